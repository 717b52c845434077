// npm run eval:records [-- --jobs N] [--only NAME[,NAME]] [--list]: measures again every
// closed-loop record the model card reads (public/models/closed_loop_*.json), several evals
// at a time, then rewrites the card (python -m training card). docs/evaluation.md has the
// protocol: the development seeds 1–5 (seed 1's records for the DNN and the oracle, the
// DNN's seed2…seed5), and the test seeds 101–110 (`--seeds test`), reported and never tuned
// on: the DNN, the oracle and each ablation of the DNN's cycle (web/src/eval/ablations.ts), and
// the DNN and the oracle with the main-sequence eye (`--eye main_sequence`); then the fidelity
// records (docs/fidelity/fidelity_*.json: `--scenario fidelity` under each controller and eye, and
// the DNN with a visual latency), and rewrites the fidelity report (scripts/fidelity_report.py).
// Each eval's progress goes to its own log (target/eval-records/NAME.log); a line here says when each
// starts and ends. Exit 1 when any eval fails (the others still run; the card is not written).
import { spawn } from 'node:child_process';
import { mkdirSync, createWriteStream } from 'node:fs';
import { cpus } from 'node:os';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const OUT = 'public/models';
/** The test seeds' trial counts per seed: 400 cannon shots, 500 placements, 30 neck and 100 reach trials over the ten. */
const TEST_SHOTS = 'cannon=40,foveation=50,neck=3,reach=10';
const ABLATIONS = ['consensus', 'fit', 'early-aim', 'limb-choice', 'neck-lead', 'neck-gain', 'all'];

/** The fidelity records' directory (docs/fidelity.md) and the human visual latency they try (ms). */
const FIDELITY_OUT = 'docs/fidelity';
const HUMAN_LATENCY_MS = '100';

/** Every record: its name and the eval's arguments (after `npm run eval --`). */
const RECORDS = [
  ...[
    ...ABLATIONS.map((a) => [`test_dnn_ablate_${a}`, ['--seeds', 'test', '--shots', TEST_SHOTS, '--controller', 'dnn', '--ablate', a]]),
    ['test_dnn', ['--seeds', 'test', '--shots', TEST_SHOTS, '--controller', 'dnn']],
    ['test_oracle', ['--seeds', 'test', '--shots', TEST_SHOTS, '--controller', 'oracle']],
    ...['dnn', 'oracle'].map((c) => [`test_${c}_eye_main_sequence`, ['--seeds', 'test', '--shots', TEST_SHOTS, '--controller', c, '--eye', 'main_sequence']]),
    ['dnn', ['--controller', 'dnn']],
    ['oracle', ['--controller', 'oracle']],
    ...[2, 3, 4, 5].map((s) => [`dnn_seed${s}`, ['--controller', 'dnn', '--seed', String(s)]]),
  ].map(([name, args]) => ({ name, args: ['--scenario', 'all', ...args, '--out', `${OUT}/closed_loop_${name}.json`] })),
  ...[
    ...['dnn', 'oracle'].flatMap((c) => ['thesis', 'main_sequence'].map((eye) => [`fidelity_${c}_${eye}`, ['--controller', c, '--eye', eye]])),
    [`fidelity_dnn_main_sequence_latency${HUMAN_LATENCY_MS}`, ['--controller', 'dnn', '--eye', 'main_sequence', '--visual-latency', HUMAN_LATENCY_MS]],
  ].map(([name, args]) => ({ name, args: ['--scenario', 'fidelity', ...args, '--out', `${FIDELITY_OUT}/${name}.json`] })),
  // What the main-sequence eye, and the human latency with it, cost on a development seed (the
  // test seeds' eye records are the card's; no card record has a latency).
  {
    name: 'dnn_main_sequence',
    args: ['--scenario', 'all', '--controller', 'dnn', '--eye', 'main_sequence', '--out', `${FIDELITY_OUT}/closed_loop_dnn_main_sequence.json`],
  },
  {
    name: `dnn_main_sequence_latency${HUMAN_LATENCY_MS}`,
    args: ['--scenario', 'all', '--controller', 'dnn', '--eye', 'main_sequence', '--visual-latency', HUMAN_LATENCY_MS, '--out', `${FIDELITY_OUT}/closed_loop_dnn_main_sequence_latency${HUMAN_LATENCY_MS}.json`],
  },
];

