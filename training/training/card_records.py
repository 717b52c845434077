"""The closed-loop records the model card reads (card.py): where they are, and whether one can
stand for the networks and the tree it is read in. A record counts only when it was measured on
this tree: its manifest sha256 is this manifest's (a re-export makes the old figures stale) and
its sources sha256 is the tree's (`sources_sha256`: the files scripts/closed_loop_sources.json
names, hashed as it says, the same definition scripts/closed_loop_sources.mjs computes for the
eval). The development seeds' records are one file per seed (closed_loop_dnn.json,
closed_loop_oracle.json, closed_loop_dnn_seed{N}.json); the test seeds' are one file per
controller or ablation with every seed in it (card_protocol.py)."""

import hashlib
import json
import re
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CLOSED_LOOP_FILES = {"dnn": "closed_loop_dnn.json", "oracle": "closed_loop_oracle.json"}
CLOSED_LOOP_FORMAT = "homunculus-closed-loop v2"
# The file set whose hash says which sources a record was measured on (scripts/eval.mjs writes it).
SOURCES_FILE = "scripts/closed_loop_sources.json"
# The DNN's `--scenario all` records on other seeds: closed_loop_dnn_seed{N}.json.
SEED_RECORD = re.compile(r"closed_loop_dnn_seed(\d+)\.json")
SCENARIOS = ("foveation", "neck", "reach", "cannon")


def manifest_sha256(out_dir: Path):
    path = Path(out_dir) / "manifest.json"
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.exists() else None


def sources_sha256(repo: Path = REPO):
    """The hash of the sources that shape the closed loop in the checkout `repo`, as
    scripts/closed_loop_sources.json defines it (its `hash`): None where git cannot list the
    files (not a checkout). A bad definition is a ValueError naming the file."""
    spec_path = Path(repo) / SOURCES_FILE
    spec = json.loads(spec_path.read_text())
    specs = spec.get("pathspecs")
    if not (isinstance(specs, list) and specs and all(isinstance(p, str) and p for p in specs)):
        raise ValueError(f"{spec_path}: 'pathspecs' must be a non-empty list of paths, got {specs!r}")
    try:
        listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard", "--", *specs],
                                cwd=repo, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    paths = sorted({p for p in listed.decode("utf-8").split("\0") if p and (Path(repo) / p).exists()}, key=lambda p: p.encode("utf-8"))
    h = hashlib.sha256()
    for p in paths:
        h.update(f"{p}\0{hashlib.sha256((Path(repo) / p).read_bytes()).hexdigest()}\n".encode("utf-8"))
    return h.hexdigest()


def tree_state(out_dir: Path, sources=None) -> dict:
    """What a record must have been measured on to count: {"manifest": out_dir's manifest sha256,
    "sources": the tree's sources sha256 (`sources`, else sources_sha256())}."""
    return {"manifest": manifest_sha256(out_dir), "sources": sources_sha256() if sources is None else sources}


def load_closed_loop(out_dir: Path) -> dict:
    """{controller: record or None} from the closed_loop_*.json files in out_dir."""
    records = {}
    for controller, name in CLOSED_LOOP_FILES.items():
        path = Path(out_dir) / name
        records[controller] = json.loads(path.read_text()) if path.exists() else None
    return records


def load_seed_records(out_dir: Path) -> list:
    """[(file name, record)] of out_dir's closed_loop_dnn_seed{N}.json, by N."""
    found = [(int(m.group(1)), p) for p in Path(out_dir).glob("closed_loop_dnn_seed*.json") if (m := SEED_RECORD.fullmatch(p.name))]
    return [(p.name, json.loads(p.read_text())) for _, p in sorted(found)]


def seed_record_status(name: str, record: dict, tree: dict, seeds_taken: set):
    """Why a seed record cannot join the table (None: it can)."""
    why = closed_loop_status("dnn", record, tree)
    if why is not None:
        return why.replace(CLOSED_LOOP_FILES["dnn"], name)
    seed = SEED_RECORD.fullmatch(name).group(1)
    if str(record.get("seed")) != seed:
        return f"its seed is {record.get('seed')!r}, not the {seed} its name says"
    if record["seed"] in seeds_taken:
        return f"seed {record['seed']} is already in the table"
    return None


