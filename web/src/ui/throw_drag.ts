/**
 * Throwing the ball by dragging on the canvas: Shift + left-drag in any scene, and any
 * left-drag or one-finger drag while throwing is on (the Cannon scene; the Cannon folder's
 * "throw by dragging"), when the view turns with the right button or two fingers. The
 * mapping (all in the world frame, m):
 *
 *   press    the ball will start where the pointer ray meets the LAUNCH plane: the plane
 *            facing the camera through the point LAUNCH_DISTANCE m from the chest toward
 *            the camera (nearer the camera than the human, so the ball flies into the scene);
 *   release  the ball will pass through where the pointer ray meets the AIM plane: the plane
 *            facing the camera through the chest (THROW_AIM) — release over what to hit;
 *   speed    from the pointer's speed at release (over its last RELEASE_WINDOW_MS):
 *            throwSpeed(px/s) = 3 m/s + 0.006 m/s per px/s, up to 15 m/s (a flick throws
 *            hard and flat, a slow drag lobs), raised to the least speed that reaches the aim;
 *   velocity the flatter ballistic solution through the aim point under gravity (throwVelocity).
 *
 * While dragging, an arrow shows the ball's path at the speed of the moment. A press on the
 * reach target's marker still drags the marker (its listener runs first); the orbit camera and
 * the muscle pick never see a throw's events (capture phase, stopped). A second finger during
 * a throw cancels it and hands both fingers to the orbit camera (pinch, two-finger turn).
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
/** Speed range of a throw (m/s) and its gain per CSS px/s of pointer speed at release. */
export const THROW_SPEED = { min: 3, max: 15, perPixelPerSecond: 0.006 };
/** The pointer's release speed is measured over its last this many ms (a flick's length). */
export const RELEASE_WINDOW_MS = 80;
/** Shortest span (ms) a speed is measured over: events closer than this give no speed of their own. */
const MIN_SPAN_MS = 4;

/** The throw speed (m/s) for a pointer speed of `pixelsPerSecond` CSS px/s at release (see the header). */
export function throwSpeed(pixelsPerSecond: number): number {
  const v = Number.isFinite(pixelsPerSecond) ? Math.max(0, pixelsPerSecond) : 0;
  return Math.min(THROW_SPEED.max, THROW_SPEED.min + THROW_SPEED.perPixelPerSecond * v);
}

/** One pointer position during a drag: time (ms, event clock), x, y (CSS px). */
export type PointerSample = readonly [number, number, number];

/**
 * The pointer's speed (CSS px/s) at the last of `samples` (oldest first): the distance over
 * the last RELEASE_WINDOW_MS, reaching further back while that spans under MIN_SPAN_MS.
 * 0 for a pointer that never moved; a move faster than any clock tick counts as a flick
 * (distance over MIN_SPAN_MS).
 */
