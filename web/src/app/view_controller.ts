/**
 * What the user sees and picks, apart from the 3-D stage itself: the display toggles (one
 * params object, bound by the GUI, the keys and the page API), the muscle pick and its
 * card, the retina panels, the muscle colour legend (shown with the muscles) and the
 * scene's phase caption. `redraw()` is the frame's one sync-and-draw call.
 */
import { DEFAULT_DISPLAY, checkDisplay, type DisplayParams } from './display';
import { nearestPolyline, projectToScreen } from '../render/muscle_picking';
import type { SimView } from '../render/sim_view';
import type { Stage } from '../render/stage';
import type { ScenePhase } from '../scenes/scene';
import { describeMuscle, type MuscleInfo } from '../sim/muscle_info';
import { safeString } from '../sim/show_value';
import type { Simulation } from '../sim/simulation';
import type { MuscleInfoPanel } from '../ui/muscle_info_panel';
import type { RetinaPanels } from '../ui/retina_panels';

export interface ViewParts {
  sim: Simulation;
  stage: Stage;
  simView: SimView;
  panels: RetinaPanels;
  muscleCard: MuscleInfoPanel;
  /** The key to the muscles' colours (ui/muscle_legend.ts); it shows while the muscles do. */
  muscleLegend?: { shown: boolean };
  /** The running scene's phase now (null without a timeline). */
  phase: () => ScenePhase | null;
  /** Show a new caption in the status line. */
  caption: (text: string) => void;
  /** Called before syncing (e.g. the divergence monitor). */
  beforeSync?: () => void;
}

export class ViewController {
  /** The display toggles (lil-gui binds to this object). */
  readonly display: DisplayParams = { ...DEFAULT_DISPLAY };
  /** Whether each muscle group is on, mirrored from the sim every redraw (the GUI binds to it). */
  readonly groups: Record<string, boolean> = {};
  private selectedName: string | null = null;
  private shownPhase: string | null = null;
  private screenScratch = new Float32Array(0);

  constructor(private readonly parts: ViewParts) {
    for (const group of parts.sim.muscleGroupNames()) this.groups[group] = parts.sim.isGroupActive(group);
    this.applyDisplay();
  }

  /** The picked muscle's name, or null. */
  get selected(): string | null {
    return this.selectedName;
  }

  /** Change some toggles (validated; throws naming a bad key or value) and return them all. */
  setDisplay(changes: unknown): DisplayParams {
    Object.assign(this.display, checkDisplay(changes));
    this.applyDisplay();
    return { ...this.display };
  }

  /** Flip one toggle (keys m and y). */
  toggle(key: keyof DisplayParams): void {
    this.setDisplay({ [key]: !this.display[key] });
  }

  /** Push the params object to the meshes and panels (after the GUI edits it). */
  applyDisplay(): void {
    this.parts.simView.apply(this.display);
    this.parts.panels.visible = this.display.retinaPanels;
    if (this.parts.muscleLegend) this.parts.muscleLegend.shown = this.display.muscles;
    if (!this.display.muscles) this.select(null);
  }

  /** Switch a group on or off (the GUI's group checkboxes, the page API). */
  setGroupActive(group: string, active: boolean): void {
    this.parts.sim.setGroupActive(group, active);
    this.groups[group] = active;
  }

  /** Pick the muscle called `name` (throws naming an unknown one), or none for null. */
  select(name: string | null): MuscleInfo | null {
    const info = name === null ? null : describeMuscle(this.parts.sim, name);
    this.selectedName = info?.name ?? null;
    this.parts.simView.muscles.select(name === null ? null : this.parts.sim.muscleIndex(name));
    this.parts.muscleCard.show(info);
    return info;
  }

  /**
   * Pick the visible muscle line nearest canvas point (x, y) (CSS px from the top-left),
   * within a few pixels; returns its name, or null (and drops the pick) when none is near.
   */
  pickAt(x: number, y: number): string | null {
    if (!Number.isFinite(x) || !Number.isFinite(y)) {
      throw new TypeError(`pickAt: x and y must be finite canvas pixels, got ${safeString(x)}, ${safeString(y)}`);
    }
    if (!this.display.muscles) return null;
    const { stage, simView, sim } = this.parts;
    const muscles = simView.muscles;
    muscles.sync(sim);
    const { width, height } = stage.canvasSize();
    stage.camera.updateMatrixWorld();
    if (this.screenScratch.length !== (muscles.points.length / 3) * 2) {
      this.screenScratch = new Float32Array((muscles.points.length / 3) * 2);
    }
    const screen = projectToScreen(muscles.points, stage.camera, width, height, this.screenScratch);
    const pick = nearestPolyline(screen, muscles.offsets, x, y);
    const name = pick === null ? null : sim.muscleNames()[pick.index];
    this.select(name);
    return name;
  }

  /** Canvas pixel (CSS px, top-left origin) of world point p (m), or null behind the camera. */
  project(p: readonly [number, number, number]): [number, number] | null {
    const { stage } = this.parts;
    const { width, height } = stage.canvasSize();
    stage.camera.updateMatrixWorld();
    const [x, y] = projectToScreen(p, stage.camera, width, height);
    return Number.isFinite(x) ? [x, y] : null;
  }

  /** The animation frame's work: sync to the sim, then draw the 3D view. */
  redraw(force = false): void {
    this.sync(force);
    this.parts.stage.render();
  }

  /**
   * Sync everything to the sim without drawing the 3D view (the next animation frame draws
   * it); `force` redraws the retina panels now. Page-API calls use this, so a script's
   * many step() / setBall() calls cost no 3-D frames of their own: Chromium does not hold
   * back WebGPU submissions for a slow GPU, and on a software one (SwiftShader, ~1 s a
   * frame) they would pile up.
   */
  sync(force = false): void {
    const { sim, simView, panels } = this.parts;
    this.parts.beforeSync?.();
    for (const group of Object.keys(this.groups)) this.groups[group] = sim.isGroupActive(group);
    const phase = this.parts.phase();
    if (phase && phase.id !== this.shownPhase) {
      this.shownPhase = phase.id;
      this.parts.caption(phase.caption);
    }
    simView.sync(sim);
    panels.sync(sim, force);
    if (this.selectedName !== null) this.parts.muscleCard.show(describeMuscle(sim, this.selectedName));
  }
}
