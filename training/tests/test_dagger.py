"""DAgger synthesis (training/dagger.py, Human.synth_dagger): the simulator evaluates a torch
motor net as torch does — with the net driving (β = 0), each tick's activations are the last
tick's plus the net's Δa, clipped to [0, 1] — while the labels stay the oracle's; β = 1 is the
oracle's own synthesis; a round's data record what drove them."""

import dataclasses

import homunculus_sim as hs
import numpy as np
import torch

from training.config import get_config
from training.dagger import policy_arguments, synthesise_round
from training.networks import human_specs
from training.checkpoint import weights_digest
from training.model import build_model

CHUNK, EPISODE = 200, 80  # control/synth.rs: samples per chunk; EPISODE_TARGETS × TICKS_PER_TARGET


def small_net(spec, config, seed=0):
    """A random net whose Δa stays moderate (its last layer scaled down), normalised around
    the synthesis's own data."""
    torch.manual_seed(seed)
    model = build_model(spec, config, hidden=(32, 32))
    with torch.no_grad():
        model.net[-1].weight.mul_(0.05)
    return model


def test_the_simulator_runs_the_net_as_torch_does():
    human = hs.Human(seed=0)
    config = get_config("tiny")
    spec = next(s for s in human_specs(human) if s.name == "motor_right_arm")
    model = small_net(spec, config)
    x, y = human.synth_dagger("right_arm", 400, 7, beta=0.0, jobs=2, **policy_arguments(model))
    assert x.shape == (400, spec.n_in) and y.shape == (400, spec.n_out)
    with torch.no_grad():
        delta = model(torch.from_numpy(x)).numpy()
    a = x[:, 3:3 + spec.n_out]
    same_episode = [k for k in range(399) if (k + 1) % CHUNK % EPISODE != 0]
    predicted = np.clip(a[same_episode] + delta[same_episode], 0, 1)
    gap = np.abs(predicted - a[[k + 1 for k in same_episode]]).max(axis=1)
    # Episodes also end where the oracle fails (rare); every other tick follows the net.
    assert np.mean(gap < 1e-5) > 0.97, f"{np.mean(gap < 1e-5):.3f} of ticks follow the net; worst gap {gap.max():.3g}"
    assert np.abs(delta).max() > 0.01  # the net does move the arm
    assert np.abs(y).max() > 0.05  # and the oracle would move it otherwise


def test_beta_one_is_the_oracles_own_synthesis():
    human = hs.Human(seed=0)
    spec = next(s for s in human_specs(human) if s.name == "motor_left_arm")
    policy = policy_arguments(small_net(spec, get_config("tiny")))
    x1, y1 = human.synth_limb("left_arm", 100, 3, jobs=1)
    x2, y2 = human.synth_dagger("left_arm", 100, 3, beta=1.0, jobs=1, **policy)
    assert np.array_equal(x1, x2) and np.array_equal(y1, y2)


def test_a_rounds_data_record_the_net_that_drove_them(tmp_path):
    human = hs.Human(seed=0)
    config = dataclasses.replace(get_config("tiny"), dagger_fraction=0.1)  # 150 of the tiny 1,500
    spec = next(s for s in human_specs(human) if s.name == "motor_left_arm")
    model = small_net(spec, config)
    out = synthesise_round(human, spec, config, model, 1, tmp_path, jobs=1, log=lambda m: None)
    progress = (out / "progress.json").read_text()
    assert weights_digest(model.state_dict()) in progress and '"complete": true' in progress
    assert np.load(out / "X.npy").shape == (150, spec.n_in)
    # Other weights → the round is made again, not kept.
    messages = []
    synthesise_round(human, spec, config, small_net(spec, config, seed=1), 1, tmp_path, jobs=1, log=messages.append)
    assert any("other settings" in m for m in messages), messages
