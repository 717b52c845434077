//! The fidelity scenario (web/src/eval/fidelity.ts), the simulator's eye motions
//! (sim-wasm/src/retina/saccade.rs through the wasm) and the cycle's visual delay line
//! (web/src/cycle/visual_delay.ts), with the real wasm module and the oracle: the thesis's
//! eye moves every saccade at 900°/s, the main-sequence eye's peak speed and duration grow
//! with amplitude within the human ranges, the eye motion survives a reset and a bad name is
//! refused by name, the delay line hands back what it held `delay` ticks before, and the
//! scenario's figures under the oracle are what each eye gives.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DelayLine } from '../../web/src/cycle/visual_delay';
import { SensorimotorCycle } from '../../web/src/cycle/sensorimotor_cycle';
import { parseEvalArgs } from '../../web/src/eval/cli';
import { FIDELITY_HUMAN, runFidelityEval } from '../../web/src/eval/fidelity';
import { correlation } from '../../web/src/eval/stats';
import { Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
const DEG = Math.PI / 180;

/** Peak speed (deg/s) and duration (ms, steps with the eye moving) of a saccade of `deg` from rest. */
async function saccade(motion: 'thesis' | 'main_sequence', deg: number): Promise<{ peak: number; durationMs: number }> {
  const sim = await Simulation.load(bytes);
  try {
    sim.setEyeMotion(motion);
    sim.setEyeTarget('left', deg * DEG, 0);
    let last = sim.eyeAngles('left')[0];
    let peak = 0;
    let moving = 0;
    for (let k = 0; k < 400; k++) {
      sim.step(1);
      const now = sim.eyeAngles('left')[0];
      const speed = Math.abs(now - last) / DEG / sim.dt;
      if (speed > 1e-6) moving++;
      peak = Math.max(peak, speed);
      last = now;
    }
    expect(last).toBeCloseTo(deg * DEG, 12);
    return { peak, durationMs: moving * sim.dt * 1e3 };
  } finally {
    sim.free();
  }
}

describe('eye motion', () => {
  it('thesis: every saccade at 900°/s; main sequence: peak speed and duration grow with amplitude, in the human ranges', async () => {
    for (const deg of [5, 20, 40]) {
      const { peak } = await saccade('thesis', deg);
      expect(peak).toBeCloseTo(900, 6);
    }
    const figures = [];
    for (const deg of [5, 10, 20, 40]) figures.push({ deg, ...(await saccade('main_sequence', deg)) });
    for (let i = 1; i < figures.length; i++) {
      expect(figures[i].peak).toBeGreaterThan(figures[i - 1].peak);
      expect(figures[i].durationMs).toBeGreaterThan(figures[i - 1].durationMs);
    }
    const { intercept_ms, slope_ms_per_deg, tolerance_ms } = FIDELITY_HUMAN.saccade_duration_ms;
    for (const f of figures) expect(Math.abs(f.durationMs - (intercept_ms + slope_ms_per_deg * f.deg))).toBeLessThanOrEqual(tolerance_ms);
    const [lo, hi] = FIDELITY_HUMAN.saccade_peak_deg_s.saturation;
    expect(figures[3].peak).toBeGreaterThanOrEqual(lo);
    expect(figures[3].peak).toBeLessThanOrEqual(hi);
  });

  it('is kept by reset, and a bad name is refused by name with the motion kept', async () => {
    const sim = await Simulation.load(bytes);
    try {
      expect(sim.eyeMotion).toBe('thesis');
      sim.setEyeMotion('main_sequence');
      sim.reset();
      expect(sim.eyeMotion).toBe('main_sequence');
      expect(() => sim.setEyeMotion('quick' as never)).toThrow(/eye motion.*main_sequence.*'quick'/);
      expect(sim.eyeMotion).toBe('main_sequence');
    } finally {
      sim.free();
    }
  });
});

describe('visual delay line', () => {
  it('hands back the value pushed `delay` ticks before (the oldest while fewer are held), and forgets on reset', () => {
    const line = new DelayLine<number>(2);
    expect([1, 2, 3, 4, 5].map((v) => line.push(v))).toEqual([1, 1, 1, 2, 3]);
    line.reset();
    expect(line.push(9)).toBe(9);
    const none = new DelayLine<number>(0);
    expect([7, 8].map((v) => none.push(v))).toEqual([7, 8]);
    expect(() => new DelayLine(1.5)).toThrow(/integer ≥ 0/);
  });

  it('the cycle refuses a latency out of range, by name', async () => {
    const sim = await Simulation.load(bytes);
    try {
      expect(() => new SensorimotorCycle(sim, null, { visualLatencyS: -0.1 })).toThrow(/visualLatencyS.*-0.1/);
      expect(() => new SensorimotorCycle(sim, null, { visualLatencyS: Number.NaN })).toThrow(/visualLatencyS.*NaN/);
      expect(new SensorimotorCycle(sim, null, { visualLatencyS: 0.1 }).params.visualLatencyS).toBe(0.1);
    } finally {
      sim.free();
    }
  });
});

describe('fidelity scenario', () => {
  it('the command line takes --eye and --visual-latency and refuses what does not fit', () => {
    const args = parseEvalArgs(['--scenario', 'fidelity', '--eye', 'main_sequence', '--visual-latency', '100']);
    expect([args.scenario, args.eye, args.visualLatencyMs, args.shots]).toEqual(['fidelity', 'main_sequence', 100, 5]);
    expect(() => parseEvalArgs(['--eye', 'fast'])).toThrow(/--eye 'fast'/);
    expect(() => parseEvalArgs(['--visual-latency', '-5'])).toThrow(/--visual-latency/);
    expect(() => parseEvalArgs(['--controller', 'oracle', '--visual-latency', '50'])).toThrow(/needs --controller dnn/);
    expect(() => parseEvalArgs(['--scenario', 'fidelity', '--controller', 'none'])).toThrow(/dnn or oracle/);
  });

  it('correlation: 1 with itself, −1 reversed', () => {
    const a = [1, 3, 2, 5, 4];
    expect(correlation(a, a)).toBeCloseTo(1, 12);
    expect(correlation(a, a.map((v) => -v))).toBeCloseTo(-1, 12);
  });

  it(
    'oracle: the thesis eye saccades at 900°/s, the main-sequence eye as the human main sequence; pursuit and reaches measured',
    async () => {
      const run = async (motion: 'thesis' | 'main_sequence') =>
        runFidelityEval(
          async () => {
            const sim = await Simulation.load(bytes);
            sim.setEyeMotion(motion);
            return sim;
          },
          null,
          { shots: 1, seed: 1, controller: 'oracle' },
        );
      const thesis = await run('thesis');
      const main = await run('main_sequence');
      expect([thesis.eye_motion, main.eye_motion]).toEqual(['thesis', 'main_sequence']);
      const big = (r: typeof thesis) => r.saccades.main_sequence.find((m) => m.step_deg === 20)!;
      expect(big(thesis).peak_deg_s).toBeCloseTo(900, 0);
      const p = big(main).peak_deg_s!;
      expect(p).toBeGreaterThan(400);
      expect(p).toBeLessThan(700);
      // The duration fit of the main-sequence eye near its model (2.2 ms/° + 21 ms); the thesis's far flatter.
      expect(main.saccades.duration_fit!.slope_ms_per_deg).toBeGreaterThan(1.5);
      expect(thesis.saccades.duration_fit!.slope_ms_per_deg).toBeLessThan(1.5);
      for (const r of [thesis, main]) {
        expect(r.saccades.trials.every((t) => t.finalErrorDeg < 1)).toBe(true);
        expect(r.pursuit.trials.map((t) => t.speedDegS)).toEqual([5, 10, 20, 30, 40]);
        for (const t of r.pursuit.trials) expect(t.gain).toBeGreaterThan(0.5);
        expect(r.reaches.trials).toHaveLength(1);
      }
    },
    240_000,
  );
});
