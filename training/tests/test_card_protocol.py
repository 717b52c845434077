"""The model card's test-seed part (training/card_protocol.py), from fake `--seeds` records: the
headline in the card's first lines is the strict rule pooled over the test seeds with the passive
body beside it; the table pools each scenario with its 95 % Wilson interval and the seeds' range;
the ablation table has the shipped cycle's row, a row per ablation record with its difference
from it, and a row saying what to run for a stage the `all` record switches off without a record
of its own; and a test record is refused, with the reason, when its seeds include a development
seed, when its seeds or counts are not the DNN test record's, or when its ablations are not the
ones its name says."""

import copy
import json

import pytest

from training.card import write_model_card
from training.card_protocol import EYE_FILES, TEST_FILES, wilson

from test_card import SCENARIOS, fake_record, models, write_records  # noqa: F401  (models: the fixture)

EVERYTHING = {s: True for s in SCENARIOS}
ABLATE_ALL = ["consensus", "fit", "neck-lead"]


def per_seed_result(controller: str, seed: int, sha, deflected: int, passed=EVERYTHING) -> dict:
    """One seed's `--scenario all` result (fake_record's figures, `deflected` of its 100 cannon shots by the strict rule)."""
    r = copy.deepcopy(fake_record(controller, passed, sha))
    r["seed"] = seed
    cannon = r["scenarios"]["cannon"]
    cannon["deflected"], cannon["rate"] = deflected, deflected / 100
    return {k: r[k] for k in ("scenario", "controller", "seed", "trials", "pass", "targets", "compute_per_control_tick", "scenarios",
                              "wall_s", "cpu_s")}


def seeds_record(controller: str, sha, seeds=(101, 102), deflected=(40, 60), ablate=(), neck=None, eye=None) -> dict:
    base = fake_record(controller, EVERYTHING, sha)
    per_seed = [per_seed_result(controller, s, sha, d) for s, d in zip(seeds, deflected)]
    if neck is not None:
        for r in per_seed:
            r["scenarios"]["neck"]["rms_deg_mean"] = neck
    record = {k: base[k] for k in ("format", "date", "git", "node", "sources", "models")}
    record.update(command=f"npm run eval -- --scenario all --seeds {','.join(map(str, seeds))} --controller {controller}",
                  scenario="all", controller=controller, seeds=list(seeds), per_seed=per_seed, limb_perception="nets",
                  ablate=list(ablate), wall_s=99.0, cpu_s=98.0)
    if ablate:
        record["ablations"] = {n: {"stage": f"the {n} stage", "instead": f"no {n}", "options": {}} for n in ablate}
    if eye is not None:
        record["options"] = {"eye": eye, "visual_latency_ms": 0}
    return record


def write(out, name, record):
    (out / name).write_text(json.dumps(record))


def test_wilson_interval():
    lo, hi = wilson(50, 100)
    assert lo == pytest.approx(0.4038, abs=1e-4) and hi == pytest.approx(0.5962, abs=1e-4)
    assert wilson(0, 10)[0] == 0.0 and wilson(10, 10)[1] == pytest.approx(1.0)


def test_the_headline_is_the_strict_rule_pooled_over_the_test_seeds(models):
    out, manifest, sha = models
    write_records(out, sha, EVERYTHING)
    card = write_model_card(manifest, out).read_text()
    assert "Their figures on the test seeds are not measured yet" in card
    assert "not measured yet — run: `npm run eval:records -- --only test_dnn`" in card
    write(out, TEST_FILES["dnn"], seeds_record("dnn", sha))
    write(out, TEST_FILES["oracle"], seeds_record("oracle", None, deflected=(70, 90)))
    card = write_model_card(manifest, out).read_text()
    first = card.split("| # | network |")[0]
    # 40 + 60 of 200 by the strict rule, the lenient 90 + 90, the passive 21 + 21 of the same shots.
    assert ("**On the test seeds 101, 102**, never used for tuning, they pass **3 of 4** targets pooled (not cannon) and "
            "deflect **50 % (100/200)** of the cannon's shots by the strict rule (90 % (180/200) by the lenient one); "
            "the passive body 21 % (42/200) of the same shots (38 % (76/200) lenient).") in first
    assert first.index("On the test seeds") < first.index("On the development seeds")
    section = card.split("## Closed loop on the test seeds 101, 102")[1].split("### Ablations")[0]
    cannon = next(line for line in section.splitlines() if line.startswith("| cannon |"))
    assert "| 50 % (100/200; 95 % 43 %–57 %; seeds 40 %–60 %) strict; lenient 90 % (180/200) — **FAIL** |" in cannon
    assert cannon.endswith("| 80 % (160/200; 95 % 74 %–85 %; seeds 70 %–90 %) strict; lenient 90 % (180/200) — **pass** |")
    assert "On the test seeds the DNN passes 3 of 4 targets; it fails cannon. The oracle passes 4 of 4." in section
    assert "| DNN (config `full`) | cannon | strict | 50 % (100/200) | 21 % (42/200) | +29 points |" in section
    assert "The **test seeds** (101, 102)" in card and "development seeds** (1: " in card


