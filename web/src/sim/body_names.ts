/**
 * The body's part names that scripts address, without the wasm: a Playwright spec's Node side
 * (or any tool) can import them; simulation.ts re-exports them.
 */

/** The limbs whose end effectors (hands, feet) can be queried. */
export const LIMBS = ['left_arm', 'right_arm', 'left_leg', 'right_leg'] as const;
export type Limb = (typeof LIMBS)[number];
/** The two eyes, in the order of eyes(). */
export const EYE_NAMES = ['left', 'right'] as const;
export type EyeName = (typeof EYE_NAMES)[number];
