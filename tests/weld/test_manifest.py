"""Output manifests (pipeweld.weld.manifest): one declaration, the same files listed and made;
every job's names among the ones an output folder may hold (PIPEWELD_OUTPUTS)."""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field

import pytest

from pipeweld.cycle.cycle_job import CYCLE_OUTPUTS
from pipeweld.design.design_job import DESIGN_OUTPUTS
from pipeweld.outputs.location import PIPEWELD_OUTPUTS
from pipeweld.weld.diagnosis_job import DIAGNOSIS_OUTPUTS
from pipeweld.weld.manifest import Manifest, OutputFile, OutputGroup
from pipeweld.weld.plan_job import PLAN_OUTPUTS
from pipeweld.weld.procedure_job import PROCEDURE_OUTPUTS
from pipeweld.weld.weld_outputs import WELD_OUTPUTS


@dataclass
class Toy:
    text: str
    extra: bool
    plots: dict[str, bytes] = field(default_factory=dict)
    made: list[str] = field(default_factory=list)


def _content(name: str):
    def make(r: Toy) -> str:
        r.made.append(name)
        return f"{name}: {r.text}"
    return make


TOY = Manifest((
    OutputFile("a.txt", "the first", _content("a.txt")),
    OutputFile("b.txt", "", _content("b.txt"), lambda r: r.extra),
    OutputGroup("plots/", lambda r: r.plots, lambda name: f"plot {name}"),
    OutputFile("z.txt", "the last", _content("z.txt")),
))


@pytest.mark.parametrize("extra", [True, False])
def test_the_files_made_are_the_files_listed_in_the_declared_order(extra):
    toy = Toy("hi", extra, {"plots/q.png": b"q", "plots/a.png": b"a"})
    expected = ["a.txt", *(["b.txt"] if extra else []), "plots/q.png", "plots/a.png", "z.txt"]
    assert TOY.names(toy) == expected
    assert toy.made == []  # listing makes no content
    files = TOY.files(toy)
    assert list(files) == expected
    assert files["a.txt"] == "a.txt: hi" and files["plots/a.png"] == b"a"
    assert toy.made == [n for n in expected if n.endswith(".txt")]  # each made once
    assert TOY.listed(toy)[0] == ("a.txt", "the first")
    assert ("plots/q.png", "plot plots/q.png") in TOY.listed(toy)
    assert TOY.top_level() == ("a.txt", "b.txt", "plots", "z.txt")
    two = Manifest((OutputFile("plots/a.png", "", _content("a")),
                    OutputFile("plots/b.png", "", _content("b"))))
    assert two.top_level() == ("plots",)  # one folder, two entries


@pytest.mark.parametrize("manifest", [WELD_OUTPUTS, CYCLE_OUTPUTS, DESIGN_OUTPUTS,
                                      PLAN_OUTPUTS, DIAGNOSIS_OUTPUTS, PROCEDURE_OUTPUTS],
                         ids=["weld", "cycle", "design", "plan", "diagnosis", "procedure"])
def test_every_name_a_job_declares_may_be_replaced_in_an_output_folder(manifest):
    """An existing folder is replaced only when it holds nothing but PIPEWELD_OUTPUTS."""
    entries = [entry.name for entry in manifest.entries]
    assert len(set(entries)) == len(entries)
    names = manifest.top_level()
    assert len(set(names)) == len(names)
    for name in names:
        assert any(fnmatch.fnmatchcase(name, p) for p in PIPEWELD_OUTPUTS), name
