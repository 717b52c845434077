"""Data synthesis through `homunculus_sim` (no physics or rendering in Python).

Motor sets (thesis eq. 3.11): `synth_neck` / `synth_limb` → X = [e, a_c, q_g, q̇_g] (error,
activations, the group's proprioception), Y = Δa (float32).
Perception sets (thesis 4.3): `synth_foveation` / `synth_limb_perception` → ONVs of both eyes
(uint8 = round(255·v)) and labels (float32), and for limb perception each scene's posture
(float32: eye angles and q); `sim-wasm/src/retina/synth.rs` documents the sampling and the
label frames.

Each set is a directory of memory-mapped .npy files written in pieces of `config.piece`
samples; `progress.json` records the pieces done, each with the sha256 of its rows, so an
interrupted run resumes where it stopped, and a piece whose rows no longer match its digest
is written again. A piece is recorded only after its rows are flushed, and progress.json is
replaced whole (files.replacing), so a kill never leaves a piece counted that is not on
disk. Piece p of a motor set uses seed (seed, set, p); perception samples are addressed by
index, so a set is the same however it was cut into pieces, or interrupted.
"""

import hashlib
import json
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from tqdm import tqdm

from .files import replacing, write_file
from .networks import LIMBS

MOTOR_SETS = ("neck",) + LIMBS
PERCEPTION_SETS = ("foveation", "limb_perception")


def set_size(config, name: str) -> int:
    return {
        "neck": config.neck_samples,
        "foveation": config.foveation_samples,
        "limb_perception": config.limb_perception_samples,
    }.get(name, config.limb_samples)


def piece_seed(seed: int, name: str, piece: int) -> int:
    """A motor piece's seed: distinct per (seed, set, piece), stable across runs."""
    index = (MOTOR_SETS + PERCEPTION_SETS).index(name)
    return (seed * 1_000_003 + index * 65_537 + piece) % (2**63)


def _arrays(name: str, n: int, dims: dict) -> dict:
    """Shapes and dtypes of a set's files."""
    if name in MOTOR_SETS:
        return {"X": ((n, dims["n_in"]), np.float32), "Y": ((n, dims["n_out"]), np.float32)}
    shapes = {
        "onv_left": ((n, dims["onv"]), np.uint8),
        "onv_right": ((n, dims["onv"]), np.uint8),
        "labels": ((n, dims["labels"]), np.float32),
    }
    if dims.get("posture"):  # limb perception: eye and joint angles as each scene was seen
        shapes["posture"] = ((n, dims["posture"]), np.float32)
    return shapes


# What a set's samples are, beyond its shapes: bumped when the Rust sampler changes what it
# draws, so `synth` writes the set again instead of keeping data of the old kind (a set
# written before versions were recorded is version 1; what each version changed:
# docs/journal/training-notes.md).
SAMPLE_VERSIONS = {"foveation": 7, "neck": 1, "left_arm": 2, "right_arm": 2, "left_leg": 2, "right_leg": 2, "limb_perception": 4}


def _dims(human, name: str) -> dict:
    groups = human.muscle_groups()
    if name in MOTOR_SETS:
        error = 2 if name == "neck" else 3
        return {"n_in": error + len(groups[name]) + len(human.proprioception(name)), "n_out": len(groups[name])}
    if name == "foveation":
        return {"onv": 3 * human.retina_layout("left").shape[0], "labels": 4}
    return {"onv": 3 * human.retina_layout("left").shape[0], "labels": 12, "posture": 4 + len(human.q)}


@contextmanager
def paced(human, group: str, step_limit):
    """`human`'s oracle drives `group` at `step_limit` (rad; None: as it is) inside the block,
    and at its former pace after it."""
    if step_limit is None:
        yield
        return
    before = human.oracle_step_limit(group)
    human.set_oracle_step_limit(group, step_limit)
    try:
        yield
    finally:
        human.set_oracle_step_limit(group, before)


def teacher_pace(config, name: str):
    """The oracle's step limit a motor set of `name` is made at (config.limb_oracle_step_limit
    for a limb; None for the neck and the perception sets, made at the simulator's own)."""
    return config.limb_oracle_step_limit if name in LIMBS else None


