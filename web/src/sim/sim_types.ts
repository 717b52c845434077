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

/**
 * The simulator's constants that the page reads, keyed by the Rust constant's own name (the
 * wasm's `shared_constants()`; the crate's constants.rs lists them all). The ones the app
 * uses are typed here; a tuple or an array of the Rust side is an array.
 */
export interface SimConstants {
  /** Control ticks per second of the Rust oracle and of the motor training data (Hz). */
  readonly CONTROL_RATE_HZ: number;
  /** Reflex gain s the DNN's motor training data were made with. */
  readonly DNN_REFLEX_GAIN: number;
  /** The teacher's settings and the limb choice's (sim-wasm/src/control/teacher.rs; m, m/s). */
  readonly INTERCEPT_Z: number;
  readonly FLIGHT_MIN_SPEED: number;
  readonly TEACHER_FAR_Z: number;
  readonly TEACHER_REACH_SHARE: number;
  readonly TEACHER_HAND_SPEED: number;
  readonly LEG_HEIGHT: number;
  readonly MAX_REACH: number;
  readonly SWITCH_MARGIN: number;
  readonly PLANE_STEP: number;
  /** The Rust oracle's default pace: the largest joint-space error its PD law acts on per tick (rad), and the most setOracleStepLimit takes. */
  readonly ORACLE_STEP_LIMIT: number;
  readonly MAX_ORACLE_STEP_LIMIT: number;
  /** Most physics steps one step(n) call takes. */
  readonly MAX_STEPS_PER_CALL: number;
  /** Gravity (m/s², −Y) that the body and the ball fall under. */
  readonly GRAVITY: number;
  /** Photoreceptor rings and angles per retina (index k = ring·RETINA_ANGLES + angle). */
  readonly RETINA_RINGS: number;
  readonly RETINA_ANGLES: number;
  /** Largest eye angle, |θ| and |φ| (rad). */
  readonly MAX_EYE_ANGLE: number;
  /** The ball's radius when none is given (m). */
  readonly DEFAULT_BALL_RADIUS: number;
  /** The sim closes a shot this long after firing at the latest (s). */
  readonly MAX_SHOT_TIME: number;
  /** The cannon's largest muzzle speed (m/s), yaw (±, rad) and pitch range (rad). */
  readonly MAX_CANNON_SPEED: number;
  readonly MAX_YAW: number;
  readonly PITCH_RANGE: readonly [number, number];
  /** Ball radii and distances (m) of the perception training data. */
  readonly BALL_RADIUS: readonly [number, number];
  readonly BALL_DISTANCE: readonly [number, number];
  readonly [name: string]: unknown;
}
