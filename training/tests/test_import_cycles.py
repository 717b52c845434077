"""scripts/import_cycles.py on small planted trees: it reports exactly the cycles planted (a
Rust one through a `use` list and an inline `crate::` path, a Python one through an import
inside a function) and nothing that only looks like one (comments, strings, test modules, a
parent's `mod` and `pub use` of its own children, a child naming its parent); a clean tree
passes; and this repository's Python has none."""

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "import_cycles.py"


def plant(root: Path, files: dict) -> Path:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return root


def run(root: Path, *languages):
    r = subprocess.run([sys.executable, str(SCRIPT), "--root", str(root), *languages], capture_output=True, text=True, timeout=60)
    cycles = [line for line in r.stdout.splitlines() if " -> " in line]
    return r.returncode, cycles, r.stdout + r.stderr


RUST = {
    "sim-wasm/src/lib.rs": "//! The crate.\npub mod a;\npub mod b;\npub mod c;\npub use b::Thing;\n",
    # a → b/other.rs (through the braces) and → b/mod.rs (Thing); not → c (a comment, a string, tests).
    "sim-wasm/src/a.rs": (
        "use crate::b::{Thing, other::Widget};\n"
        "// use crate::c::Gadget;\n"
        "/* crate::c::gadget() */\n"
        "pub fn g() -> &'static str { let _c = 'x'; \"crate::c::gadget()\" }\n"
        "#[cfg(test)]\nmod tests {\n    use crate::c::*;\n    #[test]\n    fn t() { super::g(); }\n}\n"
    ),
    # The parent's table of contents: no edge to its child.
    "sim-wasm/src/b/mod.rs": "//! b.\nmod other;\npub use other::Widget;\npub struct Thing;\n",
    # The child names its parent (no cycle) and, inline, module a (the planted cycle).
    "sim-wasm/src/b/other.rs": "use super::Thing;\npub struct Widget(Thing);\npub fn f() { crate::a::g(); }\n",
    # c names Widget through b's re-export: an edge to b/other.rs, not to b/mod.rs.
    "sim-wasm/src/c.rs": "use crate::a;\npub fn gadget() -> crate::b::Widget { a::g(); todo!() }\n",
}

PYTHON = {
    "training/training/__init__.py": '"""The package."""\n',
    "training/training/x.py": "from .y import f\n\ndef h():\n    return f()\n",
    # The import inside a function closes the cycle.
    "training/training/y.py": "def f():\n    return 1\n\ndef g():\n    from training.x import h\n    return h()\n",
    # z reads x; nothing reads z back but a string and a comment.
    "training/training/z.py": "import training.x\n# from .z import nothing\n",
    "training/training/w.py": "TEXT = 'from .z import z'\nfrom . import y\n",
    "scripts/tool.py": "from training import z\nimport training.y as y\n",
}


def test_it_reports_the_planted_rust_cycle_and_nothing_else(tmp_path):
    rc, cycles, out = run(plant(tmp_path, RUST), "rust")
    assert rc == 1, out
    assert cycles == ["sim-wasm/src/a.rs -> sim-wasm/src/b/other.rs -> sim-wasm/src/a.rs"], out


def test_it_reports_the_planted_python_cycle_through_a_function_level_import(tmp_path):
    rc, cycles, out = run(plant(tmp_path, PYTHON), "python")
    assert rc == 1, out
    assert cycles == ["training/training/x.py -> training/training/y.py -> training/training/x.py"], out


def test_a_clean_tree_passes_with_a_summary(tmp_path):
    rust = {**RUST, "sim-wasm/src/b/other.rs": "use super::Thing;\npub struct Widget(Thing);\n"}
    python = {**PYTHON, "training/training/y.py": "def f():\n    return 1\n"}
    root = plant(tmp_path, {**rust, **python})
    rc, cycles, out = run(root)
    assert rc == 0 and cycles == [], out
    lines = out.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("no import cycles: rust 5 modules"), out


def test_the_repository_python_has_no_cycles():
    rc, cycles, out = run(REPO, "python")
    assert rc == 0 and cycles == [], out
