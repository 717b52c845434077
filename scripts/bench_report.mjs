// Merges the bench parts and prints the table (and, with --json, one JSON object last).
const [json, ...parts] = process.argv.slice(2);
const all = Object.assign({ machine: `${process.platform} ${process.arch}`, date: new Date().toISOString() }, ...parts.map((p) => JSON.parse(p)));
if (all.mujoco_step_us && all.step_us_native) all.mujoco_ratio = Number((all.step_us_native / all.mujoco_step_us).toFixed(3));
const rows = [
  ['RNEA', all.rnea_us, all.rnea_us_wasm, 'µs'],
  ['CRBA', all.crba_us, all.crba_us_wasm, 'µs'],
  ['ABA', all.aba_us, all.aba_us_wasm, 'µs'],
  ['full step, skeleton only', all.step_skeleton_us_native, all.step_skeleton_us_wasm, 'µs'],
  [`full step, ${all.muscles ?? 0} muscles`, all.step_us_native, all.step_us_wasm, 'µs'],
  ['raycast, both eyes (7,200 rays)', all.raycast_ms_native, all.raycast_ms_wasm, 'ms'],
];
const fmt = (v) => (v === undefined ? '—' : v.toFixed(2)).padStart(10);
console.log(`\nHomunculus bench, ${all.nv} DOF (medians)\n`);
console.log(`${'measure'.padEnd(34)}${'native'.padStart(10)}${'wasm'.padStart(10)}  unit`);
for (const [name, n, w, unit] of rows) console.log(`${name.padEnd(34)}${fmt(n)}${fmt(w)}  ${unit}`);
if (all.mujoco_step_us) console.log(`${'MuJoCo step, same model + muscles'.padEnd(34)}${fmt(all.mujoco_step_us)}${''.padStart(10)}  µs  (ours/MuJoCo = ${all.mujoco_ratio})`);
if (all.oracle_tick_ms_native) console.log(`${'oracle control tick (all groups)'.padEnd(34)}${fmt(all.oracle_tick_ms_native)}${fmt(all.oracle_tick_ms_wasm)}  ms`);
if (all.synth_neck_samples_per_s) console.log(`${'neck synthesis'.padEnd(34)}${fmt(all.synth_neck_samples_per_s)}${''.padStart(10)}  samples/s (${all.synth_threads} threads)`);
if (all.gpu_rays_per_s) console.log(`${'GPU retina rays/s'.padEnd(34)}${(all.gpu_rays_per_s / 1e6).toFixed(2).padStart(10)}${''.padStart(10)}  M rays/s (${all.gpu_adapter}, 2 × 102,400 rays)`);
if (all.nets_ms_wasm !== undefined) console.log(`${'15 networks, one control tick'.padEnd(34)}${''.padStart(10)}${fmt(all.nets_ms_wasm)}  ms  (${all.nets_config} set, ${all.nets_total_mb.toFixed(1)} MB, onnxruntime-web 1 thread)`);
if (all.ball_contact_step_us_native) console.log(`${'full step, ball on the body'.padEnd(34)}${fmt(all.ball_contact_step_us_native)}${''.padStart(10)}  µs`);
for (const [how, p] of Object.entries(all.page_load ?? {}).filter(([k]) => k !== 'page')) {
  console.log(`${`course page, ${how} cache`.padEnd(34)}${(p.first_step_ms / 1000).toFixed(2).padStart(10)}${''.padStart(10)}  s to the first step; networks ready at ${(p.networks_ready_ms / 1000).toFixed(2)} s, ${p.transferred_mb} MB transferred`);
}
console.log('');
if (json === '1') console.log(JSON.stringify(all));
