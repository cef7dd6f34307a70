"""The keys of a scenario document that name files, and making them absolute.

A scenario file names other files relative to its own folder: ``mooring_deck`` (or
``mooring_deck.file``), ``barges[].hydrodynamics.database``, ``barges[].hull.shape.mesh`` and
``objects[].shape.file`` (:mod:`cranes.scenario_file`). A copy of the document written elsewhere (a sweep's
``DIR/cases/<id>.toml``) must carry them as absolute paths, or they would resolve from the copy's
folder: :func:`absolute_paths`.
"""
from __future__ import annotations

import copy
import os
from pathlib import Path

__all__ = ["FILE_KEYS", "absolute_paths"]

FILE_KEYS = ("mooring_deck.file", "barges[*].hydrodynamics.database", "barges[*].hull.shape.mesh",
             "objects[*].shape.file")
"""The key paths (:func:`cranes.sweep.file.parse_key_path` notation) whose values are file names."""


def _absolute(value, folder: Path):
    if isinstance(value, str) and value and not os.path.isabs(value):
        return str((folder / value).resolve())
    return value


def _table(parent, key):
    t = parent.get(key) if isinstance(parent, dict) else None
    return t if isinstance(t, dict) else None


def absolute_paths(doc: dict, folder) -> dict:
    """A deep copy of the scenario document ``doc`` with every relative file name of
    :data:`FILE_KEYS` made absolute from ``folder`` (absolute ones and values of the wrong type are
    left as they are, for the scenario reader to report)."""
    folder = Path(folder)
    out = copy.deepcopy(doc)
    deck = out.get("mooring_deck")
    if isinstance(deck, str):
        out["mooring_deck"] = _absolute(deck, folder)
    elif isinstance(deck, dict) and "file" in deck:
        deck["file"] = _absolute(deck["file"], folder)
    barges = out.get("barges")
    for b in barges if isinstance(barges, list) else ():
        hydro = _table(b, "hydrodynamics")
        if hydro is not None and "database" in hydro:
            hydro["database"] = _absolute(hydro["database"], folder)
        shape = _table(_table(b, "hull") or {}, "shape")
        if shape is not None and "mesh" in shape:
            shape["mesh"] = _absolute(shape["mesh"], folder)
    objects = out.get("objects")
    for o in objects if isinstance(objects, list) else ():
        shape = _table(o, "shape")
        if shape is not None and "file" in shape:
            shape["file"] = _absolute(shape["file"], folder)
    return out
