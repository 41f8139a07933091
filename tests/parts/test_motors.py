"""Tests of parts.motors: the packaged stepper catalogue."""

from __future__ import annotations

import numpy as np

from pipeweld.parts.motors import RAD_S_TO_RPM, load_catalogue, motors_by_name


def test_catalogue_is_real_sizes_with_sources():
    cat = load_catalogue()
    frames = {m.frame for m in cat}
    assert {"NEMA 17", "NEMA 23", "NEMA 34"} <= frames
    holding = [m.holding_torque for m in cat]
    assert holding == sorted(holding)
    for m in cat:
        assert m.part_number and m.manufacturer and m.datasheet
        assert m.pullout_source in ("datasheet curve", "estimate")
        assert max(m.pullout_torque) <= m.holding_torque
        assert list(m.pullout_rpm) == sorted(m.pullout_rpm)
        # beyond the curve: no torque
        assert m.pullout_torque_at(np.array([2 * m.pullout_rpm[-1] / RAD_S_TO_RPM]))[0] == 0.0
        # rotor and body: real magnitudes (NEMA 17 ~1e-5, NEMA 34 ~1e-4 kg m^2)
        assert 1e-6 < m.rotor_inertia < 1e-2
        assert 0.03 < m.body_length < 0.3
        assert 0.04 <= m.body_width <= 0.09
        assert "price" in m.estimates  # list prices are always estimates


def test_bigger_frames_have_bigger_rotors():
    by = motors_by_name()
    assert by["NEMA17-0.59Nm"].rotor_inertia < by["NEMA23-3.0Nm"].rotor_inertia
    assert by["NEMA23-3.0Nm"].rotor_inertia < by["NEMA34-9.0Nm-CL"].rotor_inertia
