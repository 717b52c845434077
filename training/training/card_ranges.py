"""The training data's sampling ranges as the model card (card.py) shows them: the Rust
constants the synthesis draws from, read from the simulator (constants.shared_constants()),
turned into the card's per-network "drawn as follows" lines, and the note that says when git
shows one changed after the export.
"""

import datetime
import functools
import re
import subprocess
from pathlib import Path

from .constants import shared_constants

REPO = Path(__file__).resolve().parents[2]
# The constants the card's range lines name (the perception synthesis, sim-wasm/src/retina;
# the motor synthesis and the control rate, sim-wasm/src/control): their values come from
# shared_constants(), and range_changes() looks for commits that changed them.
RANGE_CONSTANTS = (
    "FOVEATION_ECCENTRICITY_DEG", "FOVEATION_NEAR_GAZE_SHARE", "FOVEATION_NEAR_GAZE_DEG", "FOVEATION_NO_BALL_FRACTION",
    "BALL_DISTANCE", "NEAR_BALL_SHARE", "NEAR_BALL_DISTANCE", "BALL_RADIUS", "EYE_RANGE_DEG", "VERGENCE_DEG",
    "LIMB_BALL_BOX", "LIMB_FAR_BALL_SHARE", "LIMB_FAR_BALL_BOX", "HEAD_AIM_NOISE_DEG", "FOVEATION_NOISE_DEG",
    "NECK_JITTER_DEG", "LIMB_POSTURE_SHARES", "REST_JITTER_DEG",
    "HEAD_RANGE_DEG", "ARM_RANGES_DEG", "LEG_RANGES_DEG", "TICKS_PER_TARGET", "EPISODE_TARGETS", "HOLDABLE_RESIDUAL",
    "PATH_CHECKS", "MIN_FOOT_HEIGHT", "CONTROL_RATE_HZ",
)
RUST_SOURCE = "sim-wasm/src"


@functools.cache
def joint_labels(limb: str) -> tuple:
    """The joints of `limb` in the order of its synthesis ranges (the simulator's
    `group_joints`), named as the simulator names them without the side: "shoulder flexion"."""
    import homunculus_sim

    human = homunculus_sim.Human(seed=0)
    names = human.joint_names()
    side = limb.split("_")[0] + "_"
    return tuple(names[i].removeprefix(side).replace("_", " ") for i in human.group_joints(limb))


# ---- Formatting ----

def _num(x: float) -> str:
    return f"{x:g}".replace("-", "−")


def _range(lo_hi, unit: str = "") -> str:
    """A range of non-negative values: 0.5–4 m."""
    lo, hi = lo_hi
    return f"{_num(lo)}–{_num(hi)}{unit}"


def _interval(lo_hi, unit: str = "") -> str:
    """A range that may be signed: [−0.7, 0.7] m."""
    lo, hi = lo_hi
    return f"[{_num(lo)}, {_num(hi)}]{unit}"



# ---- The data ranges of each kind of network ----

