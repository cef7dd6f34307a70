"""The operability envelope of a frequency-domain screen (issue 24, item 6): the limiting Hs per Tp and heading,
with the criterion that governs it.

Each :class:`Criterion` bounds one screened response's most probable maximum (about its mean) over the screen's
duration: MPM <= ``allowed`` (m or rad; for a total-load criterion, the allowed value less the static one). The
screen is linear, so MPM = Hs x MPM per unit Hs (:attr:`cranes.hydro.screening.Screen.mpm_per_unit_hs`) and
each criterion's limiting Hs follows exactly: Hs_c = allowed / MPM per unit Hs. The envelope's OP_LIM is the
least over the criteria; a limit above the screen's largest Hs is reported as that Hs with the governing
criterion ``"none"`` (the linear screen is not extrapolated beyond the scatter it was given).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import CraneInputError, check_number

__all__ = ["Criterion", "Envelope", "operability_envelope", "utilisation", "SENSES"]

SENSES = ("abs", "up", "down")
"""How a criterion's response exceeds: in magnitude, upwards (a load above its static value), downwards (a
sling's tension below it): which way a mean response counts against the allowance (:meth:`Criterion.adverse`)."""


@dataclass(frozen=True)
class Criterion:
    """MPM of response ``response`` (a :attr:`Screen.names` entry) at most ``allowed`` (its units); ``name``
    labels it in the envelope (default the response's name)."""

    response: str
    allowed: float
    name: str = ""
    sense: str = "abs"

    def __post_init__(self):
        check_number(f"criterion {self.response!r} allowed", self.allowed, positive=True)
        if self.sense not in SENSES:
            raise CraneInputError(f"criterion {self.response!r}: sense must be one of {SENSES!r}, got {self.sense!r}")
        if not self.name:
            object.__setattr__(self, "name", self.response)

    def adverse(self, mean):
        """The part of a mean response (the wind's) that uses up the allowance: |mean| ('abs'), mean ('up':
        a total load's excess), -mean ('down': a sling's loss of tension)."""
        m = np.asarray(mean, dtype=float)
        return np.abs(m) if self.sense == "abs" else (m if self.sense == "up" else -m)


@dataclass(frozen=True)
class Envelope:
    """``tp`` (n_tp,) s, ``headings`` (n_headings,) rad; ``hs_limit`` (n_headings, n_tp) m: OP_LIM;
    ``governing`` (n_headings, n_tp) the governing criterion's name ('none': no criterion limits Hs within the
    screen's largest ``hs_max``); ``per_criterion`` {name: (n_headings, n_tp) limiting Hs, not capped}."""

    tp: np.ndarray
    headings: np.ndarray
    hs_limit: np.ndarray
    governing: np.ndarray
    per_criterion: dict
    hs_max: float
    duration: float

    def froude_scaled(self, scale: float) -> "Envelope":
        """The envelope at ``scale`` times the model's lengths (Froude: Hs x scale, Tp and the duration x
        sqrt(scale)): a model-scale screen's envelope at full scale."""
        lam = check_number("scale", scale, positive=True)
        return Envelope(tp=self.tp * math.sqrt(lam), headings=self.headings, hs_limit=self.hs_limit * lam,
                        governing=self.governing, per_criterion={k: v * lam for k, v in self.per_criterion.items()},
                        hs_max=self.hs_max * lam, duration=self.duration * math.sqrt(lam))

    def table(self) -> str:
        """The envelope as a text table: Tp rows, heading columns, OP_LIM (governing criterion)."""
        head = "Tp s    " + "".join(f"{math.degrees(h):>24.0f} deg" for h in self.headings)
        rows = [head]
        for j, t in enumerate(self.tp):
            cells = "".join(f"{self.hs_limit[i, j]:>10.3f} {self.governing[i, j]:>17.17}"
                            for i in range(self.headings.size))
            rows.append(f"{t:<8.3f}" + cells)
        return "\n".join(rows)


def operability_envelope(screen, criteria) -> Envelope:
    """The :class:`Envelope` of ``screen`` (:class:`cranes.hydro.screening.Screen`) under ``criteria``."""
    criteria = tuple(criteria)
    if not criteria:
        raise CraneInputError("operability_envelope needs at least one criterion")
    names = [c.name for c in criteria]
    if len(set(names)) != len(names):
        raise CraneInputError(f"criteria names must differ, got {names}")
    per = {}
    for c in criteria:
        if c.response not in screen.names:
            raise CraneInputError(f"criterion {c.name!r}: no response {c.response!r} in the screen (it has "
                                  f"{', '.join(screen.names)})")
        r = screen.names.index(c.response)
        if screen.wind is not None:
            per[c.name] = _windy_limit(screen, r, c)
            continue
        unit = screen.mpm_per_unit_hs[r]
        with np.errstate(divide="ignore"):
            per[c.name] = np.where(unit > 0, c.allowed / np.where(unit > 0, unit, 1.0), np.inf)
    stack = np.stack([per[n] for n in names])
    k = np.argmin(stack, axis=0)
    low = np.take_along_axis(stack, k[None], axis=0)[0]
    hs_max = float(screen.hs.max())
    governing = np.where(low > hs_max, "none", np.array(names, dtype=object)[k]).astype(str)
    return Envelope(tp=np.asarray(screen.tp), headings=np.asarray(screen.headings), hs_limit=np.minimum(low, hs_max),
                    governing=governing, per_criterion=per, hs_max=hs_max, duration=float(screen.duration))


def utilisation(screen, criterion: Criterion) -> np.ndarray:
    """(n_headings, n_tp, n_hs) the criterion's utilisation in each sea state of ``screen``: (the adverse mean
    wind response + the MPM) / allowed (the MPM alone without wind)."""
    r = screen.names.index(criterion.response)
    return (criterion.adverse(screen.mean[r])[:, None, None] + screen.mpm[r]) / criterion.allowed


def _windy_limit(screen, r: int, c: Criterion, iterations: int = 200) -> np.ndarray:
    """(n_headings, n_tp) the Hs at which the adverse mean plus the MPM of waves and gusts reaches the allowance
    (bisection; 0 where the wind alone exceeds it, inf where no Hs does within 1e6 x the screen's largest)."""
    room = c.allowed - c.adverse(screen.mean[r])[:, None] + np.zeros(screen.per_unit_hs.shape[1:])
    over = lambda hs: screen.mpm_at(r, hs) >= room                          # noqa: E731
    lo = np.zeros_like(room)
    hi = np.full_like(room, float(screen.hs.max()))
    dead = over(lo)
    for _ in range(60):
        grow = ~over(hi) & ~dead & (hi < 1e6 * screen.hs.max())
        if not grow.any():
            break
        hi = np.where(grow, 2.0 * hi, hi)
    never = ~over(hi) & ~dead
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        o = over(mid)
        hi, lo = np.where(o, mid, hi), np.where(o, lo, mid)
        if np.all(hi - lo <= 1e-12 * np.maximum(hi, 1e-300)):
            break
    return np.where(dead, 0.0, np.where(never, np.inf, 0.5 * (lo + hi)))
