/** The default scene: the seated human on a stool in an empty room. */
import { createFloor, createStool } from '../render/environment';
import type { SceneContext } from './index';

export function buildDefaultScene({ scene }: SceneContext): void {
  scene.add(createFloor(), createStool());
}
