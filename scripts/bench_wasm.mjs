// The wasm half of `npm run bench`: loads sim-wasm/pkg in Node and prints one JSON object of
// medians (µs): the full physics step and the rigid-body algorithms, run inside wasm; and
// both eyes' ray-cast optic nerve vectors (ms).
import { readFileSync } from 'node:fs';
import init, { Simulation } from '../sim-wasm/pkg/homunculus_sim.js';

await init({ module_or_path: readFileSync(new URL('../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url)) });

/** Median time per unit (µs) of `run(k)` doing k units, over `samples` batches of ~5 ms. */
function medianUs(run, samples = 31) {
  let k = 1;
  for (;;) {
    const t = performance.now();
    run(k);
    if (performance.now() - t > 5) break;
    k *= 2;
  }
  const times = [];
  for (let s = 0; s < samples; s++) {
    const t = performance.now();
    run(k);
    times.push(((performance.now() - t) * 1000) / k);
  }
  times.sort((a, b) => a - b);
  return times[samples >> 1];
}

const sim = new Simulation();
sim.step(300); // the same generic state as the native bench
const result = {
  rnea_us_wasm: medianUs((k) => sim.run_algorithm('rnea', k)),
  crba_us_wasm: medianUs((k) => sim.run_algorithm('crba', k)),
  aba_us_wasm: medianUs((k) => sim.run_algorithm('aba', k)),
  step_us_wasm: medianUs((k) => sim.step(k)),
};
const skeleton = Simulation.skeleton_only();
skeleton.step(300);
result.step_skeleton_us_wasm = medianUs((k) => skeleton.step(k));
skeleton.free();
// Both eyes' ONVs with the ball in view, as the native bench (ms).
const seeing = new Simulation();
seeing.set_ball(new Float64Array([0.15, 1.05, 1.2]), new Float64Array(3), 0.1);
result.raycast_ms_wasm = medianUs((k) => seeing.run_raycast(k), 15) / 1000;
seeing.free();
// One oracle control tick in wasm (all five groups): 1 s of simulation with the oracle ticking
// at 50 Hz, less the same second without it, per tick.
const timeSecond = (controller) => {
  const s = new Simulation();
  s.set_controller(controller);
  s.step(100);
  const t = performance.now();
  s.step(1000);
  const ms = performance.now() - t;
  s.free();
  return ms;
};
result.oracle_tick_ms_wasm = (Math.min(timeSecond('oracle'), timeSecond('oracle')) - Math.min(timeSecond('none'), timeSecond('none'))) / 50;
sim.free();
console.log(JSON.stringify(Object.fromEntries(Object.entries(result).map(([key, v]) => [key, Number(v.toFixed(key.startsWith("raycast") ? 4 : 3))]))));
