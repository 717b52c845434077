/**
 * "Reach": the oracle controller (thesis 3.3) drives the body toward a target — an orange
 * sphere in front of the chest, within the right hand's reach. Drag it with the pointer:
 * the head turns to look at it and the chosen limb (GUI "reaching limb", default the right
 * arm) reaches for it, while dragging and after release. Starts from the quiet holding pose
 * (holding_pose.ts); the oracle takes over from the first step.
 */
import { DEFAULT_TARGET } from '../app/reach_control';
import { createRoom, parseSupports } from '../render/environment';
import type { SceneContext, SceneInfo } from './scene';
import { restInHoldingPose } from './holding_pose';

export const REACH_CAPTION =
  'Reach: drag the orange target — the head looks at it and the reaching limb (right arm unless changed in Control) follows it, under the oracle.';

export function buildReachScene({ scene, sim }: SceneContext): SceneInfo {
  scene.add(createRoom(parseSupports(sim.supports())));
  return {
    caption: REACH_CAPTION,
    view: { position: [0.9, 1.35, 1.9], target: [-0.05, 0.95, 0.25] }, // in front, a little to the left
    display: { muscles: true, photoreceptorRays: false, gazeLines: true, retinaPanels: false },
    control: { controller: 'oracle', target: [...DEFAULT_TARGET], limb: 'right_arm' },
    script: { restart: (s) => void restInHoldingPose(s) },
  };
}