export function releaseSpeed(samples: readonly PointerSample[]): number {
  if (samples.length < 2) return 0;
  const [tEnd, xEnd, yEnd] = samples[samples.length - 1];
  let i = samples.length - 2;
  while (i > 0 && tEnd - samples[i - 1][0] <= RELEASE_WINDOW_MS) i--;
  while (i > 0 && tEnd - samples[i][0] < MIN_SPAN_MS) i--;
  const [t0, x0, y0] = samples[i];
  const distance = Math.hypot(xEnd - x0, yEnd - y0);
  return (1000 * distance) / Math.max(MIN_SPAN_MS, tEnd - t0);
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

/** Points of the arrow's path; the flight is drawn until it passes the aim plane or lands. */
const PATH_POINTS = 40;
/** Longest flight the arrow draws (s). */
const PATH_SECONDS = 1.5;
/** The arrowhead's length and radius (m). */
const HEAD = { length: 0.12, radius: 0.045 };

/**
 * The ball's free flight from `from` with `velocity` (m, m/s, gravity g along −Y) sampled at
 * `count` points, ending where it passes the camera-facing plane through `aim` (normal
 * `forward`) or reaches the floor, whichever comes first.
 */
export function flightPath(from: readonly number[], velocity: readonly number[], aim: readonly number[], forward: readonly number[], count = PATH_POINTS, g = simConstants().GRAVITY): Vec3[] {
  const along = (p: readonly number[]) => (p[0] - aim[0]) * forward[0] + (p[1] - aim[1]) * forward[1] + (p[2] - aim[2]) * forward[2];
  const at = (t: number): Vec3 => [from[0] + velocity[0] * t, from[1] + velocity[1] * t - 0.5 * g * t * t, from[2] + velocity[2] * t];
  // The end: the first crossing of the aim plane or the floor, found on a fine grid.
  let end = PATH_SECONDS;
  const start = along(from);
  for (let k = 1; k <= 300; k++) {
    const t = (PATH_SECONDS * k) / 300;
    const p = at(t);
    if (Math.sign(along(p)) !== Math.sign(start) || p[1] < 0) {
      end = t;
      break;
    }
  }
  return Array.from({ length: count }, (_, k) => at((end * k) / (count - 1)));
}

export class ThrowDrag {
  private start: { launch: Vec3; pointerId: number; samples: PointerSample[]; client: [number, number] } | null = null;
  /** The throw's path and arrowhead while dragging (add to the scene once). */
  readonly preview = new THREE.Group();
  private readonly path: THREE.Line;
  private readonly head: THREE.Mesh;

  /**
   * `enabled()` says whether plain left-drags throw (the scene, or the GUI's "throw by
   * dragging"); `onThrow` receives each finished throw (it sets the ball; errors go to `onError`).
   */
  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly stage: Stage,
    private readonly enabled: () => boolean,
    private readonly onThrow: (thrown: Throw) => void,
    private readonly onError: (error: unknown) => void,
  ) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * PATH_POINTS), 3).setUsage(THREE.DynamicDrawUsage));
    this.path = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: 0x1a9e3f }));
    this.path.frustumCulled = false;
    const cone = new THREE.ConeGeometry(HEAD.radius, HEAD.length, 16).translate(0, -HEAD.length / 2, 0); // tip at the origin
    this.head = new THREE.Mesh(cone, new THREE.MeshBasicMaterial({ color: 0x1a9e3f }));
    this.preview.add(this.path, this.head);
    this.preview.name = 'throw-preview';
    this.preview.visible = false;
    canvas.addEventListener('pointerdown', (event) => this.press(event), { capture: true });
    canvas.addEventListener('pointermove', (event) => this.move(event), { capture: true });
    canvas.addEventListener('pointerup', (event) => this.release(event), { capture: true });
    canvas.addEventListener('pointercancel', () => this.cancel(), { capture: true });
    canvas.addEventListener('keydown', (event) => this.showMode(event.shiftKey));
    canvas.addEventListener('keyup', (event) => this.showMode(event.shiftKey));
    this.applyOrbitButtons();
  }

  /** Whether a throw is being dragged. */
  get dragging(): boolean {
    return this.start !== null;
  }

  /**
   * The orbit camera's buttons for the mode: while plain drags throw, the right button turns
   * the view (Shift + right pans); otherwise three's defaults (left turns, right pans).
   */
  applyOrbitButtons(): void {
    const controls = this.stage.controls;
    controls.mouseButtons.LEFT = THREE.MOUSE.ROTATE;
    controls.mouseButtons.RIGHT = this.enabled() ? THREE.MOUSE.ROTATE : THREE.MOUSE.PAN;
  }

  /**
   * The throw a drag from canvas pixel (x0, y0) to (x1, y1) (CSS px) released at a pointer
   * speed of `pixelsPerSecond` makes with the camera as it is, or null when a ray misses.
   */
  throwFor(x0: number, y0: number, x1: number, y1: number, pixelsPerSecond: number): Throw | null {
    const launch = launchPoint(this.ray(x0, y0), this.cameraPosition(), this.forward());
    return launch === null ? null : this.throwFrom(launch, x1, y1, pixelsPerSecond);
  }

  private throwFrom(launch: Vec3, x1: number, y1: number, pixelsPerSecond: number): (Throw & { aim: Vec3 }) | null {
    const aim = aimPoint(this.ray(x1, y1), this.forward());
    if (aim === null) return null;
    try {
      return { from: launch, velocity: throwVelocity(launch, aim, throwSpeed(pixelsPerSecond)), aim };
    } catch {
      return null; // the aim point on the launch point: no direction
    }
  }

  private press(event: PointerEvent): void {
    if (this.handingOver) return; // the synthetic press given to the orbit camera
    if (this.start !== null) {
      if (event.pointerType === 'touch' && event.pointerId !== this.start.pointerId) this.handOver();
      return;
    }
    this.applyOrbitButtons(); // the GUI's "throw by dragging" may have changed
    if (event.button !== 0 || !(event.shiftKey || this.enabled())) return;
    const launch = launchPoint(this.ray(event.offsetX, event.offsetY), this.cameraPosition(), this.forward());
    if (launch === null) return;
    event.stopImmediatePropagation(); // neither the orbit camera nor the muscle pick sees it
    event.preventDefault();
    this.canvas.focus({ preventScroll: true });
    this.canvas.setPointerCapture(event.pointerId);
    this.start = { launch, pointerId: event.pointerId, samples: [[event.timeStamp, event.offsetX, event.offsetY]], client: [event.clientX, event.clientY] };
    this.stage.controls.enabled = false;
    this.canvas.style.cursor = 'crosshair';
    this.drawPreview();
  }

  private handingOver = false;

  /**
   * A second finger during a throw: cancel it and give the orbit camera the first finger (a
   * synthetic press where it is now) before the second's own press, which goes on, reaches it.
   */
  private handOver(): void {
    const first = this.start;
    if (first === null) return;
    this.cancel();
    if (this.canvas.hasPointerCapture(first.pointerId)) this.canvas.releasePointerCapture(first.pointerId);
    this.handingOver = true;
    try {
      this.canvas.dispatchEvent(
        new PointerEvent('pointerdown', { pointerId: first.pointerId, pointerType: 'touch', isPrimary: true, clientX: first.client[0], clientY: first.client[1], button: 0, buttons: 1, bubbles: true }),
      );
    } finally {
      this.handingOver = false;
    }
  }

  private move(event: PointerEvent): void {
    const start = this.start;
    if (start === null) {
      if (event.buttons === 0) this.showMode(event.shiftKey);
      return;
    }
    if (event.pointerId !== start.pointerId) return;
    event.stopImmediatePropagation();
    start.samples.push([event.timeStamp, event.offsetX, event.offsetY]);
    start.client = [event.clientX, event.clientY];
    // Keep the window and one sample before it: the speed needs nothing older.
    while (start.samples.length > 2 && event.timeStamp - start.samples[1][0] > RELEASE_WINDOW_MS) start.samples.shift();
    this.drawPreview();
  }

  private release(event: PointerEvent): void {
    const start = this.start;
    if (start === null || event.pointerId !== start.pointerId) return;
    event.stopImmediatePropagation(); // not a muscle click
    start.samples.push([event.timeStamp, event.offsetX, event.offsetY]);
    const thrown = this.throwFrom(start.launch, event.offsetX, event.offsetY, releaseSpeed(start.samples));
    this.cancel();
    if (this.canvas.hasPointerCapture(event.pointerId)) this.canvas.releasePointerCapture(event.pointerId);
    if (thrown === null) return;
    try {
      this.onThrow({ from: thrown.from, velocity: thrown.velocity });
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

  /** The arrow: the flight the throw would make if released now, with a head at its end. */
  private drawPreview(): void {
    const start = this.start;
    if (start === null) return;
    const [, x, y] = start.samples[start.samples.length - 1];
    const thrown = this.throwFrom(start.launch, x, y, releaseSpeed(start.samples));
    if (thrown === null) return;
    const points = flightPath(thrown.from, thrown.velocity, thrown.aim, this.forward());
    const position = this.path.geometry.getAttribute('position') as THREE.BufferAttribute;
    const array = position.array as Float32Array;
    points.forEach((p, k) => array.set(p, 3 * k));
    position.needsUpdate = true;
    const tip = points[points.length - 1];
    const before = points[points.length - 2];
    this.head.position.set(tip[0], tip[1], tip[2]);
    const direction = new THREE.Vector3(tip[0] - before[0], tip[1] - before[1], tip[2] - before[2]);
    if (direction.lengthSq() > 0) this.head.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction.normalize());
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
