/**
 * Everything drawn from the simulation, synced in one place each frame: the bones
 * (body_view.ts), the optional translucent skin (skin_view.ts), the muscles (muscle_view.ts),
 * the ball, rays, gaze lines and cannon (vision_view.ts) and the ball's trail (ball_trail.ts).
 * Display toggles only show or hide; hidden parts skip their reads.
 */
import * as THREE from 'three/webgpu';
import type { DisplayParams } from '../app/display';
import type { Simulation } from '../sim/simulation';
import { BallTrail } from './ball_trail';
import { BodyView } from './body_view';
import { MuscleView } from './muscle_view';
import { SkinView } from './skin_view';
import { VisionView } from './vision_view';

export class SimView {
  readonly root = new THREE.Group();
  readonly body: BodyView;
  readonly skin: SkinView;
  readonly muscles: MuscleView;
  readonly vision: VisionView;
  readonly trail: BallTrail;

  constructor(sim: Simulation) {
    this.root.name = 'simulation';
    this.body = new BodyView(sim);
    this.skin = new SkinView(sim);
    this.muscles = new MuscleView(sim);
    this.vision = new VisionView(sim);
    this.trail = new BallTrail(sim);
    this.root.add(this.body.root, this.skin.root, this.muscles.lines, this.vision.root, this.trail.line);
  }

  /** Show or hide the parts named in `display`. */
  apply(display: DisplayParams): void {
    this.muscles.lines.visible = display.muscles;
    this.skin.visible = display.skin;
    this.vision.rays.visible = display.photoreceptorRays;
    this.vision.gaze.visible = display.gazeLines;
  }

  /** Copy the sim's current state onto every visible mesh. */
  sync(sim: Simulation): void {
    this.body.sync(sim);
    this.skin.sync(sim);
    this.muscles.sync(sim);
    this.vision.sync(sim);
    this.trail.sync(sim);
  }

  dispose(): void {
    this.body.dispose();
    this.skin.dispose();
    this.muscles.dispose();
    this.vision.dispose();
    this.trail.dispose();
  }
}
