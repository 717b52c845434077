"""The network: a fully connected MLP (He-normal init) wrapped in its normalisation, so the
exported ONNX takes raw inputs (ONV in [0, 1], radians, metres, activations) and returns raw
outputs: y = net((f(x) − μx) / σx) · σy + μy, where f is the identity or, for perception
nets, a fixed colour-opponent stage per photoreceptor (OpponentFeatures, no weights).

A limb-perception net's input ends in `joined` posture columns (eye and joint angles): they
skip the fixed stage and join the network after its first hidden layer, beside that layer's
units, so the wide image layer stays what it was and a few angles are not lost among 14,400
image inputs (MLP.joined).

A motor net may predict the desired activations a_d and return Δa = a_d − a_c, a_c read from
its own input (`current`, the input columns holding a_c): the same interface as the thesis's
Δa net, but the layers need not learn to cancel a_c (config.motor_output = "absolute")."""

import torch
from torch import nn

ACTIVATIONS = {
    "relu": nn.ReLU, "tanh": nn.Tanh, "softsign": nn.Softsign, "softplus": nn.Softplus,
    "sigmoid": nn.Sigmoid, "hardsigmoid": nn.Hardsigmoid, "linear": nn.Identity,
}


FEATURES = ("rgb", "red", "rgb+red", "hue", "rgb+hue", "signed-red", "red+signed-red")


class OpponentFeatures(nn.Module):
    """A fixed retinal stage in front of a perception net, like a colour-opponent ganglion
    cell per photoreceptor, from its (R, G, B):
      red = ReLU(R − max(G, B)) — red against green and blue;
      hue = ReLU(R − max(G, B) − (max(G, B) − min(G, B))) — red, and not orange or brown:
            it also subtracts how far G and B differ.
    Modes: "red" / "hue" / "signed-red" (below) → the 3,600 responses alone; parts joined by
    "+" are concatenated in that order, "rgb" being the ONV itself ("rgb+red": the ONV, then
    the red responses).
    Why: a fully connected first layer of tens of units cannot pick the ball's few
    photoreceptors out of a cluttered scene by itself (it sums every receptor linearly); with
    the red responses the foveation net learns several times faster on the same data
    (training/sweep/README.md, "opponent features"). Why hue: "red" still answers 0.14 on
    the stool's wood (0.42, 0.27, 0.16) and over 0.02 on 1,600 photoreceptors when the eye
    looks down at the body, more than a ball far in the periphery gives (a 0.1 m ball 3 m
    away, 46° off the gaze, covers a tenth of its photoreceptors' apertures), and the
    foveation nets took such balls for an empty view. "hue" gives the wood 0.03, skin and
    grey 0, the ball (0.9, 0.12, 0.08) 0.74 of its shading, and stays linear in how much of
    an aperture a ball covers against a grey background.
    Both are zero for a grey (v, v, v) receptor. In closed loop, though, "hue" did worse
    (2026-12-13, left eye, 100 placements of `npm run eval -- --scenario foveation`, both
    nets polished): 57 and 54 balls foveated within 1° in two saccades (seeds 1, 2) against
    70 and 61 for "red", although its validation loss was lower (0.0178 against 0.0185).
    "signed-red" = R − max(G, B) unrectified, a cell with a resting rate that signals both
    ways. Why: the scene's former blue-grey background (0.25, 0.28, 0.33) answered −0.08, so a far ball that fills a
    tenth of a peripheral aperture against it still leaves R − max(G, B) below zero, and
    "red" answers 0. Of the 38 balls the "red" foveation nets missed in closed loop
    (2026-12-14, 100 placements, seed 1), 22 moved no red response by 0.01, though 15 of
    them changed the RGB of 2–11 photoreceptors by more than 0.05. Unrectified, any part of
    the ball raises the response above the background's, in proportion to how much of the
    aperture it fills. It finds those balls but aims worse near the fovea, where the scene's
    own responses (background −0.08, grey 0, wood 0.14) now vary under the ball's edges:
    trained alike on the same 500,000 samples and polished (validation loss 0.0117 / 0.0123
    against 0.0160 / 0.0164), the left net's median error is 0.51° at 2–5° off the gaze
    against 0.39° for "red", 1.20° against 0.94° at 5–15°, but 10° against 13° at 45–60° and
    18.5° against 40° beyond; in closed loop the first saccade now reaches the far balls above
    the gaze (to within 5–18°) and the second lands 1–3° off too often: 52 and 47 balls
    foveated (seeds 1, 2) against 62 and 52. The background is neutral grey now
    (retina::shading::Lights), where "red" itself sees any cover of the ball.
    "red+signed-red" = both, 7,200 responses: the rectified ones for the aim, the signed ones
    for the faint balls. It aimed worse still after 25 epochs (28 and 29 balls of 100, seeds
    1, 2) and was not trained to the end.
    The shipped foveation nets read "red". (Divisive gain control after "hue", h' / (Σ h' + ε),
    sharpened the aim, 4 near misses against 9, but lost more faint balls, 31 unseen against
    21, and was dropped.)"""

    MODES = ("red", "rgb+red", "hue", "rgb+hue", "signed-red", "red+signed-red")

    def __init__(self, mode: str, n_in: int):
        super().__init__()
        if mode not in self.MODES:
            raise ValueError(f"OpponentFeatures mode must be one of {', '.join(self.MODES)}, got {mode!r}")
        if n_in % 3:
            raise ValueError(f"an ONV has 3 values per photoreceptor; {n_in} inputs is not a multiple of 3")
        self.mode, self.receptors = mode, n_in // 3
        self.parts = mode.split("+")  # in output order; "rgb" = the ONV itself
        self.raw = self.parts[0] == "rgb"  # the ONV passes through first
        self.width = sum(n_in if part == "rgb" else self.receptors for part in self.parts)

    def forward(self, x):
        rgb = x.reshape(-1, self.receptors, 3)
        r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
        most = torch.maximum(g, b)
        signed = r - most
        part = {
            "rgb": lambda: x,
            "red": lambda: torch.relu(signed),
            "signed-red": lambda: signed,
            "hue": lambda: torch.relu(signed - most + torch.minimum(g, b)),
        }
        outputs = [part[p]() for p in self.parts]
        return outputs[0] if len(outputs) == 1 else torch.cat(outputs, 1)


