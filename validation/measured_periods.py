"""The model tests' natural periods (paper Section 5; ``validation/data/measured_periods.toml``)."""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from .common import StudyConfigError

__all__ = ["Measured", "load_measured", "measured_period"]

DATA_DIR = Path(__file__).resolve().parent / "data"


@dataclass(frozen=True)
class Measured:
    """A measured natural period (paper Section 5)."""

    crane: str
    dof: str
    period: float
    source: str


def load_measured(path=None) -> tuple[Measured, ...]:
    """The measured periods from ``measured_periods.toml`` (s)."""
    path = Path(path) if path is not None else DATA_DIR / "measured_periods.toml"
    with open(path, "rb") as f:
        data = tomllib.load(f)
    out = []
    for crane in ("crane_1200", "crane_2000"):
        for dof, entry in data[crane].items():
            if entry.get("unit") != "s":
                raise StudyConfigError(f"{path}: {crane}.{dof} unit must be 's', got {entry.get('unit')!r}")
            out.append(Measured(crane, dof, float(entry["value"]), entry["source"]))
    return tuple(out)


def measured_period(measured, crane, dof) -> float:
    """The period of ``crane``'s ``dof`` among ``measured`` (s); nan where it was not measured."""
    for m in measured:
        if m.crane == crane and m.dof == dof:
            return m.period
    return math.nan
