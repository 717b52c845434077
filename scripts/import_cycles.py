"""Finds import cycles between the modules of the Rust crate and of the Python code.

    python3 scripts/import_cycles.py                  # both languages
    python3 scripts/import_cycles.py rust             # sim-wasm/src only
    python3 scripts/import_cycles.py python           # training/training and scripts/*.py only
    python3 scripts/import_cycles.py --root DIR rust  # another checkout (the tests plant small trees)

Prints each elementary cycle as `a -> b -> a` (module files relative to the root, the cycle
starting at its first file in sorted order) and exits 1; with none, prints a one-line summary
and exits 0. Standard library only; run from anywhere with the system python3.

Rust (sim-wasm/src, from lib.rs along its `mod` declarations, `#[path]` honoured): a module
file's edges are the modules named by its `use` trees (braces expanded; `crate::`, `super::`,
`self::` and paths through a child module declared here) and by the `crate::…`, `super::…`,
`self::…` paths written in its code. Comments, string and character literals are blanked
first. A path resolves to the deepest module it names; an item that a module re-exports
(`pub use child::Item`, or a glob `pub use child::*` of a child that defines it) resolves on
to the module that defines it. A parent's `mod child;` and `pub use` of its own descendants
make no edge: they are the parent's table of contents, and whoever names an item through
them depends on the child, not on the parent, so `model.rs` naming `crate::dynamics::Data`
(re-exported by dynamics/mod.rs) depends on dynamics/model.rs and nothing loops through
mod.rs. A parent's private `use child::…`, and its code calling into a child, are edges
like any other. Code under `#[cfg(test)]` (test modules, inline or in their own file) is
left out: tests check one algorithm against another and are no part of the library's graph.

Python (the package training/training, and scripts/*.py as top-level modules): read with
`ast`, so every `import` statement counts wherever it stands (inside functions too) and
comments and strings never do: `from .x import a`, `from . import x`, `from training.x import
a`, `from training import x`, `import training.x`. An import names the deepest module file it
reaches; `from package import name` names the submodule when `name` is one, else the
package's `__init__.py`. A package's `__init__.py` importing its own submodules is an edge
like any other: Python runs those imports, so a submodule importing from `__init__.py` while
`__init__.py` imports it is a real cycle.
"""

import argparse
import ast
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RUST_SRC = Path("sim-wasm/src")
PYTHON_PACKAGE = Path("training/training")
PYTHON_SCRIPTS = Path("scripts")
MAX_CYCLES = 200  # printed per language; more are summarised


# ---- Rust ----