def data_ranges(entry: dict, constants: dict | None = None) -> list:
    """Markdown lines: how the network's training samples were drawn, from `constants`
    (shared_constants() when None)."""
    R = shared_constants() if constants is None else constants
    kind, dataset = entry["kind"], entry["name"].removeprefix("motor_")
    head = R["HEAD_RANGE_DEG"]
    shares = R["LIMB_POSTURE_SHARES"]
    postures = (f"each limb, independently: {100 * shares[0]:g} % at rest (the natural posture, each joint ± a Gaussian σ "
                f"{R['REST_JITTER_DEG']:g}°, `REST_JITTER_DEG`), {100 * shares[1]:g} % on the joint-space line from rest to a random "
                f"pose at a uniform fraction, {100 * shares[2]:g} % at that random pose — uniform joint angles inside the "
                "comfortable ranges (`ARM_RANGES_DEG`, `LEG_RANGES_DEG`) (`LIMB_POSTURE_SHARES`)")
    if kind == "foveation":
        return [
            f"- head at a random orientation, yaw within ±{head[0]:g}°, pitch within ±{head[1]:g}° (`HEAD_RANGE_DEG`); "
            f"both eyes at shared angles |θ|, |φ| ≤ {R['EYE_RANGE_DEG']:g}° (`EYE_RANGE_DEG`), each ± {R['VERGENCE_DEG']:g}° (`VERGENCE_DEG`)",
            f"- {postures}",
            f"- ball radius {_range(R['BALL_RADIUS'], ' m')} (`BALL_RADIUS`), {_range(R['BALL_DISTANCE'], ' m')} from the eyes "
            f"(`BALL_DISTANCE`; {100 * R['NEAR_BALL_SHARE']:g} % of the balls within reach instead, "
            f"{_range(R['NEAR_BALL_DISTANCE'], ' m')}, `NEAR_BALL_SHARE`, `NEAR_BALL_DISTANCE`), "
            f"0–{R['FOVEATION_ECCENTRICITY_DEG']:g}° from the shared gaze, uniform in angle and azimuth "
            f"(`FOVEATION_ECCENTRICITY_DEG`; {100 * R['FOVEATION_NEAR_GAZE_SHARE']:g} % within {R['FOVEATION_NEAR_GAZE_DEG']:g}° instead, "
            "where a second saccade starts, `FOVEATION_NEAR_GAZE_SHARE`, `FOVEATION_NEAR_GAZE_DEG`); "
            "redrawn unless its centre is the first thing both pupils see",
            "- label: where the ball's centre lies on this eye's retina, the retinal angles (Δθ, Δφ) (rad) an eye "
            "at (0, 0) would turn by, in the eye's own frame (`Eye::retinal_angles`); the page turns them into a "
            "saccade target from the eye's angles (web/src/cycle/gaze.ts)",
            f"- {100 * R['FOVEATION_NO_BALL_FRACTION']:g} % of the scenes have no ball, label (0, 0): hold the gaze "
            "(`FOVEATION_NO_BALL_FRACTION`)",
        ]
    if kind == "limb_perception":
        box, far = R["LIMB_BALL_BOX"], R["LIMB_FAR_BALL_BOX"]
        return [
            f"- ball centre uniform in x ∈ {_interval(box[0])}, y ∈ {_interval(box[1])}, z ∈ {_interval(box[2])} m "
            f"(world, `LIMB_BALL_BOX`); {100 * R['LIMB_FAR_BALL_SHARE']:g} % of the balls on the cannon's way beyond reach "
            f"instead, x ∈ {_interval(far[0])}, y ∈ {_interval(far[1])}, z ∈ {_interval(far[2])} m (`LIMB_FAR_BALL_SHARE`, "
            f"`LIMB_FAR_BALL_BOX`); radius {_range(R['BALL_RADIUS'], ' m')} (`BALL_RADIUS`)",
            f"- head turned toward the ball ± {R['HEAD_AIM_NOISE_DEG']:g}° (`HEAD_AIM_NOISE_DEG`), within ±{head[0]:g}° / ±{head[1]:g}°, "
            f"then each neck joint ± a Gaussian σ {R['NECK_JITTER_DEG']:g}° (`NECK_JITTER_DEG`); "
            f"each eye foveating it with a Gaussian error of σ {R['FOVEATION_NOISE_DEG']:g}° per angle (`FOVEATION_NOISE_DEG`)",
            f"- {postures}",
            "- input beside the ONV: the posture the scene was seen in, both eyes' angles and every joint angle q "
            "(`Simulation::posture`), joined after the first hidden layer",
            "- label: this limb's end effector → ball centre (m) in the skull frame",
        ]
    ticks = R["TICKS_PER_TARGET"]
    episode = (f"{ticks} control ticks per target ({ticks / R['CONTROL_RATE_HZ']:g} s at {R['CONTROL_RATE_HZ']:g} Hz, "
               f"`TICKS_PER_TARGET`), {R['EPISODE_TARGETS']} targets per episode (`EPISODE_TARGETS`), then a restart from a "
               "perturbed pose with random activations")
    pair = "- pairs: input [task error, current activations a_c], output Δa = a_d − a_c from the oracle (thesis eq. 3.11)"
    if dataset == "neck":
        return [f"- head targets: yaw within ±{head[0]:g}°, pitch within ±{head[1]:g}° (`HEAD_RANGE_DEG`); {episode}", pair]
    arm = dataset.endswith("arm")
    ranges, joints = (R["ARM_RANGES_DEG"], joint_labels("right_arm")) if arm else (R["LEG_RANGES_DEG"], joint_labels("right_leg"))
    joint_text = ", ".join(f"{name} {_interval(r, '°')}" for name, r in zip(joints, ranges))
    foot = "" if arm else f"; a foot target at least {100 * R['MIN_FOOT_HEIGHT']:g} cm above the floor (`MIN_FOOT_HEIGHT`)"
    pace = entry["training"].get("teacher_step_limit")
    paced = ([] if pace is None else
             [f"- the oracle's pace: its PD law acts on at most {pace:g} rad of joint error per tick "
              f"(`limb_oracle_step_limit`; the simulator's default {R['ORACLE_STEP_LIMIT']:g}, `ORACLE_STEP_LIMIT`)"])
    return [
        f"- targets: the {'hand' if arm else 'foot'} at uniform random joint angles in `{'ARM' if arm else 'LEG'}_RANGES_DEG` — {joint_text} — "
        f"kept when the muscles can hold the pose and the {R['PATH_CHECKS'] - 1} poses on the way from rest (static residual ≤ "
        f"{R['HOLDABLE_RESIDUAL']:g} N·m, `HOLDABLE_RESIDUAL`){foot}",
        f"- {episode}",
        *paced,
        pair,
    ]


