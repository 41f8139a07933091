"""design_report.md: the configured arm and the design side by side, and every round.

Rendered from the design summary (design.json), so that every number in the report
is the number in the JSON.
"""

from __future__ import annotations

from pipeweld.design.summary_types import (
    ConfiguredColumn,
    DesignColumn,
    DesignSummary,
    OptimizationSummary,
    RoundSummary,
)

#: The design criteria: summary key, label, unit, whether the value must be >= the limit.
CRITERIA = (
    ("motor_factor", "least motor safety factor (speed and holding)", "-", True),
    ("gearbox_factor", "least gearbox rating / load (rated and peak)", "-", True),
    ("inertia_ratio", "largest load-to-rotor inertia ratio", "-", False),
    ("link_factor", "least link safety factor", "-", True),
    ("buckling_factor", "least buckling factor (Euler, lateral-torsional)", "-", True),
    ("varying_deflection", "varying part of the tip deflection", "mm", False),
)


#: The picture of both arms (plots/best_arm.png, :mod:`pipeweld.design.arm_picture`).
BEST_ARM_LINES = (
    "![The configured arm and the design, each at its worst pose](plots/best_arm.png)", "",
    "plots/best_arm.png draws each arm in its plane at its worst pose: the sample of its "
    "weld with the largest peak abs(tau2) (the binding check is not known per sample); "
    "an arm without a weld path is drawn without a pose.", "")

#: A cell whose value is missing: the criterion was not computed for that column.
MISSING = "—"
#: The cells of a column whose round found no weld path: nothing was planned, so no
#: mass was sized and no effort computed.
NO_PATH = "no path"


def _value(value: float | bool | None, unit: str, missing: str = "-") -> str:
    if value is None:
        return missing
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int | float):
        return f"{value * 1000.0:.3g}" if unit == "mm" else f"{value:.4g}"
    return str(value)


def _number(value: float | None, spec: str, missing: str) -> str:
    """``value`` formatted with ``spec``, or ``missing`` when there is none."""
    return missing if value is None else format(value, spec)


def _parts(names: list[str], prefix: str, first: int) -> str:
    named = [f"{prefix}{k + first}: {n}" for k, n in enumerate(names) if n]
    return "<br>".join(named) if named else "none"


def _gap(column: ConfiguredColumn | DesignColumn) -> str:
    """What a missing cell of a column says: "no path" when its round planned nothing."""
    return NO_PATH if column["moving_mass"] is None else MISSING


def side_by_side(summary: DesignSummary) -> list[str]:
    """The table of the configured arm next to the design.

    A column whose round found no weld path (``moving_mass`` is None) says "no path"
    in its mass, effort and criteria cells; a criterion missing otherwise is a dash.
    """
    a, d, lim = summary["configured"], summary["design"], summary["limits"]
    ga, gd = _gap(a), _gap(d)
    none: list[float | None] = [None] * 6
    ea = none if a["peak_efforts"] is None else list(a["peak_efforts"])
    ed = none if d["peak_efforts"] is None else list(d["peak_efforts"])
    rows = ["| | configured arm | design | limit |", "|---|---|---|---|"]
    rows.append(f"| link lengths L2..L6 [m] | {', '.join(f'{v:.3f}' for v in a['link_lengths'])}"
                f" | {', '.join(f'{v:.3f}' for v in d['link_lengths'])} | |")
    picked = d["moving_mass"] is not None  # the design column's parts were sized
    profiles = _parts(d["profiles"], "link ", 2) if picked else NO_PATH
    actuators = _parts(d["actuators"], "q", 1) if picked else NO_PATH
    rows.append(f"| link sections | {a['sections']} | {profiles} | |")
    rows.append(f"| actuators | {_parts(a['actuators'], 'q', 1)} | {actuators} | |")
    rows.append(f"| moving mass [kg] | {_number(a['moving_mass'], '.2f', ga)} | "
                f"{_number(d['moving_mass'], '.2f', gd)} | |")
    for j in range(6):
        unit = "N" if j == 0 else "N m"
        rows.append(f"| peak abs(tau{j + 1}) [{unit}] | {_number(ea[j], '.4g', ga)} | "
                    f"{_number(ed[j], '.4g', gd)} | |")
    for key, label, unit, at_least in CRITERIA:
        sign = ">=" if at_least else "<="
        rows.append(f"| {label} [{unit}] | {_value(a['checks'].get(key), unit, ga)} | "
                    f"{_value(d['checks'].get(key), unit, gd)} | "
                    f"{sign} {_value(lim[key], unit, MISSING)} |")
    return rows


