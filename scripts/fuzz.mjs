// npm run fuzz (scripts/fuzz.sh): every property test of the simulator's inputs, long, from
// fresh seeds — the proptest properties of sim-wasm/fuzz (the muscle-file loader and the API
// arguments) and the fast-check properties of tests/unit/fuzz_*.test.ts (URL parameters, the
// models manifest, the page API, the postMessage protocol) — for about --minutes CPU-minutes
// in all, shared equally between the properties. Each property runs as a series of
// invocations, each with its own seed and a case count sized to take about a minute of CPU
// (PROPTEST_CASES / HOMUNCULUS_FUZZ_RUNS), until its share is spent. An invocation that fails
// or runs past its time limit (a hang) is a failure; its output is kept in the record.
//
// The record (JSON on stdout and in --out FILE): per property the cases run, the failures, the
// seeds and the CPU seconds; the toolchains and the git commit. Exit 1 on a failure, 2 on a
// bad argument.
//
//   npm run fuzz -- [--minutes M (default 10)] [--out FILE (default docs/records/fuzz-<M>min.json)]
import { execFileSync, spawnSync } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const log = (message) => process.stderr.write(`[fuzz] ${message}\n`);
const USAGE = 'usage: npm run fuzz -- [--minutes M (CPU-minutes in all, default 10)] [--out FILE (default docs/records/fuzz-<M>min.json)]';
/** CPU seconds one invocation aims at: long enough that start-up is a small part of it. */
const INVOCATION_CPU_S = 60;
/** Cases of a property's first invocation, which measures its cost per case. */
const FIRST_CASES = { proptest: 8, 'fast-check': 10 };
/** An invocation past this many times its expected CPU time (and at least 5 minutes) is a hang. */
const HANG_FACTOR = 5;
const FUZZ_CRATE = 'sim-wasm/fuzz/Cargo.toml';

function parseArgs(argv) {
  const args = { minutes: 10, out: undefined };
  for (let i = 0; i < argv.length; i++) {
    const [flag, inline] = argv[i].split('=', 2);
    const value = () => inline ?? argv[++i];
    if (flag === '--minutes') args.minutes = Number(value());
    else if (flag === '--out') args.out = value();
    else if (flag === '--help') args.help = true;
    else throw new Error(`unknown argument '${argv[i]}'`);
  }
  if (!(Number.isFinite(args.minutes) && args.minutes > 0 && args.minutes <= 24 * 60)) throw new Error(`--minutes must be a number in (0, 1440], got '${args.minutes}'`);
  args.out ??= `docs/records/fuzz-${args.minutes}min.json`;
  return args;
}

const run = (command, commandArgs) => execFileSync(command, commandArgs, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'], maxBuffer: 64 * 2 ** 20 }).trim();
const tryRun = (command, commandArgs) => {
  try {
    return run(command, commandArgs);
  } catch {
    return null;
  }
};

/** A command's exit status, output and CPU seconds (its own and its children's, from bash's `times`). */
function timed(command, commandArgs, env, timeoutS) {
  const started = process.hrtime.bigint();
  const result = spawnSync('bash', ['-c', '"$@"; status=$?; times >&3; exit $status', 'fuzz', command, ...commandArgs], {
    cwd: root,
    env: { ...process.env, ...env },
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'pipe', 'pipe'],
    timeout: timeoutS * 1000,
    killSignal: 'SIGKILL',
    maxBuffer: 64 * 2 ** 20,
  });
  const wallS = Number(process.hrtime.bigint() - started) / 1e9;
  // `times`: the shell's user and system time, then its children's ("1m2.345s 0m0.100s").
  const children = (result.output?.[3] ?? '').trim().split('\n')[1] ?? '';
  const seconds = children.split(/\s+/).map((t) => {
    const m = /^(\d+)m([\d.]+)s$/.exec(t);
    return m ? 60 * Number(m[1]) + Number(m[2]) : Number.NaN;
  });
  const cpuS = seconds.length === 2 && seconds.every(Number.isFinite) ? seconds[0] + seconds[1] : wallS;
  const timedOut = result.error?.code === 'ETIMEDOUT' || result.signal === 'SIGKILL';
  return { ok: result.status === 0 && !timedOut, timedOut, status: result.status, output: `${result.stdout ?? ''}${result.stderr ?? ''}`, cpuS, wallS };
}

