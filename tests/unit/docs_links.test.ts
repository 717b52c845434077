//! The repository explains itself without pointing outside it: every relative link of the
//! README, the docs and the model card resolves to a file of the repository; every mention of
//! a Markdown file in the source, scripts, configs and docs names one that exists (relative to
//! the mentioning file or to the repository root); and nothing names a document that lives
//! outside the repository. "Of the repository" means tracked or about to be (git's tracked
//! and untracked-but-not-ignored files), so an ignored build output never satisfies a link.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join, normalize, posix } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const ROOT = normalize(fileURLToPath(new URL('../..', import.meta.url)));
const SELF = 'tests/unit/docs_links.test.ts';

/** The repository's files (posix paths from the root): tracked, plus untracked ones git does not ignore. */
function repositoryFiles(): string[] {
  const out = execFileSync('git', ['ls-files', '-z', '--cached', '--others', '--exclude-standard'], { cwd: ROOT, maxBuffer: 64 << 20 });
  // A file deleted from the work tree but still in the index is not there to link to.
  return out.toString('utf8').split('\0').filter((f) => f !== '' && existsSync(join(ROOT, f)));
}

/** Every directory that holds a repository file ('' is the root). */
function directoriesOf(files: readonly string[]): Set<string> {
  const dirs = new Set<string>(['']);
  for (const f of files) for (let d = posix.dirname(f); d !== '.' && !dirs.has(d); d = posix.dirname(d)) dirs.add(d);
  return dirs;
}

/** A function from a character index of `text` to its line number (1-based). */
function lineNumbers(text: string): (index: number) => number {
  const starts = [0];
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) starts.push(i + 1);
  return (index) => {
    let [lo, hi] = [0, starts.length - 1];
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid] <= index) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  };
}

