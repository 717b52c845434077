/**
 * Limb perception's side of the sensorimotor cycle (step 4 of sensorimotor_cycle.ts's header):
 * what the limb-perception nets read beside the ONV (`posture`, `limbPerceptionInput`), how
 * the limbs' answers become one ball (`limbConsensus`), and where the vectors come from in
 * diagnostics (`LIMB_PERCEPTION_SOURCES`, `vergencePoint`). No simulator calls: the cycle
 * reads the state and passes it in.
 *
 * Units: SI (m, rad); world frame +Y up, the human faces +Z.
 */
import { LIMBS, type EyeName, type Limb } from '../sim/simulation';

import { dot, sub, type Vec3 } from '../math/vec3';

/**
 * Where the DNN's end effector → ball vectors come from (step 4 of the header):
 * - 'nets': the limb-perception nets, in consensus (the product): each limb's answer (both
 *   eyes' mean) put at its end effector says where the ball is; the ball is the per-axis
 *   median of those four places (`limbConsensus`), and each limb's vector runs from its end
 *   effector to it. A limb's own net is worst where it matters most, with its hand near the
 *   ball, where the scenes it learnt from are few, while the resting limbs still see the ball
 *   well: the median takes the reaching limb's error out;
 * - 'nets-per-limb': each limb's vector from its own two nets, as the thesis has it (a
 *   diagnostic: `npm run eval -- --limb-perception nets-per-limb`);
 * - 'truth': ball − end effector from the simulator's state, which the body cannot know: a
 *   diagnostic of how much the perception nets cost (`npm run eval -- --limb-perception truth`);
 * - 'vergence': the ball where the two gaze lines pass closest (`vergencePoint`, the eyes
 *   aimed by the foveation nets) − end effector, from what the body does know (its eyes' and
 *   limbs' poses); the nets' vector where the lines do not meet in front of the eyes. A
 *   diagnostic of what depth from vergence would give; the limb-perception nets are not used.
 */
export const LIMB_PERCEPTION_SOURCES = ['nets', 'nets-per-limb', 'truth', 'vergence'] as const;
export type LimbPerceptionSource = (typeof LIMB_PERCEPTION_SOURCES)[number];

/**
 * Where the limbs together put the ball (world, m): the per-axis median of each limb's end
 * effector + its perceived vector (with four limbs, the mean of the middle two).
 */
export function limbConsensus(effector: Record<Limb, Vec3>, toBall: Record<Limb, Vec3>): Vec3 {
  return [0, 1, 2].map((c) => {
    const v = LIMBS.map((limb) => effector[limb][c] + toBall[limb][c]).sort((a, b) => a - b);
    const m = v.length >> 1;
    return v.length % 2 === 1 ? v[m] : (v[m - 1] + v[m]) / 2;
  }) as Vec3;
}

/**
 * What the body knows of its own pose as it looks (the limb-perception nets' posture input,
 * Rust `Simulation::posture`): [θ_L, φ_L, θ_R, φ_R (rad, sim.eyeAngles), q (rad, sim.q(),
 * jointNames order)].
 */
export function posture(eyeAngles: Record<EyeName, readonly [number, number]>, q: Float64Array): Float32Array {
  const row = new Float32Array(4 + q.length);
  row.set(eyeAngles.left);
  row.set(eyeAngles.right, 2);
  row.set(q, 4);
  return row;
}

/**
 * A limb-perception net's input row of `width` values: [ONV, posture] — or the ONV alone for
 * nets trained on it (limb-perception data before version 4). Throws naming the net when its
 * width is neither.
 */
export function limbPerceptionInput(name: string, width: number, onv: Float32Array, pose: Float32Array): Float32Array {
  if (width === onv.length) return onv;
  if (width !== onv.length + pose.length) {
    throw new Error(`${name} takes ${width} inputs; the page gives the ONV (${onv.length}) and the posture (${pose.length}): ` +
      `${onv.length + pose.length}, or the ONV alone`);
  }
  const row = new Float32Array(width);
  row.set(onv);
  row.set(pose, onv.length);
  return row;
}

/**
 * The point (world, m) midway between the closest points of the two gaze lines p + t·g
 * (t > 0), or null where they are parallel or meet behind an eye.
 */
export function vergencePoint(pl: Vec3, gl: Vec3, pr: Vec3, gr: Vec3): Vec3 | null {
  const w = sub(pl, pr);
  const a = dot(gl, gl), b = dot(gl, gr), c = dot(gr, gr), d = dot(gl, w), e = dot(gr, w);
  const den = a * c - b * b;
  if (den <= 1e-12 * a * c) return null;
  const t = (b * e - c * d) / den;
  const u = (a * e - b * d) / den;
  if (!(t > 0 && u > 0)) return null;
  return [0, 1, 2].map((k) => (pl[k] + t * gl[k] + pr[k] + u * gr[k]) / 2) as Vec3;
}
