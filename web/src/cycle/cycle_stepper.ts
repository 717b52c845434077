/**
 * The page's Steppable in front of the scene player when the sensorimotor cycle may run
 * the DNN, whose networks answer asynchronously (onnxruntime-web): step(n) is synchronous
 * under 'oracle' and 'none' (as before: the steps have run on return; the cycle's oracle
 * path ticks without awaiting anything), and under 'dnn'
 * queues the steps and runs them through the cycle one control tick at a time, in order,
 * never two batches at once. Simulated time stays fixed-step; only how soon the steps run
 * depends on the machine.
 *
 * The frame loop's steps are dropped beyond `maxBacklog` (a lag clamp: a machine slower
 * than real time falls behind, it does not spiral); stepExactly(n) — the page API's
 * step(n) — never drops any and resolves once they have run.
 */
import type { Steppable } from '../app/loop';
import type { SensorimotorCycle } from './sensorimotor_cycle';

/** Largest step count one step(n) accepts (the sim's limit). */
const MAX_STEPS = 1_000_000;

export class CycleStepper implements Steppable {
  /** Physics steps queued, not yet run. */
  private owed = 0;
  private running: Promise<void> | null = null;

  constructor(
    private readonly inner: Steppable,
    private readonly cycle: SensorimotorCycle,
    /** A failed control tick (the queue is dropped; the caller picks another controller). */
    private readonly onError: (error: unknown) => void,
    /** Most queued steps of the frame loop (default 200: 0.2 s at dt = 1 ms). */
    private readonly maxBacklog = 200,
  ) {}

  get dt(): number {
    return this.inner.dt;
  }

  /** Whether a batch is running (a DNN tick awaits the networks). */
  get busy(): boolean {
    return this.running !== null;
  }

  /** The frame loop's (and the step button's) steps: see the header. */
  step(n: number): void {
    if (!this.queues(n)) {
      this.stepNow(n);
      return;
    }
    this.owed = Math.max(this.owed, Math.min(this.owed + n, this.maxBacklog));
    this.pump();
  }

  /** Exactly n steps, none dropped; resolves when they (and any queued before) have run. Bad n throws naming it. */
  stepExactly(n: number): Promise<void> {
    if (!this.queues(n)) {
      this.stepNow(n);
      return this.whenIdle();
    }
    this.owed += n;
    return this.pump();
  }

  /** Resolves once nothing is queued or running. */
  whenIdle(): Promise<void> {
    return this.running ?? Promise.resolve();
  }

  reset(): void {
    this.owed = 0;
    this.inner.reset(); // the scene restarts and the controller is re-applied: a tick in flight is void
  }

  /**
   * n steps at once: through the cycle when its oracle path runs (all synchronous: done on
   * return), else straight to the stepper below, which names a bad n.
   */
  private stepNow(n: number): void {
    const valid = Number.isInteger(n) && n >= 1 && n <= MAX_STEPS;
    if (valid && this.cycle.mode === 'oracle') {
      this.cycle.advance(n).catch(this.onError);
      return;
    }
    this.inner.step(n);
  }

  /** Whether n steps go through the queue: a valid n, with the DNN running or a batch in flight. */
  private queues(n: number): boolean {
    const valid = Number.isInteger(n) && n >= 1 && n <= MAX_STEPS;
    return valid && (this.cycle.mode === 'dnn' || this.running !== null);
  }

  private pump(): Promise<void> {
    if (this.running !== null) return this.running;
    const run = async (): Promise<void> => {
      try {
        while (this.owed > 0) {
          const n = Math.min(this.owed, MAX_STEPS);
          this.owed -= n;
          await this.cycle.advance(n);
        }
      } catch (error) {
        this.owed = 0;
        this.onError(error);
      } finally {
        this.running = null;
      }
    };
    this.running = run();
    return this.running;
  }
}
