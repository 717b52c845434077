// The controllers' half of `npm run bench`: the 15 shipped networks (public/models) in
// onnxruntime-web's wasm backend in Node, one thread, as the page runs them without
// cross-origin isolation. Prints one JSON object: the median of one control tick (all 15
// networks, one row each) after a warm-up (V8 optimises the runtime's wasm over ~2 s), and
// the medians of one perception and one motor network (ms).
import { readFileSync, existsSync } from 'node:fs';
import * as ort from 'onnxruntime-web';

const dir = new URL('../public/models/', import.meta.url);
if (!existsSync(new URL('manifest.json', dir))) {
  console.log('{}');
  process.exit(0);
}
ort.env.wasm.numThreads = 1;
const manifest = JSON.parse(readFileSync(new URL('manifest.json', dir), 'utf8'));
const nets = [];
for (const n of manifest.networks) {
  const session = await ort.InferenceSession.create(readFileSync(new URL(n.file, dir)), { executionProviders: ['wasm'] });
  const width = n.input.shape[1];
  const feeds = { [n.input.name]: new ort.Tensor('float32', new Float32Array(width).fill(0.25), [1, width]) };
  nets.push({ name: n.name, kind: n.kind, session, feeds });
}
const tick = async (list) => {
  for (const n of list) await n.session.run(n.feeds);
};
const median = async (list, runs) => {
  const times = [];
  for (let i = 0; i < runs; i++) {
    const t = performance.now();
    await tick(list);
    times.push(performance.now() - t);
  }
  times.sort((a, b) => a - b);
  return times[runs >> 1];
};
await median(nets, 300); // warm-up
const perception = nets.filter((n) => n.kind !== 'motor').slice(0, 1);
const motor = nets.filter((n) => n.kind === 'motor').slice(0, 1);
const result = {
  nets_ms_wasm: await median(nets, 101),
  net_perception_ms_wasm: await median(perception, 101),
  net_motor_ms_wasm: await median(motor, 101),
  nets_config: manifest.config,
  nets_total_mb: manifest.total_bytes / 1e6,
};
for (const n of nets) await n.session.release();
console.log(JSON.stringify(Object.fromEntries(Object.entries(result).map(([k, v]) => [k, typeof v === 'number' ? Number(v.toFixed(3)) : v]))));
