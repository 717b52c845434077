"""The 15 networks of the sensorimotor system (thesis ch. 4; DESIGN.md table): their thesis
numbers, datasets, inputs and outputs. One table, read by training, export and the report."""

from dataclasses import asdict, dataclass

LIMBS = ("left_arm", "right_arm", "left_leg", "right_leg")
EYES = ("left", "right")
ONV_SIZE = 10_800  # 3,600 photoreceptors × RGB


@dataclass(frozen=True)
class NetworkSpec:
    name: str
    number: int  # thesis numbering (Fig. 4.13)
    kind: str  # "foveation" | "limb_perception" | "motor"
    dataset: str  # directory under <work>/data
    n_in: int
    n_out: int
    input_name: str
    output_name: str
    input_layout: str
    output_layout: str
    eye: str = ""  # perception nets: which eye's ONV
    label_columns: tuple = ()  # perception nets: columns of the dataset's labels

    def as_dict(self):
        return asdict(self)


def network_specs(muscle_counts: dict) -> list:
    """All 15 specs, in thesis order. `muscle_counts` maps group → muscle count
    (from `homunculus_sim.Human().muscle_groups()`)."""
    specs = []
    onv_layout = "ONV: 3,600 photoreceptors × (R, G, B) in [0, 1], interleaved, ring-major (homunculus_sim onv())"
    for eye, number in (("left", 1), ("right", 6)):
        column = 0 if eye == "left" else 2
        specs.append(NetworkSpec(
            name=f"foveation_{eye}", number=number, kind="foveation", dataset="foveation",
            n_in=ONV_SIZE, n_out=2, input_name="onv", output_name="delta_angles",
            input_layout=f"{eye} eye {onv_layout}",
            output_layout="[Δθ, Δφ] (rad): eye rotation that foveates the ball (θ + toward the left, φ + up)",
            eye=eye, label_columns=(column, column + 1)))
    for eye, first in (("right", 2), ("left", 7)):
        for k, limb in enumerate(LIMBS):
            specs.append(NetworkSpec(
                name=f"perception_{eye}_eye_{limb}", number=first + k, kind="limb_perception",
                dataset="limb_perception", n_in=ONV_SIZE, n_out=3, input_name="onv",
                output_name="limb_to_ball",
                input_layout=f"{eye} eye {onv_layout}, ball foveated",
                output_layout=f"[Δx, Δy, Δz] (m): {limb} end effector → ball, skull frame (+X left, +Y up, +Z forward)",
                eye=eye, label_columns=(3 * k, 3 * k + 1, 3 * k + 2)))
    m = muscle_counts["neck"]
    specs.append(NetworkSpec(
        name="motor_neck", number=11, kind="motor", dataset="neck", n_in=2 + m, n_out=m,
        input_name="error_activations", output_name="delta_activations",
        input_layout=f"[Δθ, Δφ (rad), a_neck ({m}, muscle_groups()['neck'] order)]",
        output_layout=f"Δa_neck ({m}): a ← clamp(a + Δa, 0, 1)"))
    for k, limb in enumerate(LIMBS):
        m = muscle_counts[limb]
        specs.append(NetworkSpec(
            name=f"motor_{limb}", number=12 + k, kind="motor", dataset=limb, n_in=3 + m, n_out=m,
            input_name="error_activations", output_name="delta_activations",
            input_layout=f"[Δx, Δy, Δz (m, world: target − end effector), a_{limb} ({m}, muscle_groups()['{limb}'] order)]",
            output_layout=f"Δa_{limb} ({m}): a ← clamp(a + Δa, 0, 1)"))
    return sorted(specs, key=lambda s: s.number)
