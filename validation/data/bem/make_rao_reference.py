"""Regenerate the independent reference of the waves study's RAO check (issue 25 item 3).

    OMP_NUM_THREADS=1 python validation/data/bem/make_rao_reference.py

Writes ``crane_1200_rao_reference.nc`` in this folder: the raked 1200-ton hull on the finer mesh of
:data:`validation.rao_reference.RESOLUTION` (40, 16, 9 quarter-hull panels: 4576 hull panels and a lid) solved by
Capytaine at the waves study's RAO periods (:data:`validation.rao_reference.PERIODS`, 0.491-2 s) and wave
directions 0 and 90 deg, one frequency at a time into ``crane_1200_rao_reference_parts/`` (not shipped: an
interrupted run resumes); and ``crane_1200_rao_shipped_mesh.nc``: the shipped database's own mesh (27, 11, 6: 2100
panels) solved at the same periods (the study's split of an error into interpolation and mesh). Cost, measured (the
files' ``solve_seconds`` and ``solve_seconds_per_frequency``, wall time): the reference 37 s of CPU per frequency on
a free core (82 s wall at half a core); the shipped file's 16 frequencies took 2569 s, two solves at a time on two
cores shared with other jobs (97-270 s each), 2-10 GB of memory per solve (the most at the longer periods: one solve
at 4.2 rad/s was killed for memory once and resumed); the shipped mesh 688 s.
"""
from __future__ import annotations

import logging
import sys
from pathlib import Path

from cranes.hydro import bem
from validation import rao_reference

HERE = Path(__file__).resolve().parent


def main(crane="crane_1200"):
    logging.basicConfig(level=logging.INFO, format="%(message)s", force=True)
    for label, resolution, path in (("reference", rao_reference.RESOLUTION, rao_reference.reference_path(crane)),
                                    ("shipped_mesh", rao_reference.SHIPPED_RESOLUTION,
                                     rao_reference.shipped_mesh_path(crane))):
        ds = rao_reference.solve_reference(crane, resolution=resolution, parts_dir=HERE / f"{crane}_rao_{label}_parts")
        bem.save_database(ds, path)
        logging.info("%s %s: %d faces, %d frequencies, %.0f s of solves", crane, label, ds.attrs["faces"],
                     ds.sizes["omega"], ds.attrs["solve_seconds"])


if __name__ == "__main__":
    main(*sys.argv[1:])
