"""The model card names the joints of the synthesis ranges as the simulator orders them."""

import pytest

import homunculus_sim as hs
from training.card_ranges import joint_labels


@pytest.mark.parametrize("limb, ranges", [("right_arm", "ARM_RANGES_DEG"), ("right_leg", "LEG_RANGES_DEG")])
def test_joint_labels_follow_the_simulators_joints_one_per_range(limb, ranges):
    labels = joint_labels(limb)
    assert len(labels) == len(hs.shared_constants()[ranges])
    names = hs.Human(seed=0).joint_names()
    assert [f"right_{label.replace(' ', '_')}" for label in labels] == [names[i] for i in hs.Human(seed=0).group_joints(limb)]
    assert joint_labels(limb.replace("right", "left")) == labels


def test_group_joints_rejects_an_unknown_group_by_name():
    with pytest.raises(ValueError, match="tail"):
        hs.Human(seed=0).group_joints("tail")
