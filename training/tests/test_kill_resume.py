"""Training that survives `kill -9`: a synth, train or export step killed part way and run
again ends as the uninterrupted run ended — conftest's `tiny` pipeline, on the same config
and the same machine — bit for bit: the dataset's digest and files, each checkpoint's weights
and loss curve, each ONNX file and its manifest entry. A file cut short, as a kill in the
middle of writing it would leave it, is never taken as complete: it is found, named in the
log, and made again.

Each kill is SIGKILL from here the moment the run's own output marks a point inside the step
(a piece recorded, an epoch's line, the export's first line), and the test checks that the
step was still unfinished, so the kill cannot silently land after it. Each step is cut to
one network (--networks motor_right_arm), as test_pipeline.py's checks of a partial run are."""

import dataclasses
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
import torch
from conftest import TRAINING, run_training

from training.checkpoint import saved_checkpoint
from training.config import get_config
from training.examples import Examples, split
from training.files import save_checkpoint, write_file
from training.fit import fit_group, normalisation
from training.model import build_model
from training.networks import network_specs
from training.synth import load_set, write_set

# The runs' torch threads sleep when idle instead of spinning: on a shared two-core machine
# spinning made them several times slower. It changes no result (the thread count is the same).
ENV = {**os.environ, "OMP_WAIT_POLICY": "PASSIVE", "PYTHONUNBUFFERED": "1"}


def killed(args, at, stderr_file):
    """Runs `python -m training *args` and SIGKILLs it as soon as `at(lines)` holds, `lines`
    its stdout so far: tried on each line as it arrives and every few milliseconds (for
    conditions on files). Fails if the run ends first; returns the lines."""
    with open(stderr_file, "w") as stderr:
        run = subprocess.Popen([sys.executable, "-m", "training", *args], cwd=TRAINING, stdout=subprocess.PIPE, stderr=stderr,
                               text=True, env=ENV)
        lines = []

        def read():
            for line in iter(run.stdout.readline, ""):
                lines.append(line)
                if at(lines):
                    run.send_signal(signal.SIGKILL)

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        deadline = time.monotonic() + 600
        while run.poll() is None and not at(lines):
            assert time.monotonic() < deadline, "no kill point in 600 s"
            time.sleep(0.005)
        run.send_signal(signal.SIGKILL)
        run.wait()
        reader.join()
    assert run.returncode == -signal.SIGKILL, f"the run ended ({run.returncode}) before the kill point:\n{''.join(lines)[-3000:]}"
    return lines


def line_starts(prefix):
    return lambda lines: any(line.startswith(prefix) for line in lines)


def assert_same_checkpoint(path, reference):
    """The same weights (every tensor, bit for bit) and the same loss curve."""
    got, want = (torch.load(p, weights_only=False) for p in (path, reference))
    assert got["model"].keys() == want["model"].keys()
    for name in want["model"]:
        assert torch.equal(got["model"][name], want["model"][name]), f"{path.name}: {name} differs"
    for curve in ("train_loss", "validation_loss"):
        assert got["history"][curve] == want["history"][curve], f"{path.name}: {curve}"


def set_digest(data_dir, name):
    return json.loads((data_dir / name / "progress.json").read_text())["sha256"]


def test_a_synthesis_killed_after_a_piece_resumes_to_the_same_set(tiny, tmp_path):
    out, _, _ = tiny
    work = tmp_path / "work"
    progress = work / "data" / "right_arm" / "progress.json"  # 1,500 samples: pieces 0 and 1
    args = ("synth", "--config", "tiny", "--out", str(tmp_path / "out"), "--work", str(work), "--networks", "motor_right_arm")
    killed(args, lambda _: progress.exists() and json.loads(progress.read_text())["pieces_done"] == [0], tmp_path / "stderr")
    assert json.loads(progress.read_text())["pieces_done"] == [0]  # killed inside the step
    r = run_training(*args, env=ENV)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "right_arm: resuming, 1 of 2 pieces done" in r.stdout, r.stdout
    reference = out / "work" / "data"
    assert set_digest(work / "data", "right_arm") == set_digest(reference, "right_arm")
    for file in ("X.npy", "Y.npy"):
        assert (work / "data" / "right_arm" / file).read_bytes() == (reference / "right_arm" / file).read_bytes(), file


