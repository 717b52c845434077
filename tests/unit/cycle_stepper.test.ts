//! The page's CycleStepper (web/src/cycle/cycle_stepper.ts) over a fake cycle: synchronous
//! under 'oracle' (through the cycle) / 'none' (straight to the stepper below), queued in order under 'dnn' (one batch at a time), the frame
//! loop's backlog clamped while stepExactly drops nothing, a bad n thrown at once by the
//! stepper below, and a failed tick reported with the queue dropped.
import { describe, expect, it } from 'vitest';
import { CycleStepper } from '../../web/src/cycle/cycle_stepper';
import type { SensorimotorCycle } from '../../web/src/cycle/sensorimotor_cycle';

function fakes(mode: 'dnn' | 'oracle' | 'none') {
  const inner = {
    dt: 0.001,
    steps: 0,
    resets: 0,
    step(n: number) {
      if (!Number.isInteger(n) || n < 1) throw new Error(`step: n = ${n}`);
      this.steps += n;
    },
    reset() {
      this.resets++;
    },
  };
  const batches: number[] = [];
  let active = 0;
  let failNext = false;
  const cycle = {
    mode,
    async advance(n: number) {
      if (cycle.mode !== 'dnn') {
        // As the real cycle: without the DNN nothing is awaited, so the steps run on call.
        batches.push(n);
        inner.steps += n;
        return;
      }
      active++;
      expect(active).toBe(1); // never two at once
      await new Promise((resolve) => setTimeout(resolve, 1));
      active--;
      if (failNext) throw new Error('motor_neck: output[0] is NaN');
      batches.push(n);
      inner.steps += n;
    },
  };
  const errors: unknown[] = [];
  const stepper = new CycleStepper(inner, cycle as unknown as SensorimotorCycle, (e) => errors.push(e), 50);
  return { inner, cycle, batches, errors, stepper, fail: () => (failNext = true) };
}

describe('CycleStepper', () => {
  it("steps at once under 'oracle' (through the cycle's oracle path) and 'none' (straight below)", async () => {
    for (const mode of ['oracle', 'none'] as const) {
      const { inner, stepper, batches } = fakes(mode);
      stepper.step(7);
      expect(inner.steps).toBe(7);
      await stepper.stepExactly(3);
      expect(inner.steps).toBe(10);
      expect(batches).toEqual(mode === 'oracle' ? [7, 3] : []);
    }
  });

  it("queues under 'dnn': in order, one batch at a time, exact steps never dropped", async () => {
    const { inner, stepper, batches } = fakes('dnn');
    stepper.step(20);
    expect(stepper.busy).toBe(true);
    stepper.step(40);
    stepper.step(40);
    await stepper.whenIdle();
    expect(batches.reduce((a, b) => a + b, 0)).toBe(20 + 50); // 50 queued at most behind the running batch
    const done = stepper.stepExactly(500);
    await done;
    expect(inner.steps).toBe(20 + 50 + 500);
    expect(stepper.busy).toBe(false);
  });

  it('a bad n throws at once; a failed tick is reported and the queue dropped', async () => {
    const { stepper, errors, fail, inner } = fakes('dnn');
    expect(() => stepper.stepExactly(Number.NaN)).toThrow('NaN');
    fail();
    await stepper.stepExactly(100);
    expect(errors.map(String)).toEqual(['Error: motor_neck: output[0] is NaN']);
    expect(inner.steps).toBe(0);
    stepper.reset();
    expect(inner.resets).toBe(1);
  });
});
