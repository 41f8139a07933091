"""Tests of parts.gearboxes: the packaged gearbox catalogue and its loader."""

from __future__ import annotations

import pytest
import yaml

from pipeweld.exceptions import ConfigError
from pipeweld.parts import gearboxes
from pipeweld.parts.gearboxes import ESTIMABLE, gearboxes_by_name, load_gearboxes


def test_catalogue_covers_strain_wave_planetary_and_cycloidal_to_thousands_of_newton_metres():
    cat = load_gearboxes()
    assert {g.kind for g in cat} == {"strain_wave", "planetary", "cycloidal"}
    assert len({g.name for g in cat}) == len(cat)
    # a 6 m arm's root moment: a few thousand N m (issue 25)
    assert max(g.rated_torque for g in cat) >= 1500.0
    assert sum(g.peak_torque >= 2000.0 for g in cat) >= 5
    for g in cat:
        assert g.datasheet and g.manufacturer and g.motor_frames
        assert 0.5 <= g.efficiency <= 1.0
        assert 0.0 < g.rated_torque <= g.peak_torque
        assert g.momentary_torque is None or g.momentary_torque >= g.peak_torque
        assert g.ratio >= 1.0 and g.mass > 0.0 and g.input_inertia > 0.0
        assert g.estimates <= set(ESTIMABLE)
        assert "price" in g.estimates or g.price is None  # list prices are estimates
    peaks = [g.peak_torque for g in cat]
    assert peaks == sorted(peaks)


def test_issue_25_corrections_are_in_the_data_and_not_flagged():
    by = gearboxes_by_name()
    checked = {  # name: (rated, repeated peak) from the datasheet tables the issue names
        "CSG-40-50": (178.0, 523.0), "CSG-40-80": (268.0, 675.0),
        "CSG-40-100": (345.0, 738.0), "CSG-40-120": (382.0, 802.0), "CSG-40-160": (382.0, 841.0),
        "CSG-50-80": (484.0, 1223.0), "CSG-50-100": (611.0, 1274.0),
        "CSG-50-120": (688.0, 1404.0), "CSG-50-160": (688.0, 1534.0),
        "PLE60-10": (15.0, 24.0), "PLE80-10": (38.0, 61.0), "PLE160-8": (450.0, 720.0),
        "EG23-50": (25.0, 50.0), "EG34-50": (100.0, 200.0),
    }
    for name, (rated, peak) in checked.items():
        g = by[name]
        assert (g.rated_torque, g.peak_torque) == (rated, peak), name
        assert not g.estimated("rated_torque") and not g.estimated("peak_torque"), name
    assert by["CSG-14-100"].rated_torque == 10.0 and not by["CSG-14-100"].estimated("rated_torque")
    assert by["CSG-40-100"].momentary_torque == 1400.0
    assert by["CSG-50-100"].momentary_torque == 2678.0
    assert not by["CSG-50-100"].estimated("momentary_torque")
    assert by["CSG-50-80"].estimated("momentary_torque")  # per ratio, not per series
    assert (by["CSG-50-100"].mass, by["CSG-50-100"].length) == (8.9, 0.098)
    assert not by["CSG-50-100"].estimated("mass") and by["CSG-40-100"].estimated("mass")
    assert (by["PLE60-10"].mass, by["PLE80-10"].mass, by["PLE160-8"].mass) == (0.9, 2.1, 18.0)
    assert "PLE160-10" not in by
    assert by["PLE80-50"].mass > by["PLE80-10"].mass and by["PLE80-50"].estimated("mass")
    assert (by["EG23-50"].efficiency, by["EG34-50"].efficiency, by["EG23-10"].efficiency) == (
        0.94, 0.94, 0.96)
    assert not any(n.startswith("EG") and n.endswith("-100") for n in by)


def test_names_carry_size_and_ratio():
    g = gearboxes_by_name()["CSG-32-100"]
    assert (g.ratio, g.kind, g.series) == (100.0, "strain_wave", "Harmonic Drive CSG-2UH")
    assert g.fits("NEMA 34") and not g.fits("NEMA 17")
    ple = gearboxes_by_name()["PLE120-100"]
    assert ple.efficiency == 0.94 and ple.kind == "planetary"  # two stages
    rv = gearboxes_by_name()["RV-25N-107.66"]
    assert rv.ratio == 107.66 and rv.kind == "cycloidal"
    assert {f"CSG-{s}-100" for s in (45, 58, 65)} <= set(gearboxes_by_name())


def _load_with(monkeypatch, text: str) -> None:
    monkeypatch.setattr(gearboxes, "_catalogue_text", lambda: text)
    load_gearboxes.cache_clear()
    try:
        load_gearboxes()
    finally:
        load_gearboxes.cache_clear()


def _one_size(**size) -> str:
    base = {"size": "9", "mass": 1.0, "outer_diameter": 0.05, "length": 0.05,
            "input_inertia": 1e-6, "efficiency": 0.9, "motor_frames": ["NEMA 23"],
            "ratios": {10: [1.0, 2.0]}}
    series = {"series": "X", "prefix": "X", "kind": "planetary", "manufacturer": "m",
              "datasheet": "d", "backlash_arcmin": 1.0, "sizes": [{**base, **size}]}
    return yaml.safe_dump({"gearboxes": [series]})


@pytest.mark.parametrize(("size", "message"), [
    ({"estimates": ["weight"]}, "X9-10.estimates: invalid value 'weight'"),
    ({"ratios": {10: [3.0, 2.0]}}, "X9-10 ratios: invalid value [3.0, 2.0]"),
    ({"ratios": {10: [1.0]}}, "X9-10 ratios: invalid value [1.0]"),
])
def test_a_malformed_entry_is_one_line_naming_it(monkeypatch, size, message):
    with pytest.raises(ConfigError) as err:
        _load_with(monkeypatch, _one_size(**size))
    assert message in str(err.value) and "\n" not in str(err.value)


def test_a_flag_at_one_ratio_flags_that_ratio_only(monkeypatch):
    text = _one_size(ratios={10: [1.0, 2.0], 20: [1.0, 2.0, 3.0]},
                     estimates=["momentary_torque@20"], by_ratio={20: {"mass": 1.5}})
    monkeypatch.setattr(gearboxes, "_catalogue_text", lambda: text)
    load_gearboxes.cache_clear()
    gearboxes_by_name.cache_clear()
    try:
        by = gearboxes_by_name()
        assert by["X9-10"].estimates == frozenset() and by["X9-10"].momentary_torque is None
        assert by["X9-20"].estimates == {"momentary_torque"} and by["X9-20"].mass == 1.5
    finally:
        load_gearboxes.cache_clear()
        gearboxes_by_name.cache_clear()
