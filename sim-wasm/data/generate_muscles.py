"""Writes muscles.json, the default muscle set of the seated human (format version 1).

    python3 sim-wasm/data/generate_muscles.py      # rewrites sim-wasm/data/muscles.json

The set is data, loaded by the simulator (`muscle::Muscles::from_json`); this script is how
the default file is made and the place to change it. 352 Hill-type muscles, bilaterally
symmetric: 216 neck (108 per side in deep, intermediate and superficial layers, after the
layout of Lee & Terzopoulos 2006 used by the thesis), 29 per arm and 39 per leg (the muscle
lists of Lee et al. 2009). Attachment and via points were placed by hand from standard
anatomy texts (Gray's Anatomy; Netter's atlas) on this skeleton's bones; they are
approximate, not digitised from a scan. Strength weights are physiological cross-sectional
areas in cm², rounded from Ward et al. 2009 (leg), Holzbaur et al. 2005 (arm) and
Anderson et al. 2005 / Borst et al. 2011 (neck), split evenly between a muscle's fascicles.

Points are [x, y, z] in metres in the frame of the named body (see body/skeleton.rs: at
q = 0 every body frame is parallel to the world, +Y up, the human faces +Z, its left is +X;
a body's origin is its proximal joint). "torso" is the fixed trunk, pelvis and shoulder
girdle, in world coordinates. Coordinates are written for the left side; the right side
mirrors x. A muscle's rest length l0 is its length at the natural pose unless given.
"""

import json
from pathlib import Path

S = 0.02  # vertebra joint spacing (m), as in body/skeleton.rs
T1 = (0.0, 1.04, -0.04)
NECK_LEVELS = ["torso", "c7", "c6", "c5", "c4", "c3", "c2", "c1", "skull"]
L_UPPER_ARM, L_FOREARM = 0.2817 * 1.75 / 1.741, 0.2689 * 1.75 / 1.741
L_THIGH, L_SHANK = 0.4222 * 1.75 / 1.741, 0.4340 * 1.75 / 1.741


def world_t(dx, dy, dz):
    """A torso point given relative to T1 (m)."""
    return [T1[0] + dx, T1[1] + dy, T1[2] + dz]


def neck_point(level, landmark, lateral=1.0):
    """(body, point) of a landmark on a neck level; `lateral` = +1 on the left side."""
    yc = 0.5 * S
    if level == "torso":  # T1 and the thoracic vertebrae below, in world coordinates
        pts = {
            "body_ant": world_t(0.005 * lateral, 0.0, 0.012),
            "ant_lat": world_t(0.012 * lateral, -0.005, 0.008),
            "tp": world_t(0.03 * lateral, 0.0, -0.008),
            "lamina": world_t(0.012 * lateral, 0.0, -0.028),
            "spinous": world_t(0.005 * lateral, -0.005, -0.05),
        }
        return "torso", pts[landmark]
    if level == "skull":  # origin at the occipital condyles
        pts = {
            "basiocciput": [0.006 * lateral, 0.008, 0.02],
            "jugular": [0.03 * lateral, 0.004, 0.0],
            "mastoid": [0.05 * lateral, 0.012, -0.008],
            "inf_nuchal_medial": [0.012 * lateral, 0.02, -0.05],
            "inf_nuchal_lateral": [0.035 * lateral, 0.02, -0.045],
            "sup_nuchal_medial": [0.02 * lateral, 0.04, -0.07],
            "sup_nuchal_lateral": [0.05 * lateral, 0.035, -0.06],
            "protuberance": [0.006 * lateral, 0.045, -0.08],
        }
        return "skull", pts[landmark]
    spin_z = {"c2": -0.05, "c1": -0.035}.get(level, -0.045)
    tp_x = {"c1": 0.04}.get(level, 0.028)
    pts = {
        "body_ant": [0.005 * lateral, yc, 0.012],
        "ant_lat": [0.012 * lateral, yc, 0.008],
        "tp": [tp_x * lateral, yc, -0.005],
        "lamina": [0.012 * lateral, yc, -0.025],
        "spinous": [0.005 * lateral, yc - 0.004, spin_z],
    }
    return level, pts[landmark]


