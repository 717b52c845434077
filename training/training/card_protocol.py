"""The model card's test-seed sections (card.py): the seed protocol, the headline on the test
seeds and the ablation table, from the `--seeds` records `npm run eval:records` writes
(scripts/eval_records.mjs):

    closed_loop_test_dnn.json               npm run eval -- --scenario all --seeds test --shots … --controller dnn
    closed_loop_test_oracle.json            … --controller oracle
    closed_loop_test_dnn_ablate_NAME.json   … --controller dnn --ablate NAME (NAME: a stage, or all)
    closed_loop_test_CONTROLLER_eye_main_sequence.json   … --controller CONTROLLER --eye main_sequence

Each holds `seeds` and `per_seed`, one `--scenario all` result per seed; the card pools them
(the counts summed, the neck the mean of the seeds' RMS) with a 95 % Wilson interval and the
seeds' spread. The test seeds are the records' own; the card checks that none of them is a
development seed (the seeds of closed_loop_dnn.json and closed_loop_dnn_seed{N}.json), that every
test record has the DNN record's seeds and trial counts, and that each ablation record was measured
with exactly the ablation its name says. The stages an ablation switches off and what runs instead
are the record's own words (web/src/eval/ablations.ts wrote them), so the card keeps no copy.
"""

import json
import math
import re
from pathlib import Path

from .card_format import COUNTED, PASSIVE, _lift, _pct, _pooled, _share, _verdict, passive_table, target_text
from .card_records import SCENARIOS, closed_loop_status

TEST_FILES = {"dnn": "closed_loop_test_dnn.json", "oracle": "closed_loop_test_oracle.json"}
# The same runs with the main-sequence eye (`--eye main_sequence`; docs/fidelity.md).
EYE_FILES = {"dnn": "closed_loop_test_dnn_eye_main_sequence.json", "oracle": "closed_loop_test_oracle_eye_main_sequence.json"}
EYE_MOTION = "main_sequence"
ABLATION_FILE = re.compile(r"closed_loop_test_dnn_ablate_([a-z][a-z-]*)\.json")
# `--ablate all`: every stage together, the last row of the table.
ABLATE_ALL = "all"
RECORDS_COMMAND = "npm run eval:records"


def load_test_records(out_dir: Path) -> dict:
    """{"dnn": record or None, "oracle": record or None, "ablations": [(name, record)]} from out_dir,
    the ablations by name with `all` last."""
    out = {c: (json.loads(p.read_text()) if (p := Path(out_dir) / f).exists() else None) for c, f in TEST_FILES.items()}
    found = [(m.group(1), p) for p in Path(out_dir).glob("closed_loop_test_dnn_ablate_*.json") if (m := ABLATION_FILE.fullmatch(p.name))]
    out["ablations"] = [(n, json.loads(p.read_text())) for n, p in sorted(found, key=lambda f: (f[0] == ABLATE_ALL, f[0]))]
    out["eye"] = {c: (json.loads(p.read_text()) if (p := Path(out_dir) / f).exists() else None) for c, f in EYE_FILES.items()}
    return out


def _ablate_of(name: str, reference_all) -> list:
    """The `--ablate` list an ablation record named `name` must carry: [name], or for `all` the list of
    the `all` record itself (every stage the eval knows)."""
    if name != ABLATE_ALL:
        return [name]
    return list((reference_all or {}).get("ablate") or [])


def seeds_record_status(controller: str, record, tree: dict, name: str, dev_seeds: set, reference=None, ablate=(), eye="thesis"):
    """Why a test-seed record cannot be used (None: it can): closed_loop_status, then a `--seeds` record
    whose seeds are not development seeds and, beside `reference` (the DNN's test record), its seeds and
    counts."""
    why = closed_loop_status(controller, record, tree, name, ablate, eye)
    if why is not None:
        return why
    seeds, per_seed = record.get("seeds"), record.get("per_seed")
    if not (isinstance(seeds, list) and seeds and isinstance(per_seed, list) and [r.get("seed") for r in per_seed] == seeds
            and all(r.get("scenario") == "all" for r in per_seed)):
        return f"{name} is not a `--scenario all --seeds …` record with one result per seed"
    tuned = sorted(set(seeds) & dev_seeds)
    if tuned:
        return f"its seeds include the development seed{'s' if len(tuned) > 1 else ''} {', '.join(map(str, tuned))}: not a test set"
    if reference is not None and record is not reference:
        if seeds != reference["seeds"] or record["per_seed"][0]["trials"] != reference["per_seed"][0]["trials"]:
            return (f"measured on other seeds or trial counts ({seeds}, {record['per_seed'][0]['trials']}) than "
                    f"{TEST_FILES['dnn']} ({reference['seeds']}, {reference['per_seed'][0]['trials']})")
    return None


