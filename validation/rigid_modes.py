"""Linearised rigid-body modes of one moored barge: 6x6 mass and stiffness, periods, mode labels.

An independent linearisation for the free-decay study (it does not use Exudyn): the barge with its
crane members is one rigid body; its small motions are the six coordinates of :class:`cranes.Results`
(surge, sway, heave of a reference point O, roll, pitch, yaw about O, in the barge's heading
frame). O is the waterplane centre, (0, 0, draft) in the hull frame.

- mass: the vessel mass m and its inertia about G (members included), G at (0, 0, KG) in the hull
  frame (Table 2: LCG = 0), moved to O with the rigid-body coupling m [r_G]x, plus the added mass
  (diagonal, about O);
- hydrostatics: diag(0, 0, rho g A_wp, rho g V GM_T, rho g V GM_L, 0) about O (gravity included
  through GM);
- mooring: the tangent of the total line wrench about O by central differences of the line
  solutions at displaced fairleads (so it holds the lines' elastic, catenary and geometric
  (pretension) stiffness, and the moment of the vertical line forces).

Pure functions of plain arrays; the line objects only need ``solve(anchor, fairlead)`` returning an
object with ``fairlead_force`` (the force on the body, N).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

__all__ = ["DOF_NAMES", "LineAttachment", "Modes", "skew", "small_rotation", "mooring_stiffness",
           "rigid_mass_matrix", "hydrostatic_stiffness", "modes"]

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class LineAttachment:
    """One mooring line of the barge.

    Attributes
    ----------
    line : object
        A mooring line with ``solve(anchor, fairlead)`` (mooring.SpringLine, mooring.CatenaryLine).
    anchor : (3,) float
        Global anchor position, m.
    fairlead : (3,) float
        Fairlead in the hull frame (origin keel / midship), m.
    """

    line: object
    anchor: tuple
    fairlead: tuple


@dataclass(frozen=True)
class Modes:
    """Undamped modes of the 6-DOF system.

    Attributes
    ----------
    periods : ndarray (6,)
        s, in the order of ``labels``' DOFs (surge..yaw); nan where a DOF has no stiffness.
    labels : tuple of str
        Dominant DOF of each mode, one mode per DOF.
    shapes : ndarray (6, 6)
        Column j is the mode labelled DOF_NAMES[j] (mass normalised).
    participation : ndarray (6,)
        Share of the mode's kinetic energy in its own DOF (1: uncoupled).
    """

    periods: np.ndarray
    labels: tuple
    shapes: np.ndarray
    participation: np.ndarray


def skew(r) -> np.ndarray:
    """[r]x with [r]x v = r x v."""
    x, y, z = np.asarray(r, dtype=float)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def small_rotation(theta) -> np.ndarray:
    """Rotation matrix exp([theta]x) (Rodrigues)."""
    th = np.asarray(theta, dtype=float)
    a = float(np.linalg.norm(th))
    if a == 0.0:
        return np.eye(3)
    k = skew(th / a)
    return np.eye(3) + math.sin(a) * k + (1.0 - math.cos(a)) * (k @ k)


def _wrench(lines, origin, R, o_local, H, q, warm):
    """Total line force and moment about O on the body at the pose q (heading frame), N and N m."""
    u, th = H @ q[:3], H @ q[3:]
    Rd = small_rotation(th)
    o = origin + R @ o_local
    o_new = o + u
    f_tot, m_tot = np.zeros(3), np.zeros(3)
    for i, ln in enumerate(lines):
        p = origin + R @ np.asarray(ln.fairlead, dtype=float)
        p_new = o_new + Rd @ (p - o)
        sol = ln.line.solve(np.asarray(ln.anchor, dtype=float), p_new, initial=warm[i])
        f = np.asarray(sol.fairlead_force, dtype=float)
        f_tot += f
        m_tot += np.cross(p_new - o_new, f)
    return np.concatenate([H.T @ f_tot, H.T @ m_tot])


def mooring_stiffness(lines, origin, R, heading_matrix, *, reference=(0.0, 0.0, 0.0), step=1e-4) -> np.ndarray:
    """6x6 restoring stiffness of the lines about O, heading-frame coordinates (N/m, N, N m/rad).

    ``origin`` and ``R`` are the hull frame's global position and rotation at the linearisation
    pose; ``reference`` is O in the hull frame; ``heading_matrix`` H maps heading-frame vectors to
    global ones. Central differences with ``step`` (m, rad); returns -d(wrench)/dq, symmetrised
    (the antisymmetric part, from the moment of the pretension, is of order step and round-off
    for a pose in equilibrium).
    """
    origin = np.asarray(origin, dtype=float)
    R = np.asarray(R, dtype=float)
    H = np.asarray(heading_matrix, dtype=float)
    o_local = np.asarray(reference, dtype=float)
    warm = [ln.line.solve(np.asarray(ln.anchor, dtype=float), origin + R @ np.asarray(ln.fairlead, dtype=float))
            for ln in lines]
    K = np.zeros((6, 6))
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = step
        fp = _wrench(lines, origin, R, o_local, H, dq, warm)
        fm = _wrench(lines, origin, R, o_local, H, -dq, warm)
        K[:, j] = -(fp - fm) / (2.0 * step)
    return 0.5 * (K + K.T)


def rigid_mass_matrix(mass: float, inertia_g, r_g, added_mass) -> np.ndarray:
    """6x6 mass matrix about O of a rigid body with centre of gravity at ``r_g`` from O.

    ``inertia_g``: (3,) principal (or (3, 3)) inertia about G, kg m^2; ``added_mass``: (6,)
    diagonal added mass about O (kg, kg m^2).
    """
    Ig = np.diag(inertia_g) if np.ndim(inertia_g) == 1 else np.asarray(inertia_g, dtype=float)
    S = skew(r_g)
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[:3, 3:] = -mass * S
    M[3:, :3] = mass * S
    M[3:, 3:] = Ig - mass * S @ S
    return M + np.diag(np.asarray(added_mass, dtype=float))


def hydrostatic_stiffness(c33: float, c44: float, c55: float) -> np.ndarray:
    """diag(0, 0, c33, c44, c55, 0): N/m, N m/rad."""
    return np.diag([0.0, 0.0, float(c33), float(c44), float(c55), 0.0])


def modes(M, K) -> Modes:
    """Undamped modes of M q'' + K q = 0, each labelled by the DOF holding most of its kinetic energy.

    Labels are assigned greedily (largest energy share first) so that each DOF gets one mode.
    """
    M = 0.5 * (np.asarray(M, dtype=float) + np.asarray(M, dtype=float).T)
    K = 0.5 * (np.asarray(K, dtype=float) + np.asarray(K, dtype=float).T)
    w2, phi = eigh(K, M)
    share = np.abs(phi * (M @ phi))        # (dof, mode) kinetic-energy shares, columns sum to 1
    order = np.argsort(-share, axis=None)
    dof_of_mode, taken = {}, set()
    for flat in order:
        d, m = np.unravel_index(flat, share.shape)
        if m in dof_of_mode or d in taken:
            continue
        dof_of_mode[m] = d
        taken.add(d)
    periods = np.full(6, math.nan)
    shapes = np.zeros((6, 6))
    part = np.zeros(6)
    for m, d in dof_of_mode.items():
        periods[d] = 2.0 * math.pi / math.sqrt(w2[m]) if w2[m] > 0 else math.nan
        shapes[:, d] = phi[:, m]
        part[d] = share[d, m]
    return Modes(periods=periods, labels=DOF_NAMES, shapes=shapes, participation=part)
