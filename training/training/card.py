"""The model card, `public/models/README.md` (or OUT/README.md): generated, never hand-written,
from the export's manifest.json and the closed-loop records `npm run eval -- --scenario all --out
FILE` writes next to it, all of which `npm run eval:records` (scripts/eval_records.mjs) measures
again before it rewrites the card:

- the test seeds' `--seeds` records, the headline and the ablation table (card_protocol.py):
  closed_loop_test_dnn.json, closed_loop_test_oracle.json, closed_loop_test_dnn_ablate_NAME.json;
- the development seeds', where the cycle was tuned: closed_loop_dnn.json and
  closed_loop_oracle.json (seed 1), and closed_loop_dnn_seed{N}.json (the table "The DNN on other
  seeds").

    npm run eval:records                                                  # every record, then the card
    PYTHONPATH=training python -m training card --out public/models      # the card alone (npm run train -- card)

Export (export.py) writes the card after the report; `python -m training card` rewrites it from
the files already there, without training. A record counts only when it was measured on this
tree (card_records.py); a missing or stale one is said so in place of its figures, with the
command that measures it. The cannon's headline is the strict deflection rule
(web/src/eval/deflection.ts), the lenient rule beside it, and the cannon's and the reach's figures
stand beside the passive body's on the same trials (controller `none`) with the lift over it. The
targets each scenario is judged against are the ones the eval wrote into its record; a record
without them is an error naming its file. The data ranges are the Rust constants as the simulator
gives them now (`homunculus_sim.shared_constants()`; the manifest does not record them); where
`git log` shows one changed after the export, the card says so.
"""

import json
from pathlib import Path

from .card_format import (PASSIVE, controller_labels, _mb, _pct, _pooled, _repo_path, _seed_cell, _share, _verdict, measured_text,
                          passive_table, target_text)
from .card_protocol import headline, load_test_records, protocol_section
from .card_ranges import data_ranges, range_changes, ranges_note
# Re-exported: the tests and callers read the records' names and status from here.
from .card_records import (CLOSED_LOOP_FILES, SCENARIOS, SOURCES_FILE, check_records, closed_loop_status,  # noqa: F401
                           load_closed_loop, load_seed_records, manifest_sha256, seed_record_status, sources_sha256,
                           tree_state)
from .constants import shared_constants
from .files import write_file

CARD = "README.md"

# ---- Formatting ----


def _stopped(how: str) -> str:
    """How a training ended, as a clause: "stopped by early stopping", or a sentence that says it itself."""
    return how if how.startswith(("stopped", "early stopping after")) else f"stopped by {how}"


def rmse_text(entry: dict) -> str:
    """Validation RMSE per output in physical units (the manifest stores SI: rad, m, activation)."""
    r = entry["training"]["validation_rmse"]
    if entry["kind"] == "foveation":
        return "Δθ {:.2f}°, Δφ {:.2f}°".format(*(v * 57.29577951308232 for v in r))
    if entry["kind"] == "limb_perception":
        return "Δx {:.1f} cm, Δy {:.1f} cm, Δz {:.1f} cm".format(*(v * 100 for v in r))
    return f"Δa {sum(r) / len(r):.4f} mean, {max(r):.4f} worst over the {len(r)} muscles (activation, 0–1)"


def rounding_text(entry: dict) -> str:
    cost = entry.get("weights_rounding_cost")
    dtype = entry.get("weights_dtype")
    if dtype is None:
        return ("float32 weights as trained — the manifest records no `weights_dtype` (an export from before the "
                "float16 option), so there is no rounding cost")
    if dtype != "float16" or not cost:
        return f"{dtype} weights as trained: no rounding"
    return (f"float16 weights (computed in float32): the worst relative change of a validation RMSE is "
            f"{100 * cost['worst_relative_change']:.2g} % on {cost['rows']:,} validation rows")


# ---- Closed-loop records ----


def eval_command(controller: str, out_dir: Path) -> str:
    d = _repo_path(out_dir)
    models = f" --models {d}" if controller == "dnn" else ""
    return f"npm run eval -- --scenario all --controller {controller}{models} --out {d}/{CLOSED_LOOP_FILES[controller]}"


def card_command(out_dir: Path) -> str:
    return f"PYTHONPATH=training python -m training card --out {_repo_path(out_dir)}"