/** The proptest properties: each test binary of the fuzz crate and its tests (built here). */
function proptestProperties() {
  log('building the property tests of sim-wasm/fuzz (cargo test --release --no-run)');
  const lines = run('cargo', ['test', '--release', '--manifest-path', FUZZ_CRATE, '--no-run', '--message-format=json']).split('\n');
  const properties = [];
  for (const line of lines) {
    let message;
    try {
      message = JSON.parse(line);
    } catch {
      continue;
    }
    if (message.reason !== 'compiler-artifact' || !message.executable || !message.target.kind.includes('test')) continue;
    for (const listed of run(message.executable, ['--list']).split('\n')) {
      const m = /^(\S+): test$/.exec(listed);
      if (m) properties.push({ kind: 'proptest', property: `${message.target.name}::${m[1]}`, executable: message.executable, test: m[1] });
    }
  }
  return properties;
}

/** The fast-check properties: every test of tests/unit/fuzz_*.test.ts (vitest list). */
function fastCheckProperties() {
  const dir = mkdtempSync(join(tmpdir(), 'homunculus-fuzz-'));
  try {
    const list = join(dir, 'list.json');
    run('npx', ['vitest', 'list', `--json=${list}`, 'tests/unit/fuzz_']);
    return JSON.parse(readFileSync(list, 'utf8')).map((t) => {
      const title = t.name.split(' > ').at(-1);
      return { kind: 'fast-check', property: `${relative(root, t.file)} > ${t.name}`, file: relative(root, t.file), title };
    });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

const escapeRegExp = (text) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** One invocation of `property` with `cases` cases from a fresh seed. */
function invoke(property, cases, expectedCpuS, statsFile) {
  const timeoutS = Math.max(300, HANG_FACTOR * expectedCpuS);
  if (property.kind === 'proptest') {
    const seed = BigInt(`0x${randomBytes(8).toString('hex')}`).toString();
    const result = timed(property.executable, ['--exact', property.test, '--test-threads=1'], { PROPTEST_CASES: String(cases), PROPTEST_RNG_SEED: seed }, timeoutS);
    return { ...result, seed, cases: result.ok ? cases : 0 };
  }
  const seed = randomBytes(4).readInt32LE(0);
  writeFileSync(statsFile, '');
  // vitest's own per-test limit (vitest.config.ts) would cut a long invocation short: the hang limit replaces it.
  const result = timed('npx', ['vitest', 'run', property.file, '-t', `${escapeRegExp(property.title)}$`, `--testTimeout=${timeoutS * 1000}`], {
    HOMUNCULUS_FUZZ_RUNS: String(cases),
    HOMUNCULUS_FUZZ_SEED: String(seed),
    HOMUNCULUS_FUZZ_STATS: statsFile,
    NO_COLOR: '1',
  }, timeoutS);
  const stats = readFileSync(statsFile, 'utf8').trim().split('\n').filter(Boolean).map((line) => JSON.parse(line));
  const ran = stats.reduce((sum, s) => sum + s.runs, 0);
  const ok = result.ok && ran === cases;
  return { ...result, ok, seed, cases: ok ? ran : 0, label: stats[0]?.property, propertyMs: stats.reduce((sum, s) => sum + s.ms, 0) };
}

/** Runs `property` for about `budgetS` CPU seconds; its line of the record. */
function fuzzProperty(property, budgetS, statsFile) {
  const line = { property: property.property, kind: property.kind, cases: 0, failures: 0, invocations: 0, cpu_s: 0, seeds: [], failure_output: [] };
  let cases = FIRST_CASES[property.kind];
  let expected = 60;
  while (line.cpu_s < budgetS) {
    const result = invoke(property, cases, expected, statsFile);
    line.invocations += 1;
    line.cpu_s += result.cpuS;
    line.seeds.push(result.seed);
    if (result.label) line.label = result.label;
    if (!result.ok) {
      line.failures += 1;
      line.failure_output.push({ seed: result.seed, cases, timed_out: result.timedOut, status: result.status, output: result.output.slice(-6000) });
      log(`${property.property}: FAILED (seed ${result.seed}, ${cases} cases${result.timedOut ? ', timed out' : ''})`);
      break;
    }
    line.cases += result.cases;
    // The cost of one case: the property's own time where the runner reports it (fast-check),
    // else the invocation's CPU time; the next invocation fills about a minute of what is left.
    const perCase = Math.max(1e-6, (result.propertyMs !== undefined ? result.propertyMs / 1000 : result.cpuS) / cases);
    const left = budgetS - line.cpu_s;
    if (left <= 0) break;
    cases = Math.max(1, Math.min(10_000_000, Math.round(Math.min(INVOCATION_CPU_S, left) / perCase)));
    expected = cases * perCase + 5;
  }
  log(`${property.property}: ${line.cases} cases, ${line.failures} failures, ${line.cpu_s.toFixed(1)} CPU s in ${line.invocations} invocations`);
  if (line.failure_output.length === 0) delete line.failure_output;
  return line;
}

let args;
try {
  args = parseArgs(process.argv.slice(2));
} catch (error) {
  process.stderr.write(`fuzz: ${error.message}\n${USAGE}\n`);
  process.exit(2);
}
if (args.help) {
  process.stdout.write(`${USAGE}\n`);
  process.exit(0);
}

const started = process.hrtime.bigint();
const properties = [...proptestProperties(), ...fastCheckProperties()];
const budgetS = (60 * args.minutes) / properties.length;
log(`${properties.length} properties, ${budgetS.toFixed(0)} CPU s each (${args.minutes} CPU-minutes in all)`);
const statsDir = mkdtempSync(join(tmpdir(), 'homunculus-fuzz-'));
let lines;
try {
  lines = properties.map((p) => fuzzProperty(p, budgetS, join(statsDir, 'stats.jsonl')));
} finally {
  rmSync(statsDir, { recursive: true, force: true });
}

const packageVersion = (name) => JSON.parse(readFileSync(join(root, 'node_modules', name, 'package.json'), 'utf8')).version;
const lockVersion = (name) => {
  const lock = readFileSync(join(root, 'sim-wasm/fuzz/Cargo.lock'), 'utf8');
  return new RegExp(`name = "${name}"\\nversion = "([^"]+)"`).exec(lock)?.[1] ?? null;
};
const failures = lines.reduce((sum, l) => sum + l.failures, 0);
const record = {
  command: `npm run fuzz -- --minutes ${args.minutes} --out ${args.out}`,
  date: new Date().toISOString(),
  git_commit: tryRun('git', ['rev-parse', 'HEAD']),
  // The record of a run on uncommitted changes says so: the commit alone does not reproduce it.
  working_tree_clean: tryRun('git', ['status', '--porcelain', '--', 'sim-wasm', 'web/src', 'tests/unit', 'scripts']) === '',
  toolchains: {
    rustc: tryRun('rustc', ['--version']),
    cargo: tryRun('cargo', ['--version']),
    proptest: lockVersion('proptest'),
    node: process.version,
    vitest: packageVersion('vitest'),
    'fast-check': packageVersion('fast-check'),
  },
  machine: { cpus: cpus().length, model: cpus()[0]?.model ?? null },
  budget_cpu_s: 60 * args.minutes,
  cpu_s: lines.reduce((sum, l) => sum + l.cpu_s, 0),
  wall_s: Number(process.hrtime.bigint() - started) / 1e9,
  cases: lines.reduce((sum, l) => sum + l.cases, 0),
  failures,
  properties: lines,
  pass: failures === 0,
};
const text = `${JSON.stringify(record, null, 1)}\n`;
writeFileSync(resolve(root, args.out), text);
process.stdout.write(text);
log(`${record.cases} cases, ${failures} failures, ${record.cpu_s.toFixed(0)} CPU s; record in ${args.out}`);
process.exit(failures === 0 ? 0 : 1);
