"""The sweep on Ray (sweep.py, cluster.py), through a local cluster on this machine: a dataset
synthesised in pieces over the cluster's workers holds the rows a single process writes
(the same piece digests); the tiny sweep finishes although one run's worker is killed with
SIGKILL mid-run — Ray retries it, it resumes from its checkpoint and ends as an
uninterrupted run of it ends — and a sweep run again trains nothing it finished."""

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time

from conftest import TRAINING

from training.config import get_config
from training.synth import synthesise_set

ENV = {**os.environ, "OMP_WAIT_POLICY": "PASSIVE", "PYTHONUNBUFFERED": "1"}


def test_synthesis_over_the_cluster_writes_the_single_process_rows(tmp_path):
    """A perception set (samples addressed by index) and a motor set (pieces seeded by index),
    each in five pieces. One cluster for both, shut down before the sweep below starts its own."""
    import homunculus_sim as hs

    from training.cluster import connect

    config = dataclasses.replace(get_config("tiny"), foveation_samples=900, neck_samples=900, piece=200)
    human = hs.Human(seed=0)
    quiet = lambda *a, **k: None  # noqa: E731
    ray = connect(None, 2, log=quiet)
    try:
        for name in ("foveation", "neck"):
            alone = synthesise_set(human, config, name, tmp_path / "alone", jobs=1, log=quiet)
            spread = synthesise_set(human, config, name, tmp_path / "spread", jobs=1, log=quiet, ray=ray)
            a, b = (json.loads((d / "progress.json").read_text()) for d in (alone, spread))
            assert a["complete"] and b["complete"], name
            assert len(a["piece_sha256"]) == 5, name
            assert b["piece_sha256"] == a["piece_sha256"], name
            assert b["sha256"] == a["sha256"], name
        # A body the workers do not build (another seed: other retinas) is refused before any piece runs.
        other = hs.Human(seed=1)
        try:
            synthesise_set(other, config, "foveation", tmp_path / "other", jobs=1, log=quiet, ray=ray)
            raise AssertionError("a driver's body other than the default was taken")
        except ValueError as e:
            assert "differs from it in seed" in str(e), e
        assert not (tmp_path / "other" / "foveation" / "progress.json").exists()
    finally:
        ray.shutdown()


def _sweep(work, out):
    return subprocess.Popen([sys.executable, "-m", "training", "sweep", "--config", "tiny", "--work", str(work), "--out", str(out),
                             "--jobs", "2"], cwd=TRAINING, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=ENV)


def test_the_tiny_sweep_survives_a_killed_worker_and_keeps_what_it_finished(tmp_path):
    from training.sweep import SWEEPS, run_key, train_run

    work, out = tmp_path / "work", tmp_path / "out"
    sweep = _sweep(work, out)
    killed, deadline = None, time.time() + 300
    try:
        while killed is None and sweep.poll() is None and time.time() < deadline:
            # A run with its first epoch's checkpoint written and no result yet: kill its worker.
            for run in sorted((work / "runs").glob("*")) if (work / "runs").exists() else []:
                attempts = run / "attempts.json"
                if (run / "checkpoint.pt").exists() and not (run / "result.json").exists() and attempts.exists():
                    pid = json.loads(attempts.read_text())[-1]["pid"]
                    os.kill(pid, signal.SIGKILL)
                    killed = run.name
                    break
            time.sleep(0.02)
        output, _ = sweep.communicate(timeout=300)
    finally:
        if sweep.poll() is None:
            sweep.kill()
    assert sweep.returncode == 0, output[-4000:]
    assert killed is not None, "no run was caught between its first checkpoint and its result:\n" + output[-3000:]
    # The worker killed is the one that held a run then; it may have moved on to the next run
    # between the look and the kill, so the retried run is the one with two attempts.
    attempts = {run.parent.name: json.loads(run.read_text())["attempts"] for run in (work / "runs").glob("*/result.json")}
    retried = [run for run, n in attempts.items() if n == 2]
    assert len(retried) == 1 and sorted(attempts.values()) == [1] * (len(attempts) - 1) + [2], attempts
    killed = retried[0]
    result = json.loads((work / "runs" / killed / "result.json").read_text())

    # The killed run ended as an uninterrupted run of the same settings ends (one torch thread each).
    tiny = SWEEPS["tiny"]
    settings = next(s for runs in tiny.experiments.values() for s in runs.values() if run_key(tiny, s) == killed)
    (tmp_path / "again").mkdir()
    os.symlink(work / "data", tmp_path / "again" / "data")
    alone = train_run("tiny", str(tmp_path / "again"), settings, threads=1, log=lambda *a, **k: None)
    assert result["history"]["validation_loss"] == alone["history"]["validation_loss"]
    assert result["best_validation_loss"] == alone["best_validation_loss"]

    table = (out / "README.md").read_text()
    assert table.count("| shape |") == 2 and table.count("| learning_rate |") == 2
    results = json.loads((out / "results.json").read_text())
    assert set(results) == {"shape", "learning_rate"}

    # Run again: every run is kept, none trains.
    stamps = {p: p.stat().st_mtime_ns for p in (work / "runs").glob("*/result.json")}
    again = _sweep(work, out)
    output, _ = again.communicate(timeout=300)
    assert again.returncode == 0, output[-4000:]
    assert " epoch " not in output, output[-3000:]
    assert {p: p.stat().st_mtime_ns for p in (work / "runs").glob("*/result.json")} == stamps
    assert json.loads((out / "results.json").read_text()) == results