DECLARATION = re.compile(r"^([-+])\s*(?:pub(?:\([\w: ]+\))?\s+)?const (\w+)\s*:[^=]*=\s*(.*?)\s*;?\s*$")


def range_changes() -> list:
    """[(commit, date, constant)] of the commits that changed the value of one of
    RANGE_CONSTANTS, newest first, from `git log -p` of the Rust source; a commit that moves a
    declaration without changing its value is no change. [] where git or the history is not there."""
    try:
        log = subprocess.run(["git", "log", "--format=commit %h %cI", "-p", "-U0", "--", RUST_SOURCE], cwd=REPO,
                             capture_output=True, text=True, timeout=60, check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return []
    changes, commit, values = [], None, {}

    def close():
        for name, (removed, added) in values.items():
            if sorted(removed) != sorted(added) and (*commit, name) not in changes:
                changes.append((*commit, name))

    for line in log.splitlines():
        if line.startswith("commit "):
            if commit:
                close()
            _, h, date = line.split()
            commit, values = (h, datetime.datetime.fromisoformat(date)), {}
        elif commit and (m := DECLARATION.match(line)) and m[2] in RANGE_CONSTANTS:
            values.setdefault(m[2], ([], []))[m[1] == "+"].append(m[3])
    if commit:
        close()
    return changes


def ranges_note(created: str, changes) -> str:
    """The caveat on the ranges: read from the simulator now, not recorded by the export."""
    note = ("The ranges are read from the simulator (`homunculus_sim.shared_constants()`) when this card is written; the "
            "manifest does not record them, so a set exported before they changed was drawn from other ranges.")
    try:
        exported = datetime.datetime.fromisoformat(created)
    except ValueError:
        return note
    later = [c for c in changes if c[1] > exported]
    if later:
        names = ", ".join(sorted({c[2] for c in later}))
        commits = ", ".join(sorted({c[0] for c in later}))
        note += (f" **Here they may differ**: {names} changed in commit(s) {commits}, committed after this export ({created}); "
                 f"`git log -p {RUST_SOURCE}` gives the values before.")
    return note
