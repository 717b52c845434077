"""The committed model card and its records (public/models): the card is exactly what
training/training/card.py writes from the committed manifest and closed-loop records, no record
is stale (each, the test seeds' and every ablation's too, was measured on this manifest and on
these sources, as scripts/closed_loop_sources.json defines them), and each record's cannon
counts agree with its own shot records, seed by seed. The sources'
hash is computed the same by the eval's side (scripts/closed_loop_sources.mjs) and the card's
(card.sources_sha256), and changes when a file of the set changes and only then.

When this fails after a change to the closed loop's sources or the networks, measure again and
regenerate (docs/evaluation.md, "Records and the model card")."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from training.card import (CARD, CLOSED_LOOP_FILES, SOURCES_FILE, closed_loop_status, load_closed_loop, load_seed_records,
                           model_card, seed_record_status, sources_sha256, tree_state)
from training.card_protocol import EYE_FILES, EYE_MOTION, TEST_FILES, load_test_records, seeds_record_status

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "public" / "models"
REGENERATE = "measure again and regenerate the card (docs/evaluation.md, \"Records and the model card\")"


def node_sources_hash(repo: Path):
    """The eval's sources hash of `repo` (scripts/closed_loop_sources.mjs), or None."""
    node = shutil.which("node")
    if node is None:
        if os.environ.get("CI"):
            pytest.fail("node is not on PATH: the eval's side of the sources hash cannot be checked")
        pytest.skip("node is not on PATH")
    module = (REPO / "scripts" / "closed_loop_sources.mjs").as_uri()
    script = f"import({json.dumps(module)}).then((m) => process.stdout.write(JSON.stringify(m.sourcesHash(process.argv[1]))))"
    r = subprocess.run([node, "--input-type=module", "-e", script, str(repo)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def test_the_committed_card_is_what_the_generator_writes_from_the_committed_records():
    manifest = json.loads((MODELS / "manifest.json").read_text())
    expected = model_card(manifest, MODELS)
    committed = (MODELS / CARD).read_text()
    assert committed == expected, f"public/models/{CARD} differs from what card.py writes from the committed records: regenerate it"


def test_no_committed_record_is_stale():
    tree = tree_state(MODELS)
    assert tree["sources"] is not None, "the tree's sources cannot be hashed (git ls-files failed)"
    records = load_closed_loop(MODELS)
    for controller, name in CLOSED_LOOP_FILES.items():
        why = closed_loop_status(controller, records[controller], tree)
        assert why is None, f"{name}: {why}; {REGENERATE}"
    seeds = load_seed_records(MODELS)
    assert seeds, "no closed_loop_dnn_seed{N}.json committed"
    taken = {records["dnn"]["seed"]}
    for name, record in seeds:
        why = seed_record_status(name, record, tree, taken)
        assert why is None, f"{name}: {why}; {REGENERATE}"
        taken.add(record["seed"])
    dev_seeds = {records["dnn"]["seed"], records["oracle"]["seed"], *(r["seed"] for _, r in seeds)}
    test = load_test_records(MODELS)
    reference = test["dnn"]
    for controller, name in TEST_FILES.items():
        why = seeds_record_status(controller, test[controller], tree, name, dev_seeds, reference)
        assert why is None, f"{name}: {why}; {REGENERATE}"
    ablations = dict(test["ablations"])
    assert "all" in ablations, "no closed_loop_test_dnn_ablate_all.json committed"
    for name in [*ablations["all"]["ablate"], "all"]:
        file = f"closed_loop_test_dnn_ablate_{name}.json"
        assert name in ablations, f"{file} is not committed"
        ablate = ablations["all"]["ablate"] if name == "all" else [name]
        why = seeds_record_status("dnn", ablations[name], tree, file, dev_seeds, reference, ablate)
        assert why is None, f"{file}: {why}; {REGENERATE}"
    for controller, name in EYE_FILES.items():
        why = seeds_record_status(controller, test["eye"][controller], tree, name, dev_seeds, reference, (), EYE_MOTION)
        assert why is None, f"{name}: {why}; {REGENERATE}"
    card = (MODELS / CARD).read_text()
    assert "stale" not in card and "left out" not in card and "not measured yet" not in card


def each_seed_result():
    """(file name, one seed's `--scenario all` result, whether it has the passive run) of every committed record."""
    for name, record in [(CLOSED_LOOP_FILES[c], r) for c, r in load_closed_loop(MODELS).items()] + load_seed_records(MODELS):
        yield name, record, True
    test = load_test_records(MODELS)
    for controller, name in TEST_FILES.items():
        for result in test[controller]["per_seed"]:
            yield f"{name} seed {result['seed']}", result, True
    for ablation, record in test["ablations"]:
        for result in record["per_seed"]:
            yield f"closed_loop_test_dnn_ablate_{ablation}.json seed {result['seed']}", result, False


def test_each_records_cannon_counts_agree_with_its_shot_records():
    for name, record, with_passive in each_seed_result():
        cannon = record["scenarios"]["cannon"]
        shots = cannon["shot_records"]
        assert len(shots) == cannon["shots"], name
        strict = [s for s in shots if s["outcome"] == "deflected"]
        assert len(strict) == cannon["deflected"] == sum(cannon["by_limb"].values()), name
        assert sum(s["lenient_limb"] is not None for s in shots) == cannon["lenient"]["deflected"], name
        for s in strict:  # the strict rule, from the shot's own fields
            assert s["first_touch"]["segment"] in cannon["rule"]["distal_segments"] and s["core_after"] is None, (name, s)
            assert s["limb"] == s["lenient_limb"] == s["first_touch"]["part"], (name, s)
        assert record["pass"]["cannon"] == (cannon["rate"] >= record["targets"]["cannon"]["rate"]), name
        if not with_passive:  # an ablation: the passive body is the shipped cycle's record's
            assert cannon["passive"] is None and record["scenarios"]["reach"]["passive"] is None, name
            continue
        passive = cannon["passive"]
        assert passive["controller"] == "none" and passive["shots"] == cannon["shots"], name
        assert cannon["lift"] == pytest.approx(cannon["rate"] - passive["rate"], abs=1e-12), name
        assert cannon["lenient"]["lift"] == pytest.approx(cannon["lenient"]["rate"] - passive["lenient"]["rate"], abs=1e-12), name
        reach = record["scenarios"]["reach"]
        assert reach["passive"]["trials"] == reach["trials"], name
        assert reach["lift"] == pytest.approx(reach["rate"] - reach["passive"]["rate"], abs=1e-12), name


def test_the_sources_hash_is_the_evals_and_follows_the_file_set(tmp_path):
    assert node_sources_hash(REPO)["sha256"] == sources_sha256(REPO)
    # A small checkout: the set is src/ and one file; what lies outside it does not count.
    (tmp_path / "scripts").mkdir()
    (tmp_path / SOURCES_FILE).write_text(json.dumps({"pathspecs": ["src", "top.txt"]}))
    (tmp_path / "src").mkdir()
    (tmp_path / "src" / "b.rs").write_text("fn b() {}\n")
    (tmp_path / "src" / "a é.rs").write_text("fn a() {}\n")
    (tmp_path / "top.txt").write_text("top\n")
    (tmp_path / "other.txt").write_text("other\n")
    (tmp_path / ".gitignore").write_text("*.o\n")
    git = lambda *a: subprocess.run(["git", *a], cwd=tmp_path, check=True, capture_output=True)  # noqa: E731
    git("init", "-q")
    git("add", "-A")
    first = sources_sha256(tmp_path)
    assert node_sources_hash(tmp_path) == {"sha256": first, "files": 3, "pathspecs_file": SOURCES_FILE}
    (tmp_path / "other.txt").write_text("changed\n")
    (tmp_path / "src" / "build.o").write_text("ignored\n")
    assert sources_sha256(tmp_path) == first
    (tmp_path / "src" / "b.rs").write_text("fn b() { 1; }\n")
    changed = sources_sha256(tmp_path)
    assert changed != first and node_sources_hash(tmp_path)["sha256"] == changed
    (tmp_path / "src" / "b.rs").write_text("fn b() {}\n")
    assert sources_sha256(tmp_path) == first
    (tmp_path / "src" / "new.rs").write_text("fn n() {}\n")  # untracked, not ignored: counts
    assert sources_sha256(tmp_path) not in (first, changed)
    assert node_sources_hash(tmp_path)["files"] == 4
    (tmp_path / SOURCES_FILE).write_text(json.dumps({"pathspecs": []}))
    with pytest.raises(ValueError, match="'pathspecs' must be a non-empty list of paths, got \\[\\]"):
        sources_sha256(tmp_path)
