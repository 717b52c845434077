/**
 * The shapes of what the simulation hands the page (web/src/sim/simulation.ts re-exports them
 * all): the strides of its flat arrays, the ball's state, a ball event, the cannon's pose.
 * Plain data, no wasm.
 *
 * Units: SI (m, s, rad, N·s); world frame +Y up, the human faces +Z.
 */

/** Floats per body pose: px, py, pz (m), qx, qy, qz, qw (unit quaternion). */
export const POSE_STRIDE = 7;
/** Floats per capsule: ax, ay, az, bx, by, bz (m, segment a→b), radius (m; 0 = no shape). */
export const SHAPE_STRIDE = 7;

/** Floats per support in supports(): height, centre x, centre z, radius (m; Infinity = floor). */
export const SUPPORT_STRIDE = 4;
/** Floats per eye in eyes(): centre x, y, z (m, world), radius (m); left eye first. */
export const EYE_STRIDE = 4;

/** How the eyes move to their saccade targets (Simulation.setEyeMotion; sim-wasm/src/retina/saccade.rs). */
export const EYE_MOTIONS = ['thesis', 'main_sequence'] as const;
export type EyeMotion = (typeof EYE_MOTIONS)[number];

/** The ball: centre (m), velocity (m/s), radius (m; 0 = no ball). */
export interface BallState {
  pos: [number, number, number];
  vel: [number, number, number];
  radius: number;
}

/** One ball event (sim-wasm/src/world/ball_event.rs): a new contact, or the end of a shot without a limb hit. */
export interface BallEvent {
  kind: 'contact' | 'miss';
  /** Simulated time (s). */
  time: number;
  /** Body segment (e.g. 'right_forearm', 'skull', 'torso', 'stool_seat', 'floor', 'cannon'); '' for a miss. */
  segment: string;
  /** left_arm | right_arm | left_leg | right_leg | head | torso | stool | floor | slope | cannon ('' for a miss). */
  part: string;
  /** Why a shot missed: behind | out_of_bounds | rest | timeout ('' for a contact). */
  reason: string;
  /** Contact point (m, world). */
  point: [number, number, number];
  /** Approach speed (m/s). */
  speed: number;
  /** Impulse on the ball (N·s, world). */
  impulse: [number, number, number];
  /** Shot number (fire_cannon or set_ball with a velocity opens one). */
  shot: number;
}

/** The cannon's pose: base (m), aim (rad), muzzle (m). */
export interface CannonPose {
  base: [number, number, number];
  yaw: number;
  pitch: number;
  muzzle: [number, number, number];
}
