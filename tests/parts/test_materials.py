"""Tests of pipeweld.parts.materials: the packaged material table."""

from __future__ import annotations

import pytest

from pipeweld.exceptions import ConfigError
from pipeweld.parts.materials import get_material, load_materials


def test_materials_table():
    table = load_materials()
    assert set(table) >= {"pmma", "al6061_t6"}
    pmma = table["pmma"]
    assert pmma.density == pytest.approx(1190.0)
    assert pmma.youngs_modulus == pytest.approx(3.2e9)
    assert pmma.strength == pytest.approx(70e6)
    assert table["al6061_t6"].strength == pytest.approx(276e6)
    assert all(m.source for m in table.values())
    with pytest.raises(ConfigError, match="structure.material"):
        get_material("balsa")