def thoracic(k, landmark, lateral=1.0):
    """Torso landmark on thoracic vertebra T(k) (k = 1 … 8) or its rib, world coordinates."""
    dy = -0.022 * (k - 1)
    return {
        "tp": ("torso", world_t(0.03 * lateral, dy, -0.01)),
        "tp_lateral": ("torso", world_t(0.045 * lateral, dy, -0.015)),
        "spinous": ("torso", world_t(0.005 * lateral, dy - 0.006, -0.055 - 0.003 * k)),
        "rib_angle": ("torso", world_t(0.06 * lateral, dy, -0.03)),
    }[landmark]


TORSO = {  # world coordinates, left side
    "first_rib": [0.05, 1.015, 0.0],
    "first_rib_mid": [0.06, 1.02, -0.015],
    "second_rib": [0.075, 1.0, -0.01],
    "manubrium": [0.015, 0.99, 0.075],
    "clavicle_medial": [0.035, 1.005, 0.065],
    "clavicle_lateral": [0.14, 1.035, 0.035],
    "acromion": [0.185, 1.04, -0.005],
    "scapula_spine": [0.13, 1.03, -0.07],
    "scapula_superior_angle": [0.085, 1.01, -0.085],
    "supraspinous_fossa": [0.10, 1.025, -0.075],
    "infraspinous_fossa": [0.11, 0.94, -0.09],
    "scapula_lateral_border": [0.14, 0.91, -0.075],
    "scapula_inferior_angle": [0.11, 0.86, -0.085],
    "subscapular_fossa": [0.11, 0.95, -0.06],
    "coracoid": [0.15, 1.0, 0.04],
    "supraglenoid": [0.17, 1.015, 0.0],
    "infraglenoid": [0.165, 0.975, -0.012],
    "sternum": [0.02, 0.92, 0.09],
    "thoracolumbar": [0.05, 0.74, -0.11],
    # pelvis (hip centre at (0.09, 0.52, 0.02))
    "asis": [0.12, 0.62, 0.08],
    "aiis": [0.10, 0.585, 0.065],
    "iliac_crest": [0.15, 0.66, 0.0],
    "iliac_crest_posterior": [0.11, 0.66, -0.06],
    "iliac_fossa": [0.07, 0.63, 0.03],
    "lumbar": [0.03, 0.72, -0.02],
    "iliopectineal": [0.07, 0.535, 0.075],
    "sacrum": [0.035, 0.60, -0.10],
    "sacrum_low": [0.025, 0.54, -0.10],
    "sacrum_anterior": [0.025, 0.57, -0.07],
    "gluteal_via": [0.12, 0.50, -0.06],
    "ischial_tuberosity": [0.065, 0.455, -0.03],
    "ischial_ramus": [0.04, 0.46, 0.0],
    "pubic_body": [0.025, 0.50, 0.065],
    "pubic_ramus": [0.035, 0.47, 0.035],
    "pubic_crest": [0.03, 0.52, 0.075],
    "obturator": [0.05, 0.48, 0.035],
    "obturator_internal": [0.045, 0.49, 0.0],
    "sciatic_notch": [0.06, 0.51, -0.06],
}


def t(name):
    return ("torso", TORSO[name])


MUSCLES = []


def muscle(name, group, layer, strength, *path):
    MUSCLES.append({"name": name, "group": group, "layer": layer, "strength": strength, "path": path})