def seed_rows(dnn, seed_records: list, tree: dict) -> tuple:
    """(rows, notes): the main record (`dnn`, usable or None) and each usable seed record, in that order;
    a line per record left out, saying why."""
    rows, notes, taken = [], [], set()
    if dnn is not None:
        rows.append(dnn)
        taken.add(dnn["seed"])
    for name, record in seed_records:
        why = seed_record_status(name, record, tree, taken)
        if why is None:
            rows.append(record)
            taken.add(record["seed"])
        else:
            notes.append(f"- `{name}` is left out: {why}")
    return rows, notes


def pooled_passes(rows: list) -> dict:
    """{scenario: passed} over the records `rows` pooled (`_pooled`)."""
    return {sc: _pooled(sc, rows, rows[0]["targets"][sc])[1] for sc in SCENARIOS}


def seeds_section(rows: list, notes: list, label: str) -> list:
    """The table "The DNN on other seeds" from seed_rows' (rows, notes): a row per record, then the
    pooled figures (nothing when there are no seed records: rows of the main record alone, no notes)."""
    if len(rows) <= 1 and not notes:
        return []
    lines = ["", "### The DNN on other seeds", "",
             "The same run with other seeds of the trial streams (other shots, placements, paths and balls), to show how far "
             "one seed's figures carry; each a record of `npm run eval -- --scenario all --controller dnn --seed N --out "
             "public/models/closed_loop_dnn_seedN.json`. The last row pools them: the counts summed (the neck: the mean of "
             "the seeds' RMS) and judged against the same targets.", ""]
    lines += notes + ([""] if notes else [])
    if not rows:
        return lines + ["- none usable"]
    targets = rows[0]["targets"]
    lines += [f"| trial streams | {' | '.join(SCENARIOS)} | targets passed |", "|---" * (len(SCENARIOS) + 2) + "|"]
    for r in rows:
        cells = [f"{_seed_cell(sc, r['scenarios'][sc])} {'pass' if r['pass'][sc] else 'FAIL'}" for sc in SCENARIOS]
        lines.append(f"| seed {r['seed']} | {' | '.join(cells)} | {sum(bool(r['pass'][sc]) for sc in SCENARIOS)} of {len(SCENARIOS)} |")
    pooled = {sc: _pooled(sc, rows, targets[sc]) for sc in SCENARIOS}
    seeds = ", ".join(str(r["seed"]) for r in rows)
    lines.append(f"| seeds {seeds} pooled | {' | '.join(f'{t} — {_verdict(ok)}' for t, ok in pooled.values())} | "
                 f"{sum(ok for _, ok in pooled.values())} of {len(SCENARIOS)} |")
    failed = [sc for sc, (_, ok) in pooled.items() if not ok]
    lines += ["", f"Over seeds {seeds} together the {label} passes {len(SCENARIOS) - len(failed)} of {len(SCENARIOS)} targets"
              + (f"; it fails {', '.join(failed)}." if failed else "."),
              "", f"Pooled over seeds {seeds}, beside the passive body on the same trials:", ""]
    lines += passive_table([(label, {sc: [r["scenarios"][sc] for r in rows] for sc in PASSIVE})])
    return lines