def test_a_training_killed_between_epochs_resumes_to_the_same_weights(tiny, tmp_path):
    """Killed after its second epoch's line, the base training resumes from the checkpoint
    (weights, Adam's moments, the best weights and the epoch) and shuffles on as the
    uninterrupted run did; its DAgger round then synthesises and trains the same."""
    out, _, _ = tiny
    work = tmp_path / "work"
    shutil.copytree(out / "work" / "data" / "right_arm", work / "data" / "right_arm")
    args = ("train", "--config", "tiny", "--out", str(tmp_path / "out"), "--work", str(work), "--networks", "motor_right_arm")
    killed(args, line_starts("  motor_right_arm epoch   2:"), tmp_path / "stderr")
    state = torch.load(work / "checkpoints" / "motor_right_arm.pt", weights_only=False)
    assert not state["done"] and state["epoch"] >= 1, state["epoch"]  # killed inside the base training (≥ 5 epochs)
    r = run_training(*args, env=ENV)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert f"motor_right_arm: resuming after epoch {state['epoch']}" in r.stdout, r.stdout
    for name in ("motor_right_arm.pt", "motor_right_arm.dagger1.pt"):
        assert_same_checkpoint(work / "checkpoints" / name, out / "work" / "checkpoints" / name)
    assert set_digest(work / "data", "right_arm_dagger1") == set_digest(out / "work" / "data", "right_arm_dagger1")
    assert not [p.name for p in (work / "checkpoints").iterdir() if p.name.startswith(".")]  # no partial file left


def test_an_export_killed_while_writing_a_file_ends_with_the_same_files(tiny, tmp_path):
    """Killed while the network's ONNX file is being made, before the manifest: run again,
    the file is byte for byte the uninterrupted export's and so is every manifest entry."""
    out, manifest, _ = tiny
    copy = tmp_path / "models"
    shutil.copytree(out, copy, ignore=shutil.ignore_patterns("work"))
    (copy / "motor_right_arm.onnx").unlink()
    args = ("export", "--config", "tiny", "--out", str(copy), "--work", str(out / "work"), "--networks", "motor_right_arm")
    killed(args, line_starts("export: 1 networks into"), tmp_path / "stderr")
    assert json.loads((copy / "manifest.json").read_text())["created"] == manifest["created"]  # killed inside the step
    r = run_training(*args, env=ENV)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    again = json.loads((copy / "manifest.json").read_text())
    before = {n["name"]: n for n in manifest["networks"]}
    assert [n["name"] for n in again["networks"]] == list(before)
    for n in again["networks"]:
        assert {**n, "exported": None} == {**before[n["name"]], "exported": None}, n["name"]
        assert (copy / n["file"]).read_bytes() == (out / n["file"]).read_bytes(), n["file"]
    assert not [p.name for p in copy.iterdir() if p.name.startswith(".")]  # no partial file left


def test_a_write_killed_midway_leaves_the_old_file_whole(tmp_path):
    """files.replacing: what a kill leaves is the old file and a partial one beside it under
    another name, which nothing reads and the next write of the file clears."""
    path = tmp_path / "manifest.json"
    write_file(path, "old")
    code = ("import os, signal\nfrom training.files import replacing\n"
            f"with replacing({str(path)!r}) as partial:\n    partial.write_text('new, half of it')\n    os.kill(os.getpid(), signal.SIGKILL)\n")
    r = subprocess.run([sys.executable, "-c", code], cwd=TRAINING)
    assert r.returncode == -signal.SIGKILL
    assert path.read_text() == "old" and (tmp_path / ".manifest.partial.json").exists()
    write_file(path, "new")
    assert path.read_text() == "new" and [p.name for p in tmp_path.iterdir()] == ["manifest.json"]


def toy_set(out, messages, calls):
    """synth.write_set on 25 rows in pieces of 10 (as test_synth_sets.py), `calls` the pieces generated."""
    def generate(start, count, piece):
        calls.append(piece)
        x = np.arange(start, start + count, dtype=np.float32)[:, None] * np.ones((1, 3), np.float32)
        return x, -x[:, :1]

    meta = {"set": "toy", "samples": 25, "seed": 1, "piece": 10, "dims": {"n_in": 3}}
    return write_set(out, meta, {"X": ((25, 3), np.float32), "Y": ((25, 1), np.float32)}, generate, log=messages.append)


