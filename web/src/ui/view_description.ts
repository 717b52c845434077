/**
 * The 3-D view's text description for screen readers (#view-description, aria-live polite):
 * what the human is doing, in one sentence, rewritten at most every DESCRIBE_PERIOD_MS of wall
 * time and only when it changes.
 */
import type { Simulation } from '../sim/simulation';

/** Wall time between descriptions (ms): often enough to follow a shot, rarely enough to read. */
export const DESCRIBE_PERIOD_MS = 2000;

export interface ViewFacts {
  scene: string;
  controller: string;
  paused: boolean;
  /** Simulated time, s. */
  time: number;
  /** The ball: distance from the chest (m) and speed (m/s); null without a ball in play. */
  ball: { distance: number; speed: number } | null;
  /** The scene's phase caption, if it has one. */
  phase: string | null;
}

/** Where the ball is measured from (m, world): the seated human's chest. */
const CHEST = [0, 0.95, 0.15];

/** The facts of `sim` now, with what the app knows (scene, controller, pause, phase); a ball resting on the floor is not in play. */
export function viewFacts(sim: Pick<Simulation, 'ball' | 'time'>, app: Omit<ViewFacts, 'ball' | 'time'>): ViewFacts {
  const ball = sim.ball();
  const speed = Math.hypot(...ball.vel);
  const inPlay = ball.pos[1] > ball.radius + 0.02 || speed > 0.3;
  const distance = Math.hypot(ball.pos[0] - CHEST[0], ball.pos[1] - CHEST[1], ball.pos[2] - CHEST[2]);
  return { ...app, time: sim.time, ball: inPlay ? { distance, speed } : null };
}

/** The sentence for `facts`. */
export function describeView(facts: ViewFacts): string {
  const state = facts.paused ? 'paused' : 'running';
  const parts = [`The seated human, scene ${facts.scene}, controller ${facts.controller}, ${state} at t = ${facts.time.toFixed(1)} s.`];
  if (facts.phase) parts.push(facts.phase);
  if (facts.ball !== null) {
    const { distance, speed } = facts.ball;
    parts.push(speed > 0.3 ? `A ball ${distance.toFixed(1)} m away flies at ${speed.toFixed(1)} m/s; the eyes follow it.` : `A ball rests ${distance.toFixed(1)} m away.`);
  }
  return parts.join(' ');
}

export class ViewDescription {
  private last = -Infinity;

  constructor(private readonly element: HTMLElement) {}

  /** Describe now if DESCRIBE_PERIOD_MS passed since the last description (`nowMs`: wall clock). */
  update(nowMs: number, facts: () => ViewFacts): void {
    if (nowMs - this.last < DESCRIBE_PERIOD_MS) return;
    this.last = nowMs;
    const text = describeView(facts());
    if (this.element.textContent !== text) this.element.textContent = text;
  }
}
