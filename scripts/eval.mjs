// npm run eval (scripts/eval.sh): the closed-loop evaluation headless, in Node: the cannon,
// foveation, neck and reach scenarios (web/src/eval/: cli.ts parses the command line,
// cannon.ts, foveation.ts, neck.ts and reach.ts run the scenarios, scenarios.ts dispatches).
// The TypeScript (those modules and what they import) runs through vite's
// module runner, the same transform the unit tests get from vitest, so `?url` imports and
// the wasm package resolve as they do there; no extra dependency. The physics wasm and the
// models are read from disk; the models go through the real loader (manifest, sha256, ort).
// Every output starts with where its figures came from (the command line and its parsed
// options, the date, the git commit, the models' config and manifest sha256, and the hash of
// the sources that shape the closed loop: the file set scripts/closed_loop_sources.json
// names, the one definition training/training/card.py reads too). `--scenario all` runs the
// four: the record the model card reads (`--out public/models/closed_loop_dnn.json`).
// `--seeds LIST` runs the seeds one after another into one record (`per_seed`, the card pools
// them: the test seeds' records closed_loop_test_*.json); `--ablate` switches off stages of the
// DNN's cycle (web/src/eval/ablations.ts).
// The cannon's and the reach's figures carry the passive baseline (web/src/eval/scenarios.ts),
// and a line on stderr sets each beside it.
// Progress on stderr; one JSON object last on stdout (and in --out FILE, indented). Exit 2 on
// a bad argument, 1 on failure.
import { readFile, writeFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { dirname, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { createServer, createServerModuleRunner } from 'vite';
import { sourcesHash } from './closed_loop_sources.mjs';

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

/**
 * Where a run's figures came from: the output's first keys. `sources` is the sources' hash
 * taken before the run (what was loaded); it says `changed_during_run` when the tree's hash
 * differs after it, and the card calls such a record stale.
 */
async function provenance(args, networks, dir, sourcesBefore) {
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
  const { scenario, shots, seed, seeds, ablate, controller, limbPerception, eye, visualLatencyMs } = args;
  return {
    format: 'homunculus-closed-loop v2',
    command: commandLine(process.argv.slice(2)),
    options: { scenario, shots, seed, seeds, ablate, controller, limb_perception: limbPerception, eye, visual_latency_ms: visualLatencyMs, models: relative(root, dir) || '.' },
    date: new Date().toISOString(),
    git: gitState(),
    node: process.version,
    sources: sourcesBefore === null ? null : { ...sourcesBefore, changed_during_run: sourcesHash(root)?.sha256 !== sourcesBefore.sha256 },
    models,
  };
}

/** Successes and trials of a scenario's figures (the neck: null, it is an RMS). */
function counted(r) {
  if (r.scenario === 'cannon') return [r.deflected, r.shots];
  if (r.scenario === 'foveation') return [r.foveated, r.trials];
  if (r.scenario === 'reach') return [r.reached, r.trials];
  return null;
}

/** One line per scenario over a --seeds run's per-seed figures: the counts summed (the neck: the mean of the seeds' RMS). */
function pooledLines(perSeed) {
  const byScenario = {};
  for (const figures of perSeed) {
    for (const r of figures.scenario === 'all' ? Object.values(figures.scenarios) : [figures]) (byScenario[r.scenario] ??= []).push(r);
  }
  return Object.entries(byScenario).map(([scenario, rs]) => {
    if (scenario === 'neck') return `neck: RMS ${(rs.reduce((a, r) => a + r.rms_deg_mean, 0) / rs.length).toFixed(2)}° (mean of ${rs.length} seeds)`;
    const [n, of] = rs.map(counted).reduce(([a, b], [c, d]) => [a + c, b + d], [0, 0]);
    const passive = rs.every((r) => r.passive) ? rs.reduce(([a, b], r) => [a + (counted({ ...r.passive, scenario })?.[0] ?? 0), b + (r.passive.shots ?? r.passive.trials)], [0, 0]) : null;
    return `${scenario}: ${n}/${of} (${pct(n / of)})${passive ? `, passive ${passive[0]}/${passive[1]} (${pct(passive[0] / passive[1])})` : ''}`;
  });
}

/** A percentage with one decimal; a lift with its sign. */
const pct = (x) => `${(100 * x).toFixed(1)} %`;
const points = (x) => `${x >= 0 ? '+' : '−'}${(100 * Math.abs(x)).toFixed(1)} points`;

/** The cannon's or the reach's figures beside the passive body's, as one line (null for the other scenarios or without the baseline). */
function againstPassive(r) {
  if (r.passive === undefined || r.passive === null) return null;
  if (r.scenario === 'cannon') {
    const p = r.passive;
    return (
      `cannon, ${r.controller}: strict ${r.deflected}/${r.shots} (${pct(r.rate)}), passive ${p.deflected}/${p.shots} (${pct(p.rate)}), lift ${points(r.lift)}; ` +
      `lenient ${r.lenient.deflected}/${r.shots} (${pct(r.lenient.rate)}), passive ${p.lenient.deflected}/${p.shots} (${pct(p.lenient.rate)}), lift ${points(r.lenient.lift)}`
    );
  }
  const p = r.passive;
  return `reach, ${r.controller}: ${r.reached}/${r.trials} (${pct(r.rate)}), passive ${p.reached}/${p.trials} (${pct(p.rate)}; a hanging hand within reach ${p.within_by_other_hand}), lift ${points(r.lift)}`;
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
    const { ABLATIONS, ablationOptions } = await runner.import('/web/src/eval/ablations.ts');
    // A diagnostic limb perception (--limb-perception) and the ablations reach every scenario's cycle.
    if (args.limbPerception !== 'nets') log(`limb perception: ${args.limbPerception} (a diagnostic, not the product)`);
    for (const name of args.ablate) log(`ablated: ${ABLATIONS[name].stage}; instead ${ABLATIONS[name].instead}`);
    const cycleOptions = { limbPerception: args.limbPerception, visualLatencyS: args.visualLatencyMs / 1000, ...ablationOptions(args.ablate) };
    args.cycle = () => cycleOptions;
    // The passive body has no cycle to ablate: the run without --ablate on the same seeds has it.
    // Nor a latency: its eyes do not move.
    if (args.ablate.length > 0 || args.visualLatencyMs > 0) args.passive = false;
    if (args.eye !== 'thesis') log(`eye motion: ${args.eye}`);
    if (args.visualLatencyMs > 0) log(`visual latency: ${args.visualLatencyMs} ms`);
    const newSimulation = async () => {
      const sim = await Simulation.load(wasm);
      sim.setEyeMotion(args.eye);
      return sim;
    };
    const sourcesBefore = sourcesHash(root);
    const ablation = args.ablate.length > 0 ? { ablate: args.ablate, ablations: Object.fromEntries(args.ablate.map((n) => [n, ABLATIONS[n]])) } : { ablate: [] };
    /** One seed's figures, with its progress and summary lines on stderr. */
    const runSeed = async (seed) => {
      const options = { ...args, seed };
      if (args.scenario === 'all') {
        const figures = await runAllEval(newSimulation, networks, options, log);
        for (const scenario of ['cannon', 'reach']) {
          const line = againstPassive(figures.scenarios[scenario]);
          if (line !== null) log(line);
        }
        const pass = Object.entries(figures.pass).map(([s, p]) => `${s} ${p ? 'pass' : 'FAIL'}`).join(', ');
        const tick = figures.compute_per_control_tick.cpu_ms_per_tick;
        log(`all, seed ${seed}: ${pass}; ${tick === null ? 'no control ticks' : `${tick.toFixed(2)} CPU ms per control tick`}`);
        return figures;
      }
      const unit = { cannon: 'cannon shots', foveation: 'foveation placements', neck: 'neck trials', reach: 'reach trials', fidelity: 'saccade trials per amplitude and reaches' }[args.scenario];
      log(`${args.shots} ${unit}, seed ${seed}, controller ${args.controller}`);
      const figures = await runEvalScenario(args.scenario, newSimulation, networks, options, log);
      const line = againstPassive(figures);
      if (line !== null) log(line);
      return figures;
    };
    let result;
    if (args.seeds === null) {
      const figures = await runSeed(args.seed);
      result = { ...(await provenance(args, networks, dir, sourcesBefore)), limb_perception: args.limbPerception, ...ablation, ...figures };
    } else {
      const perSeed = [];
      for (const [i, seed] of args.seeds.entries()) {
        log(`seed ${seed} (${i + 1} of ${args.seeds.length})`);
        perSeed.push(await runSeed(seed));
      }
      for (const line of pooledLines(perSeed)) log(`seeds ${args.seeds.join(', ')} pooled: ${line}`);
      result = {
        ...(await provenance(args, networks, dir, sourcesBefore)),
        limb_perception: args.limbPerception,
        ...ablation,
        scenario: args.scenario,
        controller: args.controller,
        seeds: args.seeds,
        per_seed: perSeed,
        wall_s: perSeed.reduce((a, f) => a + f.wall_s, 0),
        cpu_s: perSeed.reduce((a, f) => a + f.cpu_s, 0),
      };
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