/** Markdown with fenced code blocks and inline code blanked out (links there are examples, not links). */
export function withoutCode(markdown: string): string {
  return markdown.replace(/^(```|~~~)[^\n]*\n[\s\S]*?^\1[^\n]*$/gm, (block) => block.replace(/[^\n]/g, ' ')).replace(/`[^`\n]*`/g, (code) => ' '.repeat(code.length));
}

/** The targets of a Markdown text's links and images, inline `[t](target "title")` and reference `[t]: target`, with their line numbers. */
export function markdownLinks(markdown: string): Array<{ target: string; line: number }> {
  const text = withoutCode(markdown);
  const links: Array<{ target: string; line: number }> = [];
  const lineAt = lineNumbers(text);
  for (const m of text.matchAll(/\]\(\s*(<[^>]*>|[^)\s]+)(?:\s+"[^"]*")?\s*\)/g)) {
    links.push({ target: m[1].replace(/^<|>$/g, ''), line: lineAt(m.index ?? 0) });
  }
  for (const m of text.matchAll(/^\s{0,3}\[[^\]]+\]:\s*(\S+)/gm)) links.push({ target: m[1], line: lineAt(m.index ?? 0) });
  return links;
}

/** Whether a link target leaves the file system: a URL (scheme:), a protocol-relative URL or an anchor in the same page. */
function isExternalOrAnchor(target: string): boolean {
  return /^[a-z][a-z0-9+.-]*:/i.test(target) || target.startsWith('//') || target.startsWith('#');
}

/**
 * The relative links of `file` (posix, from the root) with `text` that resolve to no file or
 * directory of the repository (`files`, `dirs`), as "file:line: target".
 */
export function brokenLinks(file: string, text: string, files: ReadonlySet<string>, dirs: ReadonlySet<string>): string[] {
  const broken: string[] = [];
  for (const { target, line } of markdownLinks(text)) {
    if (isExternalOrAnchor(target)) continue;
    let path = target.split('#')[0].split('?')[0];
    try {
      path = decodeURIComponent(path);
    } catch {
      // Not percent-encoded text: take it as it is.
    }
    const resolved = path.startsWith('/') ? posix.normalize(path.slice(1)) : posix.normalize(posix.join(posix.dirname(file), path));
    const clean = resolved.replace(/\/$/, '');
    const inside = !clean.startsWith('..');
    if (!(inside && (files.has(clean) || dirs.has(clean === '.' ? '' : clean)))) broken.push(`${file}:${line}: ${target}`);
  }
  return broken;
}

/** Mentions of Markdown files in any text (a path or a name ending in .md), URLs left out. */
export function markdownMentions(text: string): Array<{ name: string; line: number }> {
  const noUrls = text.replace(/(?<![a-z0-9+.-])[a-z][a-z0-9+.-]*:\/\/[^\s)>\]"'`]+/gi, (url) => ' '.repeat(url.length));
  const mentions: Array<{ name: string; line: number }> = [];
  const lineAt = lineNumbers(noUrls);
  for (const m of noUrls.matchAll(/(?<![A-Za-z0-9_.\-/])((?:\.{1,2}\/)*[A-Za-z0-9_\-][A-Za-z0-9_.\-/]*\.md)(?![A-Za-z0-9_])/g)) {
    mentions.push({ name: m[1], line: lineAt(m.index ?? 0) });
  }
  return mentions;
}

/**
 * Whether a mention of a Markdown file from `file` names one that exists: relative to the
 * mentioning file's directory or to the root. A bare name (no directory) may also be any
 * file of that name in the repository (code names the files it writes, e.g. an export's
 * `report.md`), and a leading all-capitals placeholder directory (`OUT/README.md`, a
 * command's argument) stands for any directory.
 */
export function mentionResolves(file: string, name: string, files: ReadonlySet<string>, basenames: ReadonlySet<string>): boolean {
  const candidates = [posix.normalize(posix.join(posix.dirname(file), name)), posix.normalize(name)];
  if (candidates.some((c) => files.has(c))) return true;
  const placeholder = /^[A-Z][A-Z_]*\/(.*)$/.exec(name);
  const rest = placeholder ? placeholder[1] : name;
  return !rest.includes('/') && basenames.has(rest);
}

/** Names of documents that live outside the repository: a root DESIGN or API brief, or the shared notes folder. */
export function outsideReferences(text: string): string[] {
  const found: string[] = [];
  const patterns = [/(?<![A-Za-z0-9_\-/])(?:\.\/)?(?:DESIGN|API)\.md\b/g, /\.\.\/shared\b/g, /\/work\/shared\b/g, /(?<![A-Za-z0-9_\-./])shared\/(?:DESIGN|API|STYLE|MACHINE)\.md\b/g];
  for (const p of patterns) for (const m of text.matchAll(p)) found.push(m[0]);
  return found;
}

const files = repositoryFiles();
const fileSet = new Set(files);
const dirs = directoriesOf(files);
const basenames = new Set(files.map((f) => posix.basename(f)));
const read = (f: string) => readFileSync(join(ROOT, f), 'utf8');

const DOCUMENTS = files.filter((f) => f === 'README.md' || f === 'public/models/README.md' || (f.startsWith('docs/') && f.endsWith('.md')));
const MENTIONING = files.filter((f) => f !== SELF && /\.(ts|rs|py|sh|mjs|md|toml|json)$/.test(f) && !f.endsWith('package-lock.json'));

describe('the documents link inside the repository', () => {
  it('finds the README, the docs and the model card', () => {
    expect(DOCUMENTS).toEqual(expect.arrayContaining(['README.md', 'public/models/README.md', 'docs/design.md', 'docs/api.md', 'docs/controllers.md', 'docs/evaluation.md', 'docs/journal/README.md']));
  });

  it('every relative link of the README, docs/**/*.md and the model card resolves to a file of the repository', () => {
    const broken = DOCUMENTS.flatMap((f) => brokenLinks(f, read(f), fileSet, dirs));
    expect(broken, `broken links:\n${broken.join('\n')}`).toEqual([]);
  });

  it('every mention of a .md file in the source, scripts, configs and docs names a file that exists', () => {
    const missing = MENTIONING.flatMap((f) =>
      markdownMentions(read(f))
        .filter((m) => !mentionResolves(f, m.name, fileSet, basenames))
        .map((m) => `${f}:${m.line}: ${m.name}`),
    );
    expect(missing, `mentions of missing .md files:\n${missing.join('\n')}`).toEqual([]);
  });

  it('nothing names a document outside the repository', () => {
    const outside = MENTIONING.flatMap((f) => {
      const text = read(f);
      return outsideReferences(text).map((r) => `${f}: ${r}`);
    });
    expect(outside, `references outside the repository:\n${outside.join('\n')}`).toEqual([]);
  });
});

describe('the checks themselves', () => {
  const known = new Set(['README.md', 'docs/design.md', 'docs/journal/README.md', 'public/models/report.md']);
  const knownDirs = directoriesOf([...known]);
  const names = new Set([...known].map((f) => posix.basename(f)));

  it('catch a planted broken link, and only that one', () => {
    const text = ['See [design](design.md), [the journal](journal/), [up](../README.md#two-commands),', '[gone](no_such_file.md) and [web](https://example.org/x.md).', '`[code](not_a_link.md)`', '```', '[fenced](also_not.md)', '```', '[ref]: ./missing/thing.png'].join('\n');
    expect(brokenLinks('docs/api.md', text, known, knownDirs)).toEqual(['docs/api.md:2: no_such_file.md', 'docs/api.md:7: ./missing/thing.png']);
  });

  it('catch a link that climbs out of the repository', () => {
    const outside = `../${'outside'}/notes.md`;
    expect(brokenLinks('README.md', `[brief](${outside})`, known, knownDirs)).toEqual([`README.md:1: ${outside}`]);
  });

  it('resolve mentions from the mentioning file, the root, a written file name or a placeholder directory', () => {
    expect(mentionResolves('docs/api.md', 'design.md', known, names)).toBe(true);
    expect(mentionResolves('web/src/x.ts', 'docs/design.md', known, names)).toBe(true);
    expect(mentionResolves('training/training/export.py', 'report.md', known, names)).toBe(true);
    expect(mentionResolves('training/training/card.py', 'OUT/README.md', known, names)).toBe(true);
    expect(mentionResolves('web/src/x.ts', 'docs/missing.md', known, names)).toBe(false);
    expect(mentionResolves('web/src/x.ts', 'web/report.md', known, names)).toBe(false);
  });

  it('find mentions in code but not in URLs', () => {
    const code = "// see docs/design.md and ../README.md; not https://github.com/o/r/blob/main/X.md\nconst card = 'README.md';";
    expect(markdownMentions(code).map((m) => m.name)).toEqual(['docs/design.md', '../README.md', 'README.md']);
  });

  it('name references to documents outside the repository', () => {
    const brief = ['DESIGN', 'md'].join('.');
    const api = ['API', 'md'].join('.');
    expect(outsideReferences(`see ${brief} and ../${'shared'}/${api}`)).toEqual([brief, `../${'shared'}`]);
    expect(outsideReferences(`the surface of the page (${'shared'}/${api})`)).toEqual([`${'shared'}/${api}`]);
    expect(outsideReferences('docs/design.md, docs/api.md')).toEqual([]);
  });
});
