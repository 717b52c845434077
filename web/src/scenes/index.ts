/**
 * Scene registry: `?scene=<name>` picks one builder (after the rapier.js testbed's demos).
 * To add a scene, write `scenes/<name>.ts` exporting a SceneBuilder and list it here.
 */
import type * as THREE from 'three/webgpu';
import type { Simulation } from '../sim/simulation';
import { buildArmWithoutMusclesScene } from './arm_without_muscles';
import { buildDefaultScene } from './default';

/** What a scene builder may use. */
export interface SceneContext {
  /** The three.js scene to add props to (the body meshes are added separately). */
  scene: THREE.Scene;
  /** The running simulation, to place things relative to the body or set initial state. */
  sim: Simulation;
}

/** What a scene tells the page once built. */
export interface SceneInfo {
  /** One line shown in the status line while the scene runs (what to watch for). */
  caption?: string;
}

/** Populates a scene; runs once after the simulation is loaded, before the body is drawn. */
export type SceneBuilder = (context: SceneContext) => SceneInfo;

/** Every scene by name; the first entry is the default. */
export const SCENES: Readonly<Record<string, SceneBuilder>> = {
  default: buildDefaultScene,
  'arm-without-muscles': buildArmWithoutMusclesScene, // thesis 5.1
};

export const SCENE_NAMES: readonly string[] = Object.keys(SCENES);
