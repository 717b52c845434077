/**
 * The `<homunculus-sim>` module that `npm run build` emits as `dist/homunculus-sim.js`: importing
 * it defines the element (homunculus_sim.ts; docs/embedding.md).
 */
import { defineHomunculusSim } from './homunculus_sim';

export { HomunculusSimElement, defineHomunculusSim, ELEMENT_ATTRIBUTES } from './homunculus_sim';

defineHomunculusSim();
