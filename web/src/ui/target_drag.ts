/**
 * Dragging the reach target with the pointer: a press on the marker (within its drawn
 * radius, or a few px of a small one) grabs it, and it then moves in the camera-facing
 * plane through it (render/drag_plane.ts) until release; every move sets the target, so
 * the head and the chosen limb follow while dragging. The orbit camera is switched off
 * for the drag and the press never reaches it (nor the muscle pick): our listeners run in
 * the capture phase and stop the event. The cursor shows "grab" over the marker.
 */
import * as THREE from 'three/webgpu';
import type { ReachControl } from '../app/reach_control';
import { PlaneDrag, cameraFacingPlane, grabsSphere, pointerRay } from '../render/drag_plane';
import { projectToScreen } from '../render/muscle_picking';
import type { Stage } from '../render/stage';
import { MARKER_RADIUS } from '../render/target_marker';

export class TargetDrag {
  private drag: PlaneDrag | null = null;
  private pointerId: number | null = null;
  private readonly right = new THREE.Vector3();

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly stage: Stage,
    private readonly reach: ReachControl,
  ) {
    canvas.addEventListener('pointerdown', (event) => this.press(event), { capture: true });
    canvas.addEventListener('pointermove', (event) => this.move(event), { capture: true });
    canvas.addEventListener('pointerup', (event) => this.release(event), { capture: true });
    canvas.addEventListener('pointercancel', (event) => this.release(event), { capture: true });
  }

  /** Whether a drag is in progress. */
  get dragging(): boolean {
    return this.drag !== null;
  }

  /** The marker's centre on the canvas (CSS px, top-left origin), or null when hidden or behind the camera. */
  markerOnCanvas(): [number, number] | null {
    if (!this.reach.markerVisible) return null;
    const { width, height } = this.stage.canvasSize();
    this.stage.camera.updateMatrixWorld();
    const [x, y] = projectToScreen(this.reach.target, this.stage.camera, width, height);
    return Number.isFinite(x) ? [x, y] : null;
  }

  /** The marker's drawn radius, px (its centre and a point one radius to the camera's right). */
  private markerRadiusPx(centre: [number, number]): number {
    const { width, height } = this.stage.canvasSize();
    const camera = this.stage.camera;
    this.right.setFromMatrixColumn(camera.matrixWorld, 0).multiplyScalar(MARKER_RADIUS);
    const t = this.reach.target;
    const [x, y] = projectToScreen([t[0] + this.right.x, t[1] + this.right.y, t[2] + this.right.z], camera, width, height);
    return Number.isFinite(x) ? Math.hypot(x - centre[0], y - centre[1]) : 0;
  }

  private overMarker(event: PointerEvent): boolean {
    const centre = this.markerOnCanvas();
    return centre !== null && grabsSphere(event.offsetX, event.offsetY, centre, this.markerRadiusPx(centre));
  }

  private ray(event: PointerEvent) {
    const { width, height } = this.stage.canvasSize();
    return pointerRay(this.stage.camera, event.offsetX, event.offsetY, width, height);
  }

  private press(event: PointerEvent): void {
    if (event.button !== 0 || this.drag !== null || !this.overMarker(event)) return;
    event.stopImmediatePropagation(); // neither the orbit camera nor the muscle pick sees it
    event.preventDefault();
    this.canvas.focus({ preventScroll: true });
    this.canvas.setPointerCapture(event.pointerId);
    this.pointerId = event.pointerId;
    this.stage.controls.enabled = false;
    const forward = new THREE.Vector3();
    this.stage.camera.getWorldDirection(forward);
    const start = this.reach.target;
    this.drag = new PlaneDrag(cameraFacingPlane([forward.x, forward.y, forward.z], start), start, this.ray(event));
    this.canvas.style.cursor = 'grabbing';
  }

  private move(event: PointerEvent): void {
    if (this.drag === null) {
      if (event.buttons === 0) this.canvas.style.cursor = this.overMarker(event) ? 'grab' : '';
      return;
    }
    if (event.pointerId !== this.pointerId) return;
    event.stopImmediatePropagation();
    const point = this.drag.moveTo(this.ray(event));
    if (point === null) return;
    try {
      this.reach.setTarget(point);
    } catch {
      // Only a point at the eyes is refused: the target stays where it was.
    }
  }

  private release(event: PointerEvent): void {
    if (this.drag === null || event.pointerId !== this.pointerId) return;
    event.stopImmediatePropagation(); // a release on the marker is not a muscle click
    if (this.canvas.hasPointerCapture(event.pointerId)) this.canvas.releasePointerCapture(event.pointerId);
    this.drag = null;
    this.pointerId = null;
    this.stage.controls.enabled = true;
    this.canvas.style.cursor = 'grab';
  }
}
