"""The network: a fully connected MLP (He-normal init) wrapped in its normalisation, so the
exported ONNX takes raw inputs (ONV in [0, 1], radians, metres, activations) and returns raw
outputs: y = net((f(x) − μx) / σx) · σy + μy, where f is the identity or, for perception
nets, a fixed colour-opponent stage per photoreceptor (OpponentFeatures, no weights).

A limb-perception net's input ends in `joined` posture columns (eye and joint angles): they
skip the fixed stage and join the network after its first hidden layer, beside that layer's
units, so the wide image layer reads the image alone and a few angles are not lost among
thousands of image inputs (MLP.joined).

A motor net may predict the desired activations a_d and return Δa = a_d − a_c, a_c read from
its own input (`current`, the input columns holding a_c): the same interface as the thesis's
Δa net, but the layers need not learn to cancel a_c (config.motor_output = "absolute")."""

import torch
from torch import nn

ACTIVATIONS = {
    "relu": nn.ReLU, "tanh": nn.Tanh, "softsign": nn.Softsign, "softplus": nn.Softplus,
    "sigmoid": nn.Sigmoid, "hardsigmoid": nn.Hardsigmoid, "linear": nn.Identity,
}


# Initial weights (thesis 5.2.1's weight-initialisation experiment, Keras's names): every
# shipped net starts He-normal; "uniform" and "normal" are Keras's U(±0.05) and N(0, 0.05²).
INITS = {
    "he_normal": lambda w, g: nn.init.kaiming_normal_(w, nonlinearity="relu", generator=g),
    "he_uniform": lambda w, g: nn.init.kaiming_uniform_(w, nonlinearity="relu", generator=g),
    "lecun_uniform": lambda w, g: nn.init.kaiming_uniform_(w, nonlinearity="linear", generator=g),
    "glorot_normal": lambda w, g: nn.init.xavier_normal_(w, generator=g),
    "glorot_uniform": lambda w, g: nn.init.xavier_uniform_(w, generator=g),
    "orthogonal": lambda w, g: nn.init.orthogonal_(w, generator=g),
    "uniform": lambda w, g: nn.init.uniform_(w, -0.05, 0.05, generator=g),
    "normal": lambda w, g: nn.init.normal_(w, 0.0, 0.05, generator=g),
    "zeros": lambda w, g: nn.init.zeros_(w),
    "ones": lambda w, g: nn.init.ones_(w),
}


FEATURES = ("rgb", "red", "rgb+red", "hue", "rgb+hue", "signed-red", "red+signed-red")


class OpponentFeatures(nn.Module):
    """A fixed retinal stage in front of a perception net, like a colour-opponent ganglion
    cell per photoreceptor, from its (R, G, B):
      red = ReLU(R − max(G, B)) — red against green and blue;
      hue = ReLU(R − max(G, B) − (max(G, B) − min(G, B))) — red, and not orange or brown:
            it also subtracts how far G and B differ.
    Modes: "red" / "hue" / "signed-red" (below) → one response per photoreceptor alone; parts joined by
    "+" are concatenated in that order, "rgb" being the ONV itself ("rgb+red": the ONV, then
    the red responses).
    Why: a fully connected first layer of tens of units cannot pick the ball's few
    photoreceptors out of a cluttered scene by itself (it sums every receptor linearly); with
    the red responses the foveation net learns several times faster on the same data
    (training/sweep/README.md, "opponent features"). "hue" also rejects the stool's wood and
    the body's skin, which "red" answers a little, but the shipped foveation nets read "red":
    they foveate more balls in closed loop (docs/journal/training-notes.md).
    "signed-red" = R − max(G, B) unrectified, a cell with a resting rate that signals both
    ways, so any part of a ball raises the response above a background that answers below
    zero; it finds faint balls but aims worse near the fovea.
    "red+signed-red" = both, two responses per photoreceptor: the rectified ones for the aim, the signed ones
    for the faint balls."""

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
                 joined: int = 0, seed=None, init: str = "he_normal"):
        super().__init__()
        if init not in INITS:
            raise ValueError(f"init must be one of {', '.join(INITS)}, got {init!r}")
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
        generator = None if seed is None else torch.Generator().manual_seed(seed)  # None: torch's global one
        for layer in self.modules():
            if isinstance(layer, nn.Linear):
                INITS[init](layer.weight, generator)  # He normal unless asked otherwise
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


def features_of(spec, config) -> str:
    """The fixed input stage of a network (model.FEATURES): motor nets take their inputs as they are."""
    return {"foveation": config.foveation_features, "limb_perception": config.limb_perception_features}.get(spec.kind, "rgb")


def hidden_widths(spec, config):
    return {"motor": config.motor_hidden, "foveation": config.perception_hidden}.get(spec.kind, config.limb_perception_hidden)


def current_columns(spec, config):
    """The input columns a motor net's output is relative to (MLP.current): a_c, after the
    error (2 for the neck, 3 for a limb) — with config.motor_output "absolute"; else None."""
    if spec.kind != "motor" or config.motor_output == "delta":
        return None
    if config.motor_output != "absolute":
        raise ValueError(f"motor_output must be 'absolute' or 'delta', got {config.motor_output!r}")
    start = 2 if spec.dataset == "neck" else 3
    return (start, start + spec.n_out)


def build_model(spec, config, hidden=None, activation="relu", features=None, seed=None, init="he_normal"):
    """`spec`'s MLP under `config`; `seed` draws its initial weights (None: from torch's global generator), `init` says how (INITS)."""
    return MLP(spec.n_in, tuple(hidden or hidden_widths(spec, config)), spec.n_out, activation,
               features=features or features_of(spec, config), current=current_columns(spec, config), joined=spec.posture, seed=seed,
               init=init)
