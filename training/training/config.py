"""Pipeline configurations: `tiny` (the whole pipeline in minutes, run by the test suite) and
`full` (the shipped controllers). A config is a frozen dataclass; checkpoints store it."""

from dataclasses import asdict, dataclass, field


# What the 15 exported files may weigh together: the page downloads them all.
PAGE_BUDGET_BYTES = 20_000_000


@dataclass(frozen=True)
class Config:
    name: str
    seed: int = 1
    # Dataset sizes (samples). Perception sets give one sample per eye (and per limb) each.
    neck_samples: int = 500_000
    limb_samples: int = 300_000  # per limb
    # Each photoreceptor needs many samples with the ball on it; fewer overfit and miss
    # peripheral balls (training/sweep/conclusions.md).
    foveation_samples: int = 500_000
    limb_perception_samples: int = 200_000
    # The pace of the limbs' teacher in their motor data (rad): the largest joint error the
    # oracle's PD law acts on per tick (Human.set_oracle_step_limit). 1.0 is the pace the
    # cycle's oracle reaches for a cannon ball at (CycleParams.oracleStepLimit), so the nets
    # need no urgency gain; the simulator's own default, 0.3 (≈ 2.7 rad/s at a joint), is too
    # slow for a ball that crosses the plane 0.3–0.45 s after the muzzle.
    limb_oracle_step_limit: float = 1.0
    piece: int = 10_000  # samples written per resumable piece
    # Hidden layer widths of the networks (networks.py; docs/design.md).
    motor_hidden: tuple = (300,) * 6
    perception_hidden: tuple = (64, 48, 32, 24, 16, 8)  # foveation
    # Limb perception reads the ONV and the red responses (4 inputs per photoreceptor): a first
    # layer of 48 keeps the eight nets at ≈ 11 MB (float16), within PAGE_BUDGET_BYTES.
    limb_perception_hidden: tuple = (48, 32, 24, 16, 12, 8)
    # The perception nets' fixed input stage (model.OpponentFeatures): "rgb" = the raw ONV
    # (the thesis), "red" = one red-opponent response per photoreceptor, "hue" = one that
    # also rejects orange and brown, "rgb+red" / "rgb+hue" = the ONV and them.
    # Foveation needs only where the red ball is ("red" foveates the most balls in closed
    # loop); limb perception also sees the limbs ("rgb+red").
    foveation_features: str = "red"
    # Foveation loss: each sample weighted by 1 / (|Δ| + c)², c in degrees (fit.row_weights),
    # so the answer is good relative to the eccentricity; 0 = plain MSE (the thesis).
    foveation_relative_loss_deg: float = 1.0
    # … and a scene without a ball (label (0, 0)) as a ball this far off (deg).
    foveation_no_ball_weight_deg: float = 10.0
    limb_perception_features: str = "rgb+red"
    # What a motor net's layers predict: "absolute" = the desired activations a_d, the model
    # returning Δa = a_d − a_c (model.MLP.current); "delta" = Δa itself (the thesis). Same
    # input and output either way; "absolute" learns faster and reaches closer, as the layers
    # need not learn to cancel a_c.
    motor_output: str = "absolute"
    # DAgger refinement of the motor nets (training/dagger.py): rounds after the base training,
    # each synthesising dagger_fraction × the motor set's size with the net driving (blend
    # dagger_beta·oracle + (1 − dagger_beta)·net) and the oracle labelling, then fine-tuning on
    # the union at dagger_learning_rate for up to dagger_epochs (early stopping, patience).
    dagger_rounds: int = 1
    dagger_fraction: float = 0.2
    dagger_beta: float = 0.0
    dagger_learning_rate: float = 3e-4
    dagger_epochs: int = 40
    # DAgger rounds after a warm start (train --warm-from, warm_start.py) instead of
    # dagger_rounds: none, as rounds driven by a fine-tuned net pull it off the teacher's fast
    # reaches and lower the cannon's deflections.
    warm_dagger_rounds: int = 0
    # Polish of the perception nets (training/polish.py): from the best weights, Adam at
    # polish_learning_rate for up to polish_epochs, early stopping with polish_patience.
    polish_learning_rate: float = 3e-4
    polish_epochs: int = 12
    polish_patience: int = 4
    # Training: Adam on MSE of normalised outputs, 9:1 split, early stopping.
    learning_rate: float = 1e-3
    batch_size: int = 256
    max_epochs: int = 200
    patience: int = 10
    validation_fraction: float = 0.1
    # Rows used to estimate the input normalisation (mean, std per input).
    normalisation_rows: int = 20_000
    # How the exported ONNX stores the layer weights: "float16" halves the page weight (the
    # model still computes in float32: each weight goes through a Cast that onnxruntime folds
    # at load); "float32" keeps them as trained. Biases and normalisation stay float32.
    weights_dtype: str = "float16"

    def as_dict(self):
        return asdict(self)


CONFIGS = {
    "tiny": Config(
        name="tiny",
        neck_samples=3_000,
        limb_samples=1_500,
        foveation_samples=2_000,
        limb_perception_samples=2_000,
        piece=1_000,
        motor_hidden=(64,) * 6,
        perception_hidden=(16, 16, 12, 12, 8, 8),
        limb_perception_hidden=(16, 16, 12, 12, 8, 8),
        batch_size=128,
        max_epochs=12,
        patience=4,
        dagger_epochs=4,
        warm_dagger_rounds=1,  # so the pipeline's test runs a round after a warm start
        polish_epochs=2,
    ),
    # Two DAgger rounds: one leaves the neck's closed-loop RMS above its target.
    "full": Config(name="full", dagger_rounds=2),
}


def get_config(name: str) -> Config:
    try:
        return CONFIGS[name]
    except KeyError:
        raise ValueError(f"unknown config '{name}' (choose from: {', '.join(CONFIGS)})") from None
