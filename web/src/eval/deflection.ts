/**
 * The cannon's two deflection rules (cannon.ts applies them to every shot), pure: no wasm and
 * no DOM, so a test feeds `DeflectionWatch` ball events by hand.
 *
 * - **strict** (the headline figure): the ball's first contact with the body is by a distal
 *   segment of a limb — a hand, forearm, foot or shank (`DISTAL_SEGMENTS`) — and the ball
 *   touches no torso, neck or head segment (`CORE_PARTS`) afterwards in that shot. A ball that
 *   glances off an upper arm or a thigh, or that a forearm only slows on its way into the chest,
 *   is not deflected.
 * - **lenient**: some segment of an arm or a leg touches the ball before the simulator's miss
 *   event, whatever touched it first (the simulator's own shot rule, world/ball_dynamics.rs).
 *
 * "The body" is the human's segments: the limbs' (part left_arm … right_leg), the neck's and
 * the skull (part "head") and the fixed torso capsules (part "torso": trunk, shoulder girdle,
 * pelvis); the stool, the floor, a slope and the cannon are not.
 *
 * The simulator closes its shot at the first limb touch and sends no event after it, so the
 * strict rule needs the rest of the shot watched by the eval: `DeflectionWatch` says which
 * outcome each rule has reached, and cannon.ts keeps stepping while the strict one is open.
 */
import { LIMBS, type Limb } from '../sim/body_names';

/** The distal segments per limb: a first touch by one of these can count as a strict deflection. */
export const DISTAL_SEGMENTS: Readonly<Record<Limb, readonly string[]>> = {
  left_arm: ['left_hand', 'left_forearm'],
  right_arm: ['right_hand', 'right_forearm'],
  left_leg: ['left_foot', 'left_shank'],
  right_leg: ['right_foot', 'right_shank'],
};
/** The parts whose touch after the first contact undoes a strict deflection: the torso capsules, and the neck's segments and the skull ("head"). */
export const CORE_PARTS = ['torso', 'head'] as const;

/** What `--scenario cannon` writes as its rule (the record says which rule made its figures). */
export const DEFLECTION_RULE = {
  strict: 'first contact with the body by a distal segment (distal_segments), and no core part (core_parts) touched afterwards in the shot',
  lenient: "a touch by any segment of an arm or a leg before the simulator's miss event",
  distal_segments: Object.values(DISTAL_SEGMENTS).flat(),
  core_parts: [...CORE_PARTS],
} as const;

/**
 * How a shot ends under the strict rule: 'deflected'; 'struck_after' (a distal segment first,
 * then the torso, neck or head); 'proximal_first' (an upper arm or a thigh first); 'core_first'
 * (the torso, neck or head first); 'untouched' (the ball never touched the body).
 */
export const SHOT_OUTCOMES = ['deflected', 'struck_after', 'proximal_first', 'core_first', 'untouched'] as const;
export type ShotOutcome = (typeof SHOT_OUTCOMES)[number];

/** The fields of a ball event the rules read (sim/simulation.ts `BallEvent`). */
export interface RuleEvent {
  kind: 'contact' | 'miss';
  time: number;
  segment: string;
  part: string;
  reason: string;
  speed: number;
}

/** The ball's first contact with the body. */
export interface BodyTouch {
  /** The body name ('right_forearm', 'skull', …; 'torso' for the fixed capsules). */
  segment: string;
  /** Its part: a limb, 'head' or 'torso'. */
  part: string;
  /** Simulated time of the contact (s, the step's end). */
  time: number;
  /** Approach speed along the contact normal (m/s, the event's). */
  approachSpeed: number;
}

const isLimb = (part: string): part is Limb => (LIMBS as readonly string[]).includes(part);
const isCore = (part: string) => (CORE_PARTS as readonly string[]).includes(part);

/** Whether `segment` of `part` is a distal segment of that limb. */
export function isDistal(part: string, segment: string): boolean {
  return isLimb(part) && DISTAL_SEGMENTS[part].includes(segment);
}

/**
 * Throws naming every distal segment missing from the body's names (`sim.bodyNames()`): a
 * renamed body would otherwise make every strict deflection vanish without a word.
 */
export function checkDistalSegments(bodyNames: readonly string[]): void {
  const missing = DEFLECTION_RULE.distal_segments.filter((s) => !bodyNames.includes(s));
  if (missing.length > 0) {
    throw new Error(`the strict deflection rule names segments the body does not have: ${missing.join(', ')} (body names: ${bodyNames.join(', ')})`);
  }
}

/**
 * One shot's contacts, event by event (module header): the first body contact, the first
 * limb touch before a miss (lenient), a core touch after the first contact, the sim's miss.
 */
export class DeflectionWatch {
  /** The first contact with the body, or null. */
  first: BodyTouch | null = null;
  /** The first non-body thing touched before the body (floor, stool_seat, …), or null. */
  firstOther: string | null = null;
  /** The limb of the first touch by any arm or leg segment before a miss (the lenient rule), or null. */
  lenientLimb: Limb | null = null;
  /** The first torso, neck or head segment touched after the first body contact, or null. */
  coreAfter: string | null = null;
  /** The sim's miss reason, when it closed the shot with a miss (no limb touched before it). */
  miss: string | null = null;

  /** Take events in the order the sim queued them; those after a miss are ignored. */
  take(events: readonly RuleEvent[]): void {
    for (const e of events) {
      if (this.miss !== null) return;
      if (e.kind === 'miss') {
        this.miss = e.reason || 'miss';
        continue;
      }
      const body = isLimb(e.part) || isCore(e.part);
      if (!body) {
        if (this.first === null && this.firstOther === null) this.firstOther = e.segment;
        continue;
      }
      if (this.first === null) this.first = { segment: e.segment, part: e.part, time: e.time, approachSpeed: e.speed };
      else if (isCore(e.part) && this.coreAfter === null) this.coreAfter = e.segment;
      if (isLimb(e.part) && this.lenientLimb === null) this.lenientLimb = e.part;
    }
  }

  /** The strict outcome so far ('deflected' while the shot runs means: not undone yet). */
  get outcome(): ShotOutcome {
    if (this.first === null) return 'untouched';
    if (isCore(this.first.part)) return 'core_first';
    if (!isDistal(this.first.part, this.first.segment)) return 'proximal_first';
    return this.coreAfter !== null ? 'struck_after' : 'deflected';
  }

  /** The limb of a strict deflection (the outcome so far), or null. */
  get strictLimb(): Limb | null {
    return this.outcome === 'deflected' ? (this.first!.part as Limb) : null;
  }

  /**
   * Whether both rules' outcomes are final before the ball is done: a limb has touched (the
   * lenient one is then final) and the strict one is already lost (only 'deflected' can still
   * change, by a later core touch).
   */
  get decided(): boolean {
    return this.lenientLimb !== null && this.outcome !== 'deflected';
  }
}
