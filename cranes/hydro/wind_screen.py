"""The wind in the frequency-domain screen (issue 24, item 5): the time domain's drag loads
(:mod:`cranes.loads.wind`, the same force functions, :mod:`cranes.hydro.drag`) linearised about the mean wind at the
screen's equilibrium, on the coupled dofs of :func:`cranes.hydro.screening.coupled_matrices` (the barge's six about
O, then each hanging body's).

Each drag item (the barge's above-water hull at the centre P of its side, each crane member of the barge at its
centre, each hanging object with a shape at its centre of gravity) feels F(u) with the relative wind
u = (U(z) + u_g(t)) d - v (d the wind's direction, U(z) the mean speed at the item's height, u_g the gust, v the
point's velocity). Every F is homogeneous of degree 2 in u, so about u = U d:

    F ~ F(U d) + (2 F(U d) / U) u_g - J v,    J = dF/du (3x3, by central differences of F),

a mean force, a gust force per m/s of gust, and an aerodynamic damper J. On the dofs q (point translation G q):
mean G^T F(U d), gust G^T 2F/U, damping G^T J G. The time domain's gusts share their random phases over the items
(one seed; each item's series has its own height's spectrum), so they are coherent: the gust force's amplitude
density at omega is sum_i g_i sqrt(S_i(omega)), S_i the one-sided gust spectrum per rad/s at item i's height
(S(f) / 2 pi), and a response r with row T_r(omega) (r = T_r q, q = Z^-1 f) has the spectrum
|T_r Z^-1 sum_i g_i sqrt(S_i)|^2. The mean response is the same rows at omega = 0: Z(0) = K (hydrostatic,
mooring and rigging stiffness), linear in the mean force (checked against the nonlinear equilibrium in the wind,
tests/test_wind_screen.py).
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.integrate import quad

from ..errors import CraneInputError, CraneWarning
from .drag import above_water, hull_drag, member_drag, object_drag

__all__ = ["WindForcing", "WindResponse", "wind_forcing", "gust_density", "gust_coverage", "hull_item", "member_item",
           "object_item"]


@dataclass(frozen=True)
class WindForcing:
    """A wind linearised on ``n_dof`` coupled dofs: ``mean`` (n_dof,) generalised mean force (N, N m), ``gust``
    (n_items, n_dof) generalised force per m/s of gust at each drag item, ``heights`` (n_items,) m (the items'
    heights: their gust spectra's), ``damping`` (n_dof, n_dof) the aerodynamic damper (N s/m), ``names``
    (n_items,), ``spectra`` (n_items,) callables S(f) (m^2/s^2 per Hz) or None (a steady wind)."""

    mean: np.ndarray
    gust: np.ndarray
    heights: tuple
    damping: np.ndarray
    names: tuple
    spectra: tuple


@dataclass(frozen=True)
class WindResponse:
    """The screened responses in the wind (:func:`cranes.hydro.screening.model_responses`): ``omega`` (n_w,) rad/s
    the gusts' frequency grid, ``spectrum`` (n_headings, n_responses, n_w) each response's gust spectrum (units^2
    s/rad), ``mean`` (n_headings, n_responses) the mean wind's response (its units; about the calm equilibrium),
    ``speed`` the wind's mean speed (m/s, full scale at its reference height), ``headings`` (n_headings,) rad the
    wind's direction (towards) for each screened wave heading."""

    omega: np.ndarray
    spectrum: np.ndarray
    mean: np.ndarray
    speed: float
    headings: np.ndarray


def _jacobian(f, u, h) -> np.ndarray:
    J = np.empty((3, 3))
    for m in range(3):
        d = np.zeros(3)
        d[m] = h
        J[:, m] = (f(u + d) - f(u - d)) / (2.0 * h)
    return J


def wind_forcing(items, wind, heading: float, n_dof: int) -> WindForcing:
    """The :class:`WindForcing` of drag ``items`` [(name, G (3, n_dof) the dofs' map to the item's point, height
    (m above the water), force function F(u (3,)) -> (3,)), all in one frame (the screen's heading axes)] in
    ``wind`` (:class:`cranes.hydro.wind.Wind`, at the scenario's scale) blowing towards ``heading`` rad from that
    frame's x axis."""
    d = np.array([math.cos(heading), math.sin(heading), 0.0])
    mean = np.zeros(n_dof)
    damping = np.zeros((n_dof, n_dof))
    gust, heights, names, spectra = [], [], [], []
    for name, G, z, force in items:
        U = float(wind.mean_speed(max(float(z), 1e-3)))
        u0 = U * d
        f0 = np.asarray(force(u0), dtype=float)
        mean += G.T @ f0
        J = _jacobian(force, u0, 1e-6 * max(U, 1.0))
        damping += G.T @ J @ G
        gust.append(G.T @ (2.0 * f0 / U) if U > 0 else np.zeros(n_dof))
        heights.append(float(z))
        names.append(name)
        spectra.append(wind.gust_spectrum(max(float(z), 1e-3)))
    return WindForcing(mean=mean, gust=np.array(gust).reshape(len(gust), n_dof), heights=tuple(heights),
                       damping=damping, names=tuple(names), spectra=tuple(spectra))


def gust_density(forcing: WindForcing, omega) -> np.ndarray:
    """(n_omega, n_dof) the gust force's amplitude density sum_i g_i sqrt(S_i(omega)) (module docstring;
    S_i per rad/s); zeros for a steady wind."""
    w = np.asarray(omega, dtype=float)
    out = np.zeros((w.size, forcing.gust.shape[1]))
    for g, spec in zip(forcing.gust, forcing.spectra):
        if spec is not None:
            out += np.sqrt(np.asarray(spec(w / (2.0 * math.pi)), dtype=float) / (2.0 * math.pi))[:, None] * g
    return out


def gust_coverage(forcing: WindForcing, omega, *, least: float = 0.99, warn: bool = True) -> float:
    """The least fraction, over the items, of a gust spectrum's variance that lies above the grid's lowest
    frequency ``omega[0]`` (rad/s): the slow gusts a grid starting too high would drop, which a moored barge
    follows quasi-statically; warns below ``least``. (The spectra's f^-5/3 tails above the grid carry force at
    frequencies no screened mode responds to: the wave grid's top bounds the modes.)"""
    w = np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size < 3 or np.any(np.diff(w) <= 0) or w[0] < 0:
        raise CraneInputError(f"the wind's omega must be 3 or more increasing frequencies >= 0, got {omega!r}")
    held, worst = 1.0, ""
    f_min = w[0] / (2.0 * math.pi)
    for name, spec in zip(forcing.names, forcing.spectra):
        if spec is None:
            continue
        density = lambda f: float(spec(np.array([f]))[0])            # noqa: E731
        total = quad(density, 0.0, np.inf, limit=400)[0]
        if total > 0:
            got = 1.0 - quad(density, 0.0, f_min, limit=200)[0] / total
            if got < held:
                held, worst = got, name
    if warn and held < least:
        warnings.warn(f"the wind's frequency grid starts at {w[0]:.4g} rad/s: {100 * (1 - held):.2f} % of the gust "
                      f"variance at {worst} lies below it: start it lower", CraneWarning, stacklevel=2)
    return held


def hull_item(hull, wind):
    """A barge hull's drag item's force function (heading axes): the above-water box's quadratic drag at P."""
    a_x, a_y, _ = above_water(hull)
    rho, cd = wind.air_density, wind.hull_drag
    return lambda u: np.append(hull_drag(np.asarray(u)[:2], rho, cd, (a_x, a_y))[0], 0.0)


def member_item(axis, diameter, length, wind):
    """A crane member's cross-flow drag (heading axes) about its ``axis``."""
    return lambda u: member_drag(u, axis, wind.air_density, diameter, length)


def object_item(R, areas, wind):
    """A lifted object's drag per axis of its frame ``R`` (heading axes)."""
    return lambda u: object_drag(u, R, wind.air_density, areas)