# ---------------------------------------------------------------- neck, 108 per side
def neck():
    pairs = list(zip(NECK_LEVELS[:-1], NECK_LEVELS[1:]))  # the 8 joints, lower → upper
    # Deep layer: 5 single-joint muscles per joint = 40.
    for lower, upper in pairs:
        if upper == "skull":
            muscle("rectus_capitis_anterior", "neck", "deep", 0.4, neck_point("c1", "ant_lat"), neck_point("skull", "basiocciput"))
            muscle("rectus_capitis_lateralis", "neck", "deep", 0.4, neck_point("c1", "tp"), neck_point("skull", "jugular"))
            muscle("obliquus_capitis_superior", "neck", "deep", 0.6, neck_point("c1", "tp"), neck_point("skull", "inf_nuchal_lateral"))
            muscle("rectus_capitis_posterior_minor", "neck", "deep", 0.5, neck_point("c1", "spinous"), neck_point("skull", "inf_nuchal_medial"))
            muscle("rectus_capitis_posterior_major", "neck", "deep", 0.8, neck_point("c2", "spinous"), neck_point("skull", "inf_nuchal_lateral"))
            continue
        seg = f"{lower}_{upper}"
        muscle(f"longus_colli_{seg}", "neck", "deep", 0.3, neck_point(lower, "body_ant"), neck_point(upper, "body_ant"))
        muscle(f"intertransversarius_anterior_{seg}", "neck", "deep", 0.15, neck_point(lower, "ant_lat"), neck_point(upper, "ant_lat"))
        muscle(f"intertransversarius_posterior_{seg}", "neck", "deep", 0.15, neck_point(lower, "tp"), neck_point(upper, "tp"))
        muscle(f"interspinalis_{seg}", "neck", "deep", 0.2, neck_point(lower, "spinous"), neck_point(upper, "spinous"))
        if upper == "c1":
            muscle("obliquus_capitis_inferior", "neck", "deep", 0.9, neck_point("c2", "spinous"), neck_point("c1", "tp"))
        else:
            muscle(f"rotatores_{seg}", "neck", "deep", 0.2, neck_point(lower, "tp"), neck_point(upper, "lamina"))
    # Intermediate layer: 42.
    for k in range(6):  # multifidus, two levels up (T1 … C3 → C6 … C1), and one from T2
        lower, upper = NECK_LEVELS[k], NECK_LEVELS[k + 2]
        muscle(f"multifidus_{lower}_{upper}", "neck", "intermediate", 0.4, neck_point(lower, "lamina"), neck_point(upper, "spinous"))
    muscle("multifidus_t2_c7", "neck", "intermediate", 0.4, thoracic(2, "tp"), neck_point("c7", "spinous"))
    for k, upper in zip(range(1, 6), ["c6", "c5", "c4", "c3", "c2"]):
        muscle(f"semispinalis_cervicis_t{k}_{upper}", "neck", "intermediate", 0.6, thoracic(k + 1, "tp"), neck_point(upper, "spinous"))
    for k, upper in zip(range(2, 7), ["c6", "c5", "c4", "c3", "c2"]):
        muscle(f"longissimus_cervicis_t{k}_{upper}", "neck", "intermediate", 0.4, thoracic(k, "tp_lateral"), neck_point(upper, "tp"))
    for lower in ["c5", "c4", "c3"]:
        muscle(f"longus_colli_superior_oblique_{lower}", "neck", "intermediate", 0.3, neck_point(lower, "ant_lat"), neck_point("c1", "body_ant"))
    for k, upper in zip(range(1, 4), ["c5", "c6", "c5"]):
        muscle(f"longus_colli_inferior_oblique_t{k}_{upper}", "neck", "intermediate", 0.3, thoracic(k, "tp"), neck_point(upper, "ant_lat"))
    for upper in ["c4", "c5", "c6"]:
        muscle(f"scalenus_anterior_{upper}", "neck", "intermediate", 0.7, neck_point(upper, "ant_lat"), t("first_rib"))
    for upper in ["c2", "c4", "c6"]:
        muscle(f"scalenus_medius_{upper}", "neck", "intermediate", 0.7, neck_point(upper, "tp"), t("first_rib_mid"))
    for upper in ["c4", "c5", "c6"]:
        muscle(f"scalenus_posterior_{upper}", "neck", "intermediate", 0.5, neck_point(upper, "tp"), t("second_rib"))
    for k, upper in zip([3, 4, 5], ["c1", "c2", "c3"]):
        muscle(f"splenius_cervicis_t{k}_{upper}", "neck", "intermediate", 0.6, thoracic(k, "spinous"), neck_point(upper, "tp"))
    for upper in ["c1", "c2", "c3", "c4"]:
        muscle(f"levator_scapulae_{upper}", "neck", "intermediate", 0.9, t("scapula_superior_angle"), neck_point(upper, "tp"))
    for k, upper in zip([3, 4, 5], ["c4", "c5", "c6"]):
        muscle(f"iliocostalis_cervicis_t{k}_{upper}", "neck", "intermediate", 0.4, thoracic(k, "rib_angle"), neck_point(upper, "tp"))
    # Superficial layer: 26.
    muscle("sternocleidomastoid_sternal_mastoid", "neck", "superficial", 2.0, t("manubrium"), neck_point("skull", "mastoid"))
    muscle("sternocleidomastoid_sternal_occipital", "neck", "superficial", 1.5, t("manubrium"), neck_point("skull", "sup_nuchal_lateral"))
    muscle("sternocleidomastoid_clavicular_mastoid", "neck", "superficial", 1.5, t("clavicle_medial"), neck_point("skull", "mastoid"))
    muscle("sternocleidomastoid_clavicular_occipital", "neck", "superficial", 1.2, t("clavicle_medial"), neck_point("skull", "sup_nuchal_lateral"))
    muscle("cleido_occipitalis", "neck", "superficial", 0.8, ("torso", [0.06, 1.01, 0.06]), neck_point("skull", "sup_nuchal_medial"))
    muscle("trapezius_descending_occipital", "neck", "superficial", 1.2, neck_point("skull", "protuberance"), t("clavicle_lateral"))
    for level in ["c3", "c5", "c7"]:
        muscle(f"trapezius_descending_{level}", "neck", "superficial", 1.2, neck_point(level, "spinous"), t("acromion"))
    for origin in [("t4", thoracic(4, "spinous")), ("t3", thoracic(3, "spinous")), ("t1", thoracic(1, "spinous")), ("c7", neck_point("c7", "spinous"))]:
        muscle(f"splenius_capitis_{origin[0]}", "neck", "superficial", 1.2, origin[1], neck_point("skull", "sup_nuchal_lateral"))
    for origin in [("t4", thoracic(4, "tp")), ("t3", thoracic(3, "tp")), ("t2", thoracic(2, "tp")), ("t1", thoracic(1, "tp")), ("c7", neck_point("c7", "tp"))]:
        muscle(f"semispinalis_capitis_{origin[0]}", "neck", "superficial", 1.3, origin[1], neck_point("skull", "sup_nuchal_medial"))
    for origin in [("t3", thoracic(3, "tp_lateral")), ("t2", thoracic(2, "tp_lateral")), ("c7", neck_point("c7", "tp")), ("c5", neck_point("c5", "tp"))]:
        muscle(f"longissimus_capitis_{origin[0]}", "neck", "superficial", 0.5, origin[1], neck_point("skull", "mastoid"))
    for lower in ["c3", "c4", "c5", "c6"]:
        muscle(f"longus_capitis_{lower}", "neck", "superficial", 0.5, neck_point(lower, "ant_lat"), neck_point("skull", "basiocciput"))