def closed_loop_section(manifest: dict, out_dir: Path, records: dict, seeds=((), ()), tree=None) -> list:
    """The closed-loop part of the card; `seeds`: seed_rows' (rows, notes) of the DNN on other seeds;
    `tree`: tree_state() (None: computed)."""
    tree = tree_state(out_dir) if tree is None else tree
    status = {c: closed_loop_status(c, records.get(c), tree) for c in CLOSED_LOOP_FILES}
    usable = {c: records[c] for c in CLOSED_LOOP_FILES if status[c] is None}
    # The targets of a record that stands for these networks, else of any record (stale ones still state the eval's).
    stated = [r for r in (*usable.values(), *records.values()) if r is not None and "targets" in r]
    targets = stated[0]["targets"] if stated else None
    label = controller_labels(manifest)
    lines = [
        "## Development seeds: DNN vs oracle", "",
        "Where the cycle was tuned (the seed protocol above), so these figures are not evidence of how it does on shots "
        "it was not tuned for; the test seeds' are.", "",
        "Measured headless by `npm run eval` (scripts/eval.mjs → web/src/eval/cli.ts; the scenarios web/src/eval/cannon.ts, "
        "foveation.ts, neck.ts and reach.ts say exactly what each measures, and docs/evaluation.md), in the same sensorimotor "
        "cycle the page runs, seeded, a fresh simulation per trial. Reproduce from the repository root:", "",
        "```sh",
        eval_command("dnn", out_dir),
        eval_command("oracle", out_dir),
        card_command(out_dir) + "    # this card (or: npm run train -- card --out " + _repo_path(out_dir) + ")",
        "```", "",
    ]
    for c in CLOSED_LOOP_FILES:
        if status[c] is not None:
            lines.append(f"- {label[c]}: {status[c]} — run: `{eval_command(c, out_dir)}`")
        else:
            r = usable[c]
            git = r.get("git") or {}
            commit = f", commit {git['commit'][:10]}{' (uncommitted changes)' if git.get('dirty') else ''}" if git.get("commit") else ""
            models = r.get("models")
            on = f", networks `{models['dir']}` (config `{models['config']}`, manifest sha256 {models['manifest_sha256'][:12]}…)" if models else ""
            src = r.get("sources") or {}
            sources = f", sources sha256 {src['sha256'][:12]}… ({src['files']} files)" if src.get("sha256") else ""
            lines.append(f"- {label[c]}: `{r['command']}` on {r['date']}{commit}{on}{sources}; {r['wall_s']:.0f} s of wall time")
    lines += ["", f"| scenario | target | {label['dnn']} | oracle |", "|---|---|---|---|"]
    for s in SCENARIOS:
        cells = []
        for c in CLOSED_LOOP_FILES:
            if c in usable:
                r = usable[c]
                cells.append(f"{measured_text(s, r['scenarios'][s], r['targets'][s])} — {_verdict(r['pass'][s])}")
            else:
                cells.append("not measured yet")
        target = target_text(s, targets[s]) if targets else "stated by the eval's record (none yet)"
        lines.append(f"| {s} | {target} | {' | '.join(cells)} |")
    compute, step = [], []
    for c in CLOSED_LOOP_FILES:
        t = usable[c]["compute_per_control_tick"] if c in usable else None
        if t is None or t.get("cpu_ms_per_tick") is None:
            compute.append("not measured yet")
            step.append("not measured yet")
            continue
        compute.append(f"{t['cpu_ms_per_tick']:.2f} ms CPU ({t['wall_ms_per_tick']:.2f} ms wall) over {t['steps_with_tick']:,} ticks")
        step.append(f"{t['cpu_ms_per_physics_step']:.3f} ms CPU; the whole loop {t['realtime_factor_cpu']:.2f}× real time on one core")
    rate = next((t["control_rate_hz"] for t in (u["compute_per_control_tick"] for u in usable.values())),
                shared_constants()["CONTROL_RATE_HZ"])
    lines += [
        f"| compute per control tick ({rate:g} Hz) | — | {' | '.join(compute)} |",
        f"| physics step (for scale) | — | {' | '.join(step)} |",
        "",
        "Compute per control tick is measured directly in the cannon run: after firing the cycle advances one physics step "
        "at a time, and a tick's cost is the mean CPU time of the steps that carry a control tick minus that of the steps "
        f"that do not — so it counts the whole tick (DNN: both retinas' raycast and the {len(manifest['networks'])} networks in onnxruntime-web's "
        "wasm backend, one thread; oracle: its targets and the Rust IK, inverse dynamics and muscle QP) and none of the "
        "per-step physics (muscles, reflex, dynamics), shown apart. CPU time (process.cpuUsage) is what one dedicated "
        "core would give; the wall-clock figure also carries whatever else the machine was doing.",
    ]
    if "dnn" in usable:
        failed = [s for s in SCENARIOS if not usable["dnn"]["pass"][s]]
        lines += ["", f"The DNN passes {len(SCENARIOS) - len(failed)} of {len(SCENARIOS)} targets"
                  + (f"; it fails {', '.join(failed)}." if failed else ".")]
        if "oracle" in usable:
            passed = [s for s in SCENARIOS if usable["oracle"]["pass"][s]]
            lines[-1] += f" The oracle passes {len(passed)} of {len(SCENARIOS)}."
    lines += ["", "### Against the passive body", "",
              "The cannon and the reach run a second time on the same trials with controller `none`: the body holding its rest "
              "pose, nothing steering it, so what a hanging arm or a leg in the ball's path does by itself. The cannon counts "
              "by two rules (web/src/eval/deflection.ts): **strict**, the headline and the target's — the ball's first contact "
              "with the body is by a hand, forearm, foot or shank, and it touches no torso, neck or head segment afterwards in "
              "that shot; **lenient** — any arm or leg segment touches it before the simulator's miss event. The lift is the "
              "rate less the passive rate, in percentage points.", ""]
    if usable:
        lines += passive_table([(label[c], {sc: [r["scenarios"][sc]] for sc in PASSIVE}) for c, r in usable.items()])
    else:
        lines.append("- none yet")
    lines += ["", "Details per controller (from the same records):", ""]
    for c, r in usable.items():
        can, fov, neck, reach = (r["scenarios"][s] for s in ("cannon", "foveation", "neck", "reach"))
        by_limb = ", ".join(f"{k} {v}" for k, v in can["by_limb"].items())
        outcomes = ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in can["by_outcome"].items())
        ttf = "never foveated" if can["time_to_foveate_s"] is None else f"both eyes foveated after {can['time_to_foveate_s']:.3f} s on average"
        lines += [
            f"- {label[c]}, seed {r['seed']}: cannon {can['deflected']}/{can['shots']} deflected by the strict rule ({by_limb}; "
            f"the shots by outcome: {outcomes}), gaze error "
            f"{can['foveation_error_deg']:.1f}° mean after firing, {ttf} ({can['foveated_shots']} shots; as web/src/eval/cannon.ts "
            "measures them); foveation "
            f"{_pct(fov['rate_after_1_saccade'])} after one saccade, miss after two {fov['miss_deg_after_saccade_2']['median']:.2f}° "
            f"median / {fov['miss_deg_after_saccade_2']['p95']:.2f}° p95; neck worst error {neck['max_error_deg']:.1f}°; "
            f"reach {reach['reached']}/{reach['trials']}, by limb chosen {', '.join(f'{k} {v}' for k, v in reach['by_limb'].items() if v)}; "
            f"simulation warnings {sum(r['scenarios'][s]['sim_warnings'] for s in SCENARIOS)}",
        ]
    if not usable:
        lines.append("- none yet")
    lines += seeds_section(*seeds, label["dnn"])
    return lines


