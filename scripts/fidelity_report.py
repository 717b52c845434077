"""The fidelity report (docs/fidelity.md): plots and a table of figures from the committed
fidelity records docs/fidelity/fidelity_*.json (`npm run eval -- --scenario fidelity`, written by
`npm run eval:records`; web/src/eval/fidelity.ts says what each measure is), each figure beside
the human value the record carries (`human`, FIDELITY_HUMAN in fidelity.ts, with its sources).

    python scripts/fidelity_report.py [--dir docs/fidelity] [--check]

Writes DIR/figures.md, DIR/main_sequence.svg, DIR/pursuit.svg and DIR/reach_profiles.svg.
`--check` writes nothing and exits 1 when figures.md is not what the records give (a test runs it).
Runs in the training environment (matplotlib): scripts/fidelity_report.sh.
"""

import argparse
import json
import math
import statistics
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
# The records, in the table's order: (file stem, label).
RECORDS = [
    ("fidelity_dnn_thesis", "DNN, thesis eye"),
    ("fidelity_dnn_main_sequence", "DNN, main-sequence eye"),
    ("fidelity_dnn_main_sequence_latency100", "DNN, main-sequence eye, 100 ms latency"),
    ("fidelity_oracle_thesis", "oracle, thesis eye"),
    ("fidelity_oracle_main_sequence", "oracle, main-sequence eye"),
]


def load(directory: Path) -> list:
    """[(stem, label, record)] of the records present, in RECORDS order."""
    out = []
    for stem, label in RECORDS:
        path = directory / f"{stem}.json"
        if path.exists():
            out.append((stem, label, json.loads(path.read_text())))
    if not out:
        raise SystemExit(f"fidelity_report: no fidelity record in {directory} (run `npm run eval:records -- --only "
                         f"{','.join(s for s, _ in RECORDS)}`)")
    return out


def saccades(record) -> list:
    """Every eye's first saccade of every trial: dicts with amplitudeDeg, peakDegS, durationMs, latencyMs."""
    return [e for t in record["saccades"]["trials"] for e in t["eyes"].values() if e is not None]


def human_peak(amplitude: float, human) -> float:
    """The human main sequence's peak speed (deg/s): Vmax (1 − exp(−A / C))."""
    h = human["saccade_peak_deg_s"]
    return h["vmax_deg_s"] * (1 - math.exp(-amplitude / h["c_deg"]))


def human_duration(amplitude: float, human) -> float:
    h = human["saccade_duration_ms"]
    return h["intercept_ms"] + h["slope_ms_per_deg"] * amplitude


def median(xs):
    """The median of `xs`, or None when there are none."""
    return statistics.median(xs) if xs else None


def figures(record) -> dict:
    """The report's figures of one record, each (value, human text, within: bool or None)."""
    human = record["human"]
    s = saccades(record)
    fit = record["saccades"]["duration_fit"]
    out = {}
    if fit is not None:
        h = human["saccade_duration_ms"]
        ok = abs(fit["slope_ms_per_deg"] - h["slope_ms_per_deg"]) <= 0.5 and abs(fit["intercept_ms"] - h["intercept_ms"]) <= h["tolerance_ms"]
        out["duration"] = (f"{fit['intercept_ms']:.1f} ms + {fit['slope_ms_per_deg']:.2f} ms/° · A",
                           f"{h['intercept_ms']} ms + {h['slope_ms_per_deg']} ms/° · A", ok)
    big = [e for e in s if 15 <= e["amplitudeDeg"] <= 25]
    if big:
        peak = median([e["peakDegS"] for e in big])
        amp = median([e["amplitudeDeg"] for e in big])
        want = human_peak(amp, human)
        tol = human["saccade_peak_deg_s"]["tolerance"]
        out["peak20"] = (f"{peak:.0f}°/s (at {amp:.1f}°)", f"{want:.0f}°/s ± {100 * tol:.0f} %", abs(peak - want) <= tol * want)
    lat = record["saccades"]["latency_ms_median"]
    lo, hi = human["saccade_latency_ms"]
    out["latency"] = (f"{lat:.0f} ms" if lat is not None else "—", f"{lo}–{hi} ms", None if lat is None else lo <= lat <= hi)
    lag = record["saccades"]["head_lag_ms_median"]
    lo, hi = human["head_lag_ms"]
    out["head_lag"] = (f"{lag:.0f} ms" if lag is not None else "—", f"{lo}–{hi} ms", None if lag is None else lo <= lag <= hi)
    gain = record["pursuit"]["gain_below_30_mean"]
    lo, hi = human["pursuit_gain"]["range"]
    out["pursuit"] = (f"{gain:.3f}" if gain is not None else "—", f"{lo}–{hi} (below {human['pursuit_gain']['below_deg_s']}°/s)",
                      None if gain is None else lo <= gain <= hi)
    saccades_per_s = [t["saccadesPerS"] for t in record["pursuit"]["trials"]]
    out["catch_up"] = (f"{median(saccades_per_s):.1f} per s" if saccades_per_s else "—", "smooth (few catch-up saccades)", None)
    ratio = record["reaches"]["peak_over_mean_median"]
    lo, hi = human["reach_peak_over_mean"]["range"]
    out["reach_ratio"] = (f"{ratio:.2f}" if ratio is not None else "—", f"{human['reach_peak_over_mean']['min_jerk']} ({lo}–{hi})",
                          None if ratio is None else lo <= ratio <= hi)
    r = record["reaches"]["min_jerk_correlation_median"]
    want = human["reach_profile_correlation_min"]
    out["reach_shape"] = (f"{r:.3f}" if r is not None else "—", f"≥ {want}", None if r is None else r >= want)
    return out


