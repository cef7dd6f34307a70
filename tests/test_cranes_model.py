"""The Exudyn model of the paper's floating cranes: statics, periods, eigen vs decay, joints, energy.

Closed forms used: floating at the listed draft (weight = rho g V), 2 pi sqrt((m + a) / c) for the
heave, roll and pitch periods of the unmoored vessel, the hinge reaction of a member carrying only
its own weight.
"""
from dataclasses import replace

import numpy as np
import pytest

import cranes
import mooring

G = 9.81


def zero_crossing_periods(t, x):
    """Periods between upward zero crossings of x - mean(x) (linear interpolation)."""
    x = x - x.mean()
    up = [t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]) for i in range(len(x) - 1) if x[i] < 0 <= x[i + 1]]
    return np.diff(up)


def unmoored(name, damping=False):
    sc = cranes.load_scenario(name, damping=damping)
    return replace(sc, lines=())


@pytest.mark.parametrize("name, draft", [("moored_1200", 0.100), ("moored_2000", 0.125)])
def test_barge_alone_floats_at_listed_draft(name, draft):
    model = cranes.build(unmoored(name))
    model.equilibrium()
    origin, R = model.hull_pose(cranes.load_scenario(name).barges[0].name)
    assert -origin[2] == pytest.approx(draft, abs=1e-9)      # keel at z = -draft (Table 2)
    # Table 2: LCG = 0 and a centreline CG: the vessel floats level
    assert R[2, :] == pytest.approx([0.0, 0.0, 1.0], abs=1e-9)


@pytest.mark.parametrize("name", ["moored_1200", "moored_2000"])
def test_heave_roll_pitch_periods_match_closed_form(name):
    sc = unmoored(name)
    barge = sc.barges[0].name
    model = cranes.build(sc)
    model.equilibrium()
    analytic = model.hydrostatics(barge).natural_periods()        # 2 pi sqrt((m + a) / c)
    for k, (dof, amplitude) in enumerate([("heave", 0.002), ("roll", 0.005), ("pitch", 0.002)]):
        m = cranes.build(sc)
        m.equilibrium()
        m.displace(barge, **{dof: amplitude})
        res = m.simulate(6 * analytic[k], 0.005, spectral_radius=1.0)
        periods = zero_crossing_periods(res.time, res.body_motion(barge)[:, cranes.DOF_NAMES.index(dof)])
        assert len(periods) >= 4
        assert np.mean(periods) == pytest.approx(analytic[k], rel=0.01), dof


# small amplitudes: the catenary stiffness grows with offset (at 0.02 m the surge period of the
# 2000-ton crane is already 0.9 % shorter than at 0.005 m)
@pytest.mark.parametrize("name, dofs", [("moored_1200", [("surge", 0.005), ("roll", 0.002)]),
                                        ("moored_2000", [("surge", 0.002), ("yaw", 0.002)])])
def test_eigen_analysis_matches_free_decay(name, dofs):
    """The linearisation machinery against the time domain, on the model's own discrete lines: the
    eigen-analysis is given the FEM's discrete tangent, the exact derivative of the forces the time domain
    integrates. (With the touchdown on a node that tangent was a saw-tooth and a decay of a few mm followed it;
    since the moving touchdown of issue 26 it agrees with the default closed-form tangent:
    tests/test_touchdown_periods.py.)"""
    sc = cranes.with_line_options(cranes.load_scenario(name, damping=False), touchdown_tangent="discrete")
    barge = sc.barges[0].name
    model = cranes.build(sc)
    model.equilibrium()
    eigen = model.natural_periods()
    assert len(eigen) == 6                                          # moored: all six rigid modes
    for dof, amplitude in dofs:
        m = cranes.build(sc)
        m.equilibrium()
        m.displace(barge, **{dof: amplitude})
        k = cranes.DOF_NAMES.index(dof)
        # about three cycles; compare with the eigenvalue nearest to the decay period
        guess = {"surge": 16.0, "sway": 16.0, "yaw": 7.0, "roll": 1.8}[dof]
        res = m.simulate(3.3 * guess, 0.01, spectral_radius=1.0, record_interval=0.0)
        decay = np.mean(zero_crossing_periods(res.time, res.body_motion(barge)[:, k]))
        nearest = eigen[np.argmin(np.abs(eigen - decay))]
        assert decay == pytest.approx(nearest, rel=0.02), dof


def test_linearised_periods_converged_at_the_paper_discretisation():
    """Issue 8: the 2000-ton crane's linearised periods at the paper's 20 elements against those at 160.
    With the touchdown on a node the discrete tangent's saw-tooth moved them by 3.5 % (11.97 / 11.17 / 5.21 s
    at 20 elements against 11.58 / 10.80 / 5.10 s at 160), and the closed-form tangent was the fix. Since
    the moving touchdown (issue 26) the discrete tangent is smooth: at 20 elements it gives 11.554 / 10.775 /
    5.090 s, within 0.06 % of 160 elements' 11.551 / 10.772 / 5.087 s, and the closed-form tangent (at the
    FEM's forces, whose error at 20 elements is now a smooth -0.2 % in H) 11.563 / 10.783 / 5.093 s, 0.11 %."""
    sc = cranes.load_scenario("moored_2000", damping=False)
    periods = {}
    for n in (20, 160):
        for tangent in mooring.fem.TOUCHDOWN_TANGENTS:
            model = cranes.build(cranes.with_line_options(sc, n_elements=n, touchdown_tangent=tangent))
            model.equilibrium()
            periods[n, tangent] = model.natural_periods()
    fine = periods[160, "closed_form"]
    np.testing.assert_allclose(periods[20, "discrete"], fine, rtol=1e-3)
    np.testing.assert_allclose(periods[20, "closed_form"], fine, rtol=2e-3)
    np.testing.assert_allclose(periods[160, "discrete"], fine, rtol=3e-4)   # the saw-tooth at 160 was +-1 %
    np.testing.assert_allclose(periods[20, "discrete"], periods[20, "closed_form"], rtol=1e-3)


