// npm run eval (scripts/eval.sh): the closed-loop evaluation headless, in Node: the cannon,
// foveation, neck and reach scenarios (web/src/control/eval_runner.ts parses the command
// line and runs the cannon; eval_scenarios.ts runs the others and dispatches).
// The TypeScript (those modules and what they import) runs through vite's
// module runner, the same transform the unit tests get from vitest, so `?url` imports and
// the wasm package resolve as they do there; no extra dependency. The physics wasm and the
// models are read from disk; the models go through the real loader (manifest, sha256, ort).
// Progress on stderr; one JSON object last on stdout. Exit 2 on a bad argument, 1 on failure.
import { readFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { createServer, createServerModuleRunner } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const log = (message) => process.stderr.write(`[eval] ${message}\n`);

/** A fetch over file:// URLs for loadModels (a missing file rejects with Node's message). */
async function diskFetch(url) {
  return new Response(await readFile(fileURLToPath(url)), { status: 200 });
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
  const evalRunner = await runner.import('/web/src/control/eval_runner.ts');
  let args;
  try {
    args = evalRunner.parseEvalArgs(process.argv.slice(2));
  } catch (error) {
    if (!(error instanceof Error && error.name === 'EvalArgumentError')) throw error;
    process.stderr.write(`eval: ${error.message}\n${evalRunner.EVAL_USAGE}\n`);
    code = 2;
  }
  if (args?.help) process.stdout.write(`${evalRunner.EVAL_USAGE}\n`);
  else if (args) {
    const { Simulation } = await runner.import('/web/src/sim/simulation.ts');
    const wasm = await readFile(resolve(root, 'sim-wasm/pkg/homunculus_sim_bg.wasm'));
    let networks = null;
    if (args.controller === 'dnn') {
      const dir = resolve(process.cwd(), args.models);
      if (!existsSync(resolve(dir, 'manifest.json'))) throw new Error(`--models '${args.models}': no manifest.json in ${dir}`);
      const { loadModels } = await runner.import('/web/src/control/model_loader.ts');
      log(`loading the networks from ${dir}`);
      networks = await loadModels(pathToFileURL(`${dir}/`).href, { fetch: diskFetch });
      log(`loaded ${networks.manifest.networks.length} networks (config ${networks.manifest.config ?? '?'})`);
    }
    const { runEvalScenario } = await runner.import('/web/src/control/eval_scenarios.ts');
    const unit = { cannon: 'cannon shots', foveation: 'foveation placements', neck: 'neck trials', reach: 'reach trials' }[args.scenario];
    log(`${args.shots} ${unit}, seed ${args.seed}, controller ${args.controller}`);
    const result = await runEvalScenario(args.scenario, () => Simulation.load(wasm), networks, args, log);
    await networks?.release();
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
