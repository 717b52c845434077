"""Data synthesis through `homunculus_sim` (no physics or rendering in Python).

Motor sets (thesis eq. 3.11): `synth_neck` / `synth_limb` → X = [e, a_c, q_g, q̇_g] (error,
activations, the group's proprioception), Y = Δa (float32).
Perception sets (thesis 4.3): `synth_foveation` / `synth_limb_perception` → ONVs of both eyes
(uint8 = round(255·v)) and labels (float32), and for limb perception each scene's posture
(float32: eye angles and q); `sim-wasm/src/retina/synth.rs` documents the sampling and the
label frames.

Each set is a directory of memory-mapped .npy files written in pieces of `config.piece`
samples; `progress.json` records the pieces done, so an interrupted run resumes where it
stopped. Piece p of a motor set uses seed (seed, set, p); perception samples are addressed
by index, so a set is the same however it was cut into pieces.
"""

import json
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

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


def _generate(human, name: str, n: int, seed: int, start: int, piece: int, jobs: int):
    if name == "neck":
        return human.synth_neck(n, piece_seed(seed, name, piece), jobs=jobs)
    if name in LIMBS:
        return human.synth_limb(name, n, piece_seed(seed, name, piece), jobs=jobs)
    if name == "foveation":
        return human.synth_foveation(n, seed, start=start, jobs=jobs)
    return human.synth_limb_perception(n, seed, start=start, jobs=jobs)


def synthesise_set(human, config, name: str, data_dir: Path, jobs: int, log=print) -> Path:
    """Writes (or completes) the set `name` under data_dir/name and returns its directory."""
    n, seed = set_size(config, name), config.seed
    meta = {"set": name, "samples": n, "seed": seed, "piece": config.piece, "dims": _dims(human, name), "version": SAMPLE_VERSIONS[name]}
    return write_set(Path(data_dir) / name, meta, _arrays(name, n, meta["dims"]),
                     lambda start, count, p: _generate(human, name, count, seed, start, p, jobs), log)


def write_set(out: Path, meta: dict, shapes: dict, generate, log=print) -> Path:
    """Writes (or completes) a set of `meta["samples"]` rows into out/<key>.npy (`shapes`:
    key → (shape, dtype)) in pieces of `meta["piece"]` rows, `generate(start, count, piece)`
    returning one part per key; progress.json records `meta` and the pieces done, and data
    under other `meta` are written again — but for a larger sample count alone, which keeps
    the whole pieces already written (piece p is the same in a set of any size: motor pieces
    are seeded by their index, perception samples addressed by theirs) and adds the rest."""
    n, size, name = meta["samples"], meta["piece"], meta["set"]
    out.mkdir(parents=True, exist_ok=True)
    progress_file = out / "progress.json"
    progress = json.loads(progress_file.read_text()) if progress_file.exists() else None
    if progress is not None and _grown(progress, meta):
        progress = _extend(out, progress, meta, shapes, log)
    if progress is not None and any(_recorded(progress, k) != v for k, v in meta.items()):
        log(f"  {name}: existing data has other settings ({progress_file}); starting it again")
        progress = None
    if progress is not None and progress["complete"]:
        log(f"  {name}: complete ({n} samples), kept")
        return out
    mode = "r+" if progress is not None else "w+"
    arrays = {k: np.lib.format.open_memmap(out / f"{k}.npy", mode=mode, dtype=dt, shape=shape) for k, (shape, dt) in shapes.items()}
    done = set(progress["pieces_done"]) if progress else set()
    pieces = range((n + size - 1) // size)
    started = time.time()
    with tqdm(total=n, desc=f"synth {name}", unit="sample", initial=min(n, len(done) * size), leave=True) as bar:
        for p in pieces:
            if p in done:
                continue
            start, count = p * size, min(size, n - p * size)
            parts = generate(start, count, p)
            for key, part in zip(arrays, parts):
                arrays[key][start:start + count] = part
            for a in arrays.values():
                a.flush()
            done.add(p)
            progress_file.write_text(json.dumps({**meta, "pieces_done": sorted(done), "complete": len(done) == len(pieces)}))
            bar.update(count)
    log(f"  {name}: {n} samples in {time.time() - started:.1f} s")
    return out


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
        old = np.load(path, mmap_mode="r")
        grown = np.lib.format.open_memmap(out / f"{key}.npy.growing", mode="w+", dtype=dtype, shape=shape)
        for p in kept:
            grown[p * size:(p + 1) * size] = old[p * size:(p + 1) * size]
        grown.flush()
        del old, grown
        (out / f"{key}.npy.growing").replace(path)
    progress = {**meta, "pieces_done": kept, "complete": False}
    (out / "progress.json").write_text(json.dumps(progress))
    return progress


def load_set(data_dir: Path, name: str) -> dict:
    """The arrays of a complete set, memory-mapped read-only."""
    d = Path(data_dir) / name
    progress = d / "progress.json"
    if not progress.exists() or not json.loads(progress.read_text())["complete"]:
        raise FileNotFoundError(f"dataset '{name}' under {d} is missing or incomplete: run the synth step first")
    return {f.stem: np.load(f, mmap_mode="r") for f in sorted(d.glob("*.npy"))}


def synthesise(human, config, data_dir: Path, jobs: int, log=print, names=None):
    """Writes (or completes) every dataset, or only those named in `names`."""
    chosen = [n for n in MOTOR_SETS + PERCEPTION_SETS if names is None or n in names]
    log(f"synth: {config.name} datasets into {data_dir}" + ("" if names is None else f" ({', '.join(chosen)})"))
    for name in chosen:
        synthesise_set(human, config, name, data_dir, jobs, log)