def record_targets(path: Path, record: dict) -> dict:
    """The targets a `--scenario all` record was judged against, as the eval wrote them into it;
    a ValueError naming the file when they are not all there."""
    targets = record.get("targets") if isinstance(record.get("targets"), dict) else {}
    missing = [s for s in SCENARIOS if s not in targets]
    if missing:
        raise ValueError(f"{path}: a closed-loop record without its targets for {', '.join(missing)} (the eval writes them "
                         "into every `--scenario all` record): measure it again with `npm run eval -- --scenario all`")
    return targets


def check_records(out_dir: Path, records: dict, seed_records: list):
    """record_targets() of every `--scenario all` record the card may read (other files are said unusable, not read)."""
    named = [(CLOSED_LOOP_FILES[c], r) for c, r in records.items() if c in CLOSED_LOOP_FILES] + list(seed_records)
    for name, record in named:
        if record is not None and record.get("format") == CLOSED_LOOP_FORMAT and record.get("scenario") == "all":
            record_targets(Path(out_dir) / name, record)


def closed_loop_status(controller: str, record, tree: dict, name=None, ablate=(), eye="thesis"):
    """Why a record cannot stand for these networks and this tree (None: it can); `tree`: tree_state().
    `name`: its file's name (default the development record's, CLOSED_LOOP_FILES); `ablate`: the
    ablations it must have been measured with (`--ablate`; none: the shipped cycle); `eye`: the eye
    motion (`--eye`; the simulator's default, the thesis's). No card record has a visual latency."""
    name = CLOSED_LOOP_FILES[controller] if name is None else name
    if record is None:
        return "not measured yet"
    if record.get("format") == "homunculus-closed-loop v1":
        return ("stale: a v1 record (the lenient deflection rule alone, no passive baseline, no sources hash), "
                "from before the strict rule: measure it again")
    if record.get("format") != CLOSED_LOOP_FORMAT or record.get("scenario") != "all" or record.get("controller") != controller:
        return (f"{name} is not a `--scenario all --controller {controller}` record "
                f"(format {record.get('format')!r}, scenario {record.get('scenario')!r}, controller {record.get('controller')!r})")
    if record.get("limb_perception", "nets") != "nets":
        return (f"measured with a diagnostic limb perception ({record.get('limb_perception')!r}, `--limb-perception`), "
                "not the networks' own")
    if list(record.get("ablate") or []) != list(ablate):
        measured = ", ".join(record.get("ablate") or []) or "none"
        return f"measured with the ablations {measured}, not {', '.join(ablate) or 'none'} (`--ablate`)"
    options = record.get("options") or {}
    if options.get("eye", "thesis") != eye:
        return f"measured with the eye motion {options.get('eye')!r}, not {eye!r} (`--eye`)"
    if options.get("visual_latency_ms", 0) != 0:
        return f"measured with a visual latency of {options.get('visual_latency_ms')} ms (`--visual-latency`), not the shipped cycle's none"
    sha = tree["manifest"]
    if controller == "dnn":
        measured = (record.get("models") or {}).get("manifest_sha256")
        if sha is not None and measured != sha:
            return (f"measured on other networks (manifest sha256 {str(measured)[:12]}…, this one is {sha[:12]}…): "
                    "stale, not measured for these networks yet")
    sources = tree["sources"]
    if (record.get("sources") or {}).get("changed_during_run"):
        return "stale: its sources changed while it was measured: measure it again"
    measured = (record.get("sources") or {}).get("sha256")
    if sources is not None and measured != sources:
        return (f"stale: measured on other sources (sources sha256 {str(measured)[:12]}…, the tree's is {sources[:12]}…; "
                f"{SOURCES_FILE} names the files): measure it again")
    return None