# ---- The card ----

def _test_status(test) -> str:
    """The card's first closed-loop sentence: the headline on the test seeds (card_protocol.headline)."""
    record, passes, seeds = test
    if record is None:
        return " Their figures on the test seeds are not measured yet (below)."
    failed = [s for s in SCENARIOS if not passes[s][1]]
    per_seed = record["per_seed"]
    can = [r["scenarios"]["cannon"] for r in per_seed]
    total = sum(c["shots"] for c in can)
    text = (f" **On the test seeds {seeds}**, never used for tuning, they pass **{len(SCENARIOS) - len(failed)} of "
            f"{len(SCENARIOS)}** targets pooled" + (f" (not {', '.join(failed)})" if failed else "")
            + f" and deflect **{_share(sum(c['deflected'] for c in can), total)}** of the cannon's shots by the strict rule "
            f"({_share(sum(c['lenient']['deflected'] for c in can), total)} by the lenient one)")
    if all(c.get("passive") for c in can):
        text += (f"; the passive body {_share(sum(c['passive']['deflected'] for c in can), total)} of the same shots "
                 f"({_share(sum(c['passive']['lenient']['deflected'] for c in can), total)} lenient)")
    return text + "."


def _status_lines(manifest: dict, dnn, pooled=None, seeds="", test=(None, None, "")) -> list:
    """What these networks are; `test`: card_protocol.headline's (record, passes, seeds) on the test seeds;
    `dnn`: their development seed-1 record when it stands for them, else None; `pooled`: {scenario: passed}
    over the development seeds `seeds` (seeds_section), or None."""
    nets = manifest["networks"]
    samples = [e["training"]["samples"] for e in nets]
    epochs = [e["training"]["epochs"] for e in nets]
    text = (f"Config `{manifest['config']}`: datasets of {min(samples):,}–{max(samples):,} samples per network, "
            f"{min(epochs)}–{max(epochs)} epochs (training/training/config.py).")
    if manifest["config"] != "full":
        text += (f" These are the `{manifest['config']}` config's networks — placeholders from the pipeline's quick run, not the "
                 "full training (`npm run train -- all --config full`): they load and run in the page, but far too little "
                 "trained to control it.")
    text += _test_status(test)
    if dnn is None:
        text += " Their closed-loop figures on the development seeds are not measured yet (below)."
    else:
        passed = sum(bool(dnn["pass"][s]) for s in SCENARIOS)
        text += (f" On the development seeds, where the cycle was tuned, they pass **{passed} of {len(SCENARIOS)}** targets on seed {dnn['seed']} "
                 "(below; the oracle's figures beside them).")
        can = dnn["scenarios"]["cannon"]
        passive = can.get("passive")
        text += (f" They deflect {_share(can['deflected'], can['shots'])} of the cannon's shots by the strict rule "
                 f"({_share(can['lenient']['deflected'], can['shots'])} by the lenient one)"
                 + (f"; the passive body {_share(passive['deflected'], passive['shots'])} of the same shots "
                    f"({_share(passive['lenient']['deflected'], passive['shots'])} lenient)." if passive else "."))
        if pooled is not None:
            failed = [s for s in SCENARIOS if not pooled[s]]
            text += (f" Over seeds {seeds} pooled they pass **{len(SCENARIOS) - len(failed)} of {len(SCENARIOS)}**"
                     + (f" (not {', '.join(failed)})." if failed else "."))
    return [text]


