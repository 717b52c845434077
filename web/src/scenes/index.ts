/**
 * Scene registry: `?scene=<name>` picks one builder (after the rapier.js testbed's demos).
 * To add a scene, write `scenes/<name>.ts` exporting a SceneBuilder and list it here.
 */
import type * as THREE from 'three/webgpu';
import type { Simulation } from '../sim/simulation';
import { buildDefaultScene } from './default';

/** What a scene builder may use. */
export interface SceneContext {
  /** The three.js scene to add props to (the body meshes are added separately). */
  scene: THREE.Scene;
  /** The running simulation, to place things relative to the body or set initial state. */
  sim: Simulation;
}

/** Populates a scene; runs once after the simulation is loaded. */
export type SceneBuilder = (context: SceneContext) => void;

/** Every scene by name; the first entry is the default. */
export const SCENES: Readonly<Record<string, SceneBuilder>> = {
  default: buildDefaultScene,
};

export const SCENE_NAMES: readonly string[] = Object.keys(SCENES);
