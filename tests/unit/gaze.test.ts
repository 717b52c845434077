//! The saccade target of a foveation answer (web/src/cycle/gaze.ts) against the Rust
//! definition through the real wasm module: from seeded eye angles up to 80° and points all
//! around the face, turning an eye by where the point lies on its retina
//! (sim.sensorimotor.retinalAngles, the foveation labels) lands on the angles that foveate it
//! (sim.sensorimotor.foveatingAngles) and puts the point on the optical axis; at (0, 0) the retinal
//! angles are the change of eye angles; and away from it they are not (the reason the
//! composition exists).
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { saccadeTarget } from '../../web/src/cycle/gaze';
import { gazeMissDeg } from '../../web/src/eval/common';
import { seededRandom } from '../../web/src/eval/shots';
import { EYE_NAMES, Simulation, simConstants } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));

describe('saccadeTarget', () => {
  beforeAll(async () => (await Simulation.load(bytes)).free()); // the eye's limit comes from the sim

  it('is the identity of angles at rest and clamps to the eye range', () => {
    const [t, p] = saccadeTarget(0, 0, 0.3, -0.2);
    expect(t).toBeCloseTo(0.3, 12);
    expect(p).toBeCloseTo(-0.2, 12);
    const far = saccadeTarget(1.4, 0, 0.5, 0);
    expect(far[0]).toBe(simConstants().MAX_EYE_ANGLE);
  });

  it('turns the eye onto the point from any eye angles (parity with the Rust definition)', async () => {
    const sim = await Simulation.load(bytes);
    const random = seededRandom(7);
    let worstRad = 0;
    let worstMissDeg = 0;
    let naiveWorstDeg = 0;
    for (let k = 0; k < 60; k++) {
      const point: [number, number, number] = [-1.5 + 3 * random(), 0.3 + 1.8 * random(), 0.4 + 2.5 * random()];
      for (const eye of EYE_NAMES) {
        const angles: [number, number] = [(-80 + 160 * random()) * (Math.PI / 180), (-80 + 160 * random()) * (Math.PI / 180)];
        sim.setEyeAngles(eye, ...angles);
        const retinal = sim.sensorimotor.retinalAngles(eye, point);
        const exact = sim.sensorimotor.foveatingAngles(eye, point);
        if (Math.max(...exact.map(Math.abs)) > simConstants().MAX_EYE_ANGLE - 1e-9) continue; // clamped: no exact target
        const target = saccadeTarget(...angles, ...retinal);
        worstRad = Math.max(worstRad, ...target.map((v, c) => Math.abs(v - exact[c])));
        naiveWorstDeg = Math.max(naiveWorstDeg, ...[0, 1].map((c) => (Math.abs(angles[c] + retinal[c] - exact[c]) * 180) / Math.PI));
        sim.setEyeAngles(eye, ...target);
        worstMissDeg = Math.max(worstMissDeg, gazeMissDeg(sim, eye, point));
        sim.setEyeAngles(eye, 0, 0);
        const atRest = sim.sensorimotor.retinalAngles(eye, point);
        const fromRest = sim.sensorimotor.foveatingAngles(eye, point);
        for (let c = 0; c < 2; c++) expect(atRest[c]).toBeCloseTo(fromRest[c], 12);
      }
    }
    console.log(`gaze: saccadeTarget vs foveatingAngles worst ${worstRad.toExponential(2)} rad, gaze miss after it ${worstMissDeg.toExponential(2)}°; angles + retinal offset would miss by up to ${naiveWorstDeg.toFixed(1)}°`);
    expect(worstRad).toBeLessThan(1e-9);
    expect(worstMissDeg).toBeLessThan(1e-4); // acos near 1: ~1e-6° of rounding
    expect(naiveWorstDeg).toBeGreaterThan(5);
    sim.free();
  });
});