def _heading(entry: dict) -> str:
    return f"DNN {entry['number']}: `{entry['name']}` ({entry['kind'].replace('_', ' ')})"


def _anchor(entry: dict) -> str:
    """GitHub's anchor of the network's heading (lower case, punctuation but - and _ dropped, spaces → -)."""
    return "".join(c for c in _heading(entry).lower() if c.isalnum() or c in " -_").replace(" ", "-")


def refinement_lines(training: dict) -> list:
    """The card's lines for the refinement after the base training: a motor net's warm start
    (training/warm_start.py) and DAgger rounds (training/dagger.py), a perception net's polish
    (training/polish.py); none for a manifest written before them."""
    lines = []
    start = training.get("initialised_from")
    if start:  # training/warm_start.py
        lines.append(f"- started from the shipped `{start['file']}` (sha256 {start['sha256'][:16]}…; validation loss on this data "
                     f"{start['validation_loss_before']:.4g} before), fine-tuned instead of trained from random weights")
    for d in training.get("dagger") or []:
        lines.append(f"- DAgger round {d['round']}: {d['samples']:,} samples with the net driving (β = {d['beta']:g}) and the oracle "
                     f"labelling; validation loss on the union {d['validation_loss_before']:.4g} before, {d['validation_loss']:.4g} after "
                     f"{d['epochs']} epochs ({d['stopped']}, {d['seconds']:g} s); the base net's own validation loss "
                     f"{training['base_validation_loss']:.4g}")
    p = training.get("polish")
    if p:
        lines.append(f"- polish at learning rate {p['learning_rate']:g}: validation loss {p['validation_loss_before']:.4g} → "
                     f"{p['validation_loss']:.4g} in {p['epochs']} epochs ({p['stopped']}); {p['kept']} weights shipped")
    return lines


def network_section(entry: dict, constants: dict | None = None) -> list:
    t = entry["training"]
    hidden = "×".join(map(str, entry["hidden"]))
    return [
        f"### {_heading(entry)}", "",
        f"- input `{entry['input']['name']}` ({entry['input']['shape'][1]:,}): {entry['input']['layout']}",
        f"- output `{entry['output']['name']}` ({entry['output']['shape'][1]}): {entry['output']['layout']}",
        f"- network: {entry['activation']} MLP, hidden {hidden}, {entry['weights']:,} weights; {entry['normalisation']}",
        f"- dataset: {t['samples']:,} samples ({t['train_samples']:,} training, {t['validation_samples']:,} validation), drawn as follows:",
        *["  " + line for line in data_ranges(entry, constants)],
        f"- training: {t['epochs']} epochs, {_stopped(t['stopped'])}, {t['seconds']:g} s wall time"
        + (f" on {t['device']}" if t.get("device") else " (the device was not recorded)"),
        *refinement_lines(t),
        f"- validation loss ({t.get('loss', 'MSE of normalised outputs, 1.0 = predicting the mean')}): {t['validation_loss']:.4g}",
        f"- validation RMSE: {rmse_text(entry)}",
        f"- file: `{entry['file']}`, {_mb(entry['bytes'])} ({entry['bytes']:,} bytes), sha256 {entry['sha256'][:16]}…; {rounding_text(entry)}; "
        f"onnxruntime vs torch {entry['parity_onnxruntime_vs_torch']:.1g}",
        "",
        f"![DNN {entry['number']} loss curve: {entry['name']}]({t['loss_curve']})",
        "",
    ]


