/**
 * What a scene is: the builder's context and what it tells the page (camera, display
 * presets, the timeline ScenePlayer runs, the controller to start with). The registry of
 * scenes is index.ts; each scene is a file of its own that imports these types.
 */
import type * as THREE from 'three/webgpu';
import type { ControlPreset } from '../app/reach_control';
import type { Simulation } from '../sim/simulation';

/** What a scene builder may use. */
export interface SceneContext {
  /** The three.js scene to add props to (the body meshes are added separately). */
  scene: THREE.Scene;
  /** The running simulation, to place things relative to the body or set initial state. */
  sim: Simulation;
}

/** Display toggles a scene may preset (the user can change them afterwards). */
export interface SceneDisplay {
  muscles?: boolean;
  photoreceptorRays?: boolean;
  gazeLines?: boolean;
  skin?: boolean;
  retinaPanels?: boolean;
}

/** A stretch of a scene's timeline: a short id (for scripts) and what the user is told. */
export interface ScenePhase {
  id: string;
  caption: string;
}

/** Something a scene does once, when simulated time reaches `at` (s). */
export interface SceneEvent {
  at: number;
  run(sim: Simulation): void;
}

/** Something a scene does every `period` s of simulated time, starting at t = 0. */
export interface SceneTick {
  period: number;
  run(sim: Simulation, time: number): void;
}

/**
 * A scene's timeline, run off SIMULATED time by ScenePlayer (scene_player.ts): the physics
 * is stepped up to each event exactly, whatever the frame rate or the size of step(n).
 */
export interface SceneScript {
  /** Set up the start (t = 0): once after building, and again after every reset. */
  restart(sim: Simulation): void;
  /** One-off events, in ascending time. */
  events?: readonly SceneEvent[];
  /** Periodic actions (e.g. moving the ball at a fixed control rate). */
  ticks?: readonly SceneTick[];
  /** The phase at simulated time `time` (s), shown as the caption. */
  phaseAt?(time: number): ScenePhase;
}

/** A camera direction (position → target, m) and the points to frame with the human (m). */
export interface SceneView {
  position: [number, number, number];
  target: [number, number, number];
  include?: readonly (readonly [number, number, number])[];
}

/** What a scene tells the page once built. */
export interface SceneInfo {
  /** One line shown in the status line while the scene runs (what to watch for). */
  caption?: string;
  /**
   * Camera: the direction it looks from (position → target, world, m). The page moves the
   * camera along that direction until the human, the cannon in a scene that fires it and `include` (what
   * the human acts on, world points, m) fill the part of the view no panel covers
   * (render/camera_framer.ts); `position` is kept as it is where nothing is framed.
   * `portrait`: the view for a canvas taller than wide (a phone held upright).
   */
  view?: SceneView & { portrait?: SceneView };
  /** Plain drags throw the ball (orbiting moves to right-drag / two fingers); default false: Shift-drag throws. */
  throwByDrag?: boolean;
  display?: SceneDisplay;
  script?: SceneScript;
  /** Controller and reach target to start with (re-applied after every reset). */
  control?: ControlPreset;
  /** The cannon's auto-fire to start with (interval in simulated s). */
  cannon?: { autoFire?: boolean; interval?: number; speed?: number };
}

/** Populates a scene; runs once after the simulation is loaded, before the body is drawn. */
export type SceneBuilder = (context: SceneContext) => SceneInfo;
