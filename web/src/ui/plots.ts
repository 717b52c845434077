/**
 * Live plots (uPlot) over the last PLOT_WINDOW_S of SIMULATED time: the eye angles (θ, φ of
 * each eye, °), the head's error to its target and each eye's gaze error to the ball (°), and
 * the distance from each hand to the ball (m). One sample per rendered frame, keyed by sim
 * time (never wall-clock), kept in a ring buffer; the charts redraw every few frames only.
 * The head error is the angle between the head's orientation and the sim's head target (the
 * one its controller pursues: the look-at toward the target or the ball).
 */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { gazeError } from '../render/vision_view';
import { EYE_NAMES, type BallState } from '../sim/simulation';

/** Simulated seconds shown. */
export const PLOT_WINDOW_S = 10;
/** Samples kept: 10 s at 60 fps even at the slowest time scale (0.1×). */
export const PLOT_CAPACITY = 6000;
/** Redraw the charts once per this many frames. */
const REDRAW_EVERY_FRAMES = 6;
const DEG = 180 / Math.PI;

/** Columns of one sample row (after time, column 0). */
export const SERIES = [
  'L θ', 'L φ', 'R θ', 'R φ', // eye angles, °
  'head', 'L gaze', 'R gaze', // head error and each eye's gaze error to the ball, °
  'L hand', 'R hand', // hand–ball distance, m
] as const;

/** The charts: title, unit and the SERIES columns (1-based, as in a row) they draw. */
const CHARTS = [
  { title: 'eye angles (°)', columns: [1, 2, 3, 4] },
  { title: 'head / gaze error (°)', columns: [5, 6, 7] },
  { title: 'hand to ball (m)', columns: [8, 9] },
] as const;
const COLOURS = ['#2563eb', '#60a5fa', '#dc2626', '#f87171'];

/** What a sample reads from the simulation (the Simulation wrapper, or a fake in tests). */
export interface PlotSim {
  readonly time: number;
  eyeAngles(eye: string): [number, number];
  headOrientation(): [number, number];
  headTarget(): [number, number];
  endEffector(limb: string): [number, number, number];
  pupil(eye: string): [number, number, number];
  gaze(eye: string): [number, number, number];
  ball(): BallState;
}

/** Fixed-capacity ring of rows [t, ...SERIES] keyed by increasing sim time (s). */
export class SampleRing {
  private readonly rows: Float64Array;
  private start = 0;
  private count = 0;

  constructor(
    readonly width: number,
    readonly capacity: number,
  ) {
    this.rows = new Float64Array(width * capacity);
  }

  get length(): number {
    return this.count;
  }

  /** Time of the newest row, or null when empty. */
  get lastTime(): number | null {
    return this.count === 0 ? null : this.rows[this.slot(this.count - 1) * this.width];
  }

  /**
   * Add a row (row[0] = sim time). A time before the newest one (a reset) starts over; the
   * same time (paused) replaces the newest row, so the x values stay strictly increasing.
   */
  push(row: ArrayLike<number>): void {
    if (row.length !== this.width) throw new RangeError(`SampleRing.push: row has ${row.length} values, expected ${this.width}`);
    const last = this.lastTime;
    if (last !== null && row[0] < last) this.clear();
    let index: number;
    if (last !== null && row[0] === last) index = this.slot(this.count - 1);
    else if (this.count < this.capacity) index = this.slot(this.count++);
    else {
      index = this.start;
      this.start = (this.start + 1) % this.capacity;
    }
    this.rows.set(row, index * this.width);
  }

  clear(): void {
    this.start = 0;
    this.count = 0;
  }

  /**
   * uPlot's data: one array per column, oldest first, of the rows within `seconds` of the
   * newest; NaN becomes null (a gap, e.g. no ball).
   */
  columns(seconds: number): (number | null)[][] {
    const out: (number | null)[][] = Array.from({ length: this.width }, () => []);
    const last = this.lastTime;
    if (last === null) return out;
    for (let i = 0; i < this.count; i++) {
      const base = this.slot(i) * this.width;
      if (this.rows[base] < last - seconds) continue;
      for (let c = 0; c < this.width; c++) {
        const v = this.rows[base + c];
        out[c].push(Number.isNaN(v) ? null : v);
      }
    }
    return out;
  }

  private slot(i: number): number {
    return (this.start + i) % this.capacity;
  }
}

/** Angle (rad) between two egocentric directions (θ toward the left, φ up). */
export function angleBetween([t1, p1]: readonly number[], [t2, p2]: readonly number[]): number {
  const a = [Math.cos(p1) * Math.sin(t1), Math.sin(p1), Math.cos(p1) * Math.cos(t1)];
  const b = [Math.cos(p2) * Math.sin(t2), Math.sin(p2), Math.cos(p2) * Math.cos(t2)];
  const cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return Math.acos(Math.min(1, Math.max(-1, cos)));
}

/** One row [t (s), ...SERIES] from the sim now. Missing values (no ball) are NaN. */
export function plotSample(sim: PlotSim, into = new Float64Array(1 + SERIES.length)): Float64Array {
  into[0] = sim.time;
  let c = 1;
  for (const eye of EYE_NAMES) {
    const [theta, phi] = sim.eyeAngles(eye);
    into[c++] = theta * DEG;
    into[c++] = phi * DEG;
  }
  into[c++] = angleBetween(sim.headOrientation(), sim.headTarget()) * DEG;
  const ball = sim.ball();
  for (const eye of EYE_NAMES) into[c++] = (gazeError(sim.pupil(eye), sim.gaze(eye), ball) ?? NaN) * DEG;
  for (const limb of ['left_arm', 'right_arm']) {
    const [x, y, z] = sim.endEffector(limb);
    into[c++] = ball.radius > 0 ? Math.hypot(x - ball.pos[0], y - ball.pos[1], z - ball.pos[2]) : NaN;
  }
  return into;
}

/** The panel: three uPlot charts, fed once per frame by `sample()`. */
export class PlotPanel {
  readonly ring = new SampleRing(1 + SERIES.length, PLOT_CAPACITY);
  private readonly charts: { chart: uPlot; columns: readonly number[] }[];
  private readonly row = new Float64Array(1 + SERIES.length);
  private frames = 0;

  constructor(
    private readonly container: HTMLElement,
    private readonly sim: PlotSim,
  ) {
    this.charts = CHARTS.map(({ title, columns }) => {
      const opts: uPlot.Options = {
        title,
        width: 300,
        height: 90,
        legend: { show: true, live: false },
        cursor: { show: false },
        scales: { x: { time: false } },
        axes: [{ size: 28 }, { size: 40 }],
        series: [{ label: 't (s)' }, ...columns.map((col, k) => ({ label: SERIES[col - 1], stroke: COLOURS[k], width: 1.5 }))],
      };
      return { chart: new uPlot(opts, [[], ...columns.map(() => [])], container), columns };
    });
  }

  /** Whether the panel is visible (the GUI's "plots" toggle and the P key). */
  get shown(): boolean {
    return !this.container.hidden;
  }

  set shown(shown: boolean) {
    this.container.hidden = !shown;
    if (shown) this.redraw();
  }

  /** Per rendered frame: take a sample; redraw every few frames while shown. */
  sample(): void {
    this.ring.push(plotSample(this.sim, this.row));
    if (++this.frames % REDRAW_EVERY_FRAMES === 0 && this.shown) this.redraw();
  }

  redraw(): void {
    const data = this.ring.columns(PLOT_WINDOW_S);
    for (const { chart, columns } of this.charts) {
      chart.setData([data[0], ...columns.map((col) => data[col])] as uPlot.AlignedData);
    }
  }
}
