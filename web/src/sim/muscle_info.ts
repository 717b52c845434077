/** What the info panel and the page API tell about one muscle. */
import type { Simulation } from './simulation';

export interface MuscleInfo {
  name: string;
  /** Its group: neck, left_arm, right_arm, left_leg or right_leg. */
  group: string;
  /** Path length at the current pose, m. */
  length: number;
  /** Tension from the last step, N. */
  force: number;
  /** Effective activation after the reflex, in [0, 1]. */
  activation: number;
  /** Voluntary activation as set (before the reflex), in [0, 1]. */
  voluntary: number;
  /** Whether its group is switched on. */
  groupActive: boolean;
}

/** Describe the muscle called `name`; throws an Error naming an unknown one. */
export function describeMuscle(sim: Simulation, name: string): MuscleInfo {
  const i = sim.muscleIndex(name);
  const group = sim.muscleGroupNames()[sim.muscleGroupIds()[i]] ?? 'unknown';
  return {
    name,
    group,
    length: sim.muscleLengths()[i],
    force: sim.muscleTensions()[i],
    activation: sim.effectiveActivations()[i],
    voluntary: sim.activations()[i],
    groupActive: sim.isGroupActive(group),
  };
}
