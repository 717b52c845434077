/**
 * The run's clocks: simulated, wall and CPU seconds of a scenario, and the compute of one
 * control tick measured in the closed loop (`TickTimer`).
 *
 * control_tick: after firing, the cannon scenario advances the cycle one physics step per
 * call; a step that carries a control tick (the cycle's report changed) costs the tick plus
 * the step, every other step the step alone, so cpu_ms_per_tick = mean CPU ms of the steps
 * with a tick − mean CPU ms of the steps without (wall_ms_per_tick the same on the wall
 * clock). That counts all of a tick wherever it runs — under 'dnn' the two retinas' raycast
 * and the 15 networks in onnxruntime; under 'oracle' the TypeScript targets and the Rust
 * oracle (IK, inverse dynamics, the muscle QP), which runs inside the first physics step of
 * the tick — and nothing of the per-step physics (muscles, reflex, dynamics, ball), given
 * apart as cpu_ms_per_physics_step. Under 'none' there are no ticks (null figures).
 */

/** The compute of one control tick, measured in the closed loop (module header). */
export interface ControlTickCompute {
  method: string;
  /** Control ticks per simulated second (1 / (periodSteps · dt)). */
  control_rate_hz: number;
  /** Single-step advances measured: with a tick, and without. */
  steps_with_tick: number;
  steps_without_tick: number;
  /** Mean CPU ms of a step with a tick − that of a step without (null: none measured). */
  cpu_ms_per_tick: number | null;
  /** The same on the wall clock. */
  wall_ms_per_tick: number | null;
  /** Mean CPU ms of a physics step without a tick. */
  cpu_ms_per_physics_step: number | null;
  wall_ms_per_physics_step: number | null;
}

export const CONTROL_TICK_METHOD =
  'direct: after firing, one physics step per cycle.advance call; mean CPU (wall) ms of the steps that carry a control tick minus that of the steps that do not, ' +
  'so the whole tick is counted (dnn: raycast + 15 networks; oracle: TS targets + the Rust IK/ID/QP inside the step) and the per-step physics is not; process.cpuUsage (user + system)';

/** Sums of single-step CPU and wall time, split by whether the step carried a control tick. */
export class TickTimer {
  private readonly sums = { tick: { n: 0, cpu: 0, wall: 0 }, plain: { n: 0, cpu: 0, wall: 0 } };
  controlRateHz = Number.NaN;

  /** One single-step advance: its CPU seconds, wall ms and whether a tick ran in it. */
  add(tick: boolean, cpuS: number, wallMs: number): void {
    const s = tick ? this.sums.tick : this.sums.plain;
    s.n++;
    s.cpu += cpuS * 1000;
    s.wall += wallMs;
  }

  figures(): ControlTickCompute {
    const { tick, plain } = this.sums;
    const meanOf = (s: { n: number }, total: number) => (s.n > 0 && Number.isFinite(total) ? total / s.n : null);
    const diff = (a: number | null, b: number | null) => (a !== null && b !== null ? a - b : null);
    const plainCpu = meanOf(plain, plain.cpu);
    const plainWall = meanOf(plain, plain.wall);
    return {
      method: CONTROL_TICK_METHOD,
      control_rate_hz: this.controlRateHz,
      steps_with_tick: tick.n,
      steps_without_tick: plain.n,
      cpu_ms_per_tick: diff(meanOf(tick, tick.cpu), plainCpu),
      wall_ms_per_tick: diff(meanOf(tick, tick.wall), plainWall),
      cpu_ms_per_physics_step: plainCpu,
      wall_ms_per_physics_step: plainWall,
    };
  }
}

/** CPU seconds this process has used (user + system; NaN outside Node). */
export function processCpuSeconds(): number {
  if (typeof process === 'undefined' || typeof process.cpuUsage !== 'function') return Number.NaN;
  const { user, system } = process.cpuUsage();
  return (user + system) / 1e6;
}

/** Where a run's clocks come from (tests pass fakes). */
export interface ClockHooks {
  /** Wall clock in ms (default performance.now). */
  now?: () => number;
  /** CPU seconds of this process (default Node's process.cpuUsage, user + system; NaN elsewhere). */
  cpuSeconds?: () => number;
}

/** The run's bookkeeping every scenario reports. */
export interface RunFigures {
  simulated_s: number;
  wall_s: number;
  cpu_s: number;
  sim_warnings: number;
}

/** Start a run's clock: the trials add their simulated time and warnings; `figures()` reads it. */
export function startClock(hooks: ClockHooks) {
  const now = hooks.now ?? (() => performance.now());
  const cpuSeconds = hooks.cpuSeconds ?? processCpuSeconds;
  const start = now();
  const cpuStart = cpuSeconds();
  const clock = {
    simulated: 0,
    warnings: 0,
    figures: (): RunFigures => ({ simulated_s: clock.simulated, wall_s: (now() - start) / 1000, cpu_s: cpuSeconds() - cpuStart, sim_warnings: clock.warnings }),
  };
  return clock;
}