def wilson(n: int, of: int, z: float = 1.959964) -> tuple:
    """The 95 % Wilson score interval of a rate n/of."""
    if of == 0:
        return (0.0, 1.0)
    p = n / of
    centre = (p + z * z / (2 * of)) / (1 + z * z / of)
    half = z * math.sqrt(p * (1 - p) / of + z * z / (4 * of * of)) / (1 + z * z / of)
    return (max(0.0, centre - half), min(1.0, centre + half))


def _seeds_text(seeds: list) -> str:
    """101–110 for a run of consecutive seeds, else the list."""
    if len(seeds) > 2 and seeds == list(range(seeds[0], seeds[0] + len(seeds))):
        return f"{seeds[0]}–{seeds[-1]}"
    return ", ".join(map(str, seeds))


def pooled_cell(scenario: str, per_seed: list) -> str:
    """A scenario's figure over the seeds of a `--seeds` record: the pooled rate with its interval and the
    seeds' range (the neck: the mean RMS and the seeds' range)."""
    rs = [r["scenarios"][scenario] for r in per_seed]
    if scenario == "neck":
        rms = [r["rms_deg_mean"] for r in rs]
        return f"RMS {sum(rms) / len(rms):.2f}° (seeds {min(rms):.2f}–{max(rms):.2f}°)"
    hit, of = COUNTED[scenario]
    n, total = sum(r[hit] for r in rs), sum(r[of] for r in rs)
    lo, hi = wilson(n, total)
    rates = [r[hit] / r[of] for r in rs]
    text = f"{_pct(n / total)} ({n}/{total}; 95 % {_pct(lo)}–{_pct(hi)}; seeds {_pct(min(rates))}–{_pct(max(rates))})"
    if scenario == "cannon":
        lenient = sum(r["lenient"]["deflected"] for r in rs)
        text += f" strict; lenient {_pct(lenient / total)} ({lenient}/{total})"
    return text


def pooled_passes(per_seed: list) -> dict:
    """{scenario: (text, passed)} of a `--seeds` record pooled, judged against its first seed's targets."""
    targets = per_seed[0]["targets"]
    return {sc: _pooled(sc, per_seed, targets[sc]) for sc in SCENARIOS}


def headline(test: dict, tree: dict, dev_seeds: set):
    """(usable DNN test record or None, its pooled passes or None, the seeds' text) for the card's first lines."""
    dnn = test.get("dnn")
    if seeds_record_status("dnn", dnn, tree, TEST_FILES["dnn"], dev_seeds) is not None:
        return None, None, ""
    return dnn, pooled_passes(dnn["per_seed"]), _seeds_text(dnn["seeds"])


def _record_line(label: str, name: str, record, why) -> str:
    if why is not None:
        return f"- {label}: {why} — run: `{RECORDS_COMMAND} -- --only {name.removeprefix('closed_loop_').removesuffix('.json')}`"
    git = record.get("git") or {}
    commit = f", commit {git['commit'][:10]}{' (uncommitted changes)' if git.get('dirty') else ''}" if git.get("commit") else ""
    return f"- {label}: `{record['command']}` on {record['date']}{commit}; {record['wall_s']:.0f} s of wall time"


