/**
 * The reach scenario of `npm run eval` (scenarios.ts header: one controller, a seeded
 * stream, a fresh Simulation per trial; the pieces the scenarios share in common.ts).
 *
 * **reach** — target: a hand reaches a static reachable ball to within 3 cm within 1.0 s for
 * ≥ 90 % of trials. One trial: `restInHoldingPose`, the cycle in the chosen mode, `SETTLE_S`
 * with no ball, then the ball (radius 0.1) shown at a seeded point of `REACH_BOX` and held
 * there (re-placed at rest before every step) for 1.0 s. The box is in front of the chest,
 * within the arms' reach: shoulders at y ≈ 1.02 m, z ≈ −0.02 m, upper arm + forearm + hand to
 * the palm ≈ 0.64 m; the motor training targets (sample_limb_target: comfortable joint ranges,
 * holdable all the way from rest) are not exported to wasm, so the box is one the oracle
 * reaches all over (docs/journal/cycle-tunables.md); a wider one takes in points high in front
 * of the face or far out to a side that the oracle misses. Success: the end effector of the REACHING hand
 * (the cycle's reaching limb after that step's tick) — the palm centre, 1 cm palmar of the
 * hand capsule's axis — within `REACH_WITHIN_M` of the ball's SURFACE (distance to the centre
 * − radius ≤ 3 cm) at some step. A hand that was not sent (the DNN's resting limb drifting
 * onto the ball) does not count; such trials are counted apart. The hand is not stopped by
 * the ball: contacts are impulses shared by the masses and an overlap is undone by moving the
 * light ball alone (world/ball_dynamics.rs), and the ball is put back every step, so a hand
 * pushing on it passes into it (under the oracle, which aims at the centre, the palm gets
 * ≈ 2 cm inside, the hand's capsule ≈ 4 cm). "Within 3 cm" is thus from outside or inside, i.e. a palm on (or in) the
 * ball; a touch with the fingertips alone leaves the palm ≈ 10 cm off. Also reported: the
 * least palm distances to the surface (< 0: inside) and the centre, the least gap between a
 * hand's capsule and the ball (< 0: overlapping), the reaching palm's distance to the surface
 * when the trial ends (whether the hand stays on the ball or went past it), the time to reach, and which limb the
 * cycle chose (the one reaching at most control ticks). Under the DNN, at every control tick
 * with a limb reaching: how far its perceived end effector → ball vector (the limb
 * perception's, or `--limb-perception`'s) is from the true one, and that error's component
 * along the line of sight from the eyes' midpoint (the pupils') to the ball, where one eye's
 * image tells least (medians over the trial's ticks and over all ticks).
 *
 * Units: SI (m, s), angles in the JSON in degrees where the key says so.
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import { LIMBS, type Limb, type Simulation } from '../sim/simulation';
import { SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import { add, distance, dot, normalise, scale, sub, type Vec3 } from '../math/vec3';
import type { NetworkSet } from '../models/network_set';
import { startClock, type RunFigures } from './clock';
import { bodyCapsule, lerp, runTrials, segmentDistance, settle, type EvalController, type ScenarioHooks, type ScenarioOptions } from './common';
import { seededRandom } from './shots';
import { median, ratio } from './stats';

// ---- Targets (the issues' thresholds) ----

/** Reach: the palm within this of the ball's surface (m) … */
export const REACH_WITHIN_M = 0.03;
/** … within this time of the ball appearing (s) … */
export const REACH_TIME_S = 1.0;
/** … for at least this share of trials. */
export const REACH_RATE = 0.9;

// ---- Scenario parameters ----

/** Reach: ball centres (m, world), in front of the chest within the arms' reach; ball radius (m). */
export const REACH_BOX = { x: [-0.3, 0.3], y: [0.8, 1.2], z: [0.3, 0.45] } as const;
export const REACH_RADIUS_M = 0.1;

// ---- Reach ----

/** The next reach target: a ball centre uniform over REACH_BOX (m). */
export function drawReachPoint(random: () => number): Vec3 {
  return [lerp(REACH_BOX.x, random()), lerp(REACH_BOX.y, random()), lerp(REACH_BOX.z, random())];
}

/** One reach trial's outcome. */
export interface ReachRecord {
  index: number;
  ball: Vec3;
  /** The reaching hand's palm within REACH_WITHIN_M of the ball's surface at some step. */
  reached: boolean;
  /** Seconds from the ball appearing to that step, or null. */
  timeToReach: number | null;
  /** The hand that reached, or null. */
  hand: Limb | null;
  /** The hand whose palm came closest to the ball (reaching or not). */
  closestHand: Limb;
  /** Least palm → ball-surface distance over the trial (m; < 0: inside the held ball), that hand. */
  closestSurface: number;
  /** Least palm → ball-centre distance (m), that hand. */
  closestCentre: number;
  /** Least gap between either hand's capsule and the ball (m; ≤ 0 touching). */
  closestHandGap: number;
  /** The limb reaching at most control ticks (null: no limb reached at any tick). */
  chosen: Limb | null;
  /** Not reached, but a hand that was not reaching came within REACH_WITHIN_M. */
  byOtherHand: boolean;
  /** DNN: |perceived − true| end effector → ball of the reaching limb at each tick (m); [] otherwise. */
  perceivedError: number[];
  /** DNN: |that error's component along the line of sight| at each tick (m). */
  perceivedErrorAlongSight: number[];
  /** The palm of the hand reaching at the trial's end → the ball's surface then (m; < 0 inside), or null when no hand was reaching then. */
  finalSurface: number | null;
}

