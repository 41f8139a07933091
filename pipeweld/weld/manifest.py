"""A job's output folder, declared once: each file, what it holds, how it is made.

Each job (weld, plan, diagnosis, cycle, design) declares one :class:`Manifest` of its
result type. The manifest makes the folder's contents (:meth:`Manifest.files`, which
:func:`pipeweld.weld.output_folder.write_output_folder` writes) and lists the files a
run writes with their notes (:meth:`Manifest.listed`, a report's Outputs section), so
that the two cannot drift apart. ``tests/outputs`` checks every manifest's top-level
names against :data:`pipeweld.outputs.location.PIPEWELD_OUTPUTS`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Generic, TypeVar

R = TypeVar("R")
Content = str | bytes


def _always(result: object) -> bool:
    return True


@dataclass(frozen=True)
class OutputFile(Generic[R]):
    """One file of an output folder.

    Attributes:
        name: its path in the folder (e.g. ``report.md``).
        note: what it holds, for the report's Outputs section.
        content: makes its content from the job's result.
        written: whether this run writes it (cheap: no content is made to tell).
    """

    name: str
    note: str
    content: Callable[[R], Content]
    written: Callable[[R], bool] = _always

    def listed(self, result: R) -> list[tuple[str, str]]:
        """(name, note) when this run writes it."""
        return [(self.name, self.note)] if self.written(result) else []

    def files(self, result: R) -> dict[str, Content]:
        """Its content, keyed by its name, when this run writes it."""
        return {self.name: self.content(result)} if self.written(result) else {}


@dataclass(frozen=True)
class OutputGroup(Generic[R]):
    """Files a stage made already, in one folder (e.g. ``plots/``, ``ros/``).

    Attributes:
        name: the folder, with its slash (e.g. ``plots/``).
        made: the files of this run from the result, path -> content, in listing order.
        note: what a file holds, from its path.
    """

    name: str
    made: Callable[[R], Mapping[str, Content]]
    note: Callable[[str], str]

    def listed(self, result: R) -> list[tuple[str, str]]:
        """(path, note) of each file of this run."""
        return [(path, self.note(path)) for path in self.made(result)]

    def files(self, result: R) -> dict[str, Content]:
        """The content of each file of this run, keyed by its path."""
        return dict(self.made(result))


@dataclass(frozen=True)
class Manifest(Generic[R]):
    """A job's output folder: its entries, in the order a report lists them."""

    entries: tuple[OutputFile[R] | OutputGroup[R], ...]

    def listed(self, result: R) -> list[tuple[str, str]]:
        """(path, note) of every file this run writes, in order."""
        return [item for entry in self.entries for item in entry.listed(result)]

    def names(self, result: R) -> list[str]:
        """The paths of every file this run writes, in order."""
        return [name for name, _ in self.listed(result)]

    def files(self, result: R) -> dict[str, Content]:
        """The folder's contents, path -> content."""
        out: dict[str, Content] = {}
        for entry in self.entries:
            out.update(entry.files(result))
        return out

    def top_level(self) -> tuple[str, ...]:
        """The names at the top of the folder, each once (a folder without its slash).

        A folder several entries write into (``plots/convergence.png`` and
        ``plots/pareto.png``) is one name.
        """
        return tuple(dict.fromkeys(entry.name.split("/", 1)[0] for entry in self.entries))