def protocol_section(test: dict, tree: dict, dev_seeds: set, label: dict) -> list:
    """The seed protocol, the headline on the test seeds and the ablation table."""
    dnn = test.get("dnn")
    status = {"dnn": seeds_record_status("dnn", dnn, tree, TEST_FILES["dnn"], dev_seeds)}
    reference = dnn if status["dnn"] is None else None
    status["oracle"] = seeds_record_status("oracle", test.get("oracle"), tree, TEST_FILES["oracle"], dev_seeds, reference)
    usable = {c: test[c] for c in TEST_FILES if status[c] is None}
    dev = ", ".join(map(str, sorted(dev_seeds))) or "none recorded"
    seeds = _seeds_text(reference["seeds"]) if reference else "as their records say"
    trials = (" (" + ", ".join(f"{sc} {n}" for sc, n in reference["per_seed"][0]["trials"].items()) + " trials per seed)") if reference else ""
    lines = [
        "## The seed protocol", "",
        f"Every constant, threshold and gain of the cycle was chosen on the **development seeds** ({dev}: the records of "
        "\"Development seeds\" below; docs/journal/cycle-tunables.md has the measurements). The **test seeds** "
        f"({seeds}) are reported and never used to choose a constant, a threshold or a training range; the headline "
        f"and the ablations are theirs. Each test seed runs the four scenarios with its own trial streams{trials}; "
        "every test record has the same seeds and counts. All of them are measured again, and this card "
        f"rewritten, by `{RECORDS_COMMAND}` (scripts/eval_records.mjs lists each record's command).", "",
        f"## Closed loop on the test seeds{' ' + seeds if reference else ''}", "",
    ]
    for c in TEST_FILES:
        lines.append(_record_line(label[c], TEST_FILES[c], test.get(c), status[c]))
    passes = {c: pooled_passes(r["per_seed"]) for c, r in usable.items()}
    if not usable:
        return lines + ["", "No figures on the test seeds yet."] + ablation_section(test, tree, dev_seeds, reference)
    lines += ["", f"| scenario | target | {label['dnn']} | oracle |", "|---|---|---|---|"]
    targets = next(iter(usable.values()))["per_seed"][0]["targets"]
    for sc in SCENARIOS:
        cells = [f"{pooled_cell(sc, usable[c]['per_seed'])} — {_verdict(passes[c][sc][1])}" if c in usable else "not measured yet"
                 for c in TEST_FILES]
        lines.append(f"| {sc} | {target_text(sc, targets[sc])} | {' | '.join(cells)} |")
    lines += ["", "Pooled: the counts summed over the seeds (the neck: the mean of the seeds' RMS), judged against the same "
              "targets; 95 %: the Wilson score interval of the pooled rate; seeds: the lowest and highest seed's own figure."]
    if "dnn" in usable:
        failed = [sc for sc in SCENARIOS if not passes["dnn"][sc][1]]
        lines += ["", f"On the test seeds the DNN passes {len(SCENARIOS) - len(failed)} of {len(SCENARIOS)} targets"
                  + (f"; it fails {', '.join(failed)}." if failed else ".")]
        if "oracle" in usable:
            lines[-1] += f" The oracle passes {sum(ok for _, ok in passes['oracle'].values())} of {len(SCENARIOS)}."
    lines += ["", "Beside the passive body (controller `none`) on the same trials, pooled over the test seeds:", ""]
    lines += passive_table([(label[c], {sc: [s["scenarios"][sc] for s in r["per_seed"]] for sc in PASSIVE})
                            for c, r in usable.items()])
    lines += ablation_section(test, tree, dev_seeds, reference)
    lines += eye_section(test, tree, dev_seeds, reference, usable, label)
    return lines


def eye_section(test: dict, tree: dict, dev_seeds: set, reference, usable: dict, label: dict) -> list:
    """The DNN's and the oracle's test-seed figures with the main-sequence eye, beside the thesis's eye
    (the records above), each with its difference from it."""
    lines = ["", "### With the main-sequence eye", "",
             "The same runs with the simulator's eyes moving as a person's do (`--eye main_sequence`: ballistic saccades "
             "of the human main sequence's duration and peak speed, sim-wasm/src/retina/saccade.rs; docs/fidelity.md) "
             "instead of the thesis's constant 900°/s; in brackets the difference from the thesis eye's figure above.", "",
             "| controller | cannon strict | cannon lenient | reach | neck RMS | foveation |", "|---|---|---|---|---|---|"]
    for c, file in EYE_FILES.items():
        record = (test.get("eye") or {}).get(c)
        why = seeds_record_status(c, record, tree, file, dev_seeds, reference, (), EYE_MOTION)
        if why is not None:
            name = file.removeprefix("closed_loop_").removesuffix(".json")
            lines.append(f"| {label[c]} | {why} — run: `{RECORDS_COMMAND} -- --only {name}` | | | | |")
            continue
        base = usable[c]["per_seed"] if c in usable else None
        cells = [_ablation_cell("cannon", record["per_seed"], base), _ablation_cell("cannon", record["per_seed"], base, lenient=True),
                 _ablation_cell("reach", record["per_seed"], base), _ablation_cell("neck", record["per_seed"], base),
                 _ablation_cell("foveation", record["per_seed"], base)]
        lines.append(f"| {label[c]} | {' | '.join(cells)} |")
    return lines


def _counts(scenario: str, per_seed: list, lenient=False) -> tuple:
    """(successes, trials) of a counted scenario over a `--seeds` record's per_seed (the cannon's by the lenient rule if asked)."""
    rs = [r["scenarios"][scenario] for r in per_seed]
    hit, of = COUNTED[scenario]
    return sum(r["lenient"]["deflected"] if lenient else r[hit] for r in rs), sum(r[of] for r in rs)


