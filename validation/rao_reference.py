"""The independent reference of the regular-wave RAO check (issue 25 item 3): a Capytaine solution of the
raked 1200-ton hull on a finer mesh of its own, solved at the RAO's own periods and headings.

What the :mod:`validation.waves` study compares its time domain and its frequency domain against: the
frequency-domain RAO (:func:`cranes.hydro.rao_exact.solved_rao`: the model's own mass, hydrostatic
restoring, mooring tangent and viscous damping) with A(omega), B(omega), X(omega, heading) from this
module's database, taken at the solved frequencies and headings themselves (no interpolation of any
kind). The mesh is not the shipped database's: :data:`RESOLUTION` quarter-hull panels (40 along the
half length, 16 over the half breadth, 9 over the draft, cosine-spaced: 4576 hull panels against the
shipped 2100, panel size about 0.03 m against the shortest wave 2 pi g / 12.8^2 = 0.38 m), with the lid
of :class:`cranes.hydro.bem.BemBody` (a tenth of the draft below the free surface) that removes the
irregular frequencies (the hull's first is near 10.1 rad/s, inside the band).

The shipped file ``validation/data/bem/crane_1200_rao_reference.nc`` is written by
``validation/data/bem/make_rao_reference.py``, one frequency at a time (resumable); its ``attrs`` give the
cost. The same code path on a coarse mesh is what the default tests run (:func:`solve_reference`).
"""
from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

LOG = logging.getLogger(__name__)
DATA_DIR = Path(__file__).resolve().parent / "data" / "bem"
RESOLUTION = (40, 16, 9)
"""Quarter-hull panels of the reference mesh (half length, half breadth, draft); the shipped mesh is (27, 11, 6)."""
CUT_OFF = 12.8
"""rad/s: the shipped databases' last frequency, above which the wave load gives no excitation
(:func:`cranes.hydro.rao.excitation_at`): the top of the band an irregular sea excites in the model."""
PERIODS = (2 * math.pi / CUT_OFF, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 1.0, 1.08, 1.19, 1.25, 1.35, 1.5, 2.0)
"""s: the RAO periods, from the cut-off (0.491 s) to 2 s; heave, pitch and roll peak at 1.08, 1.19, 1.25 s."""
HEADINGS_DEG = (0.0, 90.0)


SHIPPED_RESOLUTION = (27, 11, 6)
"""The shipped database's mesh (``validation/data/bem/make_databases.py``'s FINE), solved at the RAO periods too
(``<crane>_rao_shipped_mesh.nc``): the frequency domain on it against the shipped database's, interpolated, is
the interpolation's share of an error; against the reference, the mesh's share."""


def reference_path(crane: str = "crane_1200") -> Path:
    return DATA_DIR / f"{crane}_rao_reference.nc"


def shipped_mesh_path(crane: str = "crane_1200") -> Path:
    return DATA_DIR / f"{crane}_rao_shipped_mesh.nc"


def hull_input(crane: str, resolution, periods, headings_deg=HEADINGS_DEG):
    """The :class:`cranes.hydro.bem.BemInput` of the paper's hull ``crane`` (``validation/data/hulls.toml``) on
    ``resolution`` quarter-hull panels with the lid, at omega = 2 pi / ``periods`` and the wave directions
    ``headings_deg``, at the scenario's water depth, density and gravity; no infinite frequency (the RAO does
    not need A_inf)."""
    from cranes.hydro import bem
    from cranes.scenario.paper import _read, _v, default_data_dir, paper_hulls

    hull, draft = paper_hulls()[crane]
    models = _read(default_data_dir() / "crane_models.toml")
    depth = float(_v(_read(default_data_dir() / "mooring_table3.toml")["depth"]))
    return bem.BemInput(bodies=(bem.BemBody(crane, hull, draft, resolution=tuple(resolution), lid=True),),
                        omegas=tuple(2 * math.pi / float(T) for T in periods),
                        headings=tuple(math.radians(h) for h in headings_deg), water_depth=depth,
                        water_density=float(_v(models["environment"]["water_density"])),
                        gravity=float(_v(models["environment"]["gravity"])), infinite_frequency=False)


def solve_reference(crane: str = "crane_1200", *, resolution=RESOLUTION, periods=PERIODS, headings_deg=HEADINGS_DEG,
                    parts_dir=None, n_threads: int | None = None):
    """The reference database (xarray Dataset, :mod:`cranes.hydro.bem` layout): :func:`hull_input` solved one
    frequency at a time, each frequency kept in ``parts_dir`` (if given) and reused by a later call. Each
    frequency is its own problem, so the result equals one solve of the whole grid. ``attrs``: the inputs of the
    whole grid, ``solve_seconds`` (sum), ``solve_seconds_per_frequency`` (JSON list), ``faces``."""
    import xarray as xr

    from cranes.hydro import bem

    spec = hull_input(crane, resolution, periods, headings_deg)
    pieces, seconds = [], []
    folder = None if parts_dir is None else Path(parts_dir)
    if folder is not None:
        folder.mkdir(parents=True, exist_ok=True)
    for w in spec.omegas:
        path = None if folder is None else folder / f"omega_{w:.6f}.nc"
        if path is not None and path.exists():
            ds = bem.load_database(path)
        else:
            t0 = time.perf_counter()
            ds = bem.solve(replace(spec, omegas=(w,)), n_threads=n_threads)
            ds.attrs["solve_seconds"] = round(time.perf_counter() - t0, 1)
            LOG.info("%s %s: omega %.6f rad/s (T %.4f s) in %.1f s", crane, list(resolution), w, 2 * math.pi / w,
                     ds.attrs["solve_seconds"])
            if path is not None:
                bem.save_database(ds, path)
        seconds.append(float(ds.attrs["solve_seconds"]))
        pieces.append(ds)
    whole = xr.concat(pieces, dim="omega", data_vars="minimal", coords="minimal", compat="override")
    whole = whole.sortby("omega")
    attrs = {k: v for k, v in pieces[0].attrs.items() if k != "added_mass_infinite_water_depth"}     # none solved
    whole.attrs = dict(attrs, input_hash=spec.key(), inputs=json.dumps(spec.describe(), sort_keys=True),
                       solve_seconds=round(sum(seconds), 1),
                       solve_seconds_per_frequency=json.dumps([round(s, 1) for s in seconds]),
                       solve_seconds_order="the order of periods",
                       periods=json.dumps([float(T) for T in periods]),
                       faces=int(whole.sizes[f"face__{crane}"]),
                       purpose="independent reference of the waves study's RAO check (validation.rao_reference)")
    return whole


def load_reference(crane: str = "crane_1200", path=None):
    """The shipped reference database (``validation/data/bem/<crane>_rao_reference.nc``)."""
    from cranes.hydro import bem

    return bem.load_database(path if path is not None else reference_path(crane))


def periods_of(ds) -> np.ndarray:
    """The solved periods (s, ascending frequency order) of a reference database."""
    return 2 * math.pi / np.asarray(ds["omega"].values, dtype=float)