def failures_list(summary: DesignSummary) -> list[str]:
    """Every constraint the last round fails, the binding one first."""
    failures = summary["rounds"][-1]["failures"] if summary["rounds"] else []
    if not failures:
        return []
    return ["Constraints the design fails (each with the best part of the catalogue):", "",
            *[f"- {text}" for text in failures], ""]


def _changed(r: RoundSummary) -> str:
    if r["refusal"] is not None:
        return "none: the round found no weld path"
    if r["checked"]:
        return "none heavier asked for: the mounted parts checked on their own loads"
    return r["changed"] or "none (repeats)"


def rounds_table(summary: DesignSummary) -> list[str]:
    """One row per round: time, mass, peak tau2, what changed, whether its checks pass."""
    rows = ["| round | time [s] | moving mass [kg] | peak abs(tau2) [N m] | parts changed "
            "| checks pass |", "|---:|---:|---:|---:|---|---|"]
    for r in summary["rounds"]:
        gap = NO_PATH if r["moving_mass"] is None else MISSING
        peak = _number(None if r["peak_efforts"] is None else r["peak_efforts"][1], ".4g", gap)
        rows.append(f"| {r['index']} | {r['seconds']:.2f} | "
                    f"{_number(r['moving_mass'], '.2f', gap)} | {peak} | "
                    f"{_changed(r)} | {_value(r['ok'], '-', gap)} |")
    return rows


def search_table(summary: DesignSummary) -> list[str]:
    """The length search's trials, when it ran."""
    trials = summary.get("length_search")
    if not trials:
        return []
    rows = ["", "## Link-length search", "",
            f"L2..L6 scaled by one factor, the paper's ratios kept; the reach bound is "
            f"{summary['reach_scale']:.4f} (the tip reaches the seam's far side). Trials in "
            "the order they ran:", "",
            "| factor | arm length [m] | rounds | works | binding |", "|---:|---:|---:|---|---|"]
    for t in trials:
        rows.append(f"| {t['scale']:.4f} | {t['arm_length']:.3f} | {t['rounds']} | "
                    f"{_value(t['feasible'], '-')} | {t['binding'] or ''} |")
    return rows


def optimization_section(summary: DesignSummary) -> list[str]:
    """The search of ``design --optimize``: its budget, the best, why lighter ones failed."""
    o = summary.get("optimization")
    if o is None:
        return []
    fronted = o["objective"] == "pareto" and o["pareto"]["chosen"] is not None
    what = ("the member of the Pareto front with the largest least safety margin"
            if fronted else "the lightest working design")
    found = (f"trial {o['best']} is {what}" if o["best"] is not None
             else f"no candidate works; trial {o['nearest']} is the nearest")
    values = ", ".join([*(f"{k} {v:.4g} m" for k, v in o["variables"].items()),
                        f"construction side {o['side']}"])
    ranges = ", ".join([*(f"{k} [{lo:.4g}, {hi:.4g}] m" for k, (lo, hi) in o["ranges"].items()),
                        f"construction side {{{', '.join(o['sides'])}}}"])
    lines = ["## The search (design --optimize)", "",
             f"{o['trials']} candidates (Optuna "
             f"{'NSGA-II over moving mass and price' if o['objective'] == 'pareto' else 'TPE'}"
             f", seed {o['seed']}, batches of "
             f"{o['batch']} on {o['workers']} worker(s), {o['seconds']:.1f} s): "
             f"{o['screened_out']} screened out by the pose-free limits, {o['planned']} "
             f"passed to the sizing loop, {o['feasible']} working.", "",
             f"Ranges: {ranges}.", "",
             f"Found: {found} ({values}; moving mass "
             f"{_number(o['moving_mass'], '.4g', MISSING)} kg"
             f"{'' if not o['binding'] else '; binding: ' + o['binding']}).", ""]
    if o["lighter_failures"]:
        lines += ["Why the lighter candidates failed (candidates, binding constraint; those "
                  "never sized have no mass to compare):", "",
                  *(f"- {n}: {what}" for what, n in o["lighter_failures"].items()), ""]
    w = o["weld_check"]
    lines += [f"The weld job on this design (its verdict covers the path's joint limits, "
              f"clearances and collisions; the design's checks are the table above): "
              f"{'feasible' if w['feasible'] else 'not feasible'}"
              f"{'' if not w['reason'] else ' (' + w['reason'] + ')'}.", "",
              "history.csv and history.parquet list every candidate; "
              "plots/convergence.png draws their moving masses by trial and the best so far.",
              "", *pareto_section(o)]
    return lines


