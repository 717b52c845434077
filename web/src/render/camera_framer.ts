/**
 * Keeps the human framed: the camera looks from the scene's direction and stands as close as
 * it can while the human's bounding box, and what the scene adds (the cannon, points it
 * names), project inside the #stage-area element, the part of the view no panel covers
 * (render/framing.ts does the geometry). It frames again when the canvas or that area changes
 * size (a window resize, a panel shown, collapsed or moved) until the user turns or zooms the
 * view; "frame the human" (key F, the toolbar's Frame) frames now and resumes following.
 */
import * as THREE from 'three/webgpu';
import { boxCorners, frameCamera, ndcOfArea } from './framing';
import type { Stage } from './stage';
import type { Vec3 } from '../math/vec3';

/** Share of the free area's size left clear on each side, so the body does not touch a panel. */
const AREA_MARGIN = 0.06;
/** Smallest free area (CSS px) worth framing into; below it the whole canvas is used. */
const MIN_AREA_PX = 80;
/** Below this width / height of the canvas (a phone held upright) the scene's portrait view is used, if it has one. */
const PORTRAIT_ASPECT = 0.8;
/** The stage's haze (m from the camera) when the camera stands at the usual distance. */
const FOG = { near: 8, far: 20 };
/** The orbit camera's usual farthest distance (m); raised when the framing needs more. */
const MAX_ORBIT_DISTANCE = 10;

/** A view to frame from: the camera's direction and the scene's points to keep in view (m). */
export interface FramedView {
  position: readonly number[];
  target: readonly number[];
  include?: readonly (readonly number[])[];
}

/** The world box of the meshes of `object` that are drawn (Box3.setFromObject also counts hidden ones: a muzzle flash, a spare part). */
export function visibleBox(object: THREE.Object3D, box: THREE.Box3): THREE.Box3 {
  box.makeEmpty();
  object.updateWorldMatrix(true, true);
  const part = new THREE.Box3();
  object.traverseVisible((child) => {
    const geometry = (child as THREE.Mesh).isMesh ? (child as THREE.Mesh).geometry : null;
    if (geometry === null) return;
    if (geometry.boundingBox === null) geometry.computeBoundingBox();
    if (geometry.boundingBox === null) return;
    box.union(part.copy(geometry.boundingBox).applyMatrix4(child.matrixWorld));
  });
  return box;
}

export interface FramerParts {
  stage: Stage;
  canvas: HTMLCanvasElement;
  /** The element marking the uncovered part of the view (same coordinates as the canvas). */
  area: HTMLElement;
  /** The human: its bounding box is framed. */
  human: THREE.Object3D;
  /** Further objects framed while visible (the cannon). */
  extras: () => readonly THREE.Object3D[];
}

export class CameraFramer {
  private landscape: { forward: Vec3; include: readonly (readonly number[])[] } = { forward: [-1.5, -0.53, -2.15], include: [] };
  private portrait: { forward: Vec3; include: readonly (readonly number[])[] } | null = null;
  private following = true;
  private dirty = true;
  private readonly observer: ResizeObserver;
  private readonly box = new THREE.Box3();

  constructor(private readonly parts: FramerParts) {
    this.observer = new ResizeObserver(() => (this.dirty = true));
    this.observer.observe(parts.canvas);
    this.observer.observe(parts.area);
    // The user turning or zooming the view takes it over until "frame the human".
    parts.stage.controls.addEventListener('start', () => (this.following = false));
  }

  /** Whether the camera still follows the layout (false once the user moved it). */
  get isFollowing(): boolean {
    return this.following;
  }

  /**
   * The scene's view (the direction from `position` to `target`, extra points to frame) and,
   * optionally, the one for a canvas taller than wide (a phone held upright).
   */
  setSceneView(view: FramedView, portrait?: FramedView): void {
    const of = (v: FramedView) => ({ forward: [v.target[0] - v.position[0], v.target[1] - v.position[1], v.target[2] - v.position[2]] as Vec3, include: v.include ?? [] });
    this.landscape = of(view);
    this.portrait = portrait ? of(portrait) : null;
    this.parts.stage.setView(view.position, view.target);
    this.frameNow();
  }

  /** Frame at the next update and keep following the layout (key F). */
  frameNow(): void {
    this.following = true;
    this.dirty = true;
  }

  /** A view set from outside (the page API): kept as given, no longer following. */
  release(): void {
    this.following = false;
  }

  /** Frame if the layout changed while following (once per animation frame, after the body's sync). */
  update(): void {
    if (!this.dirty || !this.following) return;
    this.dirty = false;
    const points = this.points();
    if (points.length === 0) return;
    const { stage, canvas, area } = this.parts;
    const c = canvas.getBoundingClientRect();
    const a = area.getBoundingClientRect();
    if (c.width < 1 || c.height < 1) return;
    const free = a.width >= MIN_AREA_PX && a.height >= MIN_AREA_PX ? { left: a.left - c.left, top: a.top - c.top, width: a.width, height: a.height } : { left: 0, top: 0, width: c.width, height: c.height };
    const camera = stage.camera;
    const upright = c.width / c.height < PORTRAIT_ASPECT;
    const view = this.portrait !== null && upright ? this.portrait : this.landscape;
    const { position, target } = frameCamera([...points, ...view.include], view.forward, camera.fov, c.width / c.height, ndcOfArea(free, c.width, c.height, AREA_MARGIN));
    // The orbit camera clamps its distance: let it keep the framed one (a cannon 3.5 m away, a tall phone).
    const distance = Math.hypot(position[0] - target[0], position[1] - target[1], position[2] - target[2]);
    stage.controls.maxDistance = Math.max(MAX_ORBIT_DISTANCE, 1.5 * distance);
    stage.setView(position, target);
    // The haze starts behind what is framed, so a far camera does not wash the human out.
    const fog = stage.scene.fog;
    if (fog instanceof THREE.Fog) [fog.near, fog.far] = [Math.max(FOG.near, distance + 4), Math.max(FOG.far, distance + 14)];
  }

  /** The canvas rectangle (CSS px) the human's 3-D box projects into, or null when it reaches behind the camera. */
  humanOnCanvas(): { left: number; top: number; right: number; bottom: number } | null {
    const { stage, human } = this.parts;
    visibleBox(human, this.box);
    if (this.box.isEmpty()) return null;
    const { width, height } = stage.canvasSize();
    stage.camera.updateMatrixWorld();
    const rect = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
    const v = new THREE.Vector3();
    for (const corner of boxCorners(this.box.min.toArray(), this.box.max.toArray())) {
      v.set(corner[0], corner[1], corner[2]).applyMatrix4(stage.camera.matrixWorldInverse);
      if (v.z >= 0) return null; // at or behind the camera
      v.applyMatrix4(stage.camera.projectionMatrix);
      const x = ((v.x + 1) / 2) * width;
      const y = ((1 - v.y) / 2) * height;
      rect.left = Math.min(rect.left, x);
      rect.right = Math.max(rect.right, x);
      rect.top = Math.min(rect.top, y);
      rect.bottom = Math.max(rect.bottom, y);
    }
    return rect;
  }

  /** The human's box corners and the visible extras' (m, world). */
  private points(): Vec3[] {
    const points: Vec3[] = [];
    const add = (object: THREE.Object3D) => {
      visibleBox(object, this.box);
      if (!this.box.isEmpty()) points.push(...boxCorners(this.box.min.toArray(), this.box.max.toArray()));
    };
    add(this.parts.human);
    for (const extra of this.parts.extras()) if (extra.visible) add(extra);
    return points;
  }

  dispose(): void {
    this.observer.disconnect();
  }
}
