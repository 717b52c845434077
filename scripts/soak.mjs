// npm run soak (scripts/soak.sh): the closed loop headless for --minutes of simulated time
// under random events (web/src/soak/soak.ts says which), through vite's module runner as
// scripts/eval.mjs does. It fails (exit 1) when the run found a NaN or Inf, when an event or a
// control tick threw, or when the heap grew past its bound between the first simulated minute
// and the end (JS after a forced GC, with node --expose-gc, as soak.sh runs it; the wasm
// linear memory, which never shrinks). Progress on stderr every simulated minute; the report
// as JSON on stdout and in --out FILE. Exit 2 on a bad argument.
//
//   npm run soak -- [--minutes M] [--seed S] [--controllers dnn|oracle] [--out FILE]
import { readFile, writeFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { dirname, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { createServer, createServerModuleRunner } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const log = (message) => process.stderr.write(`[soak] ${message}\n`);
/** Growth allowed from the first simulated minute to the end (MB): a leak of a tick's buffers would pass it within minutes. */
const MAX_GROWTH_MB = { js: 32, wasm: 8 };
const USAGE = 'usage: npm run soak -- [--minutes M (default 60)] [--seed S (default 1)] [--controllers dnn|oracle (default dnn: the networks, the oracle and none; oracle: no networks)] [--out FILE]';

function parseArgs(argv) {
  const args = { minutes: 60, seed: 1, controllers: 'dnn', out: undefined };
  for (let i = 0; i < argv.length; i++) {
    const [flag, inline] = argv[i].split('=', 2);
    const value = () => inline ?? argv[++i];
    if (flag === '--minutes') args.minutes = Number(value());
    else if (flag === '--seed') args.seed = Number(value());
    else if (flag === '--controllers') args.controllers = value();
    else if (flag === '--out') args.out = value();
    else if (flag === '--help') args.help = true;
    else throw new Error(`unknown argument '${argv[i]}'`);
  }
  if (!(Number.isFinite(args.minutes) && args.minutes > 0 && args.minutes <= 24 * 60)) throw new Error(`--minutes must be a number in (0, 1440], got '${args.minutes}'`);
  if (!Number.isInteger(args.seed) || args.seed < 0) throw new Error(`--seed must be an integer ≥ 0, got '${args.seed}'`);
  if (!['dnn', 'oracle'].includes(args.controllers)) throw new Error(`--controllers must be dnn or oracle, got '${args.controllers}'`);
  return args;
}

function gitCommit() {
  try {
    return execFileSync('git', ['rev-parse', 'HEAD'], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
  } catch {
    return null;
  }
}

let args;
try {
  args = parseArgs(process.argv.slice(2));
} catch (error) {
  process.stderr.write(`soak: ${error.message}\n${USAGE}\n`);
  process.exit(2);
}
if (args.help) {
  process.stdout.write(`${USAGE}\n`);
  process.exit(0);
}

const server = await createServer({
  configFile: false,
  root,
  logLevel: 'error',
  appType: 'custom',
  server: { middlewareMode: true, hmr: false, ws: false },
  optimizeDeps: { noDiscovery: true, include: [] },
});
const runner = createServerModuleRunner(server.environments.ssr, { hmr: false });
let code = 0;
try {
  const { Simulation } = await runner.import('/web/src/sim/simulation.ts');
  const wasmBytes = await readFile(resolve(root, 'sim-wasm/pkg/homunculus_sim_bg.wasm'));
  const sim = await Simulation.load(wasmBytes);
  // The module's exports (its linear memory): wasm-bindgen's init resolves to them, once loaded.
  const { default: init } = await runner.import('/sim-wasm/pkg/homunculus_sim.js');
  const exports = await init();
  const memory = () => {
    globalThis.gc?.();
    return { jsMB: process.memoryUsage().heapUsed / 2 ** 20, wasmMB: exports.memory.buffer.byteLength / 2 ** 20 };
  };
  let networks = null;
  if (args.controllers === 'dnn') {
    const dir = resolve(root, 'public/models');
    if (!existsSync(resolve(dir, 'manifest.json'))) throw new Error(`no networks in ${dir}: run 'npm run train' or use --controllers oracle`);
    const { loadModels } = await runner.import('/web/src/models/loader.ts');
    networks = await loadModels(pathToFileURL(`${dir}/`).href, { fetch: async (url) => new Response(await readFile(fileURLToPath(url)), { status: 200 }) });
  }
  const { runSoak } = await runner.import('/web/src/soak/soak.ts');
  log(`${args.minutes} simulated min, seed ${args.seed}, controllers ${args.controllers === 'dnn' ? 'dnn, oracle, none' : 'oracle, none'}`);
  let afterFirstMinute = null;
  const report = await runSoak(sim, networks, { minutes: args.minutes, seed: args.seed }, {
    memory,
    onProgress: (simulatedS, r) => {
      if (afterFirstMinute === null) afterFirstMinute = memory();
      const heap = memory();
      log(
        `${(simulatedS / 60).toFixed(0)} min: ${r.realTimeFactor.toFixed(2)}× real time, ${Object.values(r.events).reduce((a, b) => a + b, 0)} events, ` +
          `${r.nonFinite.count} NaN/Inf, ${r.divergenceResets.count} divergence resets, ${r.errors.count} errors, JS ${heap.jsMB.toFixed(1)} MB, wasm ${heap.wasmMB.toFixed(1)} MB`,
      );
    },
  });
  const baseline = afterFirstMinute ?? report.heap.start;
  const growth = { jsMB: report.heap.end.jsMB - baseline.jsMB, wasmMB: report.heap.end.wasmMB - baseline.wasmMB };
  const failures = [];
  if (report.nonFinite.count > 0) failures.push(`${report.nonFinite.count} NaN/Inf in the state (first: ${report.nonFinite.examples[0]})`);
  if (report.errors.count > 0) failures.push(`${report.errors.count} errors (first: ${report.errors.examples[0]})`);
  if (growth.jsMB > MAX_GROWTH_MB.js) failures.push(`the JS heap grew ${growth.jsMB.toFixed(1)} MB (bound ${MAX_GROWTH_MB.js})`);
  if (growth.wasmMB > MAX_GROWTH_MB.wasm) failures.push(`the wasm memory grew ${growth.wasmMB.toFixed(1)} MB (bound ${MAX_GROWTH_MB.wasm})`);
  const result = {
    command: ['npm', 'run', 'soak', '--', ...process.argv.slice(2)].join(' '),
    date: new Date().toISOString(),
    git_commit: gitCommit(),
    node: process.version,
    controllers: args.controllers === 'dnn' ? ['dnn', 'oracle', 'none'] : ['oracle', 'none'],
    ...report,
    heap: { ...report.heap, after_first_minute: afterFirstMinute, growth_mb: growth, bound_mb: MAX_GROWTH_MB },
    pass: failures.length === 0,
    failures,
  };
  log(
    `done: ${report.simulatedS.toFixed(0)} s simulated in ${report.wallS.toFixed(0)} s (${report.realTimeFactor.toFixed(2)}× real time); ` +
      `${report.nonFinite.count} NaN/Inf, ${report.divergenceResets.count} divergence resets, ${report.errors.count} errors; ` +
      `heap growth JS ${growth.jsMB.toFixed(1)} MB, wasm ${growth.wasmMB.toFixed(1)} MB: ${failures.length === 0 ? 'pass' : `FAIL: ${failures.join('; ')}`}`,
  );
  await networks?.release();
  sim.free();
  if (args.out !== undefined) {
    const file = resolve(process.env.INIT_CWD ?? process.cwd(), args.out);
    if (!existsSync(dirname(file))) throw new Error(`--out '${args.out}': no directory ${dirname(file)}`);
    await writeFile(file, `${JSON.stringify(result, null, 1)}\n`);
    log(`wrote ${file}`);
  }
  process.stdout.write(`${JSON.stringify(result)}\n`);
  if (failures.length > 0) code = 1;
} catch (error) {
  process.stderr.write(`soak: ${error instanceof Error ? error.message : String(error)}\n`);
  code = 1;
} finally {
  await runner.close();
  await server.close();
}
process.exit(code);
