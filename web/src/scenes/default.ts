/** The default scene: the seated human on the simulated stool in an empty room. */
import { createRoom, parseSupports } from '../render/environment';
import type { SceneContext, SceneInfo } from './scene';

export function buildDefaultScene({ scene, sim }: SceneContext): SceneInfo {
  scene.add(createRoom(parseSupports(sim.supports())));
  return {};
}
