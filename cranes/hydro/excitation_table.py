"""The wave excitation X(omega, heading) between a database's frequencies and headings (pure numpy).

X of a hull that is long against the wavelength turns its phase quickly with frequency: in short
waves the force comes from the up-wave end of the hull, so X ~ |X| e^{i k d(beta)} with d(beta) the
up-wave extremity's position along the wave direction (Capytaine's phase reference is the incident
wave at the origin). For the 1200-ton model hull in head seas the phase turns by 90 deg between 8.8
and 9.6 rad/s; X interpolated linearly in the complex plane lost 18 % of its magnitude there
(1599 N/m at 8.976 rad/s between 1955.7 and 1915.2; issue 25).

Here X is interpolated in the variable X~ = X e^{-i k d} (the excitation relative to the incident wave's phase at a
point d along the wave's direction), by a cubic spline in frequency (:func:`spline`) and linearly in heading, and
turned back with the target's k and d. For each heading and mode, d is the point about which that mode's X turns
slowest: of the fractions -1, -7/8, ..., 1 (:data:`REFERENCE_FRACTIONS`) of the hull's up-wave extremity
d_lead(beta) (the minimum of x cos(beta) + y sin(beta) over the immersed mesh's vertices, database frame), the one
whose leave-one-out errors on the database's grid have the least sum of squares (:func:`reference_points`). In
short waves that is the up-wave end (head-sea heave: 1), in long waves the origin. X~ turns slowly; where X passes
through zero the spline passes through it too (an interpolation in magnitude and phase would go round the origin
instead).

:func:`leave_one_out` bounds the interpolation error on the database's own grid: each interior frequency is
dropped and interpolated from its two neighbours (twice the grid's step). Checked against the same mesh
solved at frequencies between the grid points (``validation/data/bem/crane_1200_midpoints.nc``,
``tests/test_excitation_table.py``): at every solved midpoint, heading and mode the error stays below the
leave-one-out errors of the grid points around it (X~ linear in frequency, the bound; measured with X~
linear: up to 7.4 rad/s at most 1.4 % of the mode's largest |X| over the headings, where the complex-linear
form was off by up to 4.7 %; 8.4-11.6 rad/s at most 12.9 %, against 39.6 %). With X~ cubic in frequency
(issue 25 item 3: the linear form cost the frequency-domain surge RAO 4 % at T = 1.08 s against an
independent solution, ``validation/rao_reference.py``): up to 7.4 rad/s at most 0.27 %, 8.4-11.6 rad/s at
most 15.3 % (roll at 11.6 rad/s, where the grid's 0.8 rad/s step leaves neither form accurate).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import waves as wv

__all__ = ["leading_edge", "phase_reference", "bilinear", "REFERENCE_FRACTIONS", "reference_points", "spline", "interpolate",
           "LeaveOneOut", "leave_one_out", "matrix_leave_one_out", "table_wavenumbers", "excitation_leave_one_out"]


def leading_edge(vertices, heading) -> np.ndarray:
    """d (n,): min over ``vertices`` (m, 3) of x cos(beta) + y sin(beta) for each wave direction ``heading`` (n,)
    (rad): the position of the hull's up-wave extremity along the wave's direction of travel, m."""
    v = np.asarray(vertices, dtype=float)
    b = np.atleast_1d(np.asarray(heading, dtype=float))
    return np.min(np.cos(b)[:, None] * v[None, :, 0] + np.sin(b)[:, None] * v[None, :, 1], axis=1)


def phase_reference(k, d) -> np.ndarray:
    """e^{i k d}: the incident wave's complex amplitude at the up-wave point (per unit amplitude at the origin)."""
    return np.exp(1j * np.asarray(k, dtype=float) * np.asarray(d, dtype=float))


def bilinear(w, b, table, omega, heading) -> tuple:
    """(values (n, m), omega as an array): ``table`` (len(w), len(b), m) linear in the frequencies ``w``
    (clamped at the ends) and the headings ``b`` (sorted, rad; headings taken modulo 2 pi), at the pairs
    ``omega``, ``heading`` (n,)."""
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    hd = np.mod(np.broadcast_to(np.asarray(heading, dtype=float), om.shape), 2 * math.pi)
    jw = np.clip(np.searchsorted(w, om) - 1, 0, w.size - 2)
    fw = np.clip((om - w[jw]) / (w[jw + 1] - w[jw]), 0.0, 1.0)
    jb = np.clip(np.searchsorted(b, hd, side="right") - 1, 0, b.size - 2)
    fb = (hd - b[jb]) / (b[jb + 1] - b[jb])
    out = ((1 - fw)[:, None] * ((1 - fb)[:, None] * table[jw, jb] + fb[:, None] * table[jw, jb + 1])
           + fw[:, None] * ((1 - fb)[:, None] * table[jw + 1, jb] + fb[:, None] * table[jw + 1, jb + 1]))
    return out, om


