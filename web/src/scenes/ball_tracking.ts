/**
 * "Ball tracking" (thesis 4.2, Figs. 4.8–4.10): the eyes stay fixed straight ahead while a
 * ball drifts across the visual field in front of the face — a slow Lissajous path, set
 * every 10 ms of simulated time with its velocity, so the ball moves smoothly in between —
 * and the retina panels show it crossing the retinas and the retino-cortical maps. The body
 * holds still (holding_pose.ts).
 */
import { createRoom, parseSupports } from '../render/environment';
import { EYE_NAMES, type Simulation } from '../sim/simulation';
import type { SceneContext, SceneInfo } from './scene';
import { restInHoldingPose } from './holding_pose';

/** Ball path: centre (m), amplitudes (m) and periods (s) of x(t) and y(t); z fixed. */
export const BALL_PATH = {
  centre: [0, 1.25, 1.0] as const,
  amplitude: [0.6, 0.3] as const,
  period: [8, 5] as const,
  radius: 0.1,
};
/** How often the ball's position and velocity are set, s (a 100 Hz control tick). */
export const BALL_TICK = 0.01;

/** The ball's centre (m) and velocity (m/s) at simulated time t (s). */
export function ballOnPath(t: number): { pos: [number, number, number]; vel: [number, number, number] } {
  const { centre, amplitude, period } = BALL_PATH;
  const wx = (2 * Math.PI) / period[0];
  const wy = (2 * Math.PI) / period[1];
  return {
    pos: [centre[0] + amplitude[0] * Math.sin(wx * t), centre[1] + amplitude[1] * Math.sin(wy * t), centre[2]],
    vel: [amplitude[0] * wx * Math.cos(wx * t), amplitude[1] * wy * Math.cos(wy * t), 0],
  };
}

function placeBall(sim: Simulation, t: number): void {
  const { pos, vel } = ballOnPath(t);
  sim.setBall(pos, vel, BALL_PATH.radius);
}

export function buildBallTrackingScene({ scene, sim }: SceneContext): SceneInfo {
  scene.add(createRoom(parseSupports(sim.supports())));
  return {
    caption: 'Ball tracking: the eyes look straight ahead while the ball drifts across the field of view; watch the retina panels.',
    view: { position: [1.6, 1.9, -1.3], target: [0.1, 1.0, 0.5] }, // over the shoulder, toward the ball
    display: { muscles: false, photoreceptorRays: true, gazeLines: true, retinaPanels: true },
    script: {
      restart: (s) => {
        restInHoldingPose(s);
        for (const eye of EYE_NAMES) s.setEyeAngles(eye, 0, 0);
      },
      ticks: [{ period: BALL_TICK, run: placeBall }],
    },
  };
}