def test_member_hinge_reaction_balances_its_weight():
    sc = unmoored("moored_1200")
    model = cranes.build(sc)
    model.equilibrium()
    for member in sc.barges[0].members:
        force = model.member_joint_force(sc.barges[0].name, member.name)
        # the member carries only its weight: the hinge pushes up with m g and nothing else
        assert force == pytest.approx([0.0, 0.0, member.mass * G], abs=1e-9 * member.mass * G)


@pytest.mark.parametrize("name", ["moored_1200", "moored_2000"])
def test_undamped_moored_surge_does_not_gain_energy(name):
    # Undamped, spectral radius 1 (no numerical dissipation). A line force lagged by one step
    # would act as negative damping zeta = -omega dt / 2: about +1.3 % amplitude per surge cycle
    # here. The linearised coupling keeps the peaks within 2e-4 of the release amplitude over four
    # cycles; what remains is beating with the pitch and heave modes (the rigid surge offset is not
    # an eigenvector): it is the same at dt = 0.02, 0.01, 0.005 s (checked while writing this test).
    sc = cranes.load_scenario(name, damping=False)
    barge = sc.barges[0].name
    m = cranes.build(sc)
    m.equilibrium()
    m.displace(barge, surge=0.05)
    res = m.simulate(60.0, 0.01, spectral_radius=1.0)
    x = res.body_motion(barge)[:, 0]
    peaks = np.array([x[i] for i in range(1, len(x) - 1) if x[i] > x[i - 1] and x[i] >= x[i + 1] and x[i] > 0])
    assert len(peaks) >= 3
    assert np.max(peaks) / 0.05 - 1.0 < 1e-3
    # and with the default numerical damping the envelope cannot grow either
    m2 = cranes.build(sc)
    m2.equilibrium()
    m2.displace(barge, surge=0.05)
    x2 = m2.simulate(60.0, 0.01).body_motion(barge)[:, 0]
    assert np.max(np.abs(x2[len(x2) // 2:])) <= np.max(np.abs(x2[: len(x2) // 2])) * (1 + 1e-3)


def test_equilibrium_reports_pretensions():
    m = cranes.build(cranes.load_scenario("moored_2000"))
    eq = m.equilibrium()
    # the anchors were placed for 24.515 N at the nominal pose; the barge then sinks a few mm under
    # the lines' vertical pull and the tension changes by less than 1 %
    assert eq.fairlead_tension == pytest.approx(np.full(4, 24.515), rel=0.01)
    assert np.all(eq.anchor_tension < eq.fairlead_tension)
    m = cranes.build(cranes.load_scenario("moored_1200"))
    eq = m.equilibrium()
    assert eq.fairlead_tension == pytest.approx(np.full(4, 8.24), rel=0.01)
    assert eq.anchor_tension == pytest.approx(eq.fairlead_tension)      # weightless springs


def test_simulate_restarts_from_the_initial_state():
    m = cranes.build(cranes.load_scenario("moored_2000"))
    m.equilibrium()
    m.displace("crane_2000", surge=0.01)
    a = m.simulate(2.0, 0.01)
    periods = m.natural_periods()
    b = m.simulate(2.0, 0.01)
    # the same run twice (the catenary warm starts do not leak between runs) ...
    assert b.motion == pytest.approx(a.motion, abs=1e-12)
    assert b.fairlead_tension == pytest.approx(a.fairlead_tension, rel=1e-10)
    # ... and a run does not disturb the linearisation at the initial state
    assert m.natural_periods() == pytest.approx(periods, rel=1e-9)


def test_poses_and_wire_tensions_read_from_the_coordinates_equal_exudyns_outputs():
    """The coupling reads the state from one copy of the coordinates (no per-call C++ allocation)."""
    import exudyn as exu

    m = cranes.build(cranes.advance_schedules(cranes.load_scenario("uprighting"), 265.0))
    m.equilibrium()
    m.simulate(8.0, 0.01)                     # wires moving, tower and booms rotated
    mbs = m._mbs
    for i, b in enumerate(m._bodies):
        p, R = m._pose(i)
        np.testing.assert_array_equal(p, mbs.GetNodeOutput(b.node, exu.OutputVariableType.Position))
        np.testing.assert_array_equal(R, np.reshape(mbs.GetNodeOutput(b.node, exu.OutputVariableType.RotationMatrix),
                                                    (3, 3)))
    force = [mbs.GetObjectOutput(w["obj"], exu.OutputVariableType.ForceLocal) for w in m._wires]
    assert m._wire_tensions() == pytest.approx(force, rel=1e-12, abs=1e-12)
    assert np.all(m._wire_tensions() > 0.1)


def test_no_per_step_memory_allocations(capfd):
    """Exudyn warned: 'detected large amount (163417) of memory allocations, which seem to occur in every
    time step; this may be due to user functions' (8 per step from GetNodeOutput / GetObjectOutput)."""
    import exudyn as exu

    m = cranes.build(cranes.load_scenario("uprighting"))
    m.equilibrium()
    before = np.array(exu.special.InfoStat(False))
    m.simulate(10.0, 0.01, record_interval=0.0)          # 1000 steps, a record every step
    vectors = (np.array(exu.special.InfoStat(False)) - before)[2]
    assert vectors < 100                                 # was about 28000
    assert "memory allocations" not in capfd.readouterr().out
