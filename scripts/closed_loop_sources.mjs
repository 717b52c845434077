// The hash of the sources that shape the closed loop: scripts/closed_loop_sources.json names
// the files (git pathspecs) and says how they are hashed; scripts/eval.mjs writes the hash
// into every record, training/training/card.py computes the same for the tree and calls a
// record stale when the two differ (training/tests/test_card_committed.py checks that both
// sides agree). `node scripts/closed_loop_sources.mjs` prints the tree's as one JSON object.
import { existsSync, readFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

/** The file set's definition, relative to the repository root. */
export const SOURCES_FILE = 'scripts/closed_loop_sources.json';

/**
 * {sha256, files, pathspecs_file} of the checkout at `repo` (closed_loop_sources.json's
 * `hash`), or null where git cannot list it (not a checkout). A bad definition throws naming it.
 */
export function sourcesHash(repo) {
  const spec = JSON.parse(readFileSync(resolve(repo, SOURCES_FILE), 'utf8'));
  const specs = spec.pathspecs;
  if (!Array.isArray(specs) || specs.length === 0 || !specs.every((p) => typeof p === 'string' && p !== '')) {
    throw new Error(`${SOURCES_FILE}: 'pathspecs' must be a non-empty list of paths, got ${JSON.stringify(specs)}`);
  }
  let listed;
  try {
    listed = execFileSync('git', ['ls-files', '-z', '--cached', '--others', '--exclude-standard', '--', ...specs], { cwd: repo, stdio: ['ignore', 'pipe', 'ignore'] });
  } catch {
    return null;
  }
  const paths = [...new Set(listed.toString('utf8').split('\0').filter((p) => p !== ''))]
    .filter((p) => existsSync(resolve(repo, p)))
    .sort((a, b) => Buffer.compare(Buffer.from(a, 'utf8'), Buffer.from(b, 'utf8')));
  const hash = createHash('sha256');
  for (const p of paths) hash.update(`${p}\0${createHash('sha256').update(readFileSync(resolve(repo, p))).digest('hex')}\n`);
  return { sha256: hash.digest('hex'), files: paths.length, pathspecs_file: SOURCES_FILE };
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  process.stdout.write(`${JSON.stringify(sourcesHash(fileURLToPath(new URL('..', import.meta.url))))}\n`);
}
