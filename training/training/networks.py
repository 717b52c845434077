"""The 15 networks of the sensorimotor system (thesis ch. 4; docs/design.md): their thesis
numbers, datasets, inputs and outputs. One table, read by training, export and the report."""

from dataclasses import asdict, dataclass

from .constants import shared_constants

LIMBS = ("left_arm", "right_arm", "left_leg", "right_leg")
EYES = ("left", "right")
PROPRIOCEPTION = "q ({j}, rad) then q̇ ({j}, rad/s) of the joints the {group} muscles cross (proprioception('{group}'))"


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
    posture: int = 0  # limb perception: the input's last columns, the dataset's posture (model.MLP.joined)

    def as_dict(self):
        return asdict(self)


def human_specs(human) -> list:
    """The 15 specs for a `homunculus_sim.Human` (its muscle groups and their joints)."""
    groups = human.muscle_groups()
    return network_specs({g: len(v) for g, v in groups.items()}, {g: len(human.proprioception(g)) // 2 for g in groups},
                         joints=len(human.q), receptors=human.retina_layout("left").shape[0])


def network_specs(muscle_counts: dict, joint_counts: dict, joints: int | None = None, receptors: int | None = None) -> list:
    """All 15 specs, in thesis order. `muscle_counts` maps group → muscle count (from
    `homunculus_sim.Human().muscle_groups()`), `joint_counts` group → the joints its muscles
    cross (half the length of `proprioception(group)`), `joints` the length of q (default: the
    sum of `joint_counts`, as the groups cover the body's joints once each), `receptors` the
    photoreceptors per retina (default: RETINA_RINGS × RETINA_ANGLES of the simulator)."""
    if receptors is None:
        c = shared_constants()
        receptors = c["RETINA_RINGS"] * c["RETINA_ANGLES"]
    onv_size = 3 * receptors  # (R, G, B) per photoreceptor
    specs = []
    onv_layout = f"ONV: {receptors:,} photoreceptors × (R, G, B) in [0, 1], interleaved, ring-major (homunculus_sim onv())"
    joints = sum(joint_counts.values()) if joints is None else joints
    posture = 4 + joints
    posture_layout = (f"then the posture ({posture}): θ_L, φ_L, θ_R, φ_R (rad, eye_angles of both eyes), "
                      f"q ({joints}, rad, joint_names order), as the ONV was seen")
    for eye, number in (("left", 1), ("right", 6)):
        column = 0 if eye == "left" else 2
        specs.append(NetworkSpec(
            name=f"foveation_{eye}", number=number, kind="foveation", dataset="foveation",
            n_in=onv_size, n_out=2, input_name="onv", output_name="delta_angles",
            input_layout=f"{eye} eye {onv_layout}",
            output_layout="[Δθ, Δφ] (rad): eye rotation that foveates the ball (θ + toward the left, φ + up)",
            eye=eye, label_columns=(column, column + 1)))
    for eye, first in (("right", 2), ("left", 7)):
        for k, limb in enumerate(LIMBS):
            specs.append(NetworkSpec(
                name=f"perception_{eye}_eye_{limb}", number=first + k, kind="limb_perception",
                dataset="limb_perception", n_in=onv_size + posture, n_out=3, input_name="onv_posture",
                output_name="limb_to_ball",
                input_layout=f"{eye} eye {onv_layout}, ball foveated; {posture_layout}",
                output_layout=f"[Δx, Δy, Δz] (m): {limb} end effector → ball, skull frame (+X left, +Y up, +Z forward)",
                eye=eye, label_columns=(3 * k, 3 * k + 1, 3 * k + 2), posture=posture))
    # Motor nets (thesis eq. 3.11, plus proprioception: sim-wasm/src/control/synth.rs).
    m, j = muscle_counts["neck"], joint_counts["neck"]
    specs.append(NetworkSpec(
        name="motor_neck", number=11, kind="motor", dataset="neck", n_in=2 + m + 2 * j, n_out=m,
        input_name="error_activations", output_name="delta_activations",
        input_layout=f"[Δθ, Δφ (rad), a_neck ({m}, muscle_groups()['neck'] order), {PROPRIOCEPTION.format(group='neck', j=j)}]",
        output_layout=f"Δa_neck ({m}): a ← clamp(a + Δa, 0, 1)"))
    for k, limb in enumerate(LIMBS):
        m, j = muscle_counts[limb], joint_counts[limb]
        specs.append(NetworkSpec(
            name=f"motor_{limb}", number=12 + k, kind="motor", dataset=limb, n_in=3 + m + 2 * j, n_out=m,
            input_name="error_activations", output_name="delta_activations",
            input_layout=f"[Δx, Δy, Δz (m, world: target − end effector), a_{limb} ({m}, muscle_groups()['{limb}'] order), "
                         f"{PROPRIOCEPTION.format(group=limb, j=j)}]",
            output_layout=f"Δa_{limb} ({m}): a ← clamp(a + Δa, 0, 1)"))
    return sorted(specs, key=lambda s: s.number)
