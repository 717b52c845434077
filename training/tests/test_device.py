"""Where training runs (`--device`, training/device.py): the names it takes and refuses, the
device each network's manifest entry records, and — where torch sees a CUDA GPU — the same
training on the CPU and on the GPU ending within tolerance of each other."""

import dataclasses
import json

import pytest
import torch
from conftest import run_training

from training.device import describe, resolve

HAS_CUDA = torch.cuda.is_available()


def test_auto_is_the_gpu_when_there_is_one_and_the_cpu_else():
    assert resolve("auto").type == ("cuda" if HAS_CUDA else "cpu")
    assert resolve("cpu") == torch.device("cpu")
    assert resolve(" CPU ") == torch.device("cpu")


@pytest.mark.parametrize("name, words", [("gpu0", "'gpu0' is not a device"), ("mps", "not a device this pipeline trains on"),
                                         ("", "is not a device")])
def test_names_that_are_no_device_are_refused_by_name(name, words):
    with pytest.raises(ValueError, match=words):
        resolve(name)


@pytest.mark.skipif(HAS_CUDA, reason="torch sees a CUDA GPU here")
def test_cuda_without_a_gpu_says_so():
    with pytest.raises(ValueError, match="torch sees no CUDA GPU"):
        resolve("cuda")


def test_the_cli_refuses_a_bad_device_before_any_work(tmp_path):
    r = run_training("train", "--config", "tiny", "--out", str(tmp_path / "out"), "--device", "tpu", timeout=120)
    assert r.returncode != 0
    assert "--device: 'tpu'" in r.stderr, r.stderr[-2000:]
    assert not (tmp_path / "out" / "work").exists()


def test_the_manifest_records_each_networks_device_and_wall_time(tiny):
    _, manifest, _ = tiny
    expected = describe(resolve("auto"))  # the tiny run's --device is the default, auto
    for n in manifest["networks"]:
        assert n["training"]["device"] == expected, n["name"]
        assert n["training"]["seconds"] > 0, n["name"]


@pytest.mark.skipif(not HAS_CUDA, reason="torch sees no CUDA GPU here (the CPU-only half of --device is tested above)")
def test_cpu_and_cuda_train_a_network_alike(tiny, tmp_path):
    """foveation_left and motor_neck on the tiny run's data, trained again on each device
    from the same initial weights and batch order: their validation losses agree within 5 %
    (float sums run in another order on a GPU, so bitwise equality is not expected) and the
    checkpoints written on the GPU hold CPU tensors."""
    import homunculus_sim as hs

    from training.config import get_config
    from training.networks import human_specs
    from training.train import train_group

    out, _, _ = tiny
    config = dataclasses.replace(get_config("tiny"), polish_epochs=0, dagger_rounds=0)
    specs = {s.name: s for s in human_specs(hs.Human(seed=0))}
    for name in ("foveation_left", "motor_neck"):
        runs = {}
        for device in ("cpu", "cuda"):
            runs[device] = train_group([specs[name]], config, out / "work" / "data", tmp_path / device, log=lambda *a, **k: None,
                                       device=torch.device(device))[name]
        cpu, gpu = runs["cpu"]["validation_loss"], runs["cuda"]["validation_loss"]
        assert abs(cpu - gpu) <= 0.05 * cpu, (name, cpu, gpu)
        assert runs["cuda"]["device"].startswith("cuda")
        saved = torch.load(tmp_path / "cuda" / f"{name}.pt", weights_only=False)
        assert all(t.device.type == "cpu" for t in saved["model"].values())
        assert json.dumps(saved["training_key"]) == json.dumps(runs["cpu"]["training_key"])
