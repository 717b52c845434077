/**
 * "Arm without muscles" (thesis 5.1): no muscle acts yet, so the arms, which start
 * raised (the left one forward, the right one sideways), swing down under gravity and
 * oscillate until joint damping brings them to rest, while the head droops against the
 * damped springs of the cervical joints (eq. 3.1). The builder starts from that pose.
 */
import { createRoom, parseSupports } from '../render/environment';
import type { SceneContext, SceneInfo } from './scene';

export const ARM_WITHOUT_MUSCLES_CAPTION =
  'Arm without muscles: arms fall under gravity and come to rest; the head droops against its joint springs.';

export function buildArmWithoutMusclesScene({ scene, sim }: SceneContext): SceneInfo {
  sim.reset(); // the starting pose: arms raised, at rest, time 0
  scene.add(createRoom(parseSupports(sim.supports())));
  return { caption: ARM_WITHOUT_MUSCLES_CAPTION };
}