export interface ReachResult extends RunFigures {
  scenario: 'reach';
  controller: EvalController;
  seed: number;
  trials: number;
  reached: number;
  rate: number;
  time_to_reach_s_median: number | null;
  closest_surface_m_median: number;
  closest_centre_m_median: number;
  closest_hand_gap_m_median: number;
  /** Median over the trials with a hand reaching at the end of the palm → surface distance then (m), or null. */
  final_surface_m_median: number | null;
  /** The limb the cycle chose per trial (the one reaching at most ticks). */
  by_limb: Record<Limb | 'none', number>;
  /** Trials not reached in which a hand that was not reaching came within REACH_WITHIN_M. */
  within_by_other_hand: number;
  /** DNN: median over all ticks with a limb reaching of |perceived − true| end effector → ball (m); null otherwise. */
  perceived_error_m_median: number | null;
  /** DNN: median of that error's component along the line of sight, in absolute value (m); null otherwise. */
  perceived_error_along_sight_m_median: number | null;
  pass: boolean;
  thresholds: { within_m: number; time_s: number; rate: number };
  /** The passive body on the same trials, or null (not measured: the controller is 'none', or runReachEval alone). */
  passive: ReachPassive | null;
  /** rate − passive.rate, or null without the passive run. */
  lift: number | null;
  ball_box_m: typeof REACH_BOX;
  ball_radius_m: number;
}

/**
 * The passive body's figures on the same trials (controller 'none'; scenarios.ts measures
 * them). No limb is sent under 'none', so `reached` counts none by the rule; a hanging hand
 * that happens to be within REACH_WITHIN_M of the ball shows in `within_by_other_hand`.
 */
export interface ReachPassive {
  controller: 'none';
  trials: number;
  reached: number;
  rate: number;
  within_by_other_hand: number;
  wall_s: number;
  cpu_s: number;
}

/** `result` with the passive run's figures on the same trials and the lift over them. */
export function withReachPassive(result: ReachResult, passive: ReachResult): ReachResult {
  if (passive.controller !== 'none') throw new Error(`the passive baseline is controller 'none', got '${passive.controller}'`);
  if (passive.trials !== result.trials || passive.seed !== result.seed) {
    throw new Error(`the passive baseline must run the same trials: ${passive.trials} trials on seed ${passive.seed}, the run has ${result.trials} on seed ${result.seed}`);
  }
  const { trials, reached, rate, within_by_other_hand, wall_s, cpu_s } = passive;
  return { ...result, passive: { controller: 'none', trials, reached, rate, within_by_other_hand, wall_s, cpu_s }, lift: result.rate - rate };
}

/** Run the reach scenario (module header). */
export async function runReachEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  hooks: ScenarioHooks<ReachRecord> = {},
): Promise<ReachResult> {
  const { shots, seed, controller } = options;
  const clock = startClock(hooks);
  const random = seededRandom(seed);
  const records = await runTrials(newSimulation, shots, clock, hooks, (sim, index) =>
    reachTrial(sim, new SensorimotorCycle(sim, networks, options.cycle?.(sim)), controller, index, drawReachPoint(random)),
  );
  const reached = records.filter((r) => r.reached);
  const rate = ratio(reached.length, records.length);
  const byLimb = Object.fromEntries([...LIMBS, 'none'].map((l) => [l, 0])) as Record<Limb | 'none', number>;
  for (const r of records) byLimb[r.chosen ?? 'none']++;
  const finals = records.flatMap((r) => (r.finalSurface === null ? [] : [r.finalSurface]));
  return {
    scenario: 'reach',
    controller,
    seed,
    trials: records.length,
    reached: reached.length,
    rate,
    time_to_reach_s_median: reached.length > 0 ? median(reached.map((r) => r.timeToReach as number)) : null,
    closest_surface_m_median: median(records.map((r) => r.closestSurface)),
    closest_centre_m_median: median(records.map((r) => r.closestCentre)),
    closest_hand_gap_m_median: median(records.map((r) => r.closestHandGap)),
    final_surface_m_median: finals.length > 0 ? median(finals) : null,
    by_limb: byLimb,
    within_by_other_hand: records.filter((r) => r.byOtherHand).length,
    ...perceptionFigures(records),
    pass: rate >= REACH_RATE,
    thresholds: { within_m: REACH_WITHIN_M, time_s: REACH_TIME_S, rate: REACH_RATE },
    passive: null,
    lift: null,
    ball_box_m: REACH_BOX,
    ball_radius_m: REACH_RADIUS_M,
    ...clock.figures(),
  };
}