REFERENCE_FRACTIONS = np.linspace(-1.0, 1.0, 17)
"""The candidate phase-reference points, as fractions of the up-wave extremity's distance d(beta): from the
up-wave end (1) through the origin (0) to the down-wave end (-1), in eighths."""


def reference_points(w, table, *, k_table, d_lead) -> np.ndarray:
    """d (h, m): per heading and mode of ``table`` (len(w), h, m), the phase-reference point (a fraction of
    :data:`REFERENCE_FRACTIONS` times ``d_lead`` (h,)) whose leave-one-out errors over the table's frequencies
    have the least sum of squares: the point about which that mode's excitation turns slowest."""
    w = np.asarray(w, dtype=float)
    x = np.asarray(table, dtype=complex)
    cand = REFERENCE_FRACTIONS[:, None] * np.asarray(d_lead, dtype=float)[None, :]          # (c, h)
    ref = np.exp(1j * np.asarray(k_table, dtype=float)[None, :, None] * cand[:, None, :])[..., None]  # (c, n, h, 1)
    rel = x[None] / ref
    f = ((w[1:-1] - w[:-2]) / (w[2:] - w[:-2]))[None, :, None, None]
    err = np.abs(((1 - f) * rel[:, :-2] + f * rel[:, 2:]) * ref[:, 1:-1] - x[None, 1:-1])
    scale = np.abs(x[1:-1]).max(axis=1, keepdims=True)
    cost = np.sum((err / np.where(scale > 0, scale, 1.0)[None]) ** 2, axis=1)                # (c, h, m)
    best = np.argmin(cost, axis=0)
    return np.take_along_axis(np.broadcast_to(cand[..., None], cost.shape), best[None], axis=0)[0]


def spline(w, values):
    """omega -> values: the cubic spline (scipy's CubicSpline, not-a-knot ends, complex allowed) of ``values``
    (len(w), ...) over the sorted frequencies ``w`` (axis 0); linear for two frequencies."""
    from scipy.interpolate import CubicSpline

    w = np.asarray(w, dtype=float)
    v = np.asarray(values)
    if w.size > 2:
        return CubicSpline(w, v, axis=0)
    if w.size == 2:
        def line(om):
            f = (np.asarray(om, dtype=float) - w[0]) / (w[1] - w[0])
            return v[0] + f[(...,) + (None,) * (v.ndim - 1)] * (v[1] - v[0])

        return line
    return lambda om: np.broadcast_to(v[0], np.shape(om) + v.shape[1:]).copy()


def interpolate(w, b, table, omega, heading, *, k_table, d_table, k) -> np.ndarray:
    """X (n, m) at the pairs ``omega``, ``heading`` (n,) from ``table`` (len(w), len(b), m) at frequencies ``w``
    (sorted) and headings ``b`` (sorted, rad; the heading taken modulo 2 pi): X e^{-i k d} cubic in frequency
    (:func:`spline`; the frequency clamped at the table's ends) and linear in heading. ``k_table`` (len(w),): the
    table's wavenumbers; ``d_table`` (len(b), m): the phase-reference points (:func:`reference_points`), linear
    in heading between the table's; ``k`` (n,): the targets' wavenumbers."""
    w = np.asarray(w, dtype=float)
    b = np.asarray(b, dtype=float)
    d_table = np.asarray(d_table, dtype=float)
    rel = np.asarray(table, dtype=complex) * np.exp(-1j * np.asarray(k_table)[:, None, None] * d_table[None])
    om = np.atleast_1d(np.asarray(omega, dtype=float))
    hd = np.mod(np.broadcast_to(np.asarray(heading, dtype=float), om.shape), 2 * math.pi)
    jb = np.clip(np.searchsorted(b, hd, side="right") - 1, 0, b.size - 2)
    fb = ((hd - b[jb]) / (b[jb + 1] - b[jb]))[:, None]
    at_w = spline(w, rel)(np.clip(om, w[0], w[-1]))                    # (n, len(b), m)
    rows = np.arange(om.size)
    out = (1 - fb) * at_w[rows, jb] + fb * at_w[rows, jb + 1]
    d = (1 - fb) * d_table[jb] + fb * d_table[jb + 1]
    return out * np.exp(1j * np.asarray(k, dtype=float)[:, None] * d)


