// npm run eval (scripts/eval.sh): the closed-loop evaluation headless, in Node: the cannon,
// foveation, neck and reach scenarios (web/src/eval/: cli.ts parses the command line,
// cannon.ts, foveation.ts, neck.ts and reach.ts run the scenarios, scenarios.ts dispatches).
// The TypeScript (those modules and what they import) runs through vite's
// module runner, the same transform the unit tests get from vitest, so `?url` imports and
// the wasm package resolve as they do there; no extra dependency. The physics wasm and the
// models are read from disk; the models go through the real loader (manifest, sha256, ort).
// `--scenario all` runs the four and adds where the figures came from (the command line, the
// date, the git commit, the models' config and manifest sha256): the record the model card
// reads (training/training/card.py; `--out public/models/closed_loop_dnn.json`).
// Progress on stderr; one JSON object last on stdout (and in --out FILE, indented). Exit 2 on
// a bad argument, 1 on failure.
import { readFile, writeFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { dirname, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { createServer, createServerModuleRunner } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const log = (message) => process.stderr.write(`[eval] ${message}\n`);

/** A fetch over file:// URLs for loadModels (a missing file rejects with Node's message). */
async function diskFetch(url) {
  return new Response(await readFile(fileURLToPath(url)), { status: 200 });
}

/** The command line as typed from the repository root (shell-quoted where needed). */
function commandLine(argv) {
  const quote = (a) => (/^[\w@%+=:,./-]+$/.test(a) ? a : `'${a.replaceAll("'", "'\\''")}'`);
  return ['npm', 'run', 'eval', '--', ...argv].map(quote).join(' ');
}

/** The checkout's commit and whether tracked files differ from it (null outside git). */
function gitState() {
  try {
    const git = (...a) => execFileSync('git', a, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    return { commit: git('rev-parse', 'HEAD'), dirty: git('status', '--porcelain', '--untracked-files=no') !== '' };
  } catch {
    return null;
  }
}

/** Where an 'all' run's figures came from: the record's first keys. */
async function provenance(args, networks, dir) {
  let models = null;
  if (networks !== null) {
    const bytes = await readFile(resolve(dir, 'manifest.json'));
    models = {
      dir: relative(root, dir) || '.',
      config: networks.manifest.config ?? null,
      created: networks.manifest.created ?? null,
      manifest_sha256: createHash('sha256').update(bytes).digest('hex'),
    };
  }
  return {
    format: 'homunculus-closed-loop v1',
    command: commandLine(process.argv.slice(2)),
    date: new Date().toISOString(),
    git: gitState(),
    node: process.version,
    models,
  };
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
  const cli = await runner.import('/web/src/eval/cli.ts');
  let args;
  try {
    args = cli.parseEvalArgs(process.argv.slice(2));
  } catch (error) {
    if (!(error instanceof Error && error.name === 'EvalArgumentError')) throw error;
    process.stderr.write(`eval: ${error.message}\n${cli.EVAL_USAGE}\n`);
    code = 2;
  }
  if (args?.help) process.stdout.write(`${cli.EVAL_USAGE}\n`);
  else if (args) {
    const { Simulation } = await runner.import('/web/src/sim/simulation.ts');
    const wasm = await readFile(resolve(root, 'sim-wasm/pkg/homunculus_sim_bg.wasm'));
    let networks = null;
    // Paths given on the command line mean what they say where npm was called (INIT_CWD);
    // the default models directory is the repository's own public/models.
    const caller = process.env.INIT_CWD ?? process.cwd();
    const modelsGiven = process.argv.slice(2).some((a) => a === '--models' || a.startsWith('--models='));
    const dir = resolve(modelsGiven ? caller : root, args.models);
    if (args.controller === 'dnn') {
      if (!existsSync(resolve(dir, 'manifest.json'))) throw new Error(`--models '${args.models}': no manifest.json in ${dir}`);
      const { loadModels } = await runner.import('/web/src/models/loader.ts');
      log(`loading the networks from ${dir}`);
      networks = await loadModels(pathToFileURL(`${dir}/`).href, { fetch: diskFetch });
      log(`loaded ${networks.manifest.networks.length} networks (config ${networks.manifest.config ?? '?'})`);
    }
    const { runAllEval, runEvalScenario } = await runner.import('/web/src/eval/scenarios.ts');
    // A diagnostic limb perception (--limb-perception) reaches every scenario's cycle.
    if (args.limbPerception !== 'nets') log(`limb perception: ${args.limbPerception} (a diagnostic, not the product)`);
    args.cycle = () => ({ limbPerception: args.limbPerception });
    const newSimulation = () => Simulation.load(wasm);
    let result;
    if (args.scenario === 'all') {
      const figures = await runAllEval(newSimulation, networks, args, log);
      result = { ...(await provenance(args, networks, dir)), limb_perception: args.limbPerception, ...figures };
      const pass = Object.entries(figures.pass).map(([s, p]) => `${s} ${p ? 'pass' : 'FAIL'}`).join(', ');
      const tick = figures.compute_per_control_tick.cpu_ms_per_tick;
      log(`all: ${pass}; ${tick === null ? 'no control ticks' : `${tick.toFixed(2)} CPU ms per control tick`}`);
    } else {
      const unit = { cannon: 'cannon shots', foveation: 'foveation placements', neck: 'neck trials', reach: 'reach trials' }[args.scenario];
      log(`${args.shots} ${unit}, seed ${args.seed}, controller ${args.controller}`);
      result = { limb_perception: args.limbPerception, ...(await runEvalScenario(args.scenario, newSimulation, networks, args, log)) };
    }
    await networks?.release();
    if (args.out !== undefined) {
      const file = resolve(caller, args.out);
      if (!existsSync(dirname(file))) throw new Error(`--out '${args.out}': no directory ${dirname(file)}`);
      await writeFile(file, `${JSON.stringify(result, null, 1)}\n`);
      log(`wrote ${file}`);
    }
    process.stdout.write(`${JSON.stringify(result)}\n`);
  }
} catch (error) {
  process.stderr.write(`eval: ${error instanceof Error ? error.message : String(error)}\n`);
  code = 1;
} finally {
  await runner.close();
  await server.close();
}
process.exit(code);
