"""Tests of parts.gearboxes: the packaged gearbox catalogue."""

from __future__ import annotations

from pipeweld.parts.gearboxes import gearboxes_by_name, load_gearboxes


def test_catalogue_covers_strain_wave_and_planetary_to_several_hundred_newton_metres():
    cat = load_gearboxes()
    assert {g.kind for g in cat} == {"strain_wave", "planetary"}
    assert len({g.name for g in cat}) == len(cat)
    # the paper's arm with its motors mounted needs ~233-400 N m at q2
    assert max(g.rated_torque for g in cat) >= 400.0
    assert sum(g.peak_torque >= 400.0 for g in cat) >= 5
    for g in cat:
        assert g.datasheet and g.manufacturer and g.motor_frames
        assert 0.5 <= g.efficiency <= 1.0
        assert 0.0 < g.rated_torque <= g.peak_torque
        assert g.ratio >= 1.0 and g.mass > 0.0 and g.input_inertia > 0.0
        assert "torques" in g.estimates  # transcribed from memory: said so
    peaks = [g.peak_torque for g in cat]
    assert peaks == sorted(peaks)


def test_names_carry_size_and_ratio():
    g = gearboxes_by_name()["CSG-32-100"]
    assert (g.ratio, g.kind, g.series) == (100.0, "strain_wave", "Harmonic Drive CSG-2UH")
    assert g.fits("NEMA 34") and not g.fits("NEMA 17")
    ple = gearboxes_by_name()["PLE120-100"]
    assert ple.efficiency == 0.94 and ple.kind == "planetary"  # two stages