def _generate(human, name: str, n: int, seed: int, start: int, piece: int, jobs: int, pace=None):
    if name == "neck":
        return human.synth_neck(n, piece_seed(seed, name, piece), jobs=jobs)
    if name in LIMBS:
        with paced(human, name, pace):
            return human.synth_limb(name, n, piece_seed(seed, name, piece), jobs=jobs)
    if name == "foveation":
        return human.synth_foveation(n, seed, start=start, jobs=jobs)
    return human.synth_limb_perception(n, seed, start=start, jobs=jobs)


def synthesise_set(human, config, name: str, data_dir: Path, jobs: int, log=print, ray=None) -> Path:
    """Writes (or completes) the set `name` under data_dir/name and returns its directory.
    With `ray` (cluster.connect), the pieces are generated as tasks over the cluster, each on
    its own `homunculus_sim.Human(seed=0)`, and written here as they come: the same rows and
    digests as a single process writes (module header). The workers' body must be `human`:
    a driver's body that is not the default one (another seed or muscle set) is refused, and a
    worker whose default body differs from the driver's (another build) fails its piece."""
    n, seed = set_size(config, name), config.seed
    meta = {"set": name, "samples": n, "seed": seed, "piece": config.piece, "dims": _dims(human, name), "version": SAMPLE_VERSIONS[name]}
    pace = teacher_pace(config, name)
    if pace is not None:  # a limb set made at another pace is another set
        meta["oracle_step_limit"] = pace
    produce = None
    if ray is not None:
        import homunculus_sim as hs

        body, default = body_fingerprint(human), body_fingerprint(hs.Human(seed=0))
        differs = [k for k in body if body[k] != default[k]]
        if differs:
            raise ValueError(f"synth {name} on a cluster: the workers build the default body (Human(seed=0)), and this one "
                             f"differs from it in {', '.join(differs)}; synthesise it in one process (without --address)")
        produce = _cluster_pieces(ray, name, seed, config.piece, n, body, pace)
    return write_set(Path(data_dir) / name, meta, _arrays(name, n, meta["dims"]),
                     lambda start, count, p: _generate(human, name, count, seed, start, p, jobs, pace), log, produce)


_WORKER_HUMAN = {}  # a cluster worker's body, built once per worker process


def body_fingerprint(human) -> dict:
    """What a piece's rows depend on besides its seed: the retina seed, the joints and the
    muscle set (names and rest lengths)."""
    lengths = np.asarray(human.muscle_rest_lengths(), dtype=np.float64)
    return {"seed": int(human.seed), "joints": list(human.joint_names()), "muscles": list(human.muscle_names()),
            "rest_lengths_sha256": hashlib.sha256(lengths.tobytes()).hexdigest()}


def _piece_task(name: str, seed: int, start: int, count: int, piece: int, body: dict, pace=None):
    """A piece generated in a Ray worker (synthesise_set with `ray`), on the worker's default
    body, which must be the driver's (`body`, body_fingerprint)."""
    import homunculus_sim as hs

    from .cluster import worker_threads

    if "human" not in _WORKER_HUMAN:
        _WORKER_HUMAN["human"] = hs.Human(seed=0)
    mine = body_fingerprint(_WORKER_HUMAN["human"])
    if mine != body:
        differs = [k for k in body if mine.get(k) != body[k]]
        raise RuntimeError(f"this worker's body differs from the driver's in {', '.join(differs)}: "
                           "every node needs the same build of homunculus_sim")
    return _generate(_WORKER_HUMAN["human"], name, count, seed, start, piece, worker_threads(), pace)


def _cluster_pieces(ray, name: str, seed: int, size: int, n: int, body: dict, pace=None):
    """write_set's `produce` over a Ray cluster: pieces as tasks, at most two per CPU in flight."""
    from .cluster import RETRIES, bounded, cpus

    task = ray.remote(max_retries=RETRIES)(_piece_task)

    def produce(pieces):
        submit = lambda p: task.remote(name, seed, p * size, min(size, n - p * size), p, body, pace)  # noqa: E731
        for p, parts in bounded(ray, pieces, submit, in_flight=2 * cpus(ray)):
            if isinstance(parts, Exception):
                raise RuntimeError(f"synth {name}: piece {p} failed on the cluster: {parts}") from parts
            yield p, parts

    return produce


