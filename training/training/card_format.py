"""How the model card (card.py, card_protocol.py) writes figures: percentages, shares and lifts,
each scenario's target and headline figure from its eval JSON (the keys of
web/src/eval/foveation.ts, neck.ts, reach.ts and cannon.ts), scenarios pooled over seeds, and
the table beside the passive body."""

from pathlib import Path

from .card_records import REPO

def _pct(x: float) -> str:
    return f"{100 * x:.0f} %"


def _mb(n: int) -> str:
    return f"{n / 1e6:.2f} MB"


def _repo_path(path: Path) -> str:
    """`path` as typed from the repository root (absolute when outside it)."""
    path = Path(path).resolve()
    try:
        return str(path.relative_to(REPO)) or "."
    except ValueError:
        return str(path)


def target_text(scenario: str, t: dict) -> str:
    if scenario == "foveation":
        return (f"≥ {_pct(t['rate'])} of placements within {t['within_deg']:g}° in ≤ {t['saccades']} saccades "
                f"(ball within {t['eccentricity_deg']:g}° of the gaze)")
    if scenario == "neck":
        return f"head direction RMS error ≤ {t['rms_deg']:g}° following a slowly moving ball"
    if scenario == "reach":
        return f"≥ {_pct(t['rate'])} of trials with the palm within {100 * t['within_m']:g} cm of the ball in {t['time_s']:g} s"
    return (f"≥ {_pct(t['rate'])} of {t['shots']} cannon shots deflected (strict: first touched by a hand, forearm, foot or "
            "shank, and no torso, neck or head after it)")


def measured_text(scenario: str, r: dict, target: dict) -> str:
    """One scenario's headline figure from its eval JSON (the keys of web/src/eval/foveation.ts, neck.ts, reach.ts and
    cannon.ts), judged against the record's `target`."""
    if scenario == "foveation":
        return (f"{_pct(r['rate'])} ({r['foveated']}/{r['trials']}); median miss after 2 saccades "
                f"{r['miss_deg_after_saccade_2']['median']:.2f}°")
    if scenario == "neck":
        return f"RMS {r['rms_deg_mean']:.2f}° (mean of {r['trials']} trials of {r['path']['duration_s']:g} s; worst {r['rms_deg_max']:.2f}°)"
    if scenario == "reach":
        gap = r["closest_surface_m_median"]  # < 0: the palm inside the held ball
        where = f"{100 * gap:.1f} cm from" if gap >= 0 else f"{-100 * gap:.1f} cm inside"
        return f"{_pct(r['rate'])} ({r['reached']}/{r['trials']}); median closest palm {where} the ball's surface"
    text = f"{_pct(r['rate'])} ({r['deflected']}/{r['shots']}) strict; lenient {_pct(r['lenient']['rate'])} ({r['lenient']['deflected']}/{r['shots']})"
    if r["shots"] < target["shots"]:
        text += f" — only {r['shots']} shots, the target counts {target['shots']}"
    return text


def _verdict(passed: bool) -> str:
    return "**pass**" if passed else "**FAIL**"


# The counted scenarios' (successes, trials) keys in their eval JSON; the cannon's are the strict rule's.
COUNTED = {"foveation": ("foveated", "trials"), "reach": ("reached", "trials"), "cannon": ("deflected", "shots")}


# The scenarios whose figures stand beside the passive body's (controller none, the same trials).
PASSIVE = ("cannon", "reach")


def _pooled(scenario: str, records: list, target: dict):
    """(text, passed) of a scenario over several seeds' records: the counts summed (the neck: the mean RMS)."""
    rs = [r["scenarios"][scenario] for r in records]
    if scenario == "neck":
        rms = sum(r["rms_deg_mean"] for r in rs) / len(rs)
        return f"RMS {rms:.2f}° (mean)", rms <= target["rms_deg"]
    hit, of = COUNTED[scenario]
    n, total = sum(r[hit] for r in rs), sum(r[of] for r in rs)
    return f"{_pct(n / total)} ({n}/{total})", n / total >= target["rate"]


def _seed_cell(scenario: str, r: dict) -> str:
    if scenario == "neck":
        return f"RMS {r['rms_deg_mean']:.2f}°"
    hit, of = COUNTED[scenario]
    return f"{r[hit]}/{r[of]}"


def _lift(x: float) -> str:
    """A lift (a difference of rates) in percentage points, with its sign."""
    return f"{'+' if x >= 0 else '−'}{100 * abs(x):.0f} points"


def _share(n: int, of: int) -> str:
    return f"{_pct(n / of) if of else '—'} ({n}/{of})"


def passive_rows(scenario: str, rs: list) -> list:
    """[(rule, (hits, of), (passive hits, passive of))] of a PASSIVE scenario over the results `rs`
    (one seed's, or several pooled: the counts summed); [] where a result has no passive run."""
    if not rs or any(r.get("passive") is None for r in rs):
        return []
    total = lambda f: sum(f(r) for r in rs)  # noqa: E731
    if scenario == "cannon":
        shots, passive_shots = total(lambda r: r["shots"]), total(lambda r: r["passive"]["shots"])
        return [("strict", (total(lambda r: r["deflected"]), shots), (total(lambda r: r["passive"]["deflected"]), passive_shots)),
                ("lenient", (total(lambda r: r["lenient"]["deflected"]), shots),
                 (total(lambda r: r["passive"]["lenient"]["deflected"]), passive_shots))]
    return [("—", (total(lambda r: r["reached"]), total(lambda r: r["trials"])),
             (total(lambda r: r["passive"]["reached"]), total(lambda r: r["passive"]["trials"])))]


def passive_table(columns: list) -> list:
    """The table of the PASSIVE scenarios beside the passive body: `columns` [(label, [results per seed] per
    scenario {scenario: [...]})]: a row per label, scenario and rule with the rate, the passive rate and the lift."""
    lines = ["| controller | scenario | rule | measured | passive (`none`) | lift |", "|---|---|---|---|---|---|"]
    for label, per_scenario in columns:
        for sc in PASSIVE:
            rows = passive_rows(sc, per_scenario[sc])
            if not rows:
                lines.append(f"| {label} | {sc} | — | — | not measured | — |")
            for rule, (n, of), (pn, pof) in rows:
                lift = _lift(n / of - pn / pof) if of and pof else "—"
                lines.append(f"| {label} | {sc} | {rule} | {_share(n, of)} | {_share(pn, pof)} | {lift} |")
    return lines


def controller_labels(manifest: dict) -> dict:
    """How the card names each controller in its tables."""
    return {"dnn": f"DNN (config `{manifest['config']}`)", "oracle": "oracle (IK / ID / QP)"}
