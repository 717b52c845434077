"""The perception nets' fixed opponent stage (model.OpponentFeatures): the responses per
photoreceptor from its (R, G, B) — red = ReLU(R − max(G, B)), hue = ReLU(R − max(G, B) −
(max(G, B) − min(G, B))) — zero on grey, the hue one also (nearly) zero on the stool's wood,
linear in how much of an aperture the ball covers against grey; signed-red = R − max(G, B)
unrectified, which a faint ball against the blue-grey background still raises; the "rgb+"
modes pass the ONV through first."""

import pytest
import torch

from training.model import OpponentFeatures

BALL, WOOD, SKIN, GREY = (0.9, 0.12, 0.08), (0.416, 0.272, 0.157), (0.933, 0.902, 0.839), (0.6, 0.6, 0.6)
# The scene's former blue-grey background, against which "signed-red" was measured (the
# background is neutral grey now: retina::shading::Lights::default()).
BACKGROUND = (0.25, 0.28, 0.33)
NEUTRAL = (0.28, 0.28, 0.28)


def responses(mode, *colours):
    x = torch.tensor([c for colour in colours for c in colour], dtype=torch.float32)[None]
    return OpponentFeatures(mode, x.shape[1])(x)[0]


def test_red_and_hue_responses():
    red = responses("red", BALL, WOOD, SKIN, GREY)
    assert torch.allclose(red, torch.tensor([0.78, 0.144, 0.031, 0.0]), atol=1e-6)
    hue = responses("hue", BALL, WOOD, SKIN, GREY)
    assert torch.allclose(hue, torch.tensor([0.74, 0.029, 0.0, 0.0]), atol=1e-6)


def test_hue_is_linear_in_the_balls_cover_against_grey():
    for f in (0.05, 0.2, 0.7):
        mixed = tuple(f * b + (1 - f) * g for b, g in zip(BALL, GREY))
        assert responses("hue", mixed)[0].item() == pytest.approx(f * 0.74, abs=1e-6)


def test_signed_red_sees_a_faint_ball_against_the_background_where_red_does_not():
    for f in (0.02, 0.05, 0.08):
        mixed = tuple(f * b + (1 - f) * g for b, g in zip(BALL, BACKGROUND))
        assert responses("red", mixed)[0].item() == 0.0  # R < B: rectified away
        # R − B is linear in the cover here (B is the larger of G, B throughout)
        expected = f * (BALL[0] - BALL[2]) + (1 - f) * (BACKGROUND[0] - BACKGROUND[2])
        assert responses("signed-red", mixed)[0].item() == pytest.approx(expected, abs=1e-6)
        assert expected > BACKGROUND[0] - BACKGROUND[2]
    assert torch.allclose(responses("signed-red", BALL, GREY, BACKGROUND), torch.tensor([0.78, 0.0, -0.08]), atol=1e-6)


def test_rgb_modes_pass_the_onv_through_first():
    x = torch.rand(2, 30)
    for mode, width in (("red", 10), ("hue", 10), ("signed-red", 10), ("red+signed-red", 20), ("rgb+red", 40), ("rgb+hue", 40)):
        stage = OpponentFeatures(mode, 30)
        y = stage(x)
        assert y.shape == (2, width) == (2, stage.width)
        if mode.startswith("rgb+"):
            assert torch.equal(y[:, :30], x)
    both, signed = OpponentFeatures("red+signed-red", 30)(x), OpponentFeatures("signed-red", 30)(x)
    assert torch.equal(both, torch.cat([torch.relu(signed), signed], 1))
    with pytest.raises(ValueError, match="'blue'"):
        OpponentFeatures("blue", 30)


def test_red_sees_any_cover_of_the_ball_against_the_neutral_background():
    # R = G = B there: whatever part of an aperture the ball fills raises R above max(G, B).
    assert responses("red", NEUTRAL)[0].item() == 0.0
    for f in (0.01, 0.05, 0.2):
        mixed = tuple(f * b + (1 - f) * g for b, g in zip(BALL, NEUTRAL))
        assert responses("red", mixed)[0].item() == pytest.approx(f * (BALL[0] - BALL[1]), abs=1e-6)



def test_joined_posture_columns_skip_the_features_and_join_after_the_first_layer():
    """MLP(joined=k): the last k inputs (the posture) are not read as photoreceptors, reach the
    output through the layers after the first, and are normalised like the image features."""
    from training.model import MLP

    torch.manual_seed(0)
    onv, joined = 3 * 20, 5
    net = MLP(onv + joined, (8, 6), 3, features="rgb+red", joined=joined).eval()
    assert net.first[0].in_features == onv + onv // 3  # the ONV and its red responses only
    assert net.net[0].in_features == 8 + joined
    assert net.in_mean.shape == (onv + onv // 3 + joined,)
    x = torch.rand(4, onv + joined)
    staged = net.stage(x)
    torch.testing.assert_close(staged[:, -joined:], x[:, -joined:])  # passed through as they are
    torch.testing.assert_close(staged[:, :-joined], OpponentFeatures("rgb+red", onv)(x[:, :onv]))
    y = net(x)
    moved = x.clone()
    moved[:, -1] += 1.0
    assert not torch.allclose(net(moved), y)  # a posture angle changes the answer
    # Without joined columns the layers are one Sequential, as checkpoints before them stored.
    plain = MLP(onv, (8, 6), 3, features="rgb+red")
    assert plain.first is None and {k for k in plain.state_dict() if k.startswith("net.0")} == {"net.0.weight", "net.0.bias"}
    with pytest.raises(ValueError, match="joined"):
        MLP(onv, (), 3, joined=2)
