/**
 * The muscles as lines: each of the sim's muscles is drawn along its path (origin, via
 * points, insertion) as a polyline, all of them in one LineSegments mesh with per-vertex
 * colours — hue by group, brightness by effective activation (muscle_colors.ts). The
 * picked muscle is drawn in the highlight colour and sheathed in thin tubes (lines are one
 * pixel wide on WebGPU). Positions and colours are rewritten from the sim on every sync;
 * nothing is allocated there. Units: metres.
 */
import * as THREE from 'three/webgpu';
import type { Simulation } from '../sim/simulation';
import { HIGHLIGHT_COLOR, groupPalette, muscleColor, type Rgb } from './muscle_colors';

/** Radius of the tubes around the picked muscle, m. */
export const HIGHLIGHT_RADIUS = 0.004;
const UP = new THREE.Vector3(0, 1, 0);

export class MuscleView {
  /** The line mesh, with the highlight tubes as its child; add it to the scene once. */
  readonly lines: THREE.LineSegments;
  /** Tubes around the picked muscle's segments (one per segment, spares hidden). */
  readonly highlight = new THREE.Group();
  /** Start of each muscle's points in musclePaths() (len muscles + 1). */
  readonly offsets: Uint32Array;
  /** Group index of each muscle. */
  readonly groupIds: Uint32Array;
  /** World path points from the last sync, m, 3 per point. */
  points: Float64Array;
  private readonly palette: Rgb[];
  /** For each segment: its first point (the second is the next one) and its muscle. */
  private readonly segmentStart: Uint32Array;
  private readonly segmentMuscle: Uint32Array;
  private readonly positions: THREE.BufferAttribute;
  private readonly colors: THREE.BufferAttribute;
  private selected: number | null = null;
  private readonly scratchA = new THREE.Vector3();
  private readonly scratchB = new THREE.Vector3();

  constructor(sim: Simulation) {
    this.offsets = sim.musclePathOffsets();
    this.groupIds = sim.muscleGroupIds();
    this.palette = groupPalette(sim.muscleGroupNames());
    this.points = sim.musclePaths();
    const muscles = this.offsets.length - 1;
    const starts: number[] = [];
    const owners: number[] = [];
    for (let k = 0; k < muscles; k++) {
      for (let p = this.offsets[k]; p + 1 < this.offsets[k + 1]; p++) {
        starts.push(p);
        owners.push(k);
      }
    }
    this.segmentStart = Uint32Array.from(starts);
    this.segmentMuscle = Uint32Array.from(owners);
    const vertices = 2 * starts.length;
    this.positions = new THREE.BufferAttribute(new Float32Array(3 * vertices), 3).setUsage(THREE.DynamicDrawUsage);
    this.colors = new THREE.BufferAttribute(new Float32Array(3 * vertices), 3).setUsage(THREE.DynamicDrawUsage);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.positions);
    geometry.setAttribute('color', this.colors);
    this.lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.lines.name = 'muscles';
    // The paths move with the bones; a stale bounding sphere would cull them.
    this.lines.frustumCulled = false;
    this.lines.renderOrder = 1;
    const longest = Math.max(1, ...Array.from({ length: muscles }, (_, k) => this.offsets[k + 1] - this.offsets[k] - 1));
    const tube = new THREE.CylinderGeometry(1, 1, 1, 8, 1, true);
    const tubeMaterial = new THREE.MeshBasicMaterial({ color: new THREE.Color(...HIGHLIGHT_COLOR) });
    for (let i = 0; i < longest; i++) this.highlight.add(new THREE.Mesh(tube, tubeMaterial));
    this.highlight.name = 'picked_muscle';
    this.lines.add(this.highlight);
    this.sync(sim);
  }

  /** Number of line segments drawn (sum over muscles of points − 1). */
  get segmentCount(): number {
    return this.segmentStart.length;
  }

  /** Highlight one muscle (index) or none. */
  select(index: number | null): void {
    this.selected = index;
  }

  /** Read the current paths and effective activations from the sim into the mesh. */
  sync(sim: Simulation): void {
    if (!this.lines.visible) return;
    this.points = sim.musclePaths();
    this.update(this.points, sim.effectiveActivations());
  }

  /** Write positions (3 per path point, m) and activations (per muscle) into the buffers. */
  update(points: ArrayLike<number>, activations: ArrayLike<number>): void {
    const position = this.positions.array as Float32Array;
    const color = this.colors.array as Float32Array;
    for (let s = 0; s < this.segmentStart.length; s++) {
      const a = 3 * this.segmentStart[s];
      const o = 6 * s;
      for (let c = 0; c < 6; c++) position[o + c] = points[a + c];
      const k = this.segmentMuscle[s];
      if (k === this.selected) {
        color.set(HIGHLIGHT_COLOR, o);
      } else {
        muscleColor(this.palette[this.groupIds[k]], activations[k], color, o);
      }
      color.copyWithin(o + 3, o, o + 3);
    }
    this.positions.needsUpdate = true;
    this.colors.needsUpdate = true;
    this.placeHighlight(points);
  }

  /** Sheathe each segment of the picked muscle in a tube; hide the spare tubes. */
  private placeHighlight(points: ArrayLike<number>): void {
    const tubes = this.highlight.children;
    const k = this.selected;
    const first = k === null ? 0 : this.offsets[k];
    const segments = k === null ? 0 : this.offsets[k + 1] - first - 1;
    tubes.forEach((tube, i) => {
      tube.visible = i < segments;
      if (!tube.visible) return;
      const a = 3 * (first + i);
      const from = this.scratchA.set(points[a], points[a + 1], points[a + 2]);
      const to = this.scratchB.set(points[a + 3], points[a + 4], points[a + 5]);
      const length = from.distanceTo(to);
      tube.position.copy(from).add(to).multiplyScalar(0.5);
      tube.quaternion.setFromUnitVectors(UP, to.sub(from).normalize());
      tube.scale.set(HIGHLIGHT_RADIUS, Math.max(length, 1e-6), HIGHLIGHT_RADIUS);
    });
  }

  /** Colour of segment `s`'s first vertex (for tests). */
  segmentColor(s: number): [number, number, number] {
    const color = this.colors.array as Float32Array;
    return [color[6 * s], color[6 * s + 1], color[6 * s + 2]];
  }

  dispose(): void {
    this.lines.geometry.dispose();
    (this.lines.material as THREE.Material).dispose();
    const tube = this.highlight.children[0] as THREE.Mesh | undefined;
    tube?.geometry.dispose();
    (tube?.material as THREE.Material | undefined)?.dispose();
  }
}
