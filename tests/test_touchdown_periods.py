"""Issue 26 item 1, done means: the 2000-ton crane at the paper's 20 elements feels the stiffness it reports.

``Model.mooring_stiffness`` and ``Model.natural_periods`` use the closed-form touchdown tangent (within 4e-4 of
MoorPy, tests/test_touchdown_tangent.py); the statics and the time domain integrate the FEM's forces. With the
touchdown on a node those forces had a slope 4-11 % below it for moves smaller than one lift-off (surge
69.20 N/m from +-2 mm against 74.15 N/m reported) and a decay of a few mm a 3.5 % longer period. With the moving
touchdown (mooring/kernel/touchdown.py) both agree with the report.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import cranes


def zero_crossing_periods(t, x):
    """Periods between upward zero crossings of x - mean(x) (linear interpolation)."""
    x = x - x.mean()
    up = [t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]) for i in range(len(x) - 1) if x[i] < 0 <= x[i + 1]]
    return np.diff(up)


@pytest.fixture(scope="module")
def moored():
    sc = cranes.load_scenario("moored_2000", damping=False)
    model = cranes.build(sc)
    eq = model.equilibrium()
    return sc, model, eq


def test_small_offset_stiffness_is_the_reported_one(moored):
    """The lines' own forces under rigid moves of +-2 mm (+-2 mrad in yaw) about the equilibrium: their slope
    within 1 % of Model.mooring_stiffness (measured +0.15 % in surge and sway, +0.10 % in yaw; the touchdown on a
    node gave -6.7 % and -4.3 %)."""
    sc, model, eq = moored
    barge = sc.barges[0]
    origin, rot = model.hull_pose(barge.name)
    centre = origin + rot @ np.array([0.0, 0.0, barge.hull.draft])
    fairleads = [eq.fairlead_position[list(eq.line_names).index(ln.name)] for ln in sc.lines]

    def load(move):
        r = Rotation.from_rotvec(move[3:]).as_matrix()
        c = centre + move[:3]
        out = np.zeros(6)
        for ln, x in zip(sc.lines, fairleads):
            x_new = c + r @ (x - centre)
            f = ln.line.solve(np.array(ln.anchor), x_new).fairlead_force
            out[:3] += f
            out[3:] += np.cross(x_new - c, f)
        return out

    k = model.mooring_stiffness(barge.name)
    for dof in (0, 1, 5):
        step = np.zeros(6)
        step[dof] = 2e-3
        secant = -(load(step) - load(-step))[dof] / (2 * 2e-3)
        assert secant == pytest.approx(k[dof, dof], rel=0.01), dof


@pytest.mark.parametrize("dof, amplitude, guess", [("surge", 0.002, 16.0), ("sway", 0.002, 16.0),
                                                   ("yaw", 0.002, 7.0)])
def test_few_mm_free_decay_has_the_linearised_period(moored, dof, amplitude, guess):
    """Undamped decays of 2 mm (2 mrad) at 20 elements against the nearest linearised period: within 0.5 %
    (measured -0.07 %, -0.07 %, -0.05 %; the touchdown on a node gave +3.5 %, +3.5 %, +2.2 %)."""
    sc, model, _ = moored
    eigen = model.natural_periods()
    barge = sc.barges[0].name
    m = cranes.build(sc)
    m.equilibrium()
    m.displace(barge, **{dof: amplitude})
    res = m.simulate(3.3 * guess, 0.01, spectral_radius=1.0, record_interval=0.0)
    decay = np.mean(zero_crossing_periods(res.time, res.body_motion(barge)[:, cranes.DOF_NAMES.index(dof)]))
    nearest = eigen[np.argmin(np.abs(eigen - decay))]
    assert decay == pytest.approx(nearest, rel=5e-3)