class MLP(nn.Module):
    def __init__(self, n_in: int, hidden, n_out: int, activation: str = "relu", features: str = "rgb", current=None,
                 joined: int = 0):
        super().__init__()
        # (start, stop) of the input columns that the output is taken relative to, or None.
        self.current = None if current is None else (int(current[0]), int(current[1]))
        if self.current is not None and (self.current[1] - self.current[0] != n_out or not 0 <= self.current[0] < self.current[1] <= n_in):
            raise ValueError(f"current columns {self.current} must be {n_out} of the {n_in} inputs")
        if features not in FEATURES:
            raise ValueError(f"features must be one of {', '.join(FEATURES)}, got {features!r}")
        # The last `joined` inputs bypass the features stage and join after the first hidden layer.
        self.joined = int(joined)
        if not 0 <= self.joined < n_in or (self.joined and not hidden):
            raise ValueError(f"joined inputs must be 0 or fewer than the {n_in} inputs, after a hidden layer; got {joined}")
        image = n_in - self.joined
        self.features = nn.Identity() if features == "rgb" else OpponentFeatures(features, image)
        self.feature_width = image if features == "rgb" else self.features.width
        act = ACTIVATIONS[activation]
        widths = [self.feature_width, *hidden]
        layers = []
        for k, h in enumerate(hidden):
            layers += [nn.Linear(widths[k] + (self.joined if k == 1 else 0), h), act()]
        layers.append(nn.Linear(widths[-1] + (self.joined if len(hidden) == 1 else 0), n_out))
        # joined: the first layer on its own (`first`), the rest (`net`) on [its units, posture].
        self.first = nn.Sequential(*layers[:2]) if self.joined else None
        self.net = nn.Sequential(*(layers[2:] if self.joined else layers))
        for layer in self.modules():
            if isinstance(layer, nn.Linear):
                nn.init.kaiming_normal_(layer.weight, nonlinearity="relu")  # He normal
                nn.init.zeros_(layer.bias)
        width = self.feature_width + self.joined
        self.register_buffer("in_mean", torch.zeros(width))
        self.register_buffer("in_std", torch.ones(width))
        self.register_buffer("out_mean", torch.zeros(n_out))
        self.register_buffer("out_std", torch.ones(n_out))

    def set_normalisation(self, in_mean, in_std, out_mean, out_std):
        for name, value in (("in_mean", in_mean), ("in_std", in_std), ("out_mean", out_mean), ("out_std", out_std)):
            getattr(self, name).copy_(torch.as_tensor(value, dtype=torch.float32))

    def stage(self, x):
        """Raw inputs → what is normalised: f(image columns), then the joined columns as they are."""
        if not self.joined:
            return self.features(x)
        return torch.cat([self.features(x[:, :-self.joined]), x[:, -self.joined:]], 1)

    def normalise(self, x):
        """Raw inputs → the bare network's inputs: (stage(x) − μx) / σx."""
        return (self.stage(x) - self.in_mean) / self.in_std

    def normalised(self, x_normalised):
        """The bare network on normalised inputs (training works here)."""
        if not self.joined:
            return self.net(x_normalised)
        w = self.feature_width
        return self.net(torch.cat([self.first(x_normalised[:, :w]), x_normalised[:, w:]], 1))

    def normalised_target(self, x, y):
        """A dataset's target y for x (raw) → what the bare network is trained to output."""
        if self.current is not None:
            y = y + x[:, self.current[0]:self.current[1]]
        return (y - self.out_mean) / self.out_std

    def forward(self, x):
        y = self.normalised(self.normalise(x)) * self.out_std + self.out_mean
        return y if self.current is None else y - x[:, self.current[0]:self.current[1]]

    def weight_count(self) -> int:
        return sum(p.numel() for p in self.parameters())
