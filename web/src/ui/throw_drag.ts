/**
 * Throwing the ball by dragging on the canvas: Shift + left-drag, or any left-drag while the
 * Cannon folder's "throw by dragging" is on. The mapping (all in the world frame, m):
 *
 *   press    the ball will start where the pointer ray meets the LAUNCH plane: the plane
 *            facing the camera through the point LAUNCH_DISTANCE m from the chest toward
 *            the camera (nearer the camera than the human, so the ball flies into the scene);
 *   release  the ball will pass through where the pointer ray meets the AIM plane: the plane
 *            facing the camera through the chest (THROW_AIM) — release over what to hit;
 *   speed    from the drag's length on screen: throwSpeed(px) = 3 m/s + 0.04 m/s per px,
 *            up to 15 m/s (a longer drag throws harder and flatter), raised to the least
 *            speed that reaches the aim point at all;
 *   velocity the flatter ballistic solution through the aim point under gravity (throwVelocity).
 *
 * While dragging, a line shows launch → aim. A press on the reach target's marker still
 * drags the marker (its listener runs first); the orbit camera and the muscle pick never
 * see a throw's events (capture phase, stopped). Plain drags orbit as before.
 */
import * as THREE from 'three/webgpu';
import { cameraFacingPlane, intersectPlane, pointerRay, type Plane, type Ray } from '../render/drag_plane';
import type { Stage } from '../render/stage';
import type { Vec3 } from '../math/vec3';
import { simConstants } from '../sim/simulation';

/** The point thrown at: the chest of the seated human (m, world). */
export const THROW_AIM: Vec3 = [0, 0.95, 0.15];
/** How far in front of the chest, toward the camera, the ball starts (m). */
export const LAUNCH_DISTANCE = 1.5;
/** Speed range of a throw (m/s) and its gain per CSS pixel of drag. */
export const THROW_SPEED = { min: 3, max: 15, perPixel: 0.04 };

/** The throw speed (m/s) for a drag of `pixels` CSS px on screen (see the header). */
export function throwSpeed(pixels: number): number {
  const px = Number.isFinite(pixels) ? Math.max(0, pixels) : 0;
  return Math.min(THROW_SPEED.max, THROW_SPEED.min + THROW_SPEED.perPixel * px);
}

/**
 * The launch velocity (m/s) from `from` whose free flight under gravity g (m/s², −Y) passes
 * through `to` (g defaults to the sim's GRAVITY), at speed `speed` (m/s) or, when that cannot reach it, the least speed that
 * can (×1.02): the flatter of the two solutions, tan θ = (v² − √(v⁴ − g(gD² + 2Hv²)))/(gD),
 * D the horizontal distance, H the rise. Straight up or down (D ≈ 0): along to − from.
 */
export function throwVelocity(from: readonly number[], to: readonly number[], speed: number, g = simConstants().GRAVITY): Vec3 {
  const d = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const horizontal = Math.hypot(d[0], d[2]);
  const length = Math.hypot(d[0], d[1], d[2]);
  if (!(length > 1e-9)) throw new RangeError('throwVelocity: the launch and aim points coincide');
  if (horizontal < 1e-6 * length) return [(speed * d[0]) / length, (speed * d[1]) / length, (speed * d[2]) / length];
  // Least speed reaching (D, H): v² = g(H + √(H² + D²)).
  const least = Math.sqrt(g * (d[1] + length));
  const v = Math.max(speed, 1.02 * least);
  const v2 = v * v;
  const disc = Math.max(0, v2 * v2 - g * (g * horizontal * horizontal + 2 * d[1] * v2));
  const pitch = Math.atan((v2 - Math.sqrt(disc)) / (g * horizontal));
  const c = (v * Math.cos(pitch)) / horizontal;
  return [c * d[0], v * Math.sin(pitch), c * d[2]];
}

/** The camera-facing plane through `point`, for the camera looking along `forward`. */
function facingPlane(forward: Vec3, point: Vec3): Plane {
  return cameraFacingPlane(forward, point);
}

/** Where a throw starts: on the launch plane, under the press. Null when the ray misses it. */
export function launchPoint(ray: Ray, cameraPosition: readonly number[], forward: Vec3): Vec3 | null {
  const toCamera = [cameraPosition[0] - THROW_AIM[0], cameraPosition[1] - THROW_AIM[1], cameraPosition[2] - THROW_AIM[2]];
  const distance = Math.hypot(toCamera[0], toCamera[1], toCamera[2]);
  if (!(distance > 0)) return null;
  const along = Math.min(LAUNCH_DISTANCE, 0.6 * distance) / distance; // stays in front of a close camera
  const anchor: Vec3 = [THROW_AIM[0] + along * toCamera[0], THROW_AIM[1] + along * toCamera[1], THROW_AIM[2] + along * toCamera[2]];
  return intersectPlane(ray, facingPlane(forward, anchor));
}

/** Where a throw aims: on the plane through the chest, under the release. Null when the ray misses it. */
export function aimPoint(ray: Ray, forward: Vec3): Vec3 | null {
  return intersectPlane(ray, facingPlane(forward, THROW_AIM));
}

/** What a finished drag throws: from (m), velocity (m/s). */
export interface Throw {
  from: Vec3;
  velocity: Vec3;
}