function parse(argv) {
  const options = { jobs: Math.max(1, cpus().length), only: null, list: false };
  for (let i = 0; i < argv.length; i++) {
    const [key, inline] = argv[i].split(/=(.*)/s);
    const value = () => inline ?? argv[++i];
    if (key === '--jobs') {
      options.jobs = Number(value());
      if (!(Number.isInteger(options.jobs) && options.jobs >= 1)) throw new Error(`--jobs must be an integer ≥ 1, got '${argv[i]}'`);
    } else if (key === '--only') {
      options.only = value().split(',');
      const unknown = options.only.filter((n) => !RECORDS.some((r) => r.name === n));
      if (unknown.length > 0) throw new Error(`--only: no record named ${unknown.join(', ')} (expected ${RECORDS.map((r) => r.name).join(', ')})`);
    } else if (key === '--list') options.list = true;
    else throw new Error(`unknown argument '${argv[i]}' (expected --jobs N, --only NAME[,NAME] or --list)`);
  }
  return options;
}

let options;
try {
  options = parse(process.argv.slice(2));
} catch (error) {
  process.stderr.write(`eval:records: ${error.message}\n`);
  process.exit(2);
}
const records = RECORDS.filter((r) => options.only === null || options.only.includes(r.name));
if (options.list) {
  for (const r of records) process.stdout.write(`npm run eval -- ${r.args.join(' ')}\n`);
  process.exit(0);
}
// Build what the evals need once (npm, the wasm package), before any of them runs.
const setup = spawn('bash', ['-c', 'source scripts/lib.sh && ensure_npm && build_wasm'], { cwd: root, stdio: 'inherit' });
const built = await new Promise((done) => setup.on('close', done));
if (built !== 0) {
  process.stderr.write('eval:records: building the wasm package failed\n');
  process.exit(1);
}
const logs = resolve(root, 'target/eval-records');
mkdirSync(logs, { recursive: true });
const started = Date.now();
const stamp = () => `${((Date.now() - started) / 60000).toFixed(1)} min`;
const failed = [];

/** Run one eval to its log; resolves with its exit code. */
function run(record) {
  return new Promise((done) => {
    const log = createWriteStream(resolve(logs, `${record.name}.log`));
    process.stderr.write(`[records] ${stamp()}: ${record.name} started (npm run eval -- ${record.args.join(' ')})\n`);
    // node scripts/eval.mjs itself, not scripts/eval.sh: that rebuilds the wasm package on every call,
    // and a rebuild while another eval loads the package breaks it. The package is built once, above.
    const child = spawn('node', ['scripts/eval.mjs', ...record.args], { cwd: root, stdio: ['ignore', 'ignore', 'pipe'] });
    child.stderr.pipe(log);
    child.on('close', (code) => {
      process.stderr.write(`[records] ${stamp()}: ${record.name} ${code === 0 ? 'done' : `FAILED (exit ${code}; target/eval-records/${record.name}.log)`}\n`);
      if (code !== 0) failed.push(record.name);
      done(code);
    });
  });
}

const queue = [...records];
await Promise.all(Array.from({ length: Math.min(options.jobs, queue.length) }, async () => {
  while (queue.length > 0) await run(queue.shift());
}));
if (failed.length > 0) {
  process.stderr.write(`eval:records: ${failed.length} failed: ${failed.join(', ')}; the card is not written\n`);
  process.exit(1);
}
process.stderr.write(`[records] ${stamp()}: all ${records.length} measured; writing the card and the fidelity report\n`);
const card = spawn('bash', ['-c', `bash scripts/train.sh card --out ${OUT} && bash scripts/fidelity_report.sh`], { cwd: root, stdio: 'inherit' });
card.on('close', (code) => process.exit(code ?? 1));