# ---------------------------------------------------------------- arm, 29 per side
def arm():
    ua, fa, ul, hd = "upper_arm", "forearm", "elbow_flexion_link", "hand"  # ul: the ulna frame
    L1, L2 = L_UPPER_ARM, L_FOREARM

    def m(name, strength, *path):
        muscle(name, "arm", "", strength, *path)

    m("deltoid_anterior", 8.0, t("clavicle_lateral"), (ua, [0.03, -0.01, 0.035]), (ua, [0.02, -0.13, 0.01]))
    m("deltoid_middle", 15.0, t("acromion"), (ua, [0.045, -0.02, 0.0]), (ua, [0.022, -0.13, 0.0]))
    m("deltoid_posterior", 6.0, t("scapula_spine"), (ua, [0.03, -0.01, -0.035]), (ua, [0.02, -0.13, -0.008]))
    m("supraspinatus", 5.0, t("supraspinous_fossa"), (ua, [0.01, 0.025, -0.005]), (ua, [0.025, 0.005, 0.005]))
    m("infraspinatus", 9.0, t("infraspinous_fossa"), (ua, [0.02, 0.0, -0.03]), (ua, [0.027, -0.005, -0.008]))
    m("teres_minor", 3.0, t("scapula_lateral_border"), (ua, [0.025, -0.02, -0.02]))
    m("teres_major", 9.0, t("scapula_inferior_angle"), (ua, [0.002, -0.06, 0.012]))
    m("subscapularis", 15.0, t("subscapular_fossa"), (ua, [-0.005, -0.005, 0.03]), (ua, [0.008, -0.015, 0.022]))
    m("pectoralis_major_clavicular", 6.0, t("clavicle_medial"), (ua, [0.02, -0.05, 0.018]))
    m("pectoralis_major_sternal", 10.0, t("sternum"), (ua, [0.018, -0.06, 0.018]))
    m("latissimus_dorsi", 12.0, t("thoracolumbar"), t("scapula_inferior_angle"), (ua, [0.008, -0.05, 0.016]))
    m("coracobrachialis", 2.0, t("coracoid"), (ua, [-0.012, -0.14, 0.008]))
    m("biceps_long_head", 3.0, t("supraglenoid"), (ua, [0.015, -0.03, 0.022]), (ua, [0.0, -L1 + 0.04, 0.03]), (fa, [-0.006, -0.035, 0.004]))
    m("biceps_short_head", 3.0, t("coracoid"), (ua, [-0.005, -0.08, 0.03]), (ua, [0.0, -L1 + 0.04, 0.03]), (fa, [-0.006, -0.035, 0.004]))
    m("triceps_long_head", 6.0, t("infraglenoid"), (ua, [-0.005, -L1 + 0.05, -0.03]), (ul, [0.0, 0.02, -0.028]))
    m("triceps_lateral_head", 6.0, (ua, [0.015, -0.08, -0.015]), (ua, [0.0, -L1 + 0.05, -0.03]), (ul, [0.0, 0.02, -0.028]))
    m("triceps_medial_head", 6.0, (ua, [-0.005, -0.16, -0.015]), (ua, [0.0, -L1 + 0.05, -0.028]), (ul, [0.0, 0.02, -0.028]))
    m("brachialis", 7.0, (ua, [0.0, -0.17, 0.015]), (ua, [0.0, -L1 + 0.02, 0.03]), (ul, [0.0, -0.03, 0.012]))
    m("brachioradialis", 2.0, (ua, [0.025, -L1 + 0.07, 0.005]), (fa, [0.03, -0.1, 0.015]), (fa, [0.024, -L2 + 0.012, 0.005]))
    m("anconeus", 1.5, (ua, [0.03, -L1 + 0.01, -0.008]), (ul, [0.01, -0.04, -0.016]))
    m("pronator_teres", 4.0, (ua, [-0.035, -L1 + 0.01, 0.005]), (fa, [0.0, -0.07, 0.02]), (fa, [0.022, -0.12, 0.004]))
    m("pronator_quadratus", 3.0, (ul, [-0.015, -L2 + 0.04, 0.006]), (fa, [0.0, -L2 + 0.035, 0.016]), (fa, [0.022, -L2 + 0.04, 0.006]))
    m("supinator", 3.0, (ul, [0.008, -0.03, -0.014]), (fa, [0.02, -0.035, -0.01]), (fa, [0.02, -0.055, 0.012]))
    m("flexor_carpi_radialis", 2.5, (ua, [-0.035, -L1 + 0.005, 0.003]), (fa, [0.012, -L2 + 0.015, 0.013]), (hd, [0.015, -0.02, 0.01]))
    m("flexor_carpi_ulnaris", 3.5, (ua, [-0.036, -L1 + 0.005, -0.002]), (ul, [-0.016, -L2 + 0.015, 0.01]), (hd, [-0.02, -0.01, 0.012]))
    m("palmaris_longus", 1.0, (ua, [-0.035, -L1 + 0.006, 0.006]), (fa, [0.0, -L2 + 0.012, 0.016]), (hd, [0.0, -0.04, 0.015]))
    m("extensor_carpi_radialis_longus", 2.5, (ua, [0.028, -L1 + 0.05, 0.0]), (fa, [0.02, -L2 + 0.015, -0.012]), (hd, [0.015, -0.02, -0.01]))
    m("extensor_carpi_radialis_brevis", 2.5, (ua, [0.03, -L1 + 0.008, 0.004]), (fa, [0.01, -L2 + 0.015, -0.014]), (hd, [0.0, -0.02, -0.012]))
    m("extensor_carpi_ulnaris", 2.5, (ua, [0.031, -L1 + 0.007, -0.004]), (ul, [-0.012, -L2 + 0.015, -0.012]), (hd, [-0.025, -0.02, -0.008]))