def write_set(out: Path, meta: dict, shapes: dict, generate, log=print, produce=None) -> Path:
    """Writes (or completes) a set of `meta["samples"]` rows into out/<key>.npy (`shapes`:
    key → (shape, dtype)) in pieces of `meta["piece"]` rows, `generate(start, count, piece)`
    returning one part per key (or `produce(pieces)` yielding (piece, parts) for the pieces
    still to write, in any order: synthesise_set's cluster); progress.json records `meta`, the pieces done and their
    digests (module header), and data under other `meta` are written again — but for a
    larger sample count alone, which keeps the whole pieces already written (piece p is the
    same in a set of any size: motor pieces are seeded by their index, perception samples
    addressed by theirs) and adds the rest. A complete set records its digest ("sha256")."""
    n, size, name = meta["samples"], meta["piece"], meta["set"]
    out.mkdir(parents=True, exist_ok=True)
    progress_file = out / "progress.json"
    progress = _read_progress(progress_file, name, log)
    if progress is not None and _grown(progress, meta):
        progress = _extend(out, progress, meta, shapes, log)
    if progress is not None and any(_recorded(progress, k) != v for k, v in meta.items()):
        log(f"  {name}: existing data has other settings ({progress_file}); starting it again")
        progress = None
    if progress is not None:
        progress = _verified(out, progress, meta, shapes, log)
    if progress is not None and progress["complete"]:
        log(f"  {name}: complete ({n} samples), kept")
        return out
    if progress is None:  # the old record must not outlive the files about to be made anew
        progress_file.unlink(missing_ok=True)
    mode = "r+" if progress is not None else "w+"
    arrays = {k: np.lib.format.open_memmap(out / f"{k}.npy", mode=mode, dtype=dt, shape=shape) for k, (shape, dt) in shapes.items()}
    done = set(progress["pieces_done"]) if progress else set()
    digests = dict(progress.get("piece_sha256", {})) if progress else {}
    pieces = range((n + size - 1) // size)
    if done:
        log(f"  {name}: resuming, {len(done)} of {len(pieces)} pieces done")
    started = time.time()
    todo = [p for p in pieces if p not in done]
    if produce is None:
        produce = lambda ps: ((p, generate(p * size, min(size, n - p * size), p)) for p in ps)  # noqa: E731
    with tqdm(total=n, desc=f"synth {name}", unit="sample", initial=min(n, len(done) * size), leave=True) as bar:
        for p, parts in produce(todo):
            start, count = p * size, min(size, n - p * size)
            for key, part in zip(arrays, parts):
                arrays[key][start:start + count] = part
            for a in arrays.values():
                a.flush()
            done.add(p)
            digests[str(p)] = _piece_digest(arrays, start, count)
            write_file(progress_file, json.dumps(_progress(meta, done, digests, len(pieces))))
            bar.update(count)
    log(f"  {name}: {n} samples in {time.time() - started:.1f} s")
    return out


def _progress(meta: dict, done, digests: dict, pieces: int) -> dict:
    """A set's progress.json: its settings, the pieces done with their digests, and once all
    are done the set's own digest (of its pieces' digests in order)."""
    progress = {**meta, "pieces_done": sorted(done), "piece_sha256": {str(p): digests[str(p)] for p in sorted(done)},
                "complete": len(done) == pieces}
    if progress["complete"]:
        progress["sha256"] = hashlib.sha256("".join(digests[str(p)] for p in range(pieces)).encode()).hexdigest()
    return progress


def _piece_digest(arrays: dict, start: int, count: int) -> str:
    """sha256 of a piece's rows, file by file in the order of `arrays`."""
    h = hashlib.sha256()
    for a in arrays.values():
        h.update(np.ascontiguousarray(a[start:start + count]))
    return h.hexdigest()


def _read_progress(progress_file: Path, name: str, log):
    """A set's progress.json, or None when there is none or it cannot be read (then the set
    starts again: its pieces cannot be told apart)."""
    if not progress_file.exists():
        return None
    try:
        return json.loads(progress_file.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        log(f"  {name}: {progress_file} is unreadable ({e}); starting the set again")
        return None


def _verified(out: Path, progress: dict, meta: dict, shapes: dict, log):
    """`progress` (recorded under `meta`) with only the pieces the files hold as recorded,
    saying which are written again: None (start again) when a file is missing or not of the
    set's shape and dtype; else each recorded piece whose rows differ from its digest is
    dropped. A set from before digests gets them for the rows it has."""
    name, n, size = meta["set"], meta["samples"], meta["piece"]
    try:
        arrays = {k: np.load(out / f"{k}.npy", mmap_mode="r") for k in shapes}
    except (OSError, ValueError) as e:
        log(f"  {name}: its files are unreadable ({e}); starting it again")
        return None
    wrong = [k for k, (shape, dtype) in shapes.items() if arrays[k].shape != tuple(shape) or arrays[k].dtype != dtype]
    if wrong:
        log(f"  {name}: {', '.join(f'{k}.npy' for k in wrong)} not of the recorded shape; starting it again")
        return None
    recorded = progress.get("piece_sha256", {})
    digests = {str(p): _piece_digest(arrays, p * size, min(size, n - p * size)) for p in progress["pieces_done"]}
    damaged = sorted(int(p) for p, d in digests.items() if recorded.get(p, d) != d)
    if damaged:
        log(f"  {name}: pieces {damaged} differ from their recorded sha256; writing them again")
    if not damaged and recorded == digests:
        return progress
    progress = _progress(meta, {int(p) for p in digests} - set(damaged), digests, (n + size - 1) // size)
    write_file(out / "progress.json", json.dumps(progress))
    return progress


def _recorded(progress: dict, key: str):
    """A setting as a set's progress.json records it (no "version": a set from before versions, 1)."""
    return progress.get(key, 1 if key == "version" else None)


def _grown(progress: dict, meta: dict) -> bool:
    """Whether `meta` differs from a set's recorded settings only by more samples."""
    same = all(_recorded(progress, k) == v for k, v in meta.items() if k != "samples")
    return same and meta["samples"] > progress["samples"]


def _extend(out: Path, progress: dict, meta: dict, shapes: dict, log) -> dict:
    """Copies a set's whole pieces into files of the larger shape; returns its new progress."""
    size, old_n = meta["piece"], progress["samples"]
    kept = sorted(p for p in progress["pieces_done"] if (p + 1) * size <= old_n)
    log(f"  {meta['set']}: growing from {old_n} to {meta['samples']} samples, keeping {len(kept)} pieces")
    for key, (shape, dtype) in shapes.items():
        path = out / f"{key}.npy"
        with replacing(path) as partial:
            old = np.load(path, mmap_mode="r")
            grown = np.lib.format.open_memmap(partial, mode="w+", dtype=dtype, shape=shape)
            for p in kept:
                grown[p * size:(p + 1) * size] = old[p * size:(p + 1) * size]
            grown.flush()
            del old, grown
    recorded = progress.get("piece_sha256", {})
    progress = {**meta, "pieces_done": kept, "piece_sha256": {str(p): recorded[str(p)] for p in kept if str(p) in recorded},
                "complete": False}
    write_file(out / "progress.json", json.dumps(progress))
    return progress


def load_set(data_dir: Path, name: str) -> dict:
    """The arrays of a complete set, memory-mapped read-only; each must hold the set's rows."""
    d = Path(data_dir) / name
    progress = _read_progress(d / "progress.json", name, log=lambda message: None)
    if progress is None or not progress["complete"]:
        raise FileNotFoundError(f"dataset '{name}' under {d} is missing or incomplete: run the synth step first")
    arrays = {f.stem: np.load(f, mmap_mode="r") for f in sorted(d.glob("*.npy")) if not f.name.startswith(".")}  # not a kill's .partial
    short = [k for k, a in arrays.items() if a.shape[0] != progress["samples"]]
    if short:
        raise ValueError(f"dataset '{name}' under {d}: {', '.join(short)} do not hold its {progress['samples']} rows: "
                         f"run the synth step again")
    return arrays


def synthesise(human, config, data_dir: Path, jobs: int, log=print, names=None, ray=None):
    """Writes (or completes) every dataset, or only those named in `names` (with `ray`, their
    pieces generated over that cluster: synthesise_set)."""
    chosen = [n for n in MOTOR_SETS + PERCEPTION_SETS if names is None or n in names]
    log(f"synth: {config.name} datasets into {data_dir}" + ("" if names is None else f" ({', '.join(chosen)})"))
    for name in chosen:
        synthesise_set(human, config, name, data_dir, jobs, log, ray=ray)
