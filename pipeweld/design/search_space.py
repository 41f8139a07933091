"""The variables of ``pipeweld design --optimize``: the plinth distance, L2..L6, the side.

:class:`SearchSpace` holds each variable's [smallest, largest] [m]: the plinth distance
(``pipe.distance``) within ``design.distance_range`` and each of L2..L6 within
``design.link_length_ranges``. Empty ranges are derived from the configured arm: the
distance within [0.3, 1.0] x ``pipe.distance``, each length within
``design.length_scale_range`` x its configured value (L6 no shorter than the torch and
its stickout plus :data:`TORCH_MARGIN`). A variable whose two ends are equal
is fixed (the tests' one-variable problems). The construction side (``construction.side``,
the world direction in which each next link is mounted) is a categorical variable, one of
:data:`SIDES`, when the construction is stacked; a coplanar arm has every link in one
plane, so its side changes nothing and stays the configured one. The parts are not
variables: the fixed-point loop picks them inside each candidate
(:mod:`pipeweld.design.candidate`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from pipeweld.config.job_config import Config
from pipeweld.exceptions import ConfigError

if TYPE_CHECKING:
    from optuna.distributions import BaseDistribution

__all__ = [
    "DEFAULT_DISTANCE_FACTORS",
    "DEFAULT_SIDE",
    "NAMES",
    "SIDE",
    "SIDES",
    "SearchSpace",
    "TORCH_MARGIN",
    "Variables",
    "candidate_config",
]

#: The distance range when ``design.distance_range`` is empty, as factors on pipe.distance.
DEFAULT_DISTANCE_FACTORS = (0.3, 1.0)

#: The least length of link 6 beyond the torch and its stickout, in derived ranges [m].
TORCH_MARGIN = 0.01

#: The names of the variables, in their order (history.csv's columns).
NAMES = ("distance", "L2", "L3", "L4", "L5", "L6")
#: The name of the categorical variable, the construction side (history.csv's column).
SIDE = "side"
#: The construction sides (``construction.side``'s choices), in the order Optuna offers them.
SIDES = ("+y", "-y")
#: ``construction.side``'s default: the side of a :class:`Variables` or a
#: :class:`SearchSpace` built without one (the tests' problems).
DEFAULT_SIDE = "+y"


@dataclass(frozen=True)
class Variables:
    """One candidate's variables.

    Attributes:
        distance: the plinth distance ``pipe.distance`` [m].
        lengths: L2..L6 [m].
        side: the construction side ``construction.side``, one of :data:`SIDES`.
    """

    distance: float
    lengths: tuple[float, ...]
    side: str = DEFAULT_SIDE

    def values(self) -> dict[str, float]:
        """Name -> value [m], in :data:`NAMES` order."""
        return dict(zip(NAMES, (self.distance, *self.lengths), strict=True))


@dataclass(frozen=True)
class SearchSpace:
    """Each variable's [smallest, largest] [m].

    Attributes:
        distance: of the plinth distance.
        lengths: of each of L2..L6.
        sides: the construction sides tried (one: fixed at it).
    """

    distance: tuple[float, float]
    lengths: tuple[tuple[float, float], ...]
    sides: tuple[str, ...] = (DEFAULT_SIDE,)

    @classmethod
    def of(cls, cfg: Config) -> SearchSpace:
        """The ranges of ``cfg`` (empty ones derived from the configured arm).

        Raises:
            ConfigError: naming ``design.link_length_ranges[4]`` (or
                ``design.length_scale_range`` when L6's range is derived) when no length of
                link 6 in its range holds the torch: every candidate would be invalid.
        """
        d = cfg.design
        if d.distance_range:
            lo, hi = d.distance_range
        else:
            lo, hi = (f * cfg.pipe.distance for f in DEFAULT_DISTANCE_FACTORS)
        if d.link_length_ranges:
            lengths = tuple((float(a), float(b)) for a, b in d.link_length_ranges)
        else:
            s_lo, s_hi = d.length_scale_range
            lengths = tuple((s_lo * v, s_hi * v) for v in cfg.robot.link_lengths)
            # link 6 holds the torch: no shorter than it and its stickout, and a margin
            l6_min = cfg.torch.length + cfg.torch.stickout + TORCH_MARGIN
            if lengths[4][0] < l6_min < lengths[4][1]:
                lengths = (*lengths[:4], (l6_min, lengths[4][1]))
        _check_torch_fits(cfg, lengths[4][1])
        sides = SIDES if cfg.construction.kind == "stacked" else (cfg.construction.side,)
        return cls((float(lo), float(hi)), lengths, sides)

    def bounds(self) -> dict[str, tuple[float, float]]:
        """Name -> (smallest, largest) [m], in :data:`NAMES` order."""
        return dict(zip(NAMES, (self.distance, *self.lengths), strict=True))

    def free(self) -> dict[str, tuple[float, float]]:
        """The numeric variables the optimiser samples: those whose ends differ."""
        return {k: b for k, b in self.bounds().items() if b[0] < b[1]}

    def distributions(self) -> dict[str, BaseDistribution]:
        """Optuna's distribution of each free variable: floats, and the side when free."""
        # Here, not at the top: Optuna ~0.5 s more on `pipeweld --help`.
        from optuna.distributions import CategoricalDistribution, FloatDistribution

        out: dict[str, BaseDistribution] = {
            k: FloatDistribution(lo, hi) for k, (lo, hi) in self.free().items()}
        if len(self.sides) > 1:
            out[SIDE] = CategoricalDistribution(self.sides)
        return out

    def start(self, cfg: Config) -> dict[str, float | str] | None:
        """The configured arm as values of the free variables, when it lies in the ranges.

        The search tries it first, so that it never returns an arm worse than the one
        configured when that one works; its side is the configured one.
        """
        configured = Variables(cfg.pipe.distance, tuple(cfg.robot.link_lengths)).values()
        free = self.free()
        side = cfg.construction.side
        if (all(lo <= configured[k] <= hi for k, (lo, hi) in free.items())
                and side in self.sides):
            start: dict[str, float | str] = {k: float(configured[k]) for k in free}
            if len(self.sides) > 1:
                start[SIDE] = side
            return start
        return None

    def variables(self, sampled: dict[str, float | str]) -> Variables:
        """The candidate of ``sampled`` values (a fixed variable at its one value)."""
        v = {k: float(sampled.get(k, lo)) for k, (lo, _) in self.bounds().items()}
        return Variables(v["distance"], tuple(v[k] for k in NAMES[1:]),
                         str(sampled.get(SIDE, self.sides[0])))


def _check_torch_fits(cfg: Config, l6_max: float) -> None:
    """Refuse an L6 range [m] whose largest length is no longer than the torch and stickout."""
    torch = cfg.torch.length + cfg.torch.stickout
    if l6_max > torch:
        return
    d = cfg.design
    field, value = (("design.link_length_ranges[4]", list(d.link_length_ranges[4]))
                    if d.link_length_ranges else
                    ("design.length_scale_range", list(d.length_scale_range)))
    raise ConfigError(field, value, f"a range of L6 reaching beyond torch.length + "
                      f"torch.stickout = {torch:.6g} m (link 6 holds the torch; its range "
                      f"ends at {l6_max:.6g} m)")


def candidate_config(cfg: Config, v: Variables) -> Config:
    """``cfg`` with the candidate's plinth distance, link lengths and construction side.

    Raises:
        ConfigError: when the candidate's configuration is not valid (e.g. the torch no
            longer fits on link 6).
    """
    return cfg.replace(**{"pipe.distance": v.distance, "robot.link_lengths": list(v.lengths),
                          "construction.side": v.side, "design.optimize": False})
