/**
 * "Muscle deactivation" (thesis 5.1.1, Fig. 5.2): the head is held up by a static
 * least-squares activation pattern of the 216 neck muscles plus the stretch reflex; at
 * t = 2 s the neck group is switched off and the head drops forward under gravity; at
 * t = 4 s it is switched back on and the reflex lifts the head back up. The other groups
 * hold the body still (holding_pose.ts), so only the head moves. Runs off simulated time.
 */
import { createRoom, parseSupports } from '../render/environment';
import type { Simulation } from '../sim/simulation';
import type { SceneContext, SceneInfo, ScenePhase } from './scene';
import { restInHoldingPose } from './holding_pose';

/** When the neck muscles go off and back on, s of simulated time. */
export const NECK_OFF_AT = 2;
export const NECK_ON_AT = 4;

export const MUSCLE_DEACTIVATION_PHASES: Readonly<Record<'hold' | 'neck-off' | 'neck-on', ScenePhase>> = {
  hold: { id: 'hold', caption: 'Muscle deactivation (0–2 s): the neck muscles hold the head up.' },
  'neck-off': { id: 'neck-off', caption: 'Muscle deactivation (2–4 s): neck muscles OFF — the head drops.' },
  'neck-on': { id: 'neck-on', caption: 'Muscle deactivation (from 4 s): neck muscles back ON — the head lifts back up.' },
};

export function muscleDeactivationPhase(time: number): ScenePhase {
  const phases = MUSCLE_DEACTIVATION_PHASES;
  // Compare in whole milliseconds: the event at 2 s runs after exactly 2,000 steps.
  const ms = Math.round(time * 1000);
  if (ms < NECK_OFF_AT * 1000) return phases.hold;
  if (ms < NECK_ON_AT * 1000) return phases['neck-off'];
  return phases['neck-on'];
}

export function buildMuscleDeactivationScene({ scene, sim }: SceneContext): SceneInfo {
  scene.add(createRoom(parseSupports(sim.supports())));
  return {
    caption: MUSCLE_DEACTIVATION_PHASES.hold.caption,
    view: { position: [1.35, 1.35, 0.75], target: [0, 1.12, 0.1] }, // the head from the side
    display: { muscles: true, photoreceptorRays: false },
    script: {
      restart: (s: Simulation) => void restInHoldingPose(s),
      events: [
        { at: NECK_OFF_AT, run: (s) => s.setGroupActive('neck', false) },
        { at: NECK_ON_AT, run: (s) => s.setGroupActive('neck', true) },
      ],
      phaseAt: muscleDeactivationPhase,
    },
  };
}