def pareto_section(o: OptimizationSummary) -> list[str]:
    """The Pareto front over moving mass and price, one row per member."""
    p = o["pareto"]
    left = (f" {p['unpriced']} working candidate(s) with a part without a list price are "
            "left out." if p["unpriced"] else "")
    if not p["members"]:
        return ["## Pareto front (moving mass, price)", "",
                f"No working candidate has a price: no front.{left}", ""]
    rows = ["## Pareto front (moving mass, price)", "",
            f"{len(p['members'])} of the {p['priced']} working candidates with a price are "
            f"on the front: none lighter and cheaper.{left} Price: the parts' list prices "
            f"in USD (profiles' EUR at {p['usd_per_eur']:g} USD/EUR; * an estimate). Least "
            "margin: the smallest factor by which a criterion of the table clears its "
            "limit. pareto.csv lists the front, plots/pareto.png draws it.", "",
            "| trial | moving mass [kg] | price [USD] | least margin [-] | binding check "
            "| distance, L2..L6 [m] | side |", "|---:|---:|---:|---:|---|---|---|"]
    for m in p["members"]:
        mark = " ← returned" if m["trial"] == o["best"] else ""
        rows.append(f"| {m['trial']}{mark} | {m['moving_mass']:.4g} | {m['price']:.0f}"
                    f"{'*' if m['price_estimated'] else ''} | "
                    f"{_number(m['least_margin'], '.3g', MISSING)} | "
                    f"{m['margin_check'] or MISSING} | "
                    f"{', '.join(f'{v:.3f}' for v in m['variables'].values())} | "
                    f"{m['side']} |")
    return [*rows, ""]


def binding_message(summary: DesignSummary) -> str:
    """What binds the design, in one line (a design that works may have no binding)."""
    binding = summary["binding"]
    return "no constraint binds" if binding is None else binding["message"]


def design_report(summary: DesignSummary) -> str:
    """The whole design_report.md."""
    ok = summary["feasible"]
    verdict = ("**The design works**: every check passes with the parts' own masses and "
               "reflected inertias in the model, and the sizing repeats its choice."
               if ok else f"**No working design**: {binding_message(summary)}.")
    if not summary["path_found"]:
        verdict += (" No round found a weld path, so no part was sized: the table has no "
                    "masses, efforts or criteria (\"no path\"). Change the pipe placement or "
                    "the link lengths until `pipeweld plan` finds a path.")
    lines = [f"# Design of the arm for '{summary['config_name']}'", "", verdict, "",
             f"{len(summary['rounds'])} round(s) of the sizing loop in "
             f"{summary['seconds']:.1f} s (objective: {summary['objective']}).", "",
             "## The configured arm and the design", "", *side_by_side(summary), "",
             "The configured arm's column is round 1: the arm as configured, with no "
             "actuator mounted unless the configuration names them.", "",
             *BEST_ARM_LINES,
             *failures_list(summary),
             "## Rounds", "", *rounds_table(summary), *search_table(summary), "",
             *optimization_section(summary)]
    if ok:
        lines += ["## Next", "", "`pipeweld weld --config design.yaml` runs the weld with "
                  "this design; bom.csv / bom.md list the parts.", ""]
    return "\n".join(lines)
