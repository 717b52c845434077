/**
 * What the eyes see, drawn in 3-D: the ball, the cannon (cannon_view.ts), thin blue photoreceptor rays from each pupil
 * (every RAY_STRIDE-th photoreceptor, RAY_LENGTH long) and a red gaze line per eye, ending
 * on the ball when the eye looks at it, else GAZE_LENGTH along the optical axis.
 * Read from the sim on every sync into preallocated buffers. Units: metres.
 */
import * as THREE from 'three/webgpu';
import { EYE_NAMES, type BallState, type Simulation } from '../sim/simulation';
import { CannonView } from './cannon_view';
import { angleToPoint } from '../sim/gaze';
import type { Vec3 } from '../math/vec3';

/** Draw every RAY_STRIDE-th photoreceptor's ray (3,600 / 20 = 180 per eye). */
export const RAY_STRIDE = 20;
/** Length of a drawn photoreceptor ray, m. */
export const RAY_LENGTH = 0.5;
/** Length of a gaze line that misses the ball, m. */
export const GAZE_LENGTH = 3;


/**
 * Where the gaze line from `pupil` along unit `direction` ends: the first hit on the ball's
 * surface when the optical axis meets it in front of the eye, else `fallback` m along it.
 */
export function gazeEnd(pupil: Vec3, direction: Vec3, ball: BallState, fallback = GAZE_LENGTH): Vec3 {
  const oc = [ball.pos[0] - pupil[0], ball.pos[1] - pupil[1], ball.pos[2] - pupil[2]];
  const along = oc[0] * direction[0] + oc[1] * direction[1] + oc[2] * direction[2];
  const missSquared = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - along * along;
  const r2 = ball.radius * ball.radius;
  let t = fallback;
  if (ball.radius > 0 && along > 0 && missSquared <= r2) t = along - Math.sqrt(r2 - missSquared);
  return [pupil[0] + t * direction[0], pupil[1] + t * direction[1], pupil[2] + t * direction[2]];
}

/**
 * The gaze error of an eye (rad): the angle between its optical axis (unit `direction`
 * from `pupil`) and the line from the pupil to the ball's centre; 0 when it foveates the
 * ball. Null without a ball (radius 0) or with the ball at the pupil.
 */
export function gazeError(pupil: Vec3, direction: Vec3, ball: BallState): number | null {
  return ball.radius > 0 ? angleToPoint(pupil, direction, ball.pos) : null;
}

/** A LineSegments with a preallocated, dynamic position buffer of `segments` segments. */
function lineMesh(name: string, segments: number, material: THREE.LineBasicMaterial): THREE.LineSegments {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6 * segments), 3).setUsage(THREE.DynamicDrawUsage));
  const mesh = new THREE.LineSegments(geometry, material);
  mesh.name = name;
  mesh.frustumCulled = false;
  return mesh;
}

export class VisionView {
  /** Ball, rays and gaze lines; add it to the scene once. */
  readonly root = new THREE.Group();
  readonly ball: THREE.Mesh;
  readonly rays: THREE.LineSegments;
  readonly gaze: THREE.LineSegments;
  readonly cannon: CannonView;
  private readonly raysPerEye: number;

  constructor(sim: Simulation) {
    this.root.name = 'vision';
    this.ball = new THREE.Mesh(
      new THREE.SphereGeometry(1, 32, 16),
      new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.45 }),
    );
    this.ball.name = 'ball';
    this.ball.castShadow = true;
    this.raysPerEye = sim.photoreceptorDirections(EYE_NAMES[0], RAY_STRIDE).length / 3;
    this.rays = lineMesh(
      'photoreceptor_rays',
      EYE_NAMES.length * this.raysPerEye,
      new THREE.LineBasicMaterial({ color: 0x2f6bff, transparent: true, opacity: 0.55, depthWrite: false }),
    );
    this.gaze = lineMesh('gaze_lines', EYE_NAMES.length, new THREE.LineBasicMaterial({ color: 0xff1a1a }));
    this.cannon = new CannonView(sim);
    this.root.add(this.ball, this.rays, this.gaze, this.cannon.root);
    this.sync(sim);
  }

  /** Read the ball, pupils and ray directions from the sim into the meshes. */
  sync(sim: Simulation): void {
    const ball = sim.ball();
    this.ball.visible = ball.radius > 0;
    this.ball.position.set(ball.pos[0], ball.pos[1], ball.pos[2]);
    const [r, g, b] = sim.ballColor(); // the colour the retina sees, shown as sRGB like the body's
    (this.ball.material as THREE.MeshStandardMaterial).color.setRGB(r, g, b, THREE.SRGBColorSpace);
    this.ball.scale.setScalar(Math.max(ball.radius, 1e-6));
    this.cannon.sync(sim);
    if (!this.rays.visible && !this.gaze.visible) return;

    const rays = this.rays.geometry.getAttribute('position') as THREE.BufferAttribute;
    const gaze = this.gaze.geometry.getAttribute('position') as THREE.BufferAttribute;
    const rayArray = rays.array as Float32Array;
    const gazeArray = gaze.array as Float32Array;
    EYE_NAMES.forEach((eye, e) => {
      const pupil = sim.pupil(eye);
      if (this.rays.visible) {
        const directions = sim.photoreceptorDirections(eye, RAY_STRIDE);
        const n = Math.min(this.raysPerEye, directions.length / 3);
        for (let i = 0; i < n; i++) {
          const o = 6 * (e * this.raysPerEye + i);
          for (let c = 0; c < 3; c++) {
            rayArray[o + c] = pupil[c];
            rayArray[o + 3 + c] = pupil[c] + RAY_LENGTH * directions[3 * i + c];
          }
        }
      }
      if (this.gaze.visible) {
        const end = gazeEnd(pupil, sim.gaze(eye), ball);
        gazeArray.set(pupil, 6 * e);
        gazeArray.set(end, 6 * e + 3);
      }
    });
    rays.needsUpdate = true;
    gaze.needsUpdate = true;
  }

  dispose(): void {
    this.cannon.dispose();
    this.root.traverse((object) => {
      if (object instanceof THREE.Mesh || object instanceof THREE.LineSegments) {
        object.geometry.dispose();
        (object.material as THREE.Material).dispose();
      }
    });
  }
}
