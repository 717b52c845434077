/**
 * The soak (`npm run soak`): the closed loop headless for a stretch of simulated time under a
 * stream of random events, to find what breaks only after long running. No DOM; Node and the
 * browser alike. Every 0.5–3 s of simulated time (seeded) one event:
 *
 *   throw       the ball from a random place 1.5–4 m in front at 3–14 m/s through a random
 *               point near the body (sim.setBall), or a lob, or a ball dropped from above;
 *   cannon      a shot at a random point of the body at 6.5–12 m/s (sim.aimCannonAt, fireCannon);
 *   group       a muscle group switched off, or back on;
 *   controller  the cycle switched to another of dnn (when the networks are given), oracle, none;
 *   reset       the scene reset to its holding pose (scenes/holding_pose.ts);
 *   chunk       the number of steps per advance changed (1–50): what a time-scale change
 *               does to the page's loop, which steps the physics in frame-sized chunks.
 *
 * After every advance the state is checked: a NaN or Inf in q, qd, the activations or the
 * ball is counted (the figure must be 0) and the scene reset so the run goes on; the Rust
 * core's own divergence resets (sim.warnings) are counted with their messages. The report
 * gives the events, the checks, the heap at the start and end (JS and wasm, from `memory`) and
 * the real-time factor. Units: SI.
 */
import { type CycleMode, SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import { seededRandom } from '../math/random';
import type { NetworkSet } from '../models/network_set';
import { restInHoldingPose } from '../scenes/holding_pose';
import type { Simulation } from '../sim/simulation';

export const SOAK_EVENTS = ['throw', 'cannon', 'group', 'controller', 'reset', 'chunk'] as const;
export type SoakEvent = (typeof SOAK_EVENTS)[number];

/** Simulated time between events (s): long enough for a shot to play out, short enough to keep it busy. */
const EVENT_GAP_S = [0.5, 3] as const;
/** Steps per advance (the page's frame chunk at time scales up to 2× and frame rates down to 20 fps). */
const CHUNK_STEPS = [1, 50] as const;
/** Throw speeds (m/s) and the distance in front of the chest the ball starts (m). */
const THROW_SPEED = [3, 14] as const;
const THROW_DISTANCE = [1.5, 4] as const;
/** Cannon shot speeds (m/s): from a little over the least that carries 3.5 m to the body (about 5.9 m/s) to a fast shot. */
const CANNON_SPEED = [6.5, 12] as const;
/** The seated human's chest (m, world): throws aim near it. */
const CHEST = [0, 0.95, 0.15] as const;
/** Reports kept of each kind (the counts are complete). */
const KEEP_MESSAGES = 10;

export interface SoakOptions {
  /** Simulated minutes to run (> 0). */
  minutes: number;
  seed: number;
}

export interface HeapSample {
  /** JS heap in use (MB). */
  jsMB: number;
  /** The wasm module's linear memory (MB). */
  wasmMB: number;
}

export interface SoakHooks {
  now?: () => number;
  /** The heap now (Node: process.memoryUsage and the wasm memory). */
  memory?: () => HeapSample;
  /** Progress, once every simulated minute. */
  onProgress?: (simulatedS: number, report: SoakReport) => void;
}

export interface SoakReport {
  seed: number;
  simulatedS: number;
  wallS: number;
  realTimeFactor: number;
  /** Events of each kind. */
  events: Record<SoakEvent, number>;
  /** Simulated time under each controller (s). */
  controllerS: Record<CycleMode, number>;
  /** NaN or Inf found in the state after an advance (must be 0), and the first few. */
  nonFinite: { count: number; examples: string[] };
  /** The Rust core's divergence resets, and their first messages (each says what diverged). */
  divergenceResets: { count: number; messages: string[] };
  /** Errors thrown by a control tick or an event (the run resets and goes on), and the first few. */
  errors: { count: number; examples: string[] };
  heap: { start: HeapSample | null; end: HeapSample | null };
}

function between(random: () => number, [lo, hi]: readonly [number, number]): number {
  return lo + (hi - lo) * random();
}

/** The first non-finite value of the sim's state, named, or null. */
export function nonFiniteState(sim: Simulation): string | null {
  const arrays: Array<[string, ArrayLike<number>]> = [
    ['q', sim.q()],
    ['qd', sim.qd()],
    ['activations', sim.activations()],
    ['ball.pos', sim.ball().pos],
    ['ball.vel', sim.ball().vel],
  ];
  for (const [name, values] of arrays) {
    for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) return `${name}[${i}] = ${values[i]} at t = ${sim.time.toFixed(3)} s`;
  }
  return null;
}

