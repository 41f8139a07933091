"""history.csv and .parquet: the same table, read back to the same candidates; the pick."""

from __future__ import annotations

import csv
import io
import math

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from pipeweld.design.candidate import CandidateResult
from pipeweld.design.history import (
    COLUMNS,
    history_csv,
    history_parquet,
    lighter_failures,
    pick,
    read_history,
)
from pipeweld.design.screen import ScreenVerdict
from pipeweld.design.search_space import Variables
from pipeweld.exceptions import ConfigError

V = Variables(1.25, (0.5, 0.4, 0.3, 0.3, 0.3))
RESULTS = [
    CandidateResult(0, V, ScreenVerdict("reach", 0.125), False, None, 3.0,
                    "pose-free reach limit missed by 0.125 m", None, 1e-4),
    CandidateResult(1, V, ScreenVerdict(None, 0.0), False, 9.5, 3.5,
                    "varying tip deflection: 2 > 1 mm required, off by 2x", 2.0, 12.5),
    CandidateResult(2, V, ScreenVerdict(None, 0.0), True, 11.0, 4.0, "", None, 10.0,
                    price=1234.5, price_estimated=True, least_margin=1.25,
                    margin_check="motor_factor"),
    CandidateResult(3, V, None, False, None, None, "invalid configuration: x", None, 0.0),
]


def test_history_round_trips(tmp_path):
    path = tmp_path / "history.csv"
    path.write_text(history_csv(RESULTS))
    back = read_history(path)
    assert back == [r for r in RESULTS]  # outcome None in both
    assert [r.constraints for r in back] == [r.constraints for r in RESULTS]


def _csv_value(text: str, kind: pa.DataType):
    """A CSV cell as the Parquet column's type would hold it (None where it is empty)."""
    if text == "":
        return None
    if kind == pa.bool_():
        return {"1": True, "0": False}[text]
    if kind == pa.int64():
        return int(text)
    return float(text) if kind == pa.float64() else text


def test_the_parquet_holds_the_csvs_table_typed_with_nulls_where_it_is_empty():
    odd = CandidateResult(4, Variables(2.0, (0.5, 0.4, 0.3, 0.3, 0.3)), ScreenVerdict(None, 0.0),
                          False, math.inf, 3.5, "no convergence", math.nan, 2.0)
    results = [*RESULTS, odd]
    rows = list(csv.reader(io.StringIO(history_csv(results))))
    table = pq.read_table(io.BytesIO(history_parquet(results)))
    assert table.column_names == rows[0] == list(COLUMNS)
    types = dict(zip(table.column_names, table.schema.types, strict=True))
    assert types["trial"] == pa.int64() and types["feasible"] == pa.bool_()
    assert types["verdict"] == types["binding"] == pa.string()
    assert all(types[k] == pa.float64() for k in ("distance", "L6", "moving_mass", "seconds"))
    back = table.to_pylist()
    assert len(back) == len(rows) - 1 == len(results)
    for row, got in zip(rows[1:], back, strict=True):
        assert got == {k: _csv_value(v, types[k]) for k, v in zip(rows[0], row, strict=True)}
    # nulls exactly where the CSV is empty: no binding when it works, no NaN nor inf
    assert back[2]["binding"] is None and back[3]["screen_miss"] is None
    assert back[4]["moving_mass"] is None and back[4]["shortfall"] is None
    assert back[2]["price"] == 1234.5 and back[2]["price_estimated"] is True
    assert back[1]["price"] is None and back[1]["margin_check"] is None
    assert table.column("shortfall").null_count == sum(
        row[COLUMNS.index("shortfall")] == "" for row in rows[1:])


def test_constraints_say_by_how_much():
    reach, loop, works, invalid = (r.constraints for r in RESULTS)
    assert reach[0] == 0.125 and reach[1] > 0.0
    assert loop == (0.0, pytest.approx(0.6931471805599453))  # log 2
    assert works == (0.0, 0.0) and invalid[1] > 0.0


def test_pick_and_lighter_failures():
    best = pick(RESULTS)
    assert best.number == 2
    assert lighter_failures(RESULTS, best) == {"varying tip deflection": 1,
                                               "not sized: screened: reach": 1,
                                               "not sized: invalid configuration": 1}
    assert pick([RESULTS[0], RESULTS[1]]).number == 1  # nearest: no reach miss
    no_path = CandidateResult(4, V, ScreenVerdict(None, 0.0), False, None, 3.0,
                              "weld path (the planner finds no path: ...)", None, 5.0)
    # a design sized and off by 2x is nearer than one the planner refused
    assert pick([no_path, RESULTS[1]]).number == 1


def test_unreadable_history_is_a_config_error(tmp_path):
    path = tmp_path / "history.csv"
    path.write_text("a,b\n1,2\n")
    with pytest.raises(ConfigError, match="--resume"):
        read_history(path)


def test_the_side_round_trips_through_the_history(tmp_path):
    minus = Variables(0.8, (0.5, 0.4, 0.3, 0.3, 0.3), "-y")
    results = [CandidateResult(0, minus, ScreenVerdict(None, 0.0), True, 7.0, 3.0, "", None,
                               1.0), *RESULTS]
    path = tmp_path / "history.csv"
    path.write_text(history_csv(results))
    back = read_history(path)
    assert back == results
    assert [r.variables.side for r in back] == ["-y", "+y", "+y", "+y", "+y"]
    column = [row["side"] for row in csv.DictReader(io.StringIO(history_csv(results)))]
    assert column == ["-y", "+y", "+y", "+y", "+y"]
    table = pq.read_table(io.BytesIO(history_parquet(results)))
    assert table.column("side").to_pylist() == column


@pytest.mark.parametrize("bad", ["+z", "", "y"])
def test_an_unknown_side_in_a_history_is_a_config_error_naming_the_column(tmp_path, bad):
    rows = list(csv.DictReader(io.StringIO(history_csv(RESULTS))))
    rows[1]["side"] = bad
    out = io.StringIO()
    w = csv.DictWriter(out, COLUMNS, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    path = tmp_path / "history.csv"
    path.write_text(out.getvalue())
    with pytest.raises(ConfigError, match="--resume") as exc:
        read_history(path)
    assert exc.value.field == "--resume"
    assert f"trial 1: column 'side' is {bad!r}" in str(exc.value)


def test_a_resumed_history_with_an_unknown_side_is_exit_2_naming_the_column(tmp_path, capsys):
    from pipeweld.cli import main

    out = tmp_path / "out"
    out.mkdir()
    text = history_csv(RESULTS).replace(",+y,", ",+x,", 1)
    (out / "history.csv").write_text(text)
    status = main(["design", "--optimize", "--resume", "--quiet", "-o", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1, err
    assert "--resume" in err[0] and "trial 0: column 'side' is '+x'" in err[0], err
