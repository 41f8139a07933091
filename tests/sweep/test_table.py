from __future__ import annotations

import csv
import io

import pyarrow.parquet as pq

from pipeweld.sweep.spec import load_spec
from pipeweld.sweep.table import (
    PARTS_DIR,
    TABLE_CSV,
    TABLE_PARQUET,
    PartWriter,
    csv_table_text,
    read_rows,
    table_columns,
    write_table,
)
from tests.sweep.support import write_spec


def _rows(columns, n):
    rows = []
    for i in range(n):
        row = {name: None for name, _ in columns}
        row.update({"index": i, "digest": f"d{i}", "pipe.diameter": 0.5 + i,
                    "pipe.distance": 3.0, "feasible": i % 2 == 0, "reason": "" if i % 2 == 0
                    else "planner", "min_clearance": 0.1 * i if i % 2 == 0 else None,
                    "motor_q2": "NEMA34, closed loop" if i == 0 else "", "seconds": 1.0 / 3.0})
        rows.append(row)
    return rows


def test_parts_stream_then_the_table_replaces_them(tmp_path):
    spec = load_spec(write_spec(tmp_path))
    columns = table_columns(spec)
    rows = _rows(columns, 5)
    writer = PartWriter(tmp_path, columns)
    for row in reversed(rows[:3]):  # finishing order
        writer.add(row)
    writer.flush()
    writer.add(rows[3])
    writer.flush()
    parts = sorted(p.name for p in (tmp_path / PARTS_DIR).iterdir())
    assert parts == ["part-000000.parquet", "part-000001.parquet"]
    assert sorted(r["index"] for r in read_rows(tmp_path)) == [0, 1, 2, 3]
    assert PartWriter(tmp_path, columns).next == 2  # a resumed run numbers on
    (tmp_path / PARTS_DIR / "part-000002.parquet").write_bytes(b"cut short")  # a crash
    assert len(read_rows(tmp_path)) == 4
    write_table(tmp_path, list(reversed(rows)), columns)
    assert not (tmp_path / PARTS_DIR).exists()
    table = pq.read_table(tmp_path / TABLE_PARQUET)
    assert table.column_names == [n for n, _ in columns]
    assert table.to_pylist() == rows  # sorted by index, nulls kept, floats exact
    assert read_rows(tmp_path) == rows


def test_csv_cells(tmp_path):
    spec = load_spec(write_spec(tmp_path))
    columns = table_columns(spec)
    rows = _rows(columns, 2)
    text = csv_table_text(rows, columns)
    back = list(csv.DictReader(io.StringIO(text)))
    assert back[0]["feasible"] == "true" and back[1]["feasible"] == "false"
    assert back[1]["min_clearance"] == "" and back[0]["min_clearance"] == "0.0"
    assert back[0]["seconds"] == repr(1.0 / 3.0) and back[0]["motor_q2"] == "NEMA34, closed loop"
    write_table(tmp_path, rows, columns)
    assert (tmp_path / TABLE_CSV).read_text() == text
