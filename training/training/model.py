"""The network: a fully connected MLP (He-normal init) wrapped in its normalisation, so the
exported ONNX takes raw inputs (ONV in [0, 1], radians, metres, activations) and returns raw
outputs: y = net((x − μx) / σx) · σy + μy."""

import torch
from torch import nn

ACTIVATIONS = {
    "relu": nn.ReLU, "tanh": nn.Tanh, "softsign": nn.Softsign, "softplus": nn.Softplus,
    "sigmoid": nn.Sigmoid, "hardsigmoid": nn.Hardsigmoid, "linear": nn.Identity,
}


class MLP(nn.Module):
    def __init__(self, n_in: int, hidden, n_out: int, activation: str = "relu"):
        super().__init__()
        layers, width = [], n_in
        for h in hidden:
            layers += [nn.Linear(width, h), ACTIVATIONS[activation]()]
            width = h
        layers.append(nn.Linear(width, n_out))
        self.net = nn.Sequential(*layers)
        for layer in self.net:
            if isinstance(layer, nn.Linear):
                nn.init.kaiming_normal_(layer.weight, nonlinearity="relu")  # He normal
                nn.init.zeros_(layer.bias)
        self.register_buffer("in_mean", torch.zeros(n_in))
        self.register_buffer("in_std", torch.ones(n_in))
        self.register_buffer("out_mean", torch.zeros(n_out))
        self.register_buffer("out_std", torch.ones(n_out))

    def set_normalisation(self, in_mean, in_std, out_mean, out_std):
        for name, value in (("in_mean", in_mean), ("in_std", in_std), ("out_mean", out_mean), ("out_std", out_std)):
            getattr(self, name).copy_(torch.as_tensor(value, dtype=torch.float32))

    def normalised(self, x_normalised):
        """The bare network on normalised inputs (training works here)."""
        return self.net(x_normalised)

    def forward(self, x):
        return self.net((x - self.in_mean) / self.in_std) * self.out_std + self.out_mean

    def weight_count(self) -> int:
        return sum(p.numel() for p in self.parameters())
