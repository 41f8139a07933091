"""history.csv and history.parquet of ``design --optimize``, and what the report says of it.

One row per candidate in trial order (:func:`history_rows`): its variables [m] and its
construction side, the screen's verdict and miss [m], whether it works, its moving mass
[kg], the binding constraint and its shortfall, the seconds it took [s], the working
design's price [USD] and whether it is estimated, the least safety margin [-] and its
check (:mod:`pipeweld.design.merit`). The CSV and the Parquet file hold the same table; a
missing value is an empty CSV cell and a Parquet null, never NaN. :func:`read_history`
reads the CSV back (``--resume``).
"""

from __future__ import annotations

import csv
import io
import math
from collections import Counter
from pathlib import Path

from pipeweld.design.candidate import CandidateResult
from pipeweld.design.screen import ScreenVerdict
from pipeweld.design.search_space import NAMES, SIDE, SIDES, Variables
from pipeweld.exceptions import ConfigError
from pipeweld.outputs.parquet_table import Cell, Column, parquet_bytes

__all__ = [
    "COLUMNS",
    "HISTORY_COLUMNS",
    "history_csv",
    "history_parquet",
    "history_rows",
    "lighter_failures",
    "pick",
    "read_history",
]

#: The history's columns and their kinds (:data:`pipeweld.outputs.parquet_table.KINDS`),
#: history.csv's and history.parquet's.
HISTORY_COLUMNS: tuple[Column, ...] = (
    ("trial", "int"), *((name, "float") for name in NAMES), (SIDE, "str"), ("verdict", "str"),
    ("screen_miss", "float"), ("feasible", "bool"), ("moving_mass", "float"),
    ("bare_mass", "float"), ("binding", "str"), ("shortfall", "float"), ("seconds", "float"),
    ("price", "float"), ("price_estimated", "bool"), ("least_margin", "float"),
    ("margin_check", "str"))
#: history.csv's columns.
COLUMNS = tuple(name for name, _ in HISTORY_COLUMNS)


def _num(v: float | None) -> float | None:
    return None if v is None or not math.isfinite(v) else float(v)


def history_rows(results: list[CandidateResult]) -> list[dict[str, Cell]]:
    """One row per candidate, column -> typed cell (None: none, e.g. no mass, no binding)."""
    rows: list[dict[str, Cell]] = []
    for r in results:
        values: list[Cell] = [
            r.number, *(_num(x) for x in r.variables.values().values()), r.variables.side,
            r.verdict,
            _num(None if r.screen is None else r.screen.miss), r.feasible, _num(r.moving_mass),
            _num(r.bare_mass), r.binding or None, _num(r.shortfall), _num(r.seconds),
            _num(r.price), r.price_estimated, _num(r.least_margin), r.margin_check or None]
        rows.append(dict(zip(COLUMNS, values, strict=True)))
    return rows


def _text(cell: Cell) -> str:
    """A CSV cell: full-precision floats, 1/0 for a bool, empty for None."""
    if cell is None:
        return ""
    if isinstance(cell, bool):
        return str(int(cell))
    return repr(cell) if isinstance(cell, float) else str(cell)


def history_csv(results: list[CandidateResult]) -> str:
    """history.csv's text (full-precision numbers; empty cells where there is none)."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(COLUMNS)
    for row in history_rows(results):
        w.writerow([_text(row[name]) for name in COLUMNS])
    return out.getvalue()


def history_parquet(results: list[CandidateResult]) -> bytes:
    """history.parquet's bytes: history.csv's table, typed, nulls where the CSV is empty."""
    return parquet_bytes(history_rows(results), HISTORY_COLUMNS)


def _opt(text: str) -> float | None:
    return None if text == "" else float(text)


def _side(row: dict[str, str]) -> str:
    """The side cell of a history.csv row, one of :data:`SIDES`."""
    text = row[SIDE]
    if text not in SIDES:
        raise ValueError(f"trial {row['trial']}: column {SIDE!r} is {text!r}, not one of "
                         f"{', '.join(SIDES)}")
    return text


def _row(row: dict[str, str]) -> CandidateResult:
    verdict = row["verdict"]
    screen = None if verdict == "invalid" else ScreenVerdict(
        verdict.removeprefix("screened: ") if verdict.startswith("screened") else None,
        float(row["screen_miss"] or 0.0))
    return CandidateResult(
        int(row["trial"]), Variables(float(row["distance"]),
                                     tuple(float(row[k]) for k in NAMES[1:]), _side(row)),
        screen, row["feasible"] == "1", _opt(row["moving_mass"]), _opt(row["bare_mass"]),
        row["binding"], _opt(row["shortfall"]), float(row["seconds"]), None,
        _opt(row["price"]), row["price_estimated"] == "1", _opt(row["least_margin"]),
        row["margin_check"])


def read_history(path: Path) -> list[CandidateResult]:
    """The candidates of a history.csv (without their loops' rounds).

    Raises:
        ConfigError: naming ``--resume`` when the file is not a history.csv (a column
            missing, a cell that is not of its column, e.g. a side not in :data:`SIDES`).
    """
    try:
        with path.open(newline="") as f:
            rows = list(csv.DictReader(f))
        return [_row(r) for r in rows]
    except (OSError, KeyError, ValueError) as exc:
        raise ConfigError("--resume", str(path), f"a readable history.csv ({exc})") from None


def pick(results: list[CandidateResult]) -> CandidateResult:
    """The lightest working candidate, or else the nearest: least (reach miss, excess)."""
    works = [r for r in results if r.feasible]
    if works:
        return min(works, key=lambda r: (r.objective, r.number))
    return min(results, key=lambda r: (r.constraints, r.number))


def lighter_failures(results: list[CandidateResult], chosen: CandidateResult) -> dict[str, int]:
    """Per binding constraint (its name), how many failing candidates were lighter.

    Lighter: sized with a smaller moving mass than ``chosen``'s. The candidates that were
    never sized (screened out, refused by the planner, invalid) have no mass to compare;
    they are counted under ``not sized: <why>``.
    """
    def what(r: CandidateResult) -> str:
        if r.screen is not None and not r.screen.passed:
            return r.verdict
        return r.binding.split(":")[0].split(" (")[0] if r.binding else r.verdict

    mass = chosen.moving_mass
    lighter = [what(r) for r in results if not r.feasible and r.moving_mass is not None
               and (mass is None or r.moving_mass < mass)]
    unsized = [f"not sized: {what(r)}" for r in results if r.moving_mass is None]
    return dict(Counter(lighter).most_common() + Counter(unsized).most_common())
