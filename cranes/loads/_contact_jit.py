"""Compiled helper of the contacts' per-step work (issue 23, "Speed"): every contact point against its surface in
one call (its global position, its height above the surface's plane, the point beneath it in the surface's frame,
whether it is over the surface, its normal velocity relative to the surface).

Plain arithmetic, as :meth:`cranes.engine.assembly.Assembly.point` and
:meth:`cranes.engine.assembly.Assembly.hull_pose` (Euler parameters to the rotation matrix); no Exudyn, no physics
beyond that geometry.
"""
from __future__ import annotations

import math

from numba import njit

__all__ = ["gaps", "clearances", "stretches", "switches"]


@njit(cache=True)
def _rotation(q, i, ref, k, R):
    e0 = q[i + 3] + ref[k, 3]
    e1 = q[i + 4] + ref[k, 4]
    e2 = q[i + 5] + ref[k, 5]
    e3 = q[i + 6] + ref[k, 6]
    R[0, 0] = 1.0 - 2.0 * (e2 * e2 + e3 * e3)
    R[0, 1] = 2.0 * (e1 * e2 - e0 * e3)
    R[0, 2] = 2.0 * (e1 * e3 + e0 * e2)
    R[1, 0] = 2.0 * (e1 * e2 + e0 * e3)
    R[1, 1] = 1.0 - 2.0 * (e1 * e1 + e3 * e3)
    R[1, 2] = 2.0 * (e2 * e3 - e0 * e1)
    R[2, 0] = 2.0 * (e1 * e3 - e0 * e2)
    R[2, 1] = 2.0 * (e2 * e3 + e0 * e1)
    R[2, 2] = 1.0 - 2.0 * (e1 * e1 + e2 * e2)
    # angular velocity omega = 2 G(e) e_t is formed by the caller from the same e (below)
    return e0, e1, e2, e3


@njit(cache=True)
def _omega(qt, i, e0, e1, e2, e3):
    d0, d1, d2, d3 = qt[i + 3], qt[i + 4], qt[i + 5], qt[i + 6]
    return (2.0 * (-e1 * d0 + e0 * d1 - e3 * d2 + e2 * d3),
            2.0 * (-e2 * d0 + e3 * d1 + e0 * d2 - e1 * d3),
            2.0 * (-e3 * d0 - e2 * d1 + e1 * d2 + e0 * d3))


@njit(cache=True, inline="always")
def _body_point(q, qt, i, ref, k, a, b, c, R):
    """Global position and velocity (x, y, z, vx, vy, vz) of the point (a, b, c) in the frame of the body whose
    coordinates start at q[i] (reference ``ref[k]``: 3 positions, 4 Euler parameters); ``R``: a 3x3 work array."""
    e0, e1, e2, e3 = _rotation(q, i, ref, k, R)
    rx = R[0, 0] * a + R[0, 1] * b + R[0, 2] * c
    ry = R[1, 0] * a + R[1, 1] * b + R[1, 2] * c
    rz = R[2, 0] * a + R[2, 1] * b + R[2, 2] * c
    wx, wy, wz = _omega(qt, i, e0, e1, e2, e3)
    return (q[i] + ref[k, 0] + rx, q[i + 1] + ref[k, 1] + ry, q[i + 2] + ref[k, 2] + rz,
            qt[i] + (wy * rz - wz * ry), qt[i + 1] + (wz * rx - wx * rz), qt[i + 2] + (wx * ry - wy * rx))