export class ThrowDrag {
  private start: { x: number; y: number; launch: Vec3; pointerId: number } | null = null;
  /** The launch → aim preview line (add to the scene once). */
  readonly preview: THREE.Line;

  /**
   * `enabled()` says whether plain left-drags throw (the GUI's "throw by dragging");
   * `onThrow` receives each finished throw (it sets the ball; errors go to `onError`).
   */
  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly stage: Stage,
    private readonly enabled: () => boolean,
    private readonly onThrow: (thrown: Throw) => void,
    private readonly onError: (error: unknown) => void,
  ) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3).setUsage(THREE.DynamicDrawUsage));
    this.preview = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0x1a9e3f }));
    this.preview.name = 'throw-preview';
    this.preview.frustumCulled = false;
    this.preview.visible = false;
    canvas.addEventListener('pointerdown', (event) => this.press(event), { capture: true });
    canvas.addEventListener('pointermove', (event) => this.move(event), { capture: true });
    canvas.addEventListener('pointerup', (event) => this.release(event), { capture: true });
    canvas.addEventListener('pointercancel', () => this.cancel(), { capture: true });
    canvas.addEventListener('keydown', (event) => this.showMode(event.shiftKey));
    canvas.addEventListener('keyup', (event) => this.showMode(event.shiftKey));
  }

  /** Whether a throw is being dragged. */
  get dragging(): boolean {
    return this.start !== null;
  }

  /** The throw a drag from canvas pixel (x0, y0) to (x1, y1) (CSS px) makes with the camera as it is, or null when a ray misses. */
  throwFor(x0: number, y0: number, x1: number, y1: number): Throw | null {
    const launch = launchPoint(this.ray(x0, y0), this.cameraPosition(), this.forward());
    return launch === null ? null : this.throwFrom(launch, x0, y0, x1, y1);
  }

  private throwFrom(launch: Vec3, x0: number, y0: number, x1: number, y1: number): Throw | null {
    const aim = aimPoint(this.ray(x1, y1), this.forward());
    if (aim === null) return null;
    const speed = throwSpeed(Math.hypot(x1 - x0, y1 - y0));
    try {
      return { from: launch, velocity: throwVelocity(launch, aim, speed) };
    } catch {
      return null; // the aim point on the launch point: no direction
    }
  }

  private press(event: PointerEvent): void {
    if (event.button !== 0 || this.start !== null || !(event.shiftKey || this.enabled())) return;
    const launch = launchPoint(this.ray(event.offsetX, event.offsetY), this.cameraPosition(), this.forward());
    if (launch === null) return;
    event.stopImmediatePropagation(); // neither the orbit camera nor the muscle pick sees it
    event.preventDefault();
    this.canvas.focus({ preventScroll: true });
    this.canvas.setPointerCapture(event.pointerId);
    this.start = { x: event.offsetX, y: event.offsetY, launch, pointerId: event.pointerId };
    this.stage.controls.enabled = false;
    this.canvas.style.cursor = 'crosshair';
    this.drawPreview(event.offsetX, event.offsetY);
  }

  private move(event: PointerEvent): void {
    if (this.start === null) {
      if (event.buttons === 0) this.showMode(event.shiftKey);
      return;
    }
    if (event.pointerId !== this.start.pointerId) return;
    event.stopImmediatePropagation();
    this.drawPreview(event.offsetX, event.offsetY);
  }

  private release(event: PointerEvent): void {
    const start = this.start;
    if (start === null || event.pointerId !== start.pointerId) return;
    event.stopImmediatePropagation(); // not a muscle click
    const thrown = this.throwFrom(start.launch, start.x, start.y, event.offsetX, event.offsetY);
    this.cancel();
    if (this.canvas.hasPointerCapture(event.pointerId)) this.canvas.releasePointerCapture(event.pointerId);
    if (thrown === null) return;
    try {
      this.onThrow(thrown);
    } catch (error) {
      this.onError(error);
    }
  }

  private cancel(): void {
    this.start = null;
    this.preview.visible = false;
    this.stage.controls.enabled = true;
    this.canvas.style.cursor = '';
  }

  /** A crosshair over the canvas while a drag would throw. */
  private showMode(shift: boolean): void {
    if (this.start === null) this.canvas.style.cursor = shift || this.enabled() ? 'crosshair' : '';
  }

  private drawPreview(x: number, y: number): void {
    const start = this.start;
    const aim = aimPoint(this.ray(x, y), this.forward());
    if (start === null || aim === null) return;
    const position = this.preview.geometry.getAttribute('position') as THREE.BufferAttribute;
    (position.array as Float32Array).set([...start.launch, ...aim]);
    position.needsUpdate = true;
    this.preview.visible = true;
  }

  private ray(x: number, y: number): Ray {
    const { width, height } = this.stage.canvasSize();
    return pointerRay(this.stage.camera, x, y, width, height);
  }
  private forward(): Vec3 {
    const f = new THREE.Vector3();
    this.stage.camera.getWorldDirection(f);
    return [f.x, f.y, f.z];
  }
  private cameraPosition(): Vec3 {
    const p = this.stage.camera.position;
    return [p.x, p.y, p.z];
  }
}
