"""The 6-DOF linearisation of validation/rigid_modes.py against closed forms.

- mooring stiffness by central differences vs the analytic tangent of a line force F0 + K dx at the
  lever r: C = -[[K, -K[r]x], [[r]xK, -[r]xK[r]x + [F0]x[r]x]] (symmetrised). Central differences
  of a linear spring at 1e-4 m / rad: error O(step^2 T / L) ~ 1e-8 relative; asserted 1e-6.
- rigid-body mass matrix: the parallel-axis theorem and the m [r_G]x coupling, exact.
- modes of an uncoupled system: 2 pi sqrt(m / k) per DOF, labels by DOF, exact to round-off.
"""
import math

import numpy as np
import pytest

import mooring
from validation import rigid_modes as rm


def test_mooring_stiffness_matches_the_analytic_tangent():
    anchor = np.array([6.0, -5.0, -3.2])
    fl_local = np.array([1.0, -0.5, 0.08])
    origin, R = np.array([0.3, 0.2, -0.1]), np.eye(3)
    o_local = np.array([0.0, 0.0, 0.1])
    fl = origin + R @ fl_local
    line = mooring.SpringLine.from_pretension(15.0, 8.0, anchor, fl)
    K_fd = rm.mooring_stiffness([rm.LineAttachment(line, tuple(anchor), tuple(fl_local))], origin, R, np.eye(3),
                                reference=o_local)
    sol = line.solve(anchor, fl)
    K, F0 = np.asarray(sol.stiffness), np.asarray(sol.fairlead_force)
    r = fl - (origin + R @ o_local)
    S, SF = rm.skew(r), rm.skew(F0)
    C = -np.block([[K, -K @ S], [S @ K, -S @ K @ S + SF @ S]])
    C = 0.5 * (C + C.T)
    assert K_fd == pytest.approx(C, rel=1e-6, abs=1e-6 * np.max(np.abs(C)))


def test_mooring_stiffness_in_a_rotated_heading_frame():
    # the same line seen from a barge turned by -90 deg: surge becomes the global -y direction
    anchor = np.array([0.0, -8.0, -3.0])
    line = mooring.SpringLine.from_pretension(10.0, 5.0, anchor, np.zeros(3))
    H = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])      # Rz(-90 deg)
    K = rm.mooring_stiffness([rm.LineAttachment(line, tuple(anchor), (0.0, 0.0, 0.0))], np.zeros(3), H, H)
    e = -anchor / np.linalg.norm(anchor)
    e_h = H.T @ e
    expected = 10.0 * np.outer(e_h, e_h) + 5.0 / np.linalg.norm(anchor) * (np.eye(3) - np.outer(e_h, e_h))
    assert K[:3, :3] == pytest.approx(expected, rel=1e-6)
    assert K[0, 0] > K[1, 1]          # the line runs along the barge's surge axis


def test_rigid_mass_matrix_parallel_axes():
    m, Ig, rg = 150.0, np.array([20.0, 60.0, 55.0]), np.array([0.0, 0.0, 0.13])
    M = rm.rigid_mass_matrix(m, Ig, rg, np.zeros(6))
    assert M[3, 3] == pytest.approx(Ig[0] + m * rg[2] ** 2)
    assert M[4, 4] == pytest.approx(Ig[1] + m * rg[2] ** 2)
    assert M[5, 5] == pytest.approx(Ig[2])
    assert M[0, 4] == pytest.approx(m * rg[2]) and M[4, 0] == pytest.approx(m * rg[2])   # surge-pitch
    assert M[1, 3] == pytest.approx(-m * rg[2])                                          # sway-roll
    assert np.allclose(M, M.T)


def test_uncoupled_modes_are_labelled_by_dof():
    m = np.array([200.0, 250.0, 700.0, 35.0, 150.0, 80.0])
    k = np.array([30.0, 25.0, 17000.0, 430.0, 5300.0, 90.0])
    modes = rm.modes(np.diag(m), np.diag(k))
    assert modes.periods == pytest.approx(2 * math.pi * np.sqrt(m / k), rel=1e-12)
    assert modes.participation == pytest.approx(np.ones(6))
    # shapes: column j moves DOF j only
    assert np.allclose(np.abs(modes.shapes) > 1e-9, np.eye(6, dtype=bool))


def test_small_rotation_is_a_rotation():
    R = rm.small_rotation([0.1, -0.2, 0.3])
    assert R @ R.T == pytest.approx(np.eye(3))
    assert np.linalg.det(R) == pytest.approx(1.0)
    assert rm.small_rotation([0.0, 0.0, 0.0]) == pytest.approx(np.eye(3))