def blank_rust(src: str) -> str:
    """`src` with comments and the contents of string and character literals turned into
    spaces (newlines kept), so offsets into it are offsets into `src`."""
    out = list(src)
    n, i = len(src), 0

    def blank(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = src[i]
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
        elif src.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if src.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif src.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            blank(i, j)
            i = j
        elif (m := re.compile(r'b?r(#*)"').match(src, i)) and (i == 0 or not (src[i - 1].isalnum() or src[i - 1] == "_")):
            end = src.find('"' + m.group(1), m.end())
            end = n if end < 0 else end
            blank(m.end(), end)
            i = end + 1 + len(m.group(1))
        elif c == '"':
            j = i + 1
            while j < n and src[j] != '"':
                j += 2 if src[j] == "\\" else 1
            blank(i + 1, min(j, n))
            i = j + 1
        elif c == "'":
            if src.startswith("\\", i + 1):  # '\n', '\'', '\u{1F600}'
                j = src.find("'", i + 3)
                j = n if j < 0 else j
                blank(i + 1, j)
                i = j + 1
            elif i + 2 < n and src[i + 2] == "'":  # 'x'
                blank(i + 1, i + 2)
                i += 3
            else:  # a lifetime or a label
                i += 1
        else:
            i += 1
    return "".join(out)


TOKEN = re.compile(r"::|[A-Za-z_][A-Za-z0-9_]*|\S")


class RustModule:
    """One module (a file or an inline `mod name { … }`): what it declares and what it names."""

    def __init__(self, path: tuple, file: Path):
        self.path, self.file = path, file
        self.children = set()  # modules declared here (`mod x;`, `mod x { … }`)
        self.reexports = {}  # name → the path it re-exports (`pub use a::b::Name`)
        self.glob_reexports = []  # paths of `pub use a::b::*`
        self.defined = set()  # item names defined here
        self.references = []  # (path segments, line, declared_pub_use)


def _items_defined(code: str) -> set:
    return set(re.findall(r"\b(?:fn|struct|enum|trait|type|const|static|union|macro_rules!)\s+([A-Za-z_]\w*)", code))


def _use_tree(tokens, k):
    """Parses a use tree at tokens[k]; returns ([segment lists], next index)."""
    prefix = []
    while k < len(tokens):
        t = tokens[k][0]
        if t == "{":
            paths, k = [], k + 1
            while tokens[k][0] != "}":
                sub, k = _use_tree(tokens, k)
                paths += [prefix + s for s in sub]
                if tokens[k][0] == ",":
                    k += 1
            return paths, k + 1
        if t == "*":
            return [prefix + ["*"]], k + 1
        if re.fullmatch(r"[A-Za-z_]\w*", t):
            prefix.append(t)
            k += 1
            if k < len(tokens) and tokens[k][0] == "as":
                k += 2
            if k < len(tokens) and tokens[k][0] == "::":
                k += 1
                continue
            return [prefix], k
        if t == "::":  # a leading `::`: an external crate
            k += 1
            prefix.append("::")
            continue
        return [prefix] if prefix else [], k
    return [prefix], k


def _skip_item(tokens, k):
    """The index after the item starting at tokens[k]: its `;` outside brackets, or the `}`
    closing its first `{`."""
    depth = 0
    while k < len(tokens):
        t = tokens[k][0]
        if t in "([":
            depth += 1
        elif t in ")]":
            depth -= 1
        elif t == ";" and depth == 0:
            return k + 1
        elif t == "{":
            braces, k = 1, k + 1
            while k < len(tokens) and braces:
                braces += {"{": 1, "}": -1}.get(tokens[k][0], 0)
                k += 1
            return k
        k += 1
    return k


def parse_rust_file(file: Path, root: Path, module_path: tuple, modules: dict, queue: list):
    """Reads one module file: its inline modules, declarations, re-exports and references;
    queues the files of the modules it declares."""
    src = (root / file).read_text()
    code = blank_rust(src)
    tokens = [(m.group(0), m.start()) for m in TOKEN.finditer(code)]
    line_of = lambda offset: code.count("\n", 0, offset) + 1  # noqa: E731
    mod_dir = (root / file).parent if file.name in ("mod.rs", "lib.rs", "main.rs") else (root / file).with_suffix("")
    modules[module_path] = top = RustModule(module_path, file)
    stack = [(top, -1)]  # (module, brace depth at which it closes)
    depth, pending_test, path_attr, k = 0, False, None, 0
    while k < len(tokens):
        t, offset = tokens[k]
        current = stack[-1][0]
        if t == "#" and k + 1 < len(tokens) and tokens[k + 1][0] in ("[", "!"):
            j = k + 1 if tokens[k + 1][0] == "[" else k + 2
            end, brackets = j, 0
            while end < len(tokens):
                brackets += {"[": 1, "]": -1}.get(tokens[end][0], 0)
                if brackets == 0:
                    break
                end += 1
            attribute = src[tokens[j][1]:tokens[end][1] + 1] if end < len(tokens) else ""
            if re.fullmatch(r"\[\s*cfg\s*\(\s*test\s*\)\s*\]", attribute):
                pending_test = True
            elif m := re.fullmatch(r'\[\s*path\s*=\s*"([^"]*)"\s*\]', attribute):
                path_attr = m.group(1)
            k = end + 1
            continue
        if pending_test and t not in ("pub", "(", ")", "crate", "super", "in"):
            pending_test, path_attr = False, None
            k = _skip_item(tokens, k)  # `mod tests;` too: its file is never read
            continue
        if t == "mod" and k + 2 < len(tokens) and re.fullmatch(r"[A-Za-z_]\w*", tokens[k + 1][0]):
            name, after = tokens[k + 1][0], tokens[k + 2][0]
            child_path = current.path + (name,)
            current.children.add(name)
            if after == ";":
                if current is top:
                    base = (root / file).parent if path_attr else mod_dir
                    candidates = [base / path_attr] if path_attr else [mod_dir / f"{name}.rs", mod_dir / name / "mod.rs"]
                    found = next((c for c in candidates if c.exists()), None)
                    if found is not None:
                        queue.append((found.relative_to(root), child_path))
                k += 3
            elif after == "{":
                inline = RustModule(child_path, file)
                modules[child_path] = inline
                depth += 1
                stack.append((inline, depth))
                k += 3
            else:
                k += 1
            path_attr = None
            continue
        if t == "use" or (t == "pub" and _visibility_then_use(tokens, k)):
            public = t == "pub"
            while tokens[k][0] != "use":
                k += 1
            paths, k = _use_tree(tokens, k + 1)
            for segments in paths:
                current.references.append((segments, line_of(offset), public))
                if public and segments and segments[-1] != "*" and segments[0] != "::":
                    current.reexports[segments[-1] if segments[-1] != "self" else segments[-2]] = segments
                elif public and segments and segments[-1] == "*":
                    current.glob_reexports.append(segments[:-1])
            continue
        if (re.fullmatch(r"[A-Za-z_]\w*", t) and k + 1 < len(tokens) and tokens[k + 1][0] == "::"
                and not (k and tokens[k - 1][0] == "::")):  # crate::…, super::…, self::…, child::… (others resolve to None)
            segments, j = [t], k + 1
            while j + 1 < len(tokens) and tokens[j][0] == "::" and re.fullmatch(r"[A-Za-z_]\w*", tokens[j + 1][0]):
                segments.append(tokens[j + 1][0])
                j += 2
            current.references.append((segments, line_of(offset), False))
            k = j
            continue
        if t == "{":
            depth += 1
        elif t == "}":
            if len(stack) > 1 and stack[-1][1] == depth:
                stack.pop()
            depth -= 1
        k += 1
    top.defined |= _items_defined(code)
    for m in modules.values():
        if m.file == file and m is not top:
            m.defined |= top.defined  # an approximation: an inline module's items are the file's


def _visibility_then_use(tokens, k) -> bool:
    """Whether `pub`, `pub(crate)`, `pub(super)` or `pub(in path)` at tokens[k] starts a `use`."""
    j = k + 1
    if j < len(tokens) and tokens[j][0] == "(":
        while j < len(tokens) and tokens[j][0] != ")":
            j += 1
        j += 1
    return j < len(tokens) and tokens[j][0] == "use"


def rust_graph(root: Path) -> dict:
    """{module file: {module files it depends on}} of the crate at root/sim-wasm/src."""
    lib = RUST_SRC / "lib.rs"
    if not (root / lib).exists():
        raise SystemExit(f"import_cycles: no {root / lib}")
    modules, queue, seen = {}, [(lib, ("crate",))], set()
    while queue:
        file, path = queue.pop()
        if file in seen:
            continue
        seen.add(file)
        parse_rust_file(file, root, path, modules, queue)

    def resolve(context: tuple, segments: list, guard=0):
        """The module path that `segments`, written in module `context`, depends on (None: outside the crate)."""
        if not segments or segments[0] == "::" or guard > 16:
            return None
        head, rest = segments[0], segments[1:]
        if head == "crate":
            base = ("crate",)
        elif head == "self":
            base = context
        elif head == "super":
            base = context[:-1]
            while rest and rest[0] == "super":
                base, rest = base[:-1], rest[1:]
        elif head in modules[context].children:
            base, rest = context + (head,), rest
        else:
            return None
        module = base
        for k, seg in enumerate(rest):
            if seg in ("*", "self"):
                return module
            if module + (seg,) in modules:
                module = module + (seg,)
                continue
            return through_reexport(module, seg, guard)
        return module

    def through_reexport(module: tuple, name: str, guard: int):
        """The module that defines `name` as `module` exports it."""
        m = modules[module]
        if name in m.reexports:
            target = resolve(module, m.reexports[name], guard + 1)
            return module if target is None else target
        if name not in m.defined:
            for glob in m.glob_reexports:
                source = resolve(module, glob + ["*"], guard + 1)
                if source is not None and (name in modules[source].defined or name in modules[source].reexports):
                    return through_reexport(source, name, guard + 1)
        return module

    def file_of(path: tuple) -> Path:
        while path not in modules:
            path = path[:-1]
        return modules[path].file

    graph = {m.file: set() for m in modules.values()}
    for m in modules.values():
        for segments, _line, public in m.references:
            target = resolve(m.path, segments)
            if target is None:
                continue
            if public and target[:len(m.path)] == m.path:
                continue  # a re-export of its own descendant: the table of contents, no edge
            if file_of(target) != m.file:
                graph[m.file].add(file_of(target))
    return graph


# ---- Python ----

def python_modules(root: Path) -> dict:
    """{dotted name: file} of the package training/training and the scripts/*.py."""
    modules = {}
    package_root = (root / PYTHON_PACKAGE).parent
    for file in sorted((root / PYTHON_PACKAGE).rglob("*.py")):
        parts = file.relative_to(package_root).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = file.relative_to(root)
    for file in sorted((root / PYTHON_SCRIPTS).glob("*.py")):
        modules.setdefault(file.stem, file.relative_to(root))
    return modules


def python_graph(root: Path) -> dict:
    """{module file: {module files it imports}}."""
    modules = python_modules(root)
    names = {file: name for name, file in modules.items()}
    graph = {file: set() for file in modules.values()}

    def deepest(dotted: str):
        parts = dotted.split(".")
        for n in range(len(parts), 0, -1):
            if ".".join(parts[:n]) in modules:
                return ".".join(parts[:n])
        return None

    for file, name in names.items():
        is_package = file.name == "__init__.py"
        package = name if is_package else name.rpartition(".")[0]
        tree = ast.parse((root / file).read_text(), filename=str(file))
        targets = []
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                targets += [deepest(alias.name) for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    parts = package.split(".") if package else []
                    parts = parts[:len(parts) - (node.level - 1)] if node.level > 1 else parts
                    base = ".".join(parts + ([node.module] if node.module else []))
                else:
                    base = node.module or ""
                submodules = [f"{base}.{a.name}" for a in node.names if f"{base}.{a.name}" in modules]
                targets += submodules
                if len(submodules) < len(node.names):
                    targets.append(deepest(base) if base else None)
        for target in targets:
            if target is not None and modules[target] != file:
                graph[file].add(modules[target])
    return graph


# ---- Cycles ----

def strongly_connected(graph: dict) -> list:
    """Tarjan's strongly connected components (iterative), each a sorted list."""
    index, low, on_stack, stack, components, counter = {}, {}, set(), [], [], [0]
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter[0]
        counter[0] += 1
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter[0]
                    counter[0] += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                components.append(sorted(component))
    return components


def elementary_cycles(graph: dict, limit: int) -> list:
    """Up to `limit` elementary cycles, each [a, …, a] starting at its least node."""
    cycles = []
    for component in strongly_connected(graph):
        if len(component) < 2:
            continue
        members = set(component)
        for start in component:  # cycles whose least node is `start`
            allowed = {m for m in members if m >= start}
            path, work = [start], [iter(sorted(graph[start] & allowed))]
            while work and len(cycles) < limit:
                child = next(work[-1], None)
                if child is None:
                    work.pop()
                    path.pop()
                elif child == start:
                    cycles.append(path + [start])
                elif child not in path:
                    path.append(child)
                    work.append(iter(sorted(graph[child] & allowed)))
    return cycles


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("languages", nargs="*", metavar="rust|python", help="default: both")
    p.add_argument("--root", type=Path, default=ROOT, help="the checkout to read (default: this one)")
    args = p.parse_args(argv)
    unknown = [a for a in args.languages if a not in ("rust", "python")]
    if unknown:
        p.error(f"unknown language {', '.join(unknown)} (choose from: rust, python)")
    root = args.root.resolve()
    found, summary = 0, []
    for language in args.languages or ["rust", "python"]:
        graph = rust_graph(root) if language == "rust" else python_graph(root)
        cycles = elementary_cycles(graph, MAX_CYCLES)
        for cycle in cycles:
            print(" -> ".join(str(f) for f in cycle))
        if len(cycles) == MAX_CYCLES:
            print(f"{language}: {MAX_CYCLES} cycles printed, more not", file=sys.stderr)
        found += len(cycles)
        edges = sum(len(v) for v in graph.values())
        summary.append(f"{language} {len(graph)} modules, {edges} imports, {len(cycles)} cycles")
    if found:
        print(f"import cycles found: {'; '.join(summary)}", file=sys.stderr)
        return 1
    print(f"no import cycles: {'; '.join(summary)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
