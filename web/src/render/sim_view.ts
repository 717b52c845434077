/**
 * Everything drawn from the simulation, synced in one place each frame: the bones
 * (body_view.ts), the muscles (muscle_view.ts) and the ball, rays and gaze lines
 * (vision_view.ts). Display toggles only show or hide; hidden parts skip their reads.
 */
import * as THREE from 'three/webgpu';
import type { DisplayParams } from '../app/display';
import type { Simulation } from '../sim/simulation';
import { BodyView } from './body_view';
import { MuscleView } from './muscle_view';
import { VisionView } from './vision_view';

export class SimView {
  readonly root = new THREE.Group();
  readonly body: BodyView;
  readonly muscles: MuscleView;
  readonly vision: VisionView;

  constructor(sim: Simulation) {
    this.root.name = 'simulation';
    this.body = new BodyView(sim);
    this.muscles = new MuscleView(sim);
    this.vision = new VisionView(sim);
    this.root.add(this.body.root, this.muscles.lines, this.vision.root);
  }

  /** Show or hide the parts named in `display`. */
  apply(display: DisplayParams): void {
    this.muscles.lines.visible = display.muscles;
    this.vision.rays.visible = display.photoreceptorRays;
    this.vision.gaze.visible = display.gazeLines;
  }

  /** Copy the sim's current state onto every visible mesh. */
  sync(sim: Simulation): void {
    this.body.sync(sim);
    this.muscles.sync(sim);
    this.vision.sync(sim);
  }

  dispose(): void {
    this.body.dispose();
    this.muscles.dispose();
    this.vision.dispose();
  }
}
