"""The procedure's arcs as seams, their sectors by sample, and a refusal naming the pass."""

from __future__ import annotations

import numpy as np
import pytest

from pipeweld.exceptions import InfeasiblePath
from pipeweld.procedure.arc_plans import plan_arcs, sample_sectors, seam_of_arc
from pipeweld.procedure.pass_paths import pass_paths
from pipeweld.procedure.wps_table import first_sector_numbers, procedure_timings
from tests.procedure_support import example_config


def test_each_arcs_seam_is_the_arc_at_its_radius():
    cfg = example_config()
    for arc in pass_paths(cfg):
        seam = seam_of_arc(cfg, arc)
        assert (seam.phi_start, seam.phi_end, seam.radius) == (arc.phi_start, arc.phi_end,
                                                               arc.radius)
        assert seam.wrist_radius == pytest.approx(arc.radius + cfg.robot.lengths[4], abs=1e-15)


def test_sample_sectors_against_a_brute_force_scan():
    cfg = example_config()
    rng = np.random.default_rng(7)
    for arc in pass_paths(cfg):
        phi = arc.phi_start + arc.sign * rng.uniform(0.0, arc.span, 400)
        got = sample_sectors(arc, phi)
        for p, k in zip(phi, got, strict=True):
            inside = [i for i, s in enumerate(arc.sectors)
                      if min(s.phi_start, s.phi_end) <= p <= max(s.phi_start, s.phi_end)]
            assert int(k) in inside


def test_first_sector_numbers_are_procedure_csvs():
    cfg = example_config()
    arcs = pass_paths(cfg)
    numbers = [t.rows[0].sector_number for t in procedure_timings(cfg)]
    assert list(first_sector_numbers(arcs)) == numbers
    assert numbers[:2] == [1, 1 + len(arcs[0].sectors)]  # half B follows half A


def test_a_refused_arc_names_its_pass_and_half():
    cfg = example_config()
    calls = []

    def plan(c, seam):
        calls.append(seam.radius)
        if len(calls) == 3:
            raise InfeasiblePath("out of reach", phi=1.0)
        from types import SimpleNamespace

        return SimpleNamespace(seam=seam)

    with pytest.raises(InfeasiblePath) as caught:
        plan_arcs(cfg, plan)
    assert "procedure.passes[1] (hot, half A)" in caught.value.reason
    assert "out of reach" in caught.value.reason and caught.value.phi == 1.0
    assert calls[2] == pass_paths(cfg)[2].radius
