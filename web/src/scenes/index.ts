/**
 * Scene registry: `?scene=<name>` picks one builder (after the rapier.js testbed's demos).
 * To add a scene, write `scenes/<name>.ts` exporting a SceneBuilder (the types are in
 * scene.ts) and list it here.
 */
import { buildArmWithoutMusclesScene } from './arm_without_muscles';
import { buildBallTrackingScene } from './ball_tracking';
import { buildCannonScene } from './cannon';
import { buildDefaultScene } from './default';
import { buildMuscleDeactivationScene } from './muscle_deactivation';
import { buildReachScene } from './reach';
import type { SceneBuilder } from './scene';

export type { SceneBuilder, SceneContext, SceneDisplay, SceneEvent, SceneInfo, ScenePhase, SceneScript, SceneTick } from './scene';

/** Every scene by name; the first entry is the default. */
export const SCENES: Readonly<Record<string, SceneBuilder>> = {
  default: buildDefaultScene,
  'arm-without-muscles': buildArmWithoutMusclesScene, // thesis 5.1
  'muscle-deactivation': buildMuscleDeactivationScene, // thesis 5.1.1, Fig. 5.2
  'ball-tracking': buildBallTrackingScene, // thesis 4.2, Figs. 4.8–4.10
  reach: buildReachScene, // thesis 3.3: the oracle follows a dragged target
  cannon: buildCannonScene, // thesis 5.3.2: the cannon fires balls at the human
};

export const SCENE_NAMES: readonly string[] = Object.keys(SCENES);