@njit(cache=True)
def gaps(q, qt, p_start, p_ref, p_local, s_start, s_ref, s_com, level, extent, pos, under, gap, inside, vn, R, Rs):
    """Every contact point k: ``pos[k]`` its global position (its body's coordinates from ``p_start[k]``, reference
    ``p_ref[k]`` (7), body-frame point ``p_local[k]``); against its surface: a barge's deck (``s_start[k] >= 0``: the
    barge body's coordinates, reference ``s_ref[k]``, the hull-frame origin at ``-s_com[k]`` from its centre of mass)
    or a fixed surface (``s_start[k] < 0``: the global frame). ``under[k]`` = (x, y, level) of the point in the
    surface's frame, ``gap[k]`` its height above the surface's plane (z - level), ``inside[k]`` whether it lies over
    the surface's rectangle ``extent[k]`` (x_min, x_max, y_min, y_max; -inf, inf: unbounded), ``vn[k]`` the point's
    velocity along the surface's normal relative to the surface's material point there (negative: approaching).
    ``R``, ``Rs``: 3x3 work arrays."""
    for k in range(p_start.shape[0]):
        i = p_start[k]
        e0, e1, e2, e3 = _rotation(q, i, p_ref, k, R)
        u, v, w = p_local[k, 0], p_local[k, 1], p_local[k, 2]
        bx, by, bz = q[i] + p_ref[k, 0], q[i + 1] + p_ref[k, 1], q[i + 2] + p_ref[k, 2]
        rx = R[0, 0] * u + R[0, 1] * v + R[0, 2] * w
        ry = R[1, 0] * u + R[1, 1] * v + R[1, 2] * w
        rz = R[2, 0] * u + R[2, 1] * v + R[2, 2] * w
        x, y, z = bx + rx, by + ry, bz + rz
        pos[k, 0], pos[k, 1], pos[k, 2] = x, y, z
        wx, wy, wz = _omega(qt, i, e0, e1, e2, e3)
        vx = qt[i] + (wy * rz - wz * ry)
        vy = qt[i + 1] + (wz * rx - wx * rz)
        vz = qt[i + 2] + (wx * ry - wy * rx)
        j = s_start[k]
        if j < 0:
            l0, l1, l2 = x, y, z
            vn[k] = vz
        else:
            f0, f1, f2, f3 = _rotation(q, j, s_ref, k, Rs)
            cx, cy, cz = q[j] + s_ref[k, 0], q[j + 1] + s_ref[k, 1], q[j + 2] + s_ref[k, 2]
            c0, c1, c2 = s_com[k, 0], s_com[k, 1], s_com[k, 2]
            ox = cx - (Rs[0, 0] * c0 + Rs[0, 1] * c1 + Rs[0, 2] * c2)
            oy = cy - (Rs[1, 0] * c0 + Rs[1, 1] * c1 + Rs[1, 2] * c2)
            oz = cz - (Rs[2, 0] * c0 + Rs[2, 1] * c1 + Rs[2, 2] * c2)
            d0, d1, d2 = x - ox, y - oy, z - oz
            l0 = Rs[0, 0] * d0 + Rs[1, 0] * d1 + Rs[2, 0] * d2
            l1 = Rs[0, 1] * d0 + Rs[1, 1] * d1 + Rs[2, 1] * d2
            l2 = Rs[0, 2] * d0 + Rs[1, 2] * d1 + Rs[2, 2] * d2
            # the barge's material point at the contact point: its velocity qt + omega x (x - c)
            gx, gy, gz = _omega(qt, j, f0, f1, f2, f3)
            sx, sy, sz = x - cx, y - cy, z - cz
            ux = vx - (qt[j] + (gy * sz - gz * sy))
            uy = vy - (qt[j + 1] + (gz * sx - gx * sz))
            uz = vz - (qt[j + 2] + (gx * sy - gy * sx))
            vn[k] = Rs[0, 2] * ux + Rs[1, 2] * uy + Rs[2, 2] * uz
        lev = level[k]
        gap[k] = l2 - lev
        under[k, 0], under[k, 1], under[k, 2] = l0, l1, lev
        e = extent[k]
        inside[k] = e[0] <= l0 <= e[1] and e[2] <= l1 <= e[3]


@njit(cache=True)
def clearances(under, gap, extent, first, out):
    """Per group g of points ``first[g]:first[g + 1]`` (an object's outline against a surface, from :func:`gaps`): the
    gap between the outline and the surface, m: over the surface's rectangle the height of the lowest point above
    it (negative: into it); beside it the distance from the nearest point to the rectangle (its height counted only
    above the plane)."""
    for g in range(first.shape[0] - 1):
        best = math.inf
        for k in range(first[g], first[g + 1]):
            e = extent[k]
            lx, ly, dz = under[k, 0], under[k, 1], gap[k]
            dx = max(e[0] - lx, 0.0) + max(lx - e[1], 0.0)
            dy = max(e[2] - ly, 0.0) + max(ly - e[3], 0.0)
            if dx == 0.0 and dy == 0.0:
                c = dz
            else:
                up = max(dz, 0.0)
                c = math.sqrt(dx * dx + dy * dy + up * up)
            best = min(best, c)
        out[g] = best


@njit(cache=True)
def stretches(q, qt, p_start, p_ref, p_local, s_start, s_ref, m0, offset, d, v, R, Rs):
    """Each contact point's connector as Exudyn's ``CartesianSpringDamper`` sees it: ``d[k]`` = p1 - p0 - offset and
    ``v[k]`` = v1 - v0, global (p1 the object's point, as :func:`gaps`; p0 its surface marker: at ``m0[k]`` global on a
    fixed surface, or at ``m0[k]`` in the barge body's frame from its centre of mass on a deck)."""
    for k in range(p_start.shape[0]):
        x, y, z, vx, vy, vz = _body_point(q, qt, p_start[k], p_ref, k, p_local[k, 0], p_local[k, 1], p_local[k, 2], R)
        if s_start[k] < 0:
            px, py, pz = m0[k, 0], m0[k, 1], m0[k, 2]
            ux, uy, uz = 0.0, 0.0, 0.0
        else:
            px, py, pz, ux, uy, uz = _body_point(q, qt, s_start[k], s_ref, k, m0[k, 0], m0[k, 1], m0[k, 2], Rs)
        d[k, 0] = x - px - offset[k, 0]
        d[k, 1] = y - py - offset[k, 1]
        d[k, 2] = z - pz - offset[k, 2]
        v[k, 0] = vx - ux
        v[k, 1] = vy - uy
        v[k, 2] = vz - uz


@njit(cache=True)
def switches(gap, vn, inside, active, static, reach, reach_time, on, todo):
    """Which points' connectors are to be on (``on``; statics: over the surface and below it; a run: over it and less
    than ``reach + reach_time x`` the approach speed above it) and the points to act on (``todo``, their count
    returned): those switched, and in a run those on while above their surface (their markers follow them)."""
    n = 0
    for k in range(gap.shape[0]):
        if static:
            o = inside[k] and gap[k] < 0.0
        else:
            o = inside[k] and gap[k] < reach + reach_time * max(-vn[k], 0.0)
        on[k] = o
        if o != active[k] or (o and not static and gap[k] > 0.0):
            todo[n] = k
            n += 1
    return n