# ---------------------------------------------------------------- leg, 39 per side
def leg():
    th, sh, ft = "thigh", "shank", "foot"
    LT, LS = L_THIGH, L_SHANK

    def m(name, strength, *path):
        muscle(name, "leg", "", strength, *path)

    m("gluteus_maximus_superior", 15.0, t("iliac_crest_posterior"), t("gluteal_via"), (th, [0.03, -0.08, -0.02]))
    m("gluteus_maximus_inferior", 15.0, t("sacrum_low"), ("torso", [0.1, 0.47, -0.07]), (th, [0.025, -0.11, -0.02]))
    m("gluteus_medius_anterior", 12.0, t("iliac_crest"), (th, [0.05, -0.015, 0.0]))
    m("gluteus_medius_posterior", 12.0, ("torso", [0.12, 0.64, -0.05]), (th, [0.048, -0.01, -0.012]))
    m("gluteus_minimus", 8.0, ("torso", [0.13, 0.6, 0.02]), (th, [0.05, -0.02, 0.01]))
    m("iliacus", 9.0, t("iliac_fossa"), t("iliopectineal"), (th, [-0.005, -0.055, 0.0]))
    m("psoas_major", 8.0, t("lumbar"), t("iliopectineal"), (th, [-0.01, -0.06, -0.005]))
    m("tensor_fasciae_latae", 2.5, t("asis"), (th, [0.06, -0.1, 0.01]), (th, [0.045, -LT + 0.01, 0.01]), (sh, [0.035, -0.03, 0.02]))
    m("sartorius", 2.0, t("asis"), (th, [-0.03, -LT + 0.02, -0.015]), (sh, [-0.03, -0.06, 0.02]))
    m("gracilis", 2.0, t("pubic_ramus"), (th, [-0.045, -LT + 0.04, -0.01]), (sh, [-0.03, -0.07, 0.015]))
    m("adductor_longus", 6.0, t("pubic_body"), (th, [-0.005, -0.2, -0.018]))
    m("adductor_brevis", 5.0, t("pubic_ramus"), (th, [0.0, -0.11, -0.018]))
    m("adductor_magnus_anterior", 10.0, t("ischial_ramus"), (th, [0.0, -0.2, -0.02]))
    m("adductor_magnus_posterior", 10.0, t("ischial_tuberosity"), (th, [-0.035, -LT + 0.04, -0.005]))
    m("pectineus", 2.5, t("pubic_crest"), (th, [-0.005, -0.08, -0.01]))
    m("piriformis", 3.0, t("sacrum_anterior"), t("sciatic_notch"), (th, [0.045, 0.0, -0.015]))
    m("obturator_internus", 3.0, t("obturator_internal"), ("torso", [0.07, 0.47, -0.05]), (th, [0.043, -0.005, -0.02]))
    m("obturator_externus", 3.0, t("obturator"), (th, [0.035, -0.03, -0.02]))
    m("quadratus_femoris", 3.0, t("ischial_tuberosity"), (th, [0.035, -0.04, -0.025]))
    # The quadriceps reach the tibial tuberosity over the patella, modelled as a via point fixed
    # in the shank frame in front of the knee (it follows the tibia through the patellar tendon).
    patella, tuberosity = (sh, [0.0, 0.02, 0.05]), (sh, [0.0, -0.06, 0.035])
    m("rectus_femoris", 13.0, t("aiis"), (th, [0.0, -LT + 0.08, 0.045]), patella, tuberosity)
    m("vastus_lateralis", 30.0, (th, [0.03, -0.06, 0.0]), (th, [0.015, -LT + 0.08, 0.04]), patella, tuberosity)
    m("vastus_medialis", 20.0, (th, [-0.02, -0.14, 0.01]), (th, [-0.015, -LT + 0.08, 0.04]), patella, tuberosity)
    m("vastus_intermedius", 17.0, (th, [0.0, -0.1, 0.02]), (th, [0.0, -LT + 0.08, 0.04]), patella, tuberosity)
    m("biceps_femoris_long_head", 11.0, t("ischial_tuberosity"), (th, [0.02, -LT + 0.04, -0.035]), (sh, [0.035, -0.04, -0.01]))
    m("biceps_femoris_short_head", 5.0, (th, [0.0, -0.22, -0.02]), (th, [0.02, -LT + 0.04, -0.035]), (sh, [0.035, -0.04, -0.01]))
    m("semitendinosus", 4.0, t("ischial_tuberosity"), (th, [-0.025, -LT + 0.04, -0.035]), (sh, [-0.03, -0.065, 0.015]))
    m("semimembranosus", 18.0, t("ischial_tuberosity"), (th, [-0.02, -LT + 0.04, -0.035]), (sh, [-0.025, -0.035, -0.028]))
    m("gastrocnemius_medial", 20.0, (th, [-0.025, -LT + 0.02, -0.025]), (sh, [-0.015, -0.1, -0.04]), (ft, [0.0, -0.05, -0.06]))
    m("gastrocnemius_lateral", 10.0, (th, [0.025, -LT + 0.02, -0.025]), (sh, [0.015, -0.1, -0.04]), (ft, [0.0, -0.05, -0.06]))
    m("soleus", 50.0, (sh, [0.005, -0.1, -0.02]), (sh, [0.0, -LS + 0.05, -0.035]), (ft, [0.0, -0.05, -0.06]))
    m("tibialis_anterior", 10.0, (sh, [0.02, -0.08, 0.02]), (sh, [0.0, -LS + 0.03, 0.035]), (ft, [-0.025, -0.045, 0.07]))
    m("tibialis_posterior", 14.0, (sh, [0.0, -0.12, -0.012]), (sh, [-0.02, -LS + 0.01, -0.02]), (ft, [-0.03, -0.05, 0.03]))
    m("peroneus_longus", 10.0, (sh, [0.035, -0.15, -0.005]), (sh, [0.03, -LS + 0.0, -0.022]), (ft, [0.03, -0.07, 0.03]), (ft, [-0.02, -0.07, 0.08]))
    m("peroneus_brevis", 5.0, (sh, [0.035, -0.28, 0.0]), (sh, [0.03, -LS + 0.0, -0.02]), (ft, [0.035, -0.065, 0.09]))
    m("peroneus_tertius", 2.0, (sh, [0.025, -0.3, 0.015]), (sh, [0.015, -LS + 0.03, 0.035]), (ft, [0.03, -0.05, 0.1]))
    m("extensor_digitorum_longus", 5.0, (sh, [0.03, -0.1, 0.02]), (sh, [0.01, -LS + 0.03, 0.035]), (ft, [0.01, -0.06, 0.18]))
    m("extensor_hallucis_longus", 3.0, (sh, [0.02, -0.22, 0.015]), (sh, [0.0, -LS + 0.03, 0.037]), (ft, [-0.025, -0.06, 0.19]))
    m("flexor_digitorum_longus", 4.0, (sh, [-0.01, -0.18, -0.02]), (sh, [-0.02, -LS + 0.012, -0.022]), (ft, [0.01, -0.075, 0.17]))
    m("flexor_hallucis_longus", 7.0, (sh, [0.025, -0.25, -0.02]), (sh, [-0.015, -LS + 0.008, -0.025]), (ft, [-0.025, -0.075, 0.18]))