@dataclass(frozen=True)
class LeaveOneOut:
    """Leave-one-out errors of an excitation table: ``omega`` (n - 2,) the interior frequencies, ``error``
    (n - 2, h, m): |X interpolated from the two neighbours - X solved| / scale, with ``scale`` (n - 2, m) the
    largest |X| of that mode over the headings at that frequency (so a mode's near-zero at one heading is
    not divided by itself); ``old`` the same for X interpolated linearly in the complex plane."""

    omega: np.ndarray
    headings: np.ndarray
    error: np.ndarray
    old: np.ndarray
    scale: np.ndarray
    spline: np.ndarray | None = None
    """The same for :func:`interpolate`'s spline of the other points (informative: at the BEM's 1e-4 level it
    does not bound the spline's error between grid points; ``error`` does, see :func:`leave_one_out`)."""

    def bound(self, omega_max=math.inf) -> np.ndarray:
        """Per mode (m,): the largest error at interior frequencies <= ``omega_max``."""
        keep = self.omega <= omega_max
        return self.error[keep].max(axis=(0, 1))

    def interval_bound(self, omega) -> np.ndarray:
        """(n, m): the error bound at each frequency of ``omega`` (between the database's first and last
        frequencies): the larger leave-one-out error of the two interior grid points nearest to it."""
        om = np.atleast_1d(np.asarray(omega, dtype=float))
        per_w = self.error.max(axis=1)                        # (n - 2, m): over headings
        j = np.clip(np.searchsorted(self.omega, om) - 1, 0, self.omega.size - 2)
        return np.maximum(per_w[j], per_w[j + 1])


def leave_one_out(w, b, table, *, k_table, d_table) -> LeaveOneOut:
    """The leave-one-out errors (:class:`LeaveOneOut`) of ``table`` (len(w), len(b), m) at the database's own
    headings: ``error`` of X e^{-i k d} interpolated linearly from the two neighbours (reference points ``d_table``
    (len(b), m)): the bound; ``spline`` of :func:`interpolate`'s cubic through all the other points; ``old`` of the
    complex-linear interpolation. The bound is the linear form's: the spline :func:`interpolate` uses stays within
    it at every solved midpoint (``tests/test_excitation_table.py``) and mostly far below it, while its own
    leave-one-out error, an estimate at twice the step of an error of order step^4, fell short of its error at
    1.4 and 1.8 rad/s (4e-4 against 3e-4 of the heave's |X|)."""
    w = np.asarray(w, dtype=float)
    x = np.asarray(table, dtype=complex)
    ref = np.exp(1j * np.asarray(k_table)[:, None, None] * np.asarray(d_table, dtype=float)[None])
    rel = x * np.conj(ref)
    f = ((w[1:-1] - w[:-2]) / (w[2:] - w[:-2]))[:, None, None]
    new = ((1 - f) * rel[:-2] + f * rel[2:]) * ref[1:-1]
    old = (1 - f) * x[:-2] + f * x[2:]
    cubic = np.stack([spline(np.delete(w, i), np.delete(rel, i, axis=0))(w[i]) for i in range(1, w.size - 1)]) \
        * ref[1:-1]
    scale = np.abs(x[1:-1]).max(axis=1)
    s = np.where(scale > 0, scale, 1.0)[:, None, :]
    return LeaveOneOut(omega=w[1:-1], headings=np.asarray(b, dtype=float), error=np.abs(new - x[1:-1]) / s,
                       old=np.abs(old - x[1:-1]) / s, scale=scale, spline=np.abs(cubic - x[1:-1]) / s)


def matrix_leave_one_out(w, table) -> np.ndarray:
    """Leave-one-out errors (n - 2, m) of the diagonal of an added-mass or damping table (len(w), m, m)
    interpolated linearly in frequency (as the frequency-domain RAO does), each divided by its diagonal
    term's largest magnitude over all frequencies."""
    w = np.asarray(w, dtype=float)
    dia = np.diagonal(np.asarray(table, dtype=float), axis1=1, axis2=2)
    f = ((w[1:-1] - w[:-2]) / (w[2:] - w[:-2]))[:, None]
    err = np.abs((1 - f) * dia[:-2] + f * dia[2:] - dia[1:-1])
    peak = np.abs(dia).max(axis=0)
    return err / np.where(peak > 0, peak, 1.0)


def table_wavenumbers(coefs) -> np.ndarray:
    """k at a database's frequencies (its depth and gravity)."""
    return wv.wavenumber(np.asarray(coefs.omega, dtype=float), coefs.water_depth, coefs.gravity)


def excitation_leave_one_out(coefs, body=None) -> LeaveOneOut:
    """:func:`leave_one_out` of a database's excitation (HydroCoefficients with a mesh) at its own headings,
    with the reference points :func:`cranes.hydro.rao.excitation_at` uses."""
    verts = dict(coefs.vertices)
    v = verts[body] if body is not None else next(iter(verts.values()))
    k = table_wavenumbers(coefs)
    d = reference_points(coefs.omega, coefs.excitation, k_table=k, d_lead=leading_edge(v, coefs.headings))
    return leave_one_out(coefs.omega, coefs.headings, coefs.excitation, k_table=k, d_table=d)