ROWS = [
    ("duration", "saccade duration against amplitude (least squares)"),
    ("peak20", "saccade peak speed near 20°"),
    ("latency", "saccade latency after the target steps (median)"),
    ("head_lag", "the head's movement onset after the eyes' (median)"),
    ("pursuit", "pursuit gain, gaze speed / target speed"),
    ("catch_up", "catch-up saccades during pursuit (median)"),
    ("reach_ratio", "reach peak speed / (distance / duration) (median)"),
    ("reach_shape", "reach speed profile's correlation with minimum jerk (median)"),
]


def table(records) -> str:
    """figures.md: one column per record, a row per figure, the human value and whether it is within it."""
    mark = {True: "✓", False: "✗", None: ""}
    head = "| figure | human | " + " | ".join(label for _, label, _ in records) + " |"
    lines = ["# Fidelity figures", "",
             "Written by `python scripts/fidelity_report.py` from the records in this folder (docs/fidelity.md says what "
             "each figure measures and where the human values come from). ✓: within the human range; ✗: outside it.", "",
             head, "|" + "---|" * (2 + len(records))]
    figs = [figures(r) for _, _, r in records]
    for key, what in ROWS:
        human = next((f[key][1] for f in figs if key in f), "")
        cells = [f"{f[key][0]} {mark[f[key][2]]}".strip() if key in f else "—" for f in figs]
        lines.append(f"| {what} | {human} | " + " | ".join(cells) + " |")
    lines += ["", "Records:", ""]
    for stem, label, r in records:
        git = r.get("git") or {}
        commit = f", commit {git['commit'][:10]}{' (uncommitted changes)' if git.get('dirty') else ''}" if git.get("commit") else ""
        sources = (r.get("sources") or {}).get("sha256") or "?"
        lines.append(f"- {label}: [`{stem}.json`]({stem}.json), `{r['command']}` on {r['date']}{commit}, sources sha256 {sources[:12]}…; "
                     f"{r['wall_s']:.0f} s of wall time")
    return "\n".join(lines) + "\n"


def plots(records, directory: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "homunculus-fidelity"  # stable ids: the same records give the same file
    human = records[0][2]["human"]
    colours = ["C0", "C1", "C2", "C3", "C4"]
    amplitudes = [a / 2 for a in range(1, 101)]

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    tol = human["saccade_peak_deg_s"]["tolerance"]
    hp = [human_peak(a, human) for a in amplitudes]
    ax1.fill_between(amplitudes, [p * (1 - tol) for p in hp], [p * (1 + tol) for p in hp], color="0.85", label="human main sequence ± 25 %")
    hd = [human_duration(a, human) for a in amplitudes]
    t = human["saccade_duration_ms"]["tolerance_ms"]
    ax2.fill_between(amplitudes, [d - t for d in hd], [d + t for d in hd], color="0.85", label="human: 21 ms + 2.2 ms/° ± 10 ms")
    for (stem, label, r), c in zip(records, colours):
        s = saccades(r)
        ax1.scatter([e["amplitudeDeg"] for e in s], [e["peakDegS"] for e in s], s=10, color=c, label=label)
        ax2.scatter([e["amplitudeDeg"] for e in s], [e["durationMs"] for e in s], s=10, color=c, label=label)
    ax1.set(xlabel="saccade amplitude (°)", ylabel="peak speed (°/s)", xlim=(0, 50), ylim=(0, 1000), title="Main sequence: peak speed")
    ax2.set(xlabel="saccade amplitude (°)", ylabel="duration (ms)", xlim=(0, 50), ylim=(0, 160), title="Main sequence: duration")
    ax1.legend(fontsize=7)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(directory / "main_sequence.svg", metadata={"Date": None})
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5, 4))
    lo, hi = human["pursuit_gain"]["range"]
    ax.fill_between([0, human["pursuit_gain"]["below_deg_s"]], [lo, lo], [hi, hi], color="0.85", label="human gain below 30°/s")
    for (stem, label, r), c in zip(records, colours):
        trials = r["pursuit"]["trials"]
        ax.plot([p["speedDegS"] for p in trials], [p["gain"] for p in trials], "o-", color=c, label=label)
    ax.set(xlabel="target speed (°/s)", ylabel="gain (gaze speed / target speed)", xlim=(0, 45), ylim=(0, 1.3), title="Pursuit")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(directory / "pursuit.svg", metadata={"Date": None})
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5, 4))
    tau = [(i + 0.5) / 50 for i in range(50)]
    ax.plot(tau, [30 * x * x * (1 - x) ** 2 for x in tau], "k--", label="minimum jerk")
    for (stem, label, r), c in zip(records, colours):
        for k, trial in enumerate(r["reaches"]["trials"]):
            if trial["profile"] and trial["distanceM"]:
                mean_speed = trial["distanceM"] / trial["durationS"]
                ax.plot(tau, [v / mean_speed for v in trial["profile"]], color=c, alpha=0.6, label=label if k == 0 else None)
    ax.set(xlabel="time / movement duration", ylabel="speed / (distance / duration)", title="Reach speed profiles")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(directory / "reach_profiles.svg", metadata={"Date": None})
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", default=str(REPO / "docs" / "fidelity"))
    parser.add_argument("--check", action="store_true", help="exit 1 when figures.md is not what the records give")
    args = parser.parse_args(argv)
    directory = Path(args.dir)
    records = load(directory)
    text = table(records)
    if args.check:
        committed = (directory / "figures.md").read_text() if (directory / "figures.md").exists() else ""
        if committed != text:
            print(f"{directory / 'figures.md'} is not what the records give: run python scripts/fidelity_report.py", file=sys.stderr)
            return 1
        return 0
    (directory / "figures.md").write_text(text)
    plots(records, directory)
    print(f"wrote {directory / 'figures.md'} and the plots from {len(records)} records", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
