"""Design values of a sweep over random seeds (issue 24, item 2 in the sweep report): per case of the other
dimensions, each line's and wire's tension and each body motion's most probable maximum over a target duration,
by the Gumbel fit of the seeds' maxima (:func:`cranes.output.statistics.gumbel_from_seed_maxima`).

The seed dimension is the one of a parameter whose key ends in ``seed`` (``waves.seed``). Each case's maximum is
the ``max`` statistic of its whole record (``[outputs]`` must keep it), over a run of the case's ``t_end`` (the
dataset's ``run_seconds``); the cases along the seed dimension must share it. The MPM is of the response itself (its mean included), moved from
the run's length to the target duration.
"""
from __future__ import annotations

import itertools
import json
import warnings

import numpy as np

from ..errors import CraneWarning, check_number
from ..output.statistics import gumbel_from_seed_maxima

__all__ = ["seed_dimension", "design_value_rows", "seed_design_value", "DESIGN_HEADER"]

DESIGN_HEADER = ("case", "response", "seeds", "run (s)", "MPM", "MPM standard error", "quantile", "units")
_KINDS = (("line_tension", "line", "N"), ("wire_tension", "wire", "N"),
          ("body_motion", "body", "m (surge, sway, heave), rad (roll, pitch, yaw)"))


def seed_dimension(ds):
    """The dataset's dimension of random seeds (a parameter whose key ends in 'seed'), or None."""
    for name in json.loads(ds.attrs.get("parameters", "[]")):
        coord = ds.coords.get(name)
        if coord is not None and str(coord.attrs.get("key", "")).endswith("seed") and coord.dims == (name,):
            return name
    return None


def design_value_rows(ds, duration: float, *, probability: float = 0.9) -> tuple:
    """(rows, notes): one row per case of the other dimensions and response (:data:`DESIGN_HEADER`), and the
    notes the page should show (no seed dimension, too few seeds, mixed run lengths). Raises CraneInputError
    for a non-positive ``duration``."""
    t = check_number("duration", duration, positive=True)
    dim = seed_dimension(ds)
    if dim is None:
        return [], ["no seed dimension (a parameter whose key ends in 'seed', e.g. waves.seed): no design values"]
    others = [d for d in ds["status"].dims if d != dim]
    rows, notes, few = [], [], 0
    for idx in itertools.product(*[range(ds.sizes[d]) for d in others]):
        sel = dict(zip(others, idx))
        case = ", ".join(f"{d} = {ds[d].values[i]}" for d, i in sel.items()) or "all"
        sub = ds.isel(sel)
        ok = sub["status"].values == "ok"
        if "run_seconds" not in sub or ok.sum() < 2:
            notes.append(f"{case}: fewer than 2 seeds ran (or no run length recorded): no design values")
            continue
        runs = sub["run_seconds"].values[ok]
        if not np.all(np.isfinite(runs)) or np.ptp(runs) > 1e-9 * runs.max():
            notes.append(f"{case}: the seeds' run lengths differ or are not recorded ({runs}): no design values")
            continue
        for kind, names_dim, unit in _KINDS:
            var = f"{kind}_max"
            if var not in sub:
                continue
            da = sub[var]
            names = [str(n) for n in sub[names_dim].values]
            extra = [(n,) for n in names] if kind != "body_motion" else \
                [(n, str(d)) for n in names for d in sub["dof"].values]
            for key in extra:
                x = da.sel({names_dim: key[0]} | ({"dof": key[1]} if len(key) > 1 else {})).values[ok]
                if not np.all(np.isfinite(x)):
                    continue
                with warnings.catch_warnings(record=True) as caught:
                    warnings.simplefilter("always", CraneWarning)
                    est = gumbel_from_seed_maxima(x, float(runs[0]), t, probability=probability)
                few += bool(caught)
                rows.append((case, f"{kind.replace('_', ' ')} {'.'.join(key)}", int(x.size), float(runs[0]), est.mpm,
                             est.mpm_error, est.quantile, unit))
    if few:
        notes.append(f"fewer than 10 seeds: the standard errors come from these seeds only (they fall as "
                     f"1 / sqrt(seeds)); quantile: the {probability:g} non-exceedance maximum")
    return rows, notes



def seed_design_value(maxima, run_seconds: float, duration: float, *, probability: float = 0.9):
    """The design value of one response from its seeds' maxima (one per seed, each over ``run_seconds``): the
    Gumbel MPM (and quantile) over ``duration`` s, as :func:`design_value_rows` forms each row
    (:func:`cranes.output.statistics.gumbel_from_seed_maxima`; its warning for fewer than 10 seeds passes on)."""
    return gumbel_from_seed_maxima(np.asarray(maxima, dtype=float), float(run_seconds), float(duration),
                                   probability=probability)
