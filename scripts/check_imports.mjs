// npm run check:imports: the TypeScript's import graph (madge) over web/src, tests and the
// scripts, with type-only imports counted, checked against two rules; exits 1 naming every
// breach:
//   - no import circle anywhere (modules that need each other belong in one file, or the
//     part they share in a third);
//   - nothing in web/src outside web/src/eval imports web/src/eval: the live app does not
//     depend on the headless evaluation (its CLI, scripts/eval.mjs, and the tests may).
import madge from 'madge';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const EVAL = 'web/src/eval/';

const graph = await madge(['web/src', 'tests', 'scripts', 'vite.config.ts', 'vitest.config.ts', 'playwright.config.ts'], {
  baseDir: root,
  fileExtensions: ['ts', 'mjs'],
  tsConfig: `${root}tsconfig.json`,
  excludeRegExp: [/^sim-wasm\/pkg\//, /^node_modules\//, /^dist\//],
  detectiveOptions: { ts: { skipTypeImports: false }, es6: { skipTypeImports: false } },
});

const problems = [];
for (const circle of graph.circular()) problems.push(`import circle: ${[...circle, circle[0]].join(' → ')}`);
for (const [file, imports] of Object.entries(graph.obj())) {
  if (!file.startsWith('web/src/') || file.startsWith(EVAL)) continue;
  for (const target of imports) if (target.startsWith(EVAL)) problems.push(`${file} imports ${target}: only web/src/eval, the tests and scripts/eval.mjs may`);
}
// vite asset queries (?url, ?inline, ?raw) name files, not modules.
const skipped = graph.warnings().skipped.filter((path) => !/sim-wasm\/pkg\/|\?(url|inline|raw)$|^node:|^[a-z@]/.test(path));
for (const path of skipped) problems.push(`unresolved import: ${path}`);

const files = Object.keys(graph.obj()).length;
if (problems.length > 0) {
  process.stderr.write(`check:imports: ${problems.length} problem(s) in ${files} files\n${problems.map((p) => `  ${p}\n`).join('')}`);
  process.exit(1);
}
process.stdout.write(`check:imports: ${files} files, no import circle, web/src/eval imported only by itself, the tests and scripts\n`);