/** The pooled perception errors of the trials' ticks (module header), null where none was measured. */
function perceptionFigures(records: readonly ReachRecord[]): Pick<ReachResult, 'perceived_error_m_median' | 'perceived_error_along_sight_m_median'> {
  const all = records.flatMap((r) => r.perceivedError);
  const along = records.flatMap((r) => r.perceivedErrorAlongSight);
  return {
    perceived_error_m_median: all.length > 0 ? median(all) : null,
    perceived_error_along_sight_m_median: along.length > 0 ? median(along) : null,
  };
}

const ARMS = ['left_arm', 'right_arm'] as const satisfies readonly Limb[];
const HAND_BODY: Record<(typeof ARMS)[number], string> = { left_arm: 'left_hand', right_arm: 'right_hand' };

async function reachTrial(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController, index: number, ball: Vec3): Promise<ReachRecord> {
  restInHoldingPose(sim);
  await settle(sim, cycle, controller);
  const names = sim.bodyNames();
  const handBodies = ARMS.map((arm) => {
    const i = names.indexOf(HAND_BODY[arm]);
    if (i < 0) throw new Error(`reach: the body has no '${HAND_BODY[arm]}'`);
    return i;
  });
  const r = REACH_RADIUS_M;
  const steps = Math.round(REACH_TIME_S / sim.dt);
  const surface = [Infinity, Infinity];
  let gap = Infinity;
  let timeToReach: number | null = null;
  let hand: Limb | null = null;
  let byOther = false;
  const ticksBy = new Map<Limb, number>();
  const perceivedError: number[] = [];
  const perceivedErrorAlongSight: number[] = [];
  for (let k = 0; k < steps; k++) {
    sim.setBall(ball, [0, 0, 0], r);
    const before = cycle.last;
    await cycle.advance(1);
    const reaching = cycle.reachingLimb;
    const tick = cycle.last !== before ? cycle.last : null;
    if (tick !== null && reaching !== null) ticksBy.set(reaching, (ticksBy.get(reaching) ?? 0) + 1);
    if (tick !== null && tick.mode === 'dnn' && reaching !== null) {
      // Against the end effector the tick read; the line of sight from the pupils one step later (sub-mm apart).
      const error = sub(tick.limbToBall[reaching], sub(ball, tick.effector[reaching]));
      const sight = normalise(sub(ball, scale(add(sim.pupil('left'), sim.pupil('right')), 0.5)));
      perceivedError.push(Math.hypot(...error));
      perceivedErrorAlongSight.push(Math.abs(dot(error, sight)));
    }
    sim.takeBallEvents();
    const poses = sim.bodyPoses();
    const shapes = sim.bodyShapes();
    for (const [h, arm] of ARMS.entries()) {
      const d = distance(sim.endEffector(arm), ball) - r;
      surface[h] = Math.min(surface[h], d);
      const capsule = bodyCapsule(poses, shapes, handBodies[h]);
      gap = Math.min(gap, segmentDistance(ball, ball, capsule.a, capsule.b) - capsule.radius - r);
      if (d > REACH_WITHIN_M || timeToReach !== null) continue;
      if (arm === reaching) {
        timeToReach = (k + 1) * sim.dt;
        hand = arm;
      } else byOther = true;
    }
  }
  const h = surface[0] <= surface[1] ? 0 : 1;
  const last = cycle.reachingLimb;
  const finalSurface = last === 'left_arm' || last === 'right_arm' ? distance(sim.endEffector(last), ball) - r : null;
  let chosen: Limb | null = null;
  for (const [limb, n] of ticksBy) if (chosen === null || n > (ticksBy.get(chosen) ?? 0)) chosen = limb;
  return {
    index,
    ball,
    reached: timeToReach !== null,
    timeToReach,
    hand,
    closestHand: ARMS[h],
    closestSurface: surface[h],
    closestCentre: surface[h] + r,
    closestHandGap: gap,
    chosen,
    byOtherHand: timeToReach === null && byOther,
    perceivedError,
    perceivedErrorAlongSight,
    finalSurface,
  };
}

export function describeReachTrial(r: ReachRecord, done: number, total: number): string {
  const at = r.ball.map((v) => v.toFixed(2)).join(', ');
  const outcome =
    r.timeToReach !== null && r.hand !== null
      ? `reached by the ${r.hand.replace('_arm', ' hand')} at ${r.timeToReach.toFixed(3)} s`
      : `not reached${r.byOtherHand ? ' (a hand that was not reaching came within it)' : ''}`;
  return (
    `trial ${done}/${total}: ball at (${at}) m → ${outcome}; closest palm ${(100 * r.closestSurface).toFixed(1)} cm from the surface ` +
    `(${r.closestHand}, ${(100 * r.closestCentre).toFixed(1)} cm from the centre), hand–ball gap ${(100 * r.closestHandGap).toFixed(1)} cm; cycle chose ${r.chosen ?? 'no limb'}`
  );
}