def test_a_set_whose_record_or_rows_were_cut_short_is_written_again(tmp_path):
    """A progress.json cut short, a piece whose rows differ from the sha256 recorded for them,
    a data file cut short: each is named and its pieces written again, to the same set."""
    out = tmp_path / "toy"
    messages, calls = [], []
    toy_set(out, messages, calls)
    digest, rows = set_digest(tmp_path, "toy"), (out / "X.npy").read_bytes()

    def again(expected_pieces, said):
        messages.clear()
        calls.clear()
        toy_set(out, messages, calls)
        assert calls == expected_pieces and any(said in m for m in messages), messages
        assert set_digest(tmp_path, "toy") == digest and (out / "X.npy").read_bytes() == rows

    progress = out / "progress.json"
    progress.write_text(progress.read_text()[:40])
    with pytest.raises(FileNotFoundError, match="missing or incomplete"):
        load_set(tmp_path, "toy")
    again([0, 1, 2], "progress.json is unreadable")
    x = np.load(out / "X.npy", mmap_mode="r+")
    x[12] = 7.0  # a row of piece 1
    x.flush()
    del x
    again([1], "pieces [1] differ from their recorded sha256")
    (out / "X.npy").write_bytes(rows[: len(rows) // 2])
    with pytest.raises(ValueError):
        load_set(tmp_path, "toy")
    again([0, 1, 2], "its files are unreadable")
    again([], "complete (25 samples), kept")


def test_a_checkpoint_cut_short_is_trained_again(tmp_path):
    path = tmp_path / "motor_neck.pt"
    save_checkpoint({"training_key": {"seed": 1}, "done": True, "model": {"w": torch.ones(1000)}}, path)
    assert saved_checkpoint(path, {"seed": 1}, "motor_neck")["done"]
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    messages = []
    assert saved_checkpoint(path, {"seed": 1}, "motor_neck", messages.append) is None
    assert len(messages) == 1 and messages[0].startswith("  motor_neck: checkpoint motor_neck.pt is unreadable (")
    assert messages[0].endswith("), training again")


class Killed(Exception):
    pass


@pytest.fixture
def one_thread():
    """torch on one thread for a test of tiny batches, where a second only waits (3× the time on two cores)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


def test_a_group_killed_between_its_checkpoints_resumes_as_one_uninterrupted_run(tmp_path, one_thread):
    """Networks trained together (the limb-perception nets of one eye) save one after another:
    a kill between two saves leaves one an epoch behind, which catches up alone on its own
    epoch's order before the group goes on, so each ends with the weights of a run never
    killed."""
    specs = {s.name: s for s in network_specs({"neck": 216, "left_arm": 29, "right_arm": 29, "left_leg": 39, "right_leg": 39},
                                              {"neck": 24, "left_arm": 7, "right_arm": 7, "left_leg": 6, "right_leg": 6})}
    spec = specs["motor_right_arm"]
    config = dataclasses.replace(get_config("tiny"), batch_size=64, patience=10)
    rng = np.random.default_rng(0)
    examples = Examples(spec, {"X": rng.normal(size=(256, spec.n_in)).astype(np.float32),
                               "Y": rng.normal(size=(256, spec.n_out)).astype(np.float32)})
    train_rows, val_rows = split(examples.n, config.validation_fraction, config.seed)

    def models(seeds):
        built = [build_model(spec, config, hidden=(16, 16), seed=s) for s in seeds]
        for m in built:
            m.set_normalisation(*normalisation(examples, train_rows, config, m))
        return built

    def train(group, log=lambda message: None, states=None, checkpoints=(tmp_path / "a.pt", tmp_path / "b.pt")):
        return fit_group(group, [examples] * 2, train_rows, val_rows, config, max_epochs=3, log=log, labels=["a", "b"],
                         checkpoints=list(checkpoints), states=states)

    whole = models((1, 2))
    whole_histories = train(whole, checkpoints=(None, None))

    def kill_before_b_saves_epoch_2(message):
        if message.startswith("  b epoch   2"):  # a's epoch 2 is saved, b's is not
            raise Killed

    with pytest.raises(Killed):
        train(models((1, 2)), kill_before_b_saves_epoch_2)
    states = [torch.load(tmp_path / f"{k}.pt", weights_only=False) for k in "ab"]
    assert [s["epoch"] for s in states] == [2, 1]
    messages = []
    resumed = models((3, 4))  # other initial weights: the checkpoints' stand
    histories = train(resumed, messages.append, states)
    assert "  a: resuming after epoch 2" in messages and "  b: resuming after epoch 1" in messages
    for model, reference, history, whole_history in zip(resumed, whole, histories, whole_histories):
        assert history["validation_loss"] == whole_history["validation_loss"]
        for name, tensor in reference.state_dict().items():
            assert torch.equal(model.state_dict()[name], tensor), name