def test_bounded_refuses_a_bad_in_flight_count():
    from training.cluster import bounded

    for bad in (0, -1, 1.5, None):
        try:
            next(bounded(None, [1], lambda k: k, bad))
            raise AssertionError(f"in_flight {bad!r} was taken")
        except ValueError as e:
            assert repr(bad) in str(e), e


def test_a_bad_sweep_config_or_address_is_refused_by_name(tmp_path):
    r = subprocess.run([sys.executable, "-m", "training", "sweep", "--config", "huge", "--work", str(tmp_path)], cwd=TRAINING,
                       capture_output=True, text=True, env=ENV, timeout=120)
    assert r.returncode != 0 and "'huge'" in r.stderr, r.stderr[-2000:]
    r = subprocess.run([sys.executable, "-m", "training", "train", "--address", "auto"], cwd=TRAINING, capture_output=True, text=True,
                       env=ENV, timeout=120)
    assert r.returncode != 0 and "--address is for the sweep, synth and all steps" in r.stderr, r.stderr[-2000:]


def test_each_initialisation_of_the_init_experiment_draws_its_kind_of_weights():
    import math

    import torch

    from training.model import INITS, MLP

    fan_in = 400
    first = {name: MLP(fan_in, (300, 8), 2, init=name, seed=1).net[0].weight.detach() for name in INITS}
    assert torch.count_nonzero(first["zeros"]) == 0 and bool((first["ones"] == 1).all())
    assert abs(first["he_normal"].std().item() - math.sqrt(2 / fan_in)) < 0.05 * math.sqrt(2 / fan_in)
    assert first["he_uniform"].abs().max().item() <= math.sqrt(6 / fan_in)
    assert first["lecun_uniform"].abs().max().item() <= math.sqrt(3 / fan_in)
    assert first["uniform"].abs().max().item() <= 0.05 and abs(first["normal"].std().item() - 0.05) < 0.0025
    assert torch.allclose(first["orthogonal"] @ first["orthogonal"].T, torch.eye(300), atol=1e-4)
    assert abs(first["glorot_uniform"].abs().max().item() - math.sqrt(6 / (fan_in + 300))) < 0.01 * math.sqrt(6 / (fan_in + 300))
    # The shipped nets' init is the default: torch's He normal, the first draw from the seed's generator.
    he = torch.empty(300, fan_in)
    torch.nn.init.kaiming_normal_(he, nonlinearity="relu", generator=torch.Generator().manual_seed(1))
    assert torch.equal(MLP(fan_in, (300, 8), 2, seed=1).net[0].weight.detach(), he)
    try:
        MLP(fan_in, (8,), 2, init="xavier")
    except ValueError as e:
        assert "'xavier'" in str(e)
    else:
        raise AssertionError("an unknown init was accepted")
