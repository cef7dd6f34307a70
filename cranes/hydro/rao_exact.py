"""The RAO from a database solved at the RAO's own frequencies and wave directions: no interpolation (pure numpy).

:func:`cranes.hydro.rao.model_rao` interpolates a database's tables (A, B linear in omega; X in the variable of
:mod:`cranes.hydro.excitation_table`) to any frequency and heading, as the time domain does. A reference solution
must not: :func:`solved_rao` takes A(omega), B(omega) and X(omega, beta) of ``database`` at its own solved
frequencies and at a solved wave direction, and solves the same equation (the model's mass, hydrostatic
restoring, mooring tangent and linear damping, :func:`cranes.hydro.rao.rao_matrices`). A and B are symmetrised
as the time domain and the table RAO take them. On a database's grid points the two agree to rounding
(``tests/test_rao_reference.py``).
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import CraneInputError
from .rao import (Rao, _body_dofs, barge_coefficients, excitation_to_global, heading_rotation, rao_matrices,
                  solve_rao, unit_components)

__all__ = ["solved_index", "solved_rao"]

_TOL = 1e-9


def solved_index(solved, wanted, name: str, *, period: bool = False) -> np.ndarray:
    """Indices into ``solved`` (n,) of each of ``wanted`` (m,) within a relative 1e-9 (angles: 1e-9 rad, modulo
    2 pi); CraneInputError naming ``name`` and the values (periods in s if ``period``) when one is missing."""
    solved = np.asarray(solved, dtype=float)
    out = []
    for v in np.atleast_1d(np.asarray(wanted, dtype=float)):
        if name == "heading":
            diff = np.abs(np.angle(np.exp(1j * (solved - v))))
            ok = diff <= _TOL
        else:
            ok = np.abs(solved - v) <= _TOL * abs(v)
        if not ok.any():
            show = (lambda a: np.round(2 * math.pi / np.asarray(a), 6).tolist()) if period else \
                (lambda a: np.round(np.degrees(a), 6).tolist() if name == "heading" else np.round(a, 6).tolist())
            unit = "s" if period else ("deg" if name == "heading" else "rad/s")
            raise CraneInputError(f"the database was not solved at {name} {show([v])[0]!r} {unit} "
                                  f"(its {name}s: {show(solved)!r} {unit}); a solved RAO takes no interpolation")
        out.append(int(np.flatnonzero(ok)[0]))
    return np.array(out, dtype=int)


def solved_rao(model, barge: str, heading: float, database, *, periods=None) -> Rao:
    """The RAO of ``barge`` of a built (equilibrium found) BEM ``model`` in waves travelling towards ``heading``
    (rad, global) from ``database`` (path or Dataset, one body: the barge's hull, Froude-scaled as the wave load
    scales it) at its solved frequencies (``periods``: a selection of them, s; default all, ascending omega) and
    its solved wave direction ``heading`` - psi: A, B, X with no interpolation, the model's other matrices
    (:func:`cranes.hydro.rao.rao_matrices`). CraneInputError for a frequency or direction not solved, or a model
    whose barge has the simple hydrodynamics."""
    sc = model.scenario
    b = sc.barge(barge)
    mats = rao_matrices(model, barge)
    if mats.kind != "bem":
        raise CraneInputError(f"barge {barge!r} has the simple hydrodynamics: a solved RAO needs a BEM model")
    coefs = barge_coefficients(b, sc, database)
    if coefs.excitation is None:
        raise CraneInputError("the BEM database has no excitation_force (it was solved without diffraction)")
    _, multi = _body_dofs(coefs, None)
    if multi or len(coefs.dofs) != 6:
        raise CraneInputError(f"a solved RAO needs a one-body database, got dofs {list(coefs.dofs)!r}")
    w_all = np.asarray(coefs.omega, dtype=float)
    iw = (np.arange(w_all.size) if periods is None
          else solved_index(w_all, 2 * math.pi / np.atleast_1d(np.asarray(periods, dtype=float)), "period",
                            period=True))
    w = w_all[iw]
    ib = solved_index(coefs.headings, [float(heading) - mats.barge_heading], "heading")[0]
    A = np.asarray(coefs.added_mass, dtype=float)[iw]
    B = np.asarray(coefs.damping, dtype=float)[iw]
    A, B = 0.5 * (A + np.swapaxes(A, 1, 2)), 0.5 * (B + np.swapaxes(B, 1, 2))
    comp = unit_components(sc, heading, w, coefs.water_depth)
    x = np.asarray(coefs.excitation)[iw, ib, :]
    X = excitation_to_global(x, comp, position=mats.origin[:2], heading=mats.barge_heading) \
        @ heading_rotation(mats.barge_heading)
    return solve_rao(mats, w, heading, A, B, X)
