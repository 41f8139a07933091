"""A procedure's weld in the reports: the sectors outside the qualified ranges as reasons."""

from __future__ import annotations

from tests.procedure_support import example_config


def test_a_sector_outside_the_qualified_range_makes_the_weld_not_feasible():
    from pipeweld.procedure.procedure_summary import summarize_procedure
    from pipeweld.procedure.wps_table import range_breaches
    from pipeweld.reports.pass_report import procedure_reasons

    narrow = example_config(travel_speed_range=[0.0045, 0.010])
    wps = summarize_procedure(narrow)
    reasons = procedure_reasons(range_breaches(wps.rows, narrow.procedure))
    assert reasons and len(reasons) == len(wps.reasons)
    for r, text in zip(reasons, wps.reasons, strict=True):
        assert r["check"] == "procedure_travel_speed" and r["message"] == text
        assert not 0.0045 <= r["value"] <= 0.010
