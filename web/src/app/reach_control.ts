/**
 * The controller choice and the reach target, in one typed params object that the GUI
 * binds (lil-gui), the page API and the target drag drive. The target is a world point:
 * the head looks at it (the Rust look-at, from the eye midpoint) and the chosen limb's
 * end effector reaches for it, under the oracle (thesis 3.3). Everything is pushed to the
 * simulation at once; `apply()` pushes it again after a reset. Under 'dnn' the sensorimotor
 * cycle (sensorimotor_cycle.ts) drives the body from what the eyes see instead; the target
 * is kept for when the oracle comes back. With `oracleFollows: 'ball'` the oracle pursues the
 * ball instead (the cycle's oracle path: eyes foveate it, head and nearest limb go to it).
 *
 * Units: metres, radians; world frame +Y up, the human faces +Z.
 */
import { LIMBS, type Simulation } from '../sim/simulation';
import { checkControllerChoice, type AvailableController, type ControllerChoice } from './controller_choice';
import type { SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import type { Vec3 } from '../math/vec3';
import { safeString } from '../sim/show_value';
import { checkVec3 } from './cannon_control';


/** Which limb reaches for the target: one of the four, or none (the head alone follows). */
export const TARGET_LIMBS = ['right_arm', 'left_arm', 'right_leg', 'left_leg', 'none'] as const;
export type TargetLimb = (typeof TARGET_LIMBS)[number];

/** Where the target may go (world, m): a box around the seated human, above the floor. */
export const TARGET_BOUNDS = { min: [-1.2, 0.05, -0.6] as Vec3, max: [1.2, 2.0, 1.5] as Vec3 };

/** Start of the target: in front of the chest, to the right, within the right hand's reach. */
export const DEFAULT_TARGET: Vec3 = [-0.2, 0.95, 0.35];

/** What the oracle pursues: the draggable target, or the ball (through the sensorimotor cycle). */
export const ORACLE_FOLLOWS = ['target', 'ball'] as const;
export type OracleFollows = (typeof ORACLE_FOLLOWS)[number];

/** `value` if it is one of ORACLE_FOLLOWS, else an Error naming it. */
export function checkOracleFollows(value: unknown): OracleFollows {
  if ((ORACLE_FOLLOWS as readonly unknown[]).includes(value)) return value as OracleFollows;
  const shown = typeof value === 'string' ? `'${value}'` : `${safeString(value)} (${typeof value})`;
  throw new Error(`The oracle can follow ${ORACLE_FOLLOWS.map((f) => `'${f}'`).join(' or ')}, got ${shown}`);
}

/** The GUI's params object (lil-gui reads and writes these fields). */
export interface ControlParams {
  /** What the GUI shows (a refused choice only for the moment before it is reverted). */
  controller: ControllerChoice;
  /** The limb that reaches for the target. */
  limb: TargetLimb;
  /** Show (and allow dragging) the target even when the oracle is off. */
  showTarget: boolean;
  /** What the oracle pursues: the target (default) or the ball. */
  oracleFollows: OracleFollows;
}

/** What a scene may preset: the controller, the target and its limb. */
export interface ControlPreset {
  controller?: AvailableController;
  target?: Vec3;
  limb?: TargetLimb;
  showTarget?: boolean;
  oracleFollows?: OracleFollows;
}

/** `p` clamped into TARGET_BOUNDS, component by component. */
export function clampTarget(p: readonly number[]): Vec3 {
  const { min, max } = TARGET_BOUNDS;
  return [0, 1, 2].map((c) => Math.min(max[c], Math.max(min[c], p[c]))) as Vec3;
}

/** `value` if it is one of TARGET_LIMBS, else an Error naming it. */
export function checkTargetLimb(value: unknown): TargetLimb {
  if ((TARGET_LIMBS as readonly unknown[]).includes(value)) return value as TargetLimb;
  const shown = typeof value === 'string' ? `'${value}'` : `${safeString(value)} (${typeof value})`;
  throw new Error(`Unknown target limb ${shown}: expected one of ${TARGET_LIMBS.join(', ')}`);
}

export class ReachControl {
  readonly params: ControlParams = { controller: 'none', limb: 'right_arm', showTarget: false, oracleFollows: 'target' };
  /** The controller running (params.controller is what the GUI shows; the same but for a moment). */
  private active: AvailableController = 'none';
  private point: Vec3 = [...DEFAULT_TARGET];
  private headAngles: [number, number] = [0, 0];
  private readonly listeners: Array<() => void> = [];
  /** Why 'dnn' cannot run (still loading, or the file that failed), or null when it can. */
  private dnnReason: string | null = 'the controller networks are not loaded';

  /**
   * `warn` shows a message to the user (the status line) — a rejected controller choice.
   * `cycle` runs the 'dnn' controller (none: 'dnn' is never available).
   */
  constructor(
    private readonly sim: Simulation,
    private readonly warn: (message: string) => void = () => {},
    private readonly cycle: SensorimotorCycle | null = null,
  ) {}

  /** The limb the cycle sends to the ball now (while it drives), or null. */
  get reachingLimb(): string | null {
    return this.cycleDrives ? (this.cycle?.reachingLimb ?? null) : null;
  }

  /** Why 'dnn' cannot be chosen now, or null when it can. */
  get dnnUnavailable(): string | null {
    return this.cycle === null ? 'this page has no sensorimotor cycle' : this.dnnReason;
  }

  /**
   * Say whether 'dnn' can be chosen: null once the networks are loaded, else the reason
   * (shown when someone chooses it). Taking it away while 'dnn' runs (a failed control
   * tick) hands the body to the oracle, which does the same job from the true state: the
   * page goes on.
   */
  setDnnAvailability(reason: string | null): void {
    this.dnnReason = reason;
    if (reason === null || this.active !== 'dnn') return;
    this.active = 'oracle';
    this.apply();
  }

  /** The target (world, m; a copy). */
  get target(): Vec3 {
    return [...this.point];
  }
  /** The head target [θ, φ] (rad) last set toward the target. */
  get headTarget(): [number, number] {
    return [...this.headAngles];
  }
  /** The controller running. */
  get controller(): AvailableController {
    return this.active;
  }
  /** Whether the marker is drawn and draggable: under the oracle, or when shown explicitly. */
  get markerVisible(): boolean {
    return this.followsTarget || this.params.showTarget;
  }

  /** Whether the Rust oracle pursues the target now (not the ball, not another controller). */
  private get followsTarget(): boolean {
    return this.active === 'oracle' && this.params.oracleFollows === 'target';
  }
  /** Whether the cycle's oracle path pursues the ball now. */
  private get followsBall(): boolean {
    return this.active === 'oracle' && this.params.oracleFollows === 'ball' && this.cycle !== null;
  }

  /** Called after every change (the marker redraws itself). */
  onChange(listener: () => void): void {
    this.listeners.push(listener);
  }

  /** Apply a scene's preset (then push everything to the sim). Throws naming a bad value. */
  preset(preset: ControlPreset): void {
    if (preset.limb !== undefined) this.params.limb = checkTargetLimb(preset.limb);
    if (preset.showTarget !== undefined) this.params.showTarget = preset.showTarget;
    if (preset.oracleFollows !== undefined) this.params.oracleFollows = checkOracleFollows(preset.oracleFollows);
    if (preset.target !== undefined) this.point = clampTarget(preset.target);
    if (preset.controller !== undefined) this.active = checkControllerChoice(preset.controller, this.active, this.dnnUnavailable);
    this.apply();
  }

  /**
   * Choose the controller ('dnn' | 'oracle' | 'none'). 'dnn' before the networks have
   * loaded (or after they failed) or an unknown name is shown to the user and thrown,
   * naming it and why; the current one is kept.
   */
  setController(name: unknown): void {
    let choice: AvailableController;
    try {
      choice = checkControllerChoice(name, this.active, this.dnnUnavailable);
    } catch (error) {
      this.params.controller = this.active; // the GUI had already written the rejected choice
      this.warn((error as Error).message);
      throw error;
    }
    this.active = choice;
    this.apply();
  }

  /** As setController, for the GUI: a rejected choice is only shown; returns whether it took. */
  trySetController(name: unknown): boolean {
    try {
      this.setController(name);
      return true;
    } catch {
      return false;
    }
  }

  /**
   * Move the target to world point p (m; clamped into TARGET_BOUNDS) and, when given, pick
   * the limb that reaches for it. Throws naming a non-finite point or an unknown limb
   * before anything changes.
   */
  setTarget(p: readonly number[], limb?: unknown): void {
    const chosen = limb === undefined ? this.params.limb : checkTargetLimb(limb);
    const point = clampTarget(checkVec3('target', p));
    // The look-at first: it throws (keeping everything) for a point at the eyes. While the
    // cycle drives, it owns the head target: only check the point.
    this.headAngles = this.cycleDrives ? this.sim.headAnglesToward(point) : this.sim.setHeadTargetToward(point);
    this.point = point;
    this.params.limb = chosen;
    this.pushLimbTargets();
    this.notify();
  }

  /** Pick the limb that reaches for the target ('none': only the head follows). */
  setLimb(limb: unknown): void {
    this.params.limb = checkTargetLimb(limb);
    this.pushLimbTargets();
    this.notify();
  }

  /** What the oracle pursues: 'target' or 'ball'. Throws naming anything else; nothing changes then. */
  setOracleFollows(follows: unknown): void {
    this.params.oracleFollows = checkOracleFollows(follows);
    this.apply();
  }

  /** Show the marker even without the oracle (a display toggle). */
  setShowTarget(show: boolean): void {
    this.params.showTarget = show;
    this.notify();
  }

  /**
   * Push everything to the simulation: the controller (choosing the oracle or the DNN again
   * restarts its control ticks at this step, so after a reset they fall on the same steps as at the
   * start), the head target toward the target point and the limb targets. Target moves push only the targets, so dragging does not
   * disturb the fixed control rate.
   */
  apply(): void {
    this.params.controller = this.active;
    if (this.cycleDrives) {
      // The cycle sets the sim's controller ('external' or 'oracle') and restarts its ticks
      // here; it sets the head and limb targets itself.
      this.cycle!.setMode(this.active === 'dnn' ? 'dnn' : 'oracle');
      this.headAngles = this.sim.headAnglesToward(this.point);
    } else {
      if (this.cycle !== null && this.cycle.mode !== 'none') this.cycle.setMode('none');
      // Choosing 'none' again would also zero the reflex gains of a scene's holding pattern.
      if (this.active === 'oracle' || this.sim.controller !== this.active) this.sim.setController(this.active);
      this.headAngles = this.sim.setHeadTargetToward(this.point);
    }
    this.pushLimbTargets();
    this.notify();
  }

  /** Whether the sensorimotor cycle drives the targets (the DNN, or the oracle after the ball). */
  private get cycleDrives(): boolean {
    return this.active === 'dnn' || this.followsBall;
  }

  /**
   * The chosen limb reaches for the target; the others' targets are cleared (natural
   * posture). Not while the cycle drives: it sets the limb targets every tick.
   */
  private pushLimbTargets(): void {
    if (this.cycleDrives) return;
    for (const limb of LIMBS) {
      if (limb === this.params.limb) this.sim.setLimbTarget(limb, this.point);
      else this.sim.clearLimbTarget(limb);
    }
  }

  private notify(): void {
    for (const listener of this.listeners) listener();
  }
}
