/**
 * The teacher (sim-wasm/src/control/teacher.rs), typed: where a flying ball crosses a plane,
 * which plane a limb meets it on, which limb reaches, and one tick of the cycle's oracle
 * targeting. Written once, in Rust: the cycle's oracle mode runs `teacherTick`, the networks'
 * hand-written stages call `interceptPoint` and `chooseLimb`, and training synthesises from
 * the same code.
 *
 * Units: SI (m, m/s, m/s², s, rad); world frame +Y up, the human faces +Z.
 */
import { choose_limb, intercept_plane_z, intercept_point } from '../../../sim-wasm/pkg/homunculus_sim.js';
import type { Vec3 } from '../math/vec3';
import { EYE_NAMES, LIMBS, type EyeName, type Limb } from './body_names';
import { physicsCall, simConstants, type Simulation } from './simulation';

/** How the reaching limb is chosen: the rule (height split, reach limit, hysteresis) or its ablation. */
export const LIMB_CHOICES = ['rule', 'nearest'] as const;
export type LimbChoice = (typeof LIMB_CHOICES)[number];

/** The limb-choice rule's settings (m; CycleParams spells them the same). */
export interface LimbChoiceSettings {
  legHeight: number;
  maxReach: number;
  switchMargin: number;
  limbChoice?: LimbChoice;
}

/** The teacher's settings (CycleParams: interceptZ, oracleFarZ, oracleReachShare, oracleHandSpeed, flightMinSpeed and the limb choice's). */
export interface TeacherSettings extends LimbChoiceSettings {
  interceptZ: number;
  oracleFarZ: number;
  oracleReachShare: number;
  oracleHandSpeed: number;
  flightMinSpeed: number;
}

/** What one teacher tick set. */
export interface TeacherTick {
  /** Each limb's aim (world, m): where the ball's path crosses its plane, or the ball. */
  aims: Record<Limb, Vec3>;
  /** Each limb's end effector when the tick began (world, m). */
  effectors: Record<Limb, Vec3>;
  /** The limb sent to its aim, or null. */
  reaching: Limb | null;
  /** Per eye, the saccade target [θ, φ] and where the ball lay on the retina [α, β] (rad); null without a ball. */
  eyes: Record<EyeName, { target: [number, number]; retinal: [number, number] }> | null;
}

/**
 * Where a ball at `pos` (m) with velocity `vel` (m/s) crosses the plane z = `planeZ` on its
 * ballistic path under `gravity` (m/s², −Y) — or `pos` itself when it is not faster than
 * `minSpeed` (m/s), not coming toward the human (v_z ≥ 0) or already past the plane. The
 * crossing's height is kept ≥ 0 (the floor).
 */
export function interceptPoint(pos: readonly number[], vel: readonly number[], planeZ: number, gravity: number, minSpeed: number): Vec3 {
  const [x, y, z] = physicsCall('interceptPoint', () => intercept_point(Float64Array.from(pos), Float64Array.from(vel), planeZ, gravity, minSpeed));
  return [x, y, z];
}

/**
 * The plane z the teacher meets a flying ball on with one limb: the farthest z ∈ [nearZ, farZ]
 * (searched from farZ down in steps of `stepZ`) whose crossing lies within `reach` of the limb's
 * root and which the end effector, at `handSpeed` (m/s) in a straight line, gets to before the
 * ball; nearZ when none does.
 */
export function interceptPlaneZ(
  pos: readonly number[],
  vel: readonly number[],
  root: readonly number[],
  reach: number,
  effector: readonly number[],
  handSpeed: number,
  nearZ: number,
  farZ: number,
  gravity: number,
  stepZ: number = simConstants().PLANE_STEP,
): number {
  const f = (v: readonly number[]) => Float64Array.from(v);
  return physicsCall('interceptPlaneZ', () => intercept_plane_z(f(pos), f(vel), f(root), reach, f(effector), handSpeed, nearZ, farZ, gravity, stepZ));
}

/**
 * The reaching limb for each limb's aimed point (world, m), or null (docs/controllers.md,
 * stage 6): by the aimed points' mean height the arms or the legs; of those the one whose REST
 * end effector (`rest`, `Sensorimotor.restEndEffectors()`) is nearest its aim, unless beyond
 * `maxReach`; the limb reaching now (`kept`) stays while within `switchMargin` of the best.
 * `limbChoice: 'nearest'` (the rule's ablation): the limb whose CURRENT end effector
 * (`effector`, which only it reads and throws without) is nearest its aim.
 */
export function chooseLimb(
  aimed: Record<Limb, Vec3>,
  rest: Record<Limb, Vec3>,
  kept: Limb | null,
  settings: LimbChoiceSettings,
  effector?: Record<Limb, Vec3>,
): Limb | null {
  const flat = (points: Record<Limb, Vec3>) => Float64Array.from(LIMBS.flatMap((limb) => points[limb]));
  const k = physicsCall('chooseLimb', () =>
    choose_limb(
      flat(aimed),
      flat(rest),
      effector === undefined ? undefined : flat(effector),
      kept === null ? -1 : LIMBS.indexOf(kept),
      settings.legHeight,
      settings.maxReach,
      settings.switchMargin,
      settings.limbChoice ?? 'rule',
    ),
  );
  return k < 0 ? null : LIMBS[k];
}

/** The limb whose current end effector (world, m) is nearest its aimed point (the first of LIMBS on a tie). */
export function nearestLimb(aimed: Record<Limb, Vec3>, effector: Record<Limb, Vec3>): Limb {
  return chooseLimb(aimed, effector, null, { legHeight: 0, maxReach: 1, switchMargin: 0, limbChoice: 'nearest' }, effector) as Limb;
}

/**
 * One tick of the teacher on `sim`: the eyes aimed exactly at the true ball, the head looking
 * at it, each limb's aim where the ball's path crosses the limb's plane (chosen once per throw;
 * the ball itself when it is not flying at the human), the chosen limb sent there and the
 * others back to rest. The simulator's oracle then drives the muscles toward those targets.
 * Throws naming a bad setting; nothing changes then.
 */
export function teacherTick(sim: Simulation, s: TeacherSettings): TeacherTick {
  const settings = Float64Array.of(s.interceptZ, s.oracleFarZ, s.oracleReachShare, s.oracleHandSpeed, s.flightMinSpeed, s.legHeight, s.maxReach, s.switchMargin);
  const out = sim.sensorimotor.teacherTickFlat(settings, s.limbChoice ?? 'rule');
  const point = (at: number): Vec3 => [out[at], out[at + 1], out[at + 2]];
  const perLimb = (from: number) => Object.fromEntries(LIMBS.map((limb, k) => [limb, point(from + 3 * k)])) as Record<Limb, Vec3>;
  const eyes =
    out[1] === 1
      ? (Object.fromEntries(
          EYE_NAMES.map((eye, i) => [eye, { target: [out[2 + 4 * i], out[3 + 4 * i]], retinal: [out[4 + 4 * i], out[5 + 4 * i]] }]),
        ) as TeacherTick['eyes'])
      : null;
  return { reaching: out[0] < 0 ? null : LIMBS[out[0]], eyes, aims: perLimb(10), effectors: perLimb(22) };
}
