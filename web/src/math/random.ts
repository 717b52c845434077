/**
 * The app's seeded random stream (mulberry32): the page's auto-aimed shots and the
 * evaluation's draws, the same sequence from the same seed in Node and the browser.
 */

/** A small seeded generator in [0, 1) (mulberry32): reproducible aims. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
