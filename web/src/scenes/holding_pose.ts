/**
 * A quiet starting pose for the muscle scenes: the simulator's seated start with the arms
 * hanging at the sides (every arm joint at 0 rad; the start's raised arms are beyond what a
 * static pattern can hold), each muscle group holding it with a static least-activation
 * pattern plus a reflex (hold_pose). Returns the largest torque residual of any group (N·m).
 */
import type { Simulation } from '../sim/simulation';

/** Joint-name prefixes of the arms. */
const ARM_JOINT = /^(left|right)_(shoulder|elbow|forearm|wrist)_/;

export function restInHoldingPose(sim: Simulation): number {
  sim.reset();
  const q = sim.q();
  sim.jointNames().forEach((name, i) => {
    if (ARM_JOINT.test(name)) q[i] = 0;
  });
  sim.setQ(q);
  let residual = 0;
  for (const group of sim.muscleGroupNames()) residual = Math.max(residual, sim.holdPose(group));
  return residual;
}
