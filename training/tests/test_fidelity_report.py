"""The committed fidelity report (docs/fidelity/): every record the report reads is there, fresh
(measured on these sources and, for the DNN, these networks, as the card's records must be) and
with the eye motion and latency its name says, and figures.md is exactly what
scripts/fidelity_report.py writes from them. When this fails after a change to the closed loop's
sources, measure again: `npm run eval:records` (docs/evaluation.md)."""

import json
import subprocess
import sys
from pathlib import Path

from training.card_records import manifest_sha256, sources_sha256

REPO = Path(__file__).resolve().parents[2]
FIDELITY = REPO / "docs" / "fidelity"
sys.path.insert(0, str(REPO / "scripts"))
import fidelity_report  # noqa: E402


def test_every_fidelity_record_is_there_fresh_and_measured_as_its_name_says():
    sources = sources_sha256(REPO)
    manifest = manifest_sha256(REPO / "public" / "models")
    for stem, label in fidelity_report.RECORDS:
        path = FIDELITY / f"{stem}.json"
        assert path.exists(), f"{path.name} is not committed: npm run eval:records -- --only {stem}"
        record = json.loads(path.read_text())
        assert record["scenario"] == "fidelity" and record["controller"] in stem, f"{path.name}: {record['scenario']}, {record['controller']}"
        eye = "main_sequence" if "main_sequence" in stem else "thesis"
        assert record["eye_motion"] == eye, f"{path.name}: measured with the eye {record['eye_motion']!r}"
        latency = 0.1 if "latency100" in stem else 0
        assert record["visual_latency_s"] == latency, f"{path.name}: measured with a latency of {record['visual_latency_s']} s"
        assert not record["sources"]["changed_during_run"], f"{path.name}: its sources changed during the run"
        assert record["sources"]["sha256"] == sources, f"{path.name}: stale, measured on other sources: npm run eval:records"
        if record["controller"] == "dnn":
            assert record["models"]["manifest_sha256"] == manifest, f"{path.name}: measured on other networks"


def test_figures_md_is_what_the_report_writes_from_the_records():
    r = subprocess.run([sys.executable, str(REPO / "scripts" / "fidelity_report.py"), "--check"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_a_figure_outside_its_human_range_is_marked_so():
    record = json.loads((FIDELITY / "fidelity_oracle_thesis.json").read_text())
    figures = fidelity_report.figures(record)
    # The thesis's eye: every saccade at 900°/s, above the human main sequence near 20°.
    value, human, within = figures["peak20"]
    assert value.startswith("900°/s") and within is False, (value, human, within)
