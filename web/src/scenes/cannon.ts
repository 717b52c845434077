/**
 * "Cannon" (thesis 5.3.2): the cannon 3.5 m in front of the human fires a ball at a random
 * point of its body every 2.5 s of simulated time (auto-fire, Cannon folder), and the oracle
 * follows the BALL — the sensorimotor cycle's oracle path: the eyes foveate it, the head
 * looks at it and the nearest suitable limb reaches for it (cycle/sensorimotor_cycle.ts).
 * Choose 'dnn' in Control once the networks have loaded to see the trained controllers do
 * the same from what the eyes see. Plain drags throw balls here (ui/throw_drag.ts); the right
 * button or two fingers turn the view.
 * Starts from the quiet holding pose (holding_pose.ts), the ball resting on the floor.
 */
import { DEFAULT_INTERVAL } from '../app/cannon_control';
import { createRoom, parseSupports } from '../render/environment';
import type { SceneContext, SceneInfo } from './scene';
import { restInHoldingPose } from './holding_pose';

export const CANNON_CAPTION =
  'Cannon: a shot every 2.5 s at the human; the eyes, head and nearest limb follow the ball. Drag toward the human to throw one yourself.';

/** Where the ball waits before the first shot (m): on the floor beside the cannon. */
export const BALL_AT_START: [number, number, number] = [0.5, 0.1, 3.2];

export function buildCannonScene({ scene, sim }: SceneContext): SceneInfo {
  scene.add(createRoom(parseSupports(sim.supports())));
  return {
    caption: CANNON_CAPTION,
    // From in front of the human's right side, the cannon beyond it on the right: the camera
    // frames the human, the flight and the cannon (render/camera_framer.ts).
    // Upright phones: over the human's right shoulder, the cannon beyond it.
    view: { position: [-2.6, 1.8, -1.6], target: [0, 0.9, 1.3], portrait: { position: [-1.2, 1.9, -2.2], target: [0, 0.9, 1.2] } },
    throwByDrag: true,
    display: { muscles: true, photoreceptorRays: false, gazeLines: true, retinaPanels: false },
    control: { controller: 'oracle', oracleFollows: 'ball', showTarget: false },
    cannon: { autoFire: true, interval: DEFAULT_INTERVAL },
    script: {
      restart: (s) => {
        restInHoldingPose(s);
        s.cannonPresent = true;
        s.setBall(BALL_AT_START, [0, 0, 0], 0.1);
      },
    },
  };
}
