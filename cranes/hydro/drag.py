"""Quadratic air and water drag of the hulls, crane members and lifted objects: pure functions of the relative
flow (SI units), used by the time domain's loads (:mod:`cranes.loads.current`, :mod:`cranes.loads.wind`) and by
the frequency-domain screen's linearisation of the wind (:mod:`cranes.hydro.wind_screen`), so that both feel the
same force. Each is homogeneous of degree 2 in the flow: F(s u) = s^2 F(u).
"""
from __future__ import annotations

import numpy as np

__all__ = ["hull_drag", "member_drag", "MEMBER_DRAG", "object_drag", "OBJECT_DRAG", "above_water"]


def hull_drag(u_rel, rho, cd, areas):
    """(force (2,), tangent dF/dv (2,)) of the quadratic drag at the relative velocity ``u_rel`` (2,) (heading
    frame, m/s): F = 1/2 rho C A |u| u, dF/dv = -rho C A |u| (u = U - v)."""
    u = np.asarray(u_rel, dtype=float)
    k = 0.5 * rho * np.asarray(cd, dtype=float) * np.asarray(areas, dtype=float)
    return k * np.abs(u) * u, -2.0 * k * np.abs(u)


MEMBER_DRAG = 1.0
"""Drag coefficient of a crane member (a smooth circular cylinder, cross flow; module docstring)."""


def member_drag(u, axis, rho: float, diameter: float, length: float, cd: float = MEMBER_DRAG) -> np.ndarray:
    """Cross-flow drag (3,) N on a rod of ``diameter`` and ``length`` (m) along the unit ``axis`` in the
    relative flow ``u`` (3,) m/s: 1/2 rho cd D L |u_n| u_n, u_n the flow normal to the axis."""
    u = np.asarray(u, dtype=float)
    e = np.asarray(axis, dtype=float)
    un = u - (u @ e) * e
    return 0.5 * rho * cd * diameter * length * np.linalg.norm(un) * un


OBJECT_DRAG = 1.0
"""Drag coefficient of a lifted object per axis of its shape (an assumption, as MEMBER_DRAG; a sharp-edged box
in the wind has 1-2 by DNV-RP-C205's tables: give the areas' factor in the shape if it matters)."""


def object_drag(u, R, rho: float, areas, cd: float = OBJECT_DRAG) -> np.ndarray:
    """Drag (3,) N, global, on a lifted object in the relative flow ``u`` (3,) m/s: per axis i of its frame (the
    columns of ``R``), 1/2 rho cd A_i |u_i| u_i with A_i its shape's projected area seen along that axis."""
    u_local = np.asarray(R).T @ np.asarray(u, dtype=float)
    f_local = 0.5 * rho * cd * np.asarray(areas, dtype=float) * np.abs(u_local) * u_local
    return np.asarray(R) @ f_local


def above_water(hull) -> tuple:
    """(frontal area, lateral area, hull-frame height of their centre) of a hull's box above its draft (m^2, m)."""
    freeboard = max(hull.depth - hull.draft, 0.0)
    return hull.breadth * freeboard, hull.length * freeboard, hull.draft + 0.5 * freeboard