def _ablation_cell(scenario: str, per_seed: list, base, lenient=False) -> str:
    """An ablation's pooled figure and its difference from the shipped cycle's (`base`: its per_seed, or None);
    `lenient`: the cannon by the lenient rule."""
    if scenario == "neck":
        rms = sum(r["scenarios"]["neck"]["rms_deg_mean"] for r in per_seed) / len(per_seed)
        if base is None:
            return f"{rms:.2f}°"
        b = sum(r["scenarios"]["neck"]["rms_deg_mean"] for r in base) / len(base)
        return f"{rms:.2f}° ({'+' if rms >= b else '−'}{abs(rms - b):.2f}°)"
    n, total = _counts(scenario, per_seed, lenient)
    text = _share(n, total)
    if base is not None:
        bn, btotal = _counts(scenario, base, lenient)
        text += f" ({_lift(n / total - bn / btotal)})"
    return text


def paired_se(per_seed: list, base: list):
    """The standard error (a rate) of the difference of two strict cannon rates measured on the same shots,
    from their shot records matched by seed and index (the paired difference's own spread; None without them)."""
    pairs = []
    for a, b in zip(per_seed, base):
        ra, rb = a["scenarios"]["cannon"].get("shot_records"), b["scenarios"]["cannon"].get("shot_records")
        if a["seed"] != b["seed"] or not ra or not rb or len(ra) != len(rb):
            return None
        pairs += [(x["outcome"] == "deflected") - (y["outcome"] == "deflected") for x, y in zip(ra, rb)]
    n = len(pairs)
    if n < 2:
        return None
    mean = sum(pairs) / n
    return math.sqrt(sum((d - mean) ** 2 for d in pairs) / (n - 1) / n)


def ablation_section(test: dict, tree: dict, dev_seeds: set, reference) -> list:
    """The ablation table: the shipped cycle's row (the DNN's test record), a row per single ablation and the
    `all` row, each with its difference from the shipped cycle; a row per missing or unusable record."""
    lines = ["", "### Ablations on the test seeds", "",
             "The hand-written stages of the DNN's cycle that go beyond the thesis (docs/controllers.md), each switched off "
             "alone, and all of them together (`all`: the thesis's own loop, the networks between the retinas and the muscles "
             "with nothing added but the choice of the reaching limb, which the thesis does not describe and the table's "
             "`limb-choice` row replaces by the nearest limb). Same seeds and trials as the shipped cycle's row; in brackets "
             "the difference from it (percentage points; the neck in degrees, lower is better), and for the strict cannon "
             "figure the standard error of that difference over the same shots, paired shot by shot. Measured by `npm run eval -- "
             "--scenario all --seeds test … --ablate NAME` (each record's command is in the record).", "",
             "| cycle | switched off → instead | cannon strict | cannon lenient | reach | neck RMS | foveation |",
             "|---|---|---|---|---|---|---|"]
    base = reference["per_seed"] if reference is not None else None

    def row(name: str, what: str, per_seed, against) -> str:
        strict = _ablation_cell("cannon", per_seed, against)
        se = paired_se(per_seed, against) if against is not None else None
        if se is not None:
            strict = strict[:-1] + f", ± {100 * se:.1f})"
        cells = [strict, _ablation_cell("cannon", per_seed, against, lenient=True),
                 _ablation_cell("reach", per_seed, against), _ablation_cell("neck", per_seed, against),
                 _ablation_cell("foveation", per_seed, against)]
        return f"| {name} | {what} | {' | '.join(cells)} |"

    lines.append(row("shipped cycle", "nothing", base, None) if base is not None
                 else f"| shipped cycle | nothing | {TEST_FILES['dnn']}: not usable (above) | | | | |")
    records = dict(test.get("ablations") or [])
    every = records.get(ABLATE_ALL)
    names = [n for n in records if n != ABLATE_ALL]
    for n in (every or {}).get("ablate") or []:  # a stage `all` switches off without its own record
        if n not in names:
            names.append(n)
    for name in [*names, *([ABLATE_ALL] if ABLATE_ALL in records or not records else [])]:
        record = records.get(name)
        file = f"closed_loop_test_dnn_ablate_{name}.json"
        why = seeds_record_status("dnn", record, tree, file, dev_seeds, reference, _ablate_of(name, every))
        if why is not None:
            lines.append(f"| `{name}` | {why} — run: `{RECORDS_COMMAND} -- --only test_dnn_ablate_{name}` | | | | | |")
            continue
        described = record.get("ablations") or {}
        what = "every stage above" if name == ABLATE_ALL else "; ".join(
            f"{d.get('stage', n)} → {d.get('instead', '?')}" for n, d in described.items())
        lines.append(row(f"`{name}` off" if name != ABLATE_ALL else "`all` off (the thesis's loop)", what, record["per_seed"], base))
    return lines