def sided(entries, side):
    """The muscles of `entries` for one side: names prefixed, body names prefixed, x mirrored."""
    sign = 1.0 if side == "left" else -1.0
    out = []
    for e in entries:
        path = []
        for body, p in e["path"]:
            if body not in ("torso",) and body not in NECK_LEVELS:
                body = f"{side}_{body}"
            path.append({"body": body, "point": [round(sign * p[0], 6), round(p[1], 6), round(p[2], 6)]})
        group = e["group"] if e["group"] == "neck" else f"{side}_{e['group']}"
        item = {"name": f"{side}_{e['name']}", "group": group, "strength": e["strength"], "path": path}
        if e["layer"]:
            item["layer"] = e["layer"]
        out.append(item)
    return out


def main():
    neck()
    n_neck = len(MUSCLES)
    arm()
    n_arm = len(MUSCLES) - n_neck
    leg()
    n_leg = len(MUSCLES) - n_neck - n_arm
    assert (n_neck, n_arm, n_leg) == (108, 29, 39), (n_neck, n_arm, n_leg)
    names = [m["name"] for m in MUSCLES]
    assert len(set(names)) == len(names), "duplicate names"
    neck_m, arm_m, leg_m = MUSCLES[:n_neck], MUSCLES[n_neck:n_neck + n_arm], MUSCLES[n_neck + n_arm:]
    muscles = sided(neck_m, "left") + sided(neck_m, "right") + sided(arm_m, "left") + sided(arm_m, "right") + sided(leg_m, "left") + sided(leg_m, "right")
    doc = {
        "format": "homunculus-muscles",
        "version": 1,
        "description": "Default muscle set of the Homunculus seated human: 216 neck, 29 per arm, 39 per leg. "
        "Points in body frames (m); 'torso' is world-fixed. Strength = PCSA (cm^2). Generated by generate_muscles.py.",
        "muscles": muscles,
    }
    out = Path(__file__).with_name("muscles.json")
    out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {len(muscles)} muscles to {out}")


if __name__ == "__main__":
    main()
