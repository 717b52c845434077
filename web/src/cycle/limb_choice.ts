/**
 * The limb choice (docs/controllers.md): which limb reaches for the ball, from the PERCEIVED
 * aimed points under the DNN (the true ones under the oracle), so it never peeks at the ball:
 *   - the ball's height h = the mean over the four limbs of their aimed points' y;
 *   - candidates: the arms when h ≥ `legHeight`, else the legs;
 *   - the candidate whose REST end effector is nearest its aimed point reaches, unless that
 *     distance is more than `maxReach`: then no limb reaches (all rest). From the rest posture,
 *     not from where each limb is: the reaching limb nears the aim, and by its current
 *     distance it would stay chosen as the aim moves across;
 *   - hysteresis: the limb reaching keeps reaching while its distance is within
 *     `switchMargin` of the best candidate's, so the choice does not flicker.
 * With `limbChoice: 'nearest'` (the ablation of the rule) the limb whose CURRENT end effector
 * is nearest its aimed point reaches, every tick, with none of the three refinements.
 *
 * Units: SI (m); world frame +Y up, the human faces +Z.
 */
import { sub, type Vec3 } from '../math/vec3';
import { LIMBS, type Limb } from '../sim/body_names';
import type { CycleParams } from './params';

/**
 * The reaching limb for each limb's aimed point (world, m), or null (module header).
 * `restEndEffector` gives a limb's end effector at its rest posture (world, m), asked once per
 * candidate; `kept` is the limb reaching now, or null.
 */
export function chooseLimb(
  aimed: Record<Limb, Vec3>,
  restEndEffector: (limb: Limb) => Vec3,
  kept: Limb | null,
  params: Pick<CycleParams, 'legHeight' | 'maxReach' | 'switchMargin'> & Partial<Pick<CycleParams, 'limbChoice'>>,
  effector?: Record<Limb, Vec3>,
): Limb | null {
  if (params.limbChoice === 'nearest') {
    if (effector === undefined) throw new Error("chooseLimb: limbChoice 'nearest' needs the current end effectors");
    return nearestLimb(aimed, effector);
  }
  const { legHeight, maxReach, switchMargin } = params;
  const height = LIMBS.reduce((sum, limb) => sum + aimed[limb][1], 0) / LIMBS.length;
  const candidates: Limb[] = height >= legHeight ? ['left_arm', 'right_arm'] : ['left_leg', 'right_leg'];
  const away = {} as Record<Limb, number>;
  for (const limb of candidates) away[limb] = Math.hypot(...sub(aimed[limb], restEndEffector(limb)));
  let best = candidates[0];
  for (const limb of candidates) if (away[limb] < away[best]) best = limb;
  if (!(away[best] <= maxReach)) return null;
  if (kept !== null && candidates.includes(kept) && away[kept] <= away[best] + switchMargin) return kept;
  return best;
}

/** The limb whose current end effector (world, m) is nearest its aimed point (the first of LIMBS on a tie). */
export function nearestLimb(aimed: Record<Limb, Vec3>, effector: Record<Limb, Vec3>): Limb {
  let best: Limb = LIMBS[0];
  let bestAway = Infinity;
  for (const limb of LIMBS) {
    const away = Math.hypot(...sub(aimed[limb], effector[limb]));
    if (away < bestAway) [best, bestAway] = [limb, away];
  }
  return best;
}