def test_the_ablation_table_has_a_row_per_stage_with_its_difference_from_the_shipped_cycle(models):
    out, manifest, sha = models
    write_records(out, sha, EVERYTHING)
    write(out, TEST_FILES["dnn"], seeds_record("dnn", sha))
    write(out, "closed_loop_test_dnn_ablate_fit.json", seeds_record("dnn", sha, deflected=(20, 30), ablate=["fit"], neck=2.0))
    write(out, "closed_loop_test_dnn_ablate_consensus.json", seeds_record("dnn", sha, ablate=["fit"]))  # measured with another ablation
    write(out, "closed_loop_test_dnn_ablate_all.json", seeds_record("dnn", sha, deflected=(10, 10), ablate=ABLATE_ALL))
    card = write_model_card(manifest, out).read_text()
    table = card.split("### Ablations on the test seeds")[1].split("## Development seeds")[0]
    rows = [line for line in table.splitlines() if line.startswith("| ") and not line.startswith("| cycle")]
    assert rows[0] == "| shipped cycle | nothing | 50 % (100/200) | 90 % (180/200) | 95 % (38/40) | 1.40° | 97 % (194/200) |"
    assert rows[1].startswith("| `consensus` | measured with the ablations fit, not consensus (`--ablate`) — run: "
                              "`npm run eval:records -- --only test_dnn_ablate_consensus`")
    assert rows[2] == ("| `fit` off | the fit stage → no fit | 25 % (50/200) (−25 points) | 90 % (180/200) (+0 points) | "
                       "95 % (38/40) (+0 points) | 2.00° (+0.60°) | 97 % (194/200) (+0 points) |")
    assert rows[3].startswith("| `neck-lead` | not measured yet — run: `npm run eval:records -- --only test_dnn_ablate_neck-lead`")
    assert rows[4].startswith("| `all` off (the thesis's loop) | every stage above | 10 % (20/200) (−40 points) |")


def test_a_test_record_on_development_seeds_or_other_counts_is_refused(models):
    out, manifest, sha = models
    write_records(out, sha, EVERYTHING)
    write(out, TEST_FILES["dnn"], seeds_record("dnn", sha, seeds=(1, 101)))
    card = write_model_card(manifest, out).read_text()
    assert "its seeds include the development seed 1: not a test set" in card
    assert "Their figures on the test seeds are not measured yet" in card
    write(out, TEST_FILES["dnn"], seeds_record("dnn", sha))
    write(out, TEST_FILES["oracle"], seeds_record("oracle", None, seeds=(101, 103)))
    card = write_model_card(manifest, out).read_text()
    assert "measured on other seeds or trial counts ([101, 103]" in card
    stale = seeds_record("dnn", sha)
    stale["sources"] = {**stale["sources"], "sha256": "f" * 64}
    write(out, TEST_FILES["dnn"], stale)
    card = write_model_card(manifest, out).read_text()
    assert "- DNN (config `full`): stale: measured on other sources" in card


def test_the_main_sequence_eye_rows_stand_beside_the_thesis_eye_and_a_record_of_another_eye_is_refused(models):
    out, manifest, sha = models
    write_records(out, sha, EVERYTHING)
    write(out, TEST_FILES["dnn"], seeds_record("dnn", sha))
    write(out, EYE_FILES["dnn"], seeds_record("dnn", sha, deflected=(30, 40), eye="main_sequence"))
    write(out, EYE_FILES["oracle"], seeds_record("oracle", None, eye="thesis"))  # measured with the thesis's eye
    card = write_model_card(manifest, out).read_text()
    table = card.split("### With the main-sequence eye")[1].split("## ")[0]
    rows = [line for line in table.splitlines() if line.startswith("| ") and not line.startswith("| controller")]
    assert rows[0].startswith("| DNN (config `full`) | 35 % (70/200) (−15 points) | 90 % (180/200) (+0 points) |"), rows[0]
    assert rows[1].startswith("| oracle (IK / ID / QP) | measured with the eye motion 'thesis', not 'main_sequence' (`--eye`) — run: "
                              "`npm run eval:records -- --only test_oracle_eye_main_sequence`"), rows[1]
    # A record with the main-sequence eye does not stand for the shipped (thesis-eye) cycle.
    write(out, TEST_FILES["dnn"], seeds_record("dnn", sha, eye="main_sequence"))
    card = write_model_card(manifest, out).read_text()
    assert "measured with the eye motion 'main_sequence', not 'thesis' (`--eye`)" in card


def test_the_paired_standard_error_of_an_ablations_difference():
    from training.card_protocol import paired_se

    def seeds(outcomes):
        return [{"seed": s, "scenarios": {"cannon": {"shot_records": [{"outcome": o} for o in os]}}} for s, os in outcomes.items()]
    shipped = seeds({101: ["deflected", "deflected", "untouched", "core_first"], 102: ["deflected", "untouched", "untouched", "deflected"]})
    ablated = seeds({101: ["deflected", "untouched", "untouched", "deflected"], 102: ["untouched", "untouched", "untouched", "deflected"]})
    # Differences per shot: 0, −1, 0, +1, −1, 0, 0, 0 → mean −1/8, sample variance (3 − 8/64)/7.
    d = [0, -1, 0, 1, -1, 0, 0, 0]
    mean = sum(d) / 8
    expected = (sum((x - mean) ** 2 for x in d) / 7 / 8) ** 0.5
    assert paired_se(ablated, shipped) == pytest.approx(expected)
    assert paired_se(ablated, shipped[::-1]) is None  # seeds not matched
    assert paired_se(seeds({101: []}), seeds({101: []})) is None