def model_card(manifest: dict, out_dir: Path, closed_loop=None, changes=None, seed_records=None, constants=None, sources=None,
               test_records=None) -> str:
    """The card's markdown. `closed_loop`: {controller: record or None}; None reads out_dir's files.
    `test_records`: card_protocol.load_test_records' dict; None reads out_dir's closed_loop_test_*.json.
    `changes`: range_changes() (None: from git). `seed_records`: [(file name, record)] of the DNN on
    other seeds; None reads out_dir's closed_loop_dnn_seed{N}.json. `constants`: the simulator's
    (None: shared_constants()). `sources`: the tree's sources sha256 (None: sources_sha256())."""
    records = load_closed_loop(out_dir) if closed_loop is None else closed_loop
    seed_records = load_seed_records(out_dir) if seed_records is None else seed_records
    check_records(out_dir, records, seed_records)
    constants = shared_constants() if constants is None else constants
    nets = manifest["networks"]
    tree = tree_state(out_dir, sources)
    dnn = records.get("dnn") if closed_loop_status("dnn", records.get("dnn"), tree) is None else None
    rows, notes = seed_rows(dnn, seed_records, tree)
    pooled = pooled_passes(rows) if dnn is not None and len(rows) > 1 else None
    seeds = ", ".join(str(r["seed"]) for r in rows)
    test = load_test_records(out_dir) if test_records is None else test_records
    dev_seeds = {r.get("seed") for r in [*records.values(), *(r for _, r in seed_records)] if r is not None and isinstance(r.get("seed"), int)}
    label = controller_labels(manifest)
    lines = [
        "<!-- Generated by training/training/card.py from manifest.json and closed_loop_*.json: regenerate with "
        f"`{card_command(out_dir)}`; do not edit by hand. -->", "",
        f"# Model card: the {len(nets)} controller networks", "",
        f"The networks of the sensorimotor cycle (thesis Fig. 4.13; docs/design.md): exported {manifest['created']} with torch "
        f"{manifest['torch']} and onnxruntime {manifest['onnxruntime']}, {len(nets)} ONNX files, {_mb(manifest['total_bytes'])} in all.", "",
        *_status_lines(manifest, dnn, pooled, seeds, headline(test, tree, dev_seeds)), "",
        "| # | network | samples | epochs | validation loss | validation RMSE | file | weights |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for e in nets:
        t = e["training"]
        lines.append(f"| {e['number']} | [{e['name']}](#{_anchor(e)}) | "
                     f"{t['samples']:,} | {t['epochs']} ({t['stopped']}) | {t['validation_loss']:.4g} | {rmse_text(e)} | "
                     f"{_mb(e['bytes'])} | {e.get('weights_dtype') or 'float32'} |")
    lines += [""]
    lines += protocol_section(test, tree, dev_seeds, label)
    lines += [""]
    lines += closed_loop_section(manifest, out_dir, records, (rows, notes), tree)
    lines += ["", "## The networks", "",
              "Per network: the data it learned from (the sampling ranges are the Rust constants named, as "
              "`homunculus_sim.shared_constants()` gives them; sim-wasm/src/constants.rs says where each is defined), its "
              "training, its validation error in the output's units and its loss curve (training and validation loss per epoch).", "",
              ranges_note(manifest["created"], range_changes() if changes is None else changes), ""]
    for e in nets:
        lines += network_section(e, constants)
    return "\n".join(lines).rstrip() + "\n"


def write_model_card(manifest: dict, out_dir, closed_loop=None, changes=None, seed_records=None, constants=None, sources=None,
                     test_records=None) -> Path:
    """Write OUT/README.md from the manifest and the closed-loop records (see model_card)."""
    path = Path(out_dir) / CARD
    write_file(path, model_card(manifest, Path(out_dir), closed_loop, changes, seed_records, constants, sources, test_records))
    return path


def write_model_card_from_dir(out_dir) -> Path:
    """`python -m training card`: the card from out_dir's manifest.json and closed-loop files."""
    path = Path(out_dir) / "manifest.json"
    if not path.exists():
        raise FileNotFoundError(f"no manifest.json in {out_dir} (export first: python -m training export --out {out_dir})")
    return write_model_card(json.loads(path.read_text()), out_dir)