/** Run the soak on `sim` (its scene is set up here); `networks` null leaves dnn out of the controllers. */
export async function runSoak(sim: Simulation, networks: NetworkSet | null, options: SoakOptions, hooks: SoakHooks = {}): Promise<SoakReport> {
  if (!(Number.isFinite(options.minutes) && options.minutes > 0)) throw new RangeError(`soak minutes must be a number > 0, got ${String(options.minutes)}`);
  const now = hooks.now ?? (() => performance.now());
  const random = seededRandom(options.seed);
  const controllers: CycleMode[] = networks === null ? ['oracle', 'none'] : ['dnn', 'oracle', 'none'];
  const groups = sim.muscleGroupNames();
  const report: SoakReport = {
    seed: options.seed,
    simulatedS: 0,
    wallS: 0,
    realTimeFactor: 0,
    events: Object.fromEntries(SOAK_EVENTS.map((e) => [e, 0])) as Record<SoakEvent, number>,
    controllerS: { dnn: 0, oracle: 0, none: 0 },
    nonFinite: { count: 0, examples: [] },
    divergenceResets: { count: 0, messages: [] },
    errors: { count: 0, examples: [] },
    heap: { start: hooks.memory?.() ?? null, end: null },
  };
  const keep = (list: string[], text: string) => list.length < KEEP_MESSAGES && list.push(text);

  restInHoldingPose(sim);
  sim.cannonPresent = true;
  const cycle = new SensorimotorCycle(sim, networks);
  cycle.setMode(controllers[0]);
  let chunk = 10;
  let seenWarnings = sim.warnings;
  const restart = () => {
    restInHoldingPose(sim);
    for (const group of groups) sim.setGroupActive(group, true);
    cycle.restartTicks();
  };

  const event = (kind: SoakEvent) => {
    report.events[kind]++;
    switch (kind) {
      case 'throw': {
        const target = [CHEST[0] + between(random, [-0.35, 0.35]), CHEST[1] + between(random, [-0.6, 0.4]), CHEST[2] + between(random, [-0.1, 0.2])];
        const distance = between(random, THROW_DISTANCE);
        const angle = between(random, [-1, 1]);
        const from = [target[0] + distance * Math.sin(angle), between(random, [0.3, 2.2]), target[2] + distance * Math.cos(angle)];
        const speed = between(random, THROW_SPEED);
        const d = [target[0] - from[0], target[1] - from[1], target[2] - from[2]];
        const n = Math.hypot(d[0], d[1], d[2]);
        sim.setBall(from, [(speed * d[0]) / n, (speed * d[1]) / n + 0.5 * between(random, [0, 6]), (speed * d[2]) / n]);
        break;
      }
      case 'cannon': {
        const speed = between(random, CANNON_SPEED);
        const target = [CHEST[0] + between(random, [-0.3, 0.3]), CHEST[1] + between(random, [-0.5, 0.3]), CHEST[2]];
        const [yaw, pitch] = sim.aimCannonAt(target, speed);
        sim.fireCannon(speed, yaw, pitch);
        break;
      }
      case 'group': {
        const group = groups[Math.floor(random() * groups.length)];
        sim.setGroupActive(group, !sim.isGroupActive(group));
        break;
      }
      case 'controller':
        cycle.setMode(controllers[Math.floor(random() * controllers.length)]);
        break;
      case 'reset':
        restart();
        break;
      case 'chunk':
        chunk = Math.round(between(random, CHUNK_STEPS));
        break;
    }
  };

  const start = now();
  const end = options.minutes * 60;
  let nextEvent = between(random, EVENT_GAP_S);
  let nextProgress = 60;
  while (report.simulatedS < end) {
    const steps = Math.max(1, Math.min(chunk, Math.ceil((nextEvent - report.simulatedS) / sim.dt)));
    const mode = cycle.mode;
    try {
      await cycle.advance(steps);
    } catch (error) {
      report.errors.count++;
      keep(report.errors.examples, `t = ${report.simulatedS.toFixed(2)} s under ${mode}: ${error instanceof Error ? error.message : String(error)}`);
      restart();
    }
    report.simulatedS += steps * sim.dt;
    report.controllerS[mode] += steps * sim.dt;
    const bad = nonFiniteState(sim);
    if (bad !== null) {
      report.nonFinite.count++;
      keep(report.nonFinite.examples, bad);
      restart();
    }
    if (sim.warnings > seenWarnings) {
      const messages = sim.warningMessages();
      for (let i = seenWarnings; i < sim.warnings; i++) keep(report.divergenceResets.messages, messages[i] ?? `reset ${i + 1}`);
      report.divergenceResets.count += sim.warnings - seenWarnings;
      seenWarnings = sim.warnings;
    }
    if (report.simulatedS >= nextEvent) {
      const kind = SOAK_EVENTS[Math.floor(random() * SOAK_EVENTS.length)];
      try {
        event(kind);
      } catch (error) {
        report.errors.count++;
        keep(report.errors.examples, `t = ${report.simulatedS.toFixed(2)} s, event ${kind}: ${error instanceof Error ? error.message : String(error)}`);
        restart();
      }
      nextEvent = report.simulatedS + between(random, EVENT_GAP_S);
    }
    if (report.simulatedS >= nextProgress) {
      nextProgress += 60;
      report.wallS = (now() - start) / 1000;
      report.realTimeFactor = report.simulatedS / report.wallS;
      hooks.onProgress?.(report.simulatedS, report);
    }
  }
  report.wallS = (now() - start) / 1000;
  report.realTimeFactor = report.simulatedS / report.wallS;
  report.heap.end = hooks.memory?.() ?? null;
  return report;
}
