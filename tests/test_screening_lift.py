"""The screen's suspended load and tensions (issue 24, item 5; cranes.hydro.screening.model_responses): the
linearised hook block, payload, hoist and slings against closed forms (a pendulum, a double pendulum, the axial
spring), against the model's own linearisation (Exudyn's modes of the lift held over the platform,
validation/data/plans/lift_module_hanging.toml), the mooring lines' tension rows against finite differences of
the line solver, and the responses' standard deviations against a time-domain run of the same model in a small sea.
"""
import dataclasses
import functools
import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sl

import cranes
from cranes.hydro import screening as scr
from cranes.hydro import waves as wv
from cranes.scenario.file import load_scenario_document
from cranes.sweep.confirm import response_series

ROOT = Path(__file__).resolve().parents[1]
HANGING = ROOT / "validation" / "data" / "plans" / "lift_module_hanging.toml"
G = 9.81


def _clamped_periods(bodies, bars):
    """Undamped periods (s, longest first) with the barge's dofs held (a very stiff, heavy barge)."""
    M, _, K, _ = scr.coupled_matrices(bodies, bars)
    M[:6, :6] += 1e9 * np.eye(6)
    K[:6, :6] += 1e15 * np.eye(6)
    ev = sl.eigvals(K[6:, 6:], M[6:, 6:]).real
    ev = ev[ev > 1e-9]
    return np.sort(2 * math.pi / np.sqrt(ev))[::-1]


def test_a_block_on_a_fixed_tip_is_a_pendulum_and_an_axial_spring():
    m, L, k = 2.0, 0.8, 5e4
    tip = np.array([1.0, 0.0, 2.0])
    bars = [(0, tip, 1, np.zeros(3), np.array([0.0, 0.0, -1.0]), k, m * G, L, 0.0)]
    T = _clamped_periods([(m * np.eye(3), None)], bars)
    assert T[0] == pytest.approx(2 * math.pi * math.sqrt(L / G), rel=1e-9)           # two lateral swings
    assert T[1] == pytest.approx(2 * math.pi * math.sqrt(L / G), rel=1e-9)
    assert T[2] == pytest.approx(2 * math.pi * math.sqrt(m / k), rel=1e-9)           # the hoist's spring


def test_a_block_and_a_point_payload_are_a_double_pendulum():
    m1, m2, l1, l2 = 1.0, 3.0, 0.5, 0.45
    down = np.array([0.0, 0.0, -1.0])
    bars = [(0, np.array([0.0, 0.0, 2.0]), 1, np.zeros(3), down, 1e9, (m1 + m2) * G, l1, 0.0),
            (1, np.zeros(3), 2, np.zeros(3), down, 1e9, m2 * G, l2, 0.0)]
    T = _clamped_periods([(m1 * np.eye(3), None), (m2 * np.eye(3), None)], bars)
    mt = m1 + m2
    root = math.sqrt(mt * (mt * (l1 + l2) ** 2 - 4 * m1 * l1 * l2))
    w2 = [G / (2 * m1 * l1 * l2) * (mt * (l1 + l2) + s * root) for s in (-1.0, 1.0)]   # the double pendulum
    swings = T[:4]
    assert swings[0] == pytest.approx(2 * math.pi / math.sqrt(w2[0]), rel=1e-7)
    assert swings[1] == pytest.approx(2 * math.pi / math.sqrt(w2[0]), rel=1e-7)
    assert swings[2] == pytest.approx(2 * math.pi / math.sqrt(w2[1]), rel=1e-7)
    assert swings[3] == pytest.approx(2 * math.pi / math.sqrt(w2[1]), rel=1e-7)


@functools.lru_cache(maxsize=1)
def _lift():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        doc = load_scenario_document(HANGING)
        model = cranes.build(doc.scenario)
        eq = model.equilibrium()
    return doc, model, eq


def _screen_matrices(model, eq):
    bodies, bars, *_ = scr._hanging(model, "crane_2000", eq, ["module"])
    M, _, K, _ = scr.coupled_matrices(bodies, bars)
    r = scr.model_rao(model, "crane_2000", 0.0, [1.0])
    M[:6, :6] += scr.barge_mass(model, "crane_2000")
    K[:6, :6] += r.restoring + r.mooring
    return M, K


def test_the_hanging_lift_s_modes_match_the_model_s_own_linearisation():
    """The modes Exudyn's linearisation of the whole lift finds (the moored barge, the module's and the block's
    pendulums, the rigging's axial and rocking modes) against the screen's hand linearisation: within 1 %, but
    for the barge's yaw and the module's surge pendulum: model.modes() has 6.423 and 1.833 s, the screen 6.300 and
    1.857 s, and the time domain's own free decay in yaw 6.30 s (the next test; modes() symmetrises the Jacobian
    of Exudyn's linearisation, whose yaw-roll coupling the time domain does not feel)."""
    doc, model, eq = _lift()
    M, K = _screen_matrices(model, eq)
    ev = sl.eigvals(K, M).real
    ours = np.sort(2 * math.pi / np.sqrt(ev[ev > 1e-6]))[::-1]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        modes = model.modes()
    theirs = np.array([md.period for md in modes])
    names = [md.name for md in modes]
    assert theirs.size == 14 and ours.size == 14               # the module's free yaw on one hook point is dropped
    held = [i for i, n in enumerate(names) if n not in ("crane_2000 yaw", "module surge (pendulum)")]
    assert len(held) == 12
    np.testing.assert_allclose(ours[held], theirs[held], rtol=0.01)
    assert "module sway (pendulum)" in names and "hook heave" in names


def test_the_screen_s_yaw_against_the_time_domain_under_a_torque_and_in_its_free_decay():
    """A yaw torque of 0.5 N m on the barge (an Exudyn torque load added to the built lift): the model's nonlinear
    equilibrium yaws it as the screen's K^-1 f within 1 % and rolls it less than 1 % of that yaw, as the screen
    does (the buoyancy carrying the suspended weight turns with the hull; without that term the screen rolled it
    13 %); released, the barge's yaw decays with up-crossings every 6.30 s over 30 s, the screen's yaw mode
    within 1 % (model.modes(): 6.42 s)."""
    import exudyn.itemInterface as eii

    doc, model0, eq0 = _lift()
    M, K = _screen_matrices(model0, eq0)
    H = model0._asm.barges[0].Rh
    _, R0 = model0._asm.pose(model0._asm.barges[0].body)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = cranes.build(dataclasses.replace(doc.scenario, waves=None))
        asm = model._asm
        mk = asm.mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=asm.bodies[asm.barges[0].body].obj,
                                                   localPosition=[0.0, 0.0, 0.0]))
        load = asm.mbs.AddLoad(eii.LoadTorqueVector(markerNumber=mk, loadVector=(H @ [0.0, 0.0, 0.5]).tolist(),
                                                    bodyFixed=False))
        asm.mbs.Assemble()
        model.equilibrium()
        _, R1 = asm.pose(asm.barges[0].body)
        asm.mbs.SetLoadParameter(load, "loadVector", [0.0, 0.0, 0.0])
        res = model.simulate(30.0, 0.005)
    dR = H.T @ R1 @ R0.T @ H
    theirs = np.array([dR[2, 1], dR[0, 2], dR[1, 0]])
    f = np.zeros(K.shape[0])
    f[5] = 0.5
    ours = np.linalg.solve(K, f)[3:6]
    assert ours[2] == pytest.approx(theirs[2], rel=0.01)
    assert abs(theirs[0]) < 0.01 * abs(theirs[2]) and abs(ours[0]) < 0.01 * abs(ours[2])
    yaw = res.body_motion("crane_2000")[:, 5]
    y = yaw - yaw.mean()
    up = res.time[1:][(y[:-1] < 0) & (y[1:] >= 0)]
    ev, vec = sl.eig(K, M)
    slow = [n for n in range(ev.size) if 1e-6 < ev[n].real < (2 * math.pi / 3.0) ** 2]    # periods above 3 s
    yaw_mode = max(slow, key=lambda n: abs(vec[5, n]) / np.abs(vec[:6, n]).max())
    period = 2 * math.pi / math.sqrt(ev[yaw_mode].real)
    assert period == pytest.approx(6.30, abs=0.01)
    assert len(up) >= 4
    assert np.median(np.diff(up)) == pytest.approx(period, rel=0.01)


def test_the_line_tension_rows_against_finite_differences_of_the_line():
    doc, model, eq = _lift()
    asm = model._asm
    xi = np.zeros((6, 6), dtype=complex)
    xi[np.arange(6), np.arange(6)] = 1.0                        # a unit motion per dof
    names, static, grads = scr._line_gradients(model, "crane_2000")
    rows = scr._line_rows(xi, grads, asm.barges[0].Rh)
    assert names[0] == "DF01.tension" and static[0] == pytest.approx(eq.fairlead_tension[0], rel=1e-9)
    info = asm.barges[0]
    o = scr._barge_origin(model, "crane_2000")
    ln = model._mooring.lines[0]
    p, R = asm.pose(ln["body"])
    x = p + R @ ln["local"]
    r = info.Rh.T @ (x - o)
    for dof in range(6):
        h = 1e-6
        du = np.zeros(3, dtype=float)
        unit = np.zeros(6)
        unit[dof] = h
        du = info.Rh @ (unit[:3] + np.cross(unit[3:], r))
        t = [np.linalg.norm(ln["spec"].line.solve(ln["anchor"], x + s * du).fairlead_force) for s in (1, -1)]
        assert rows[0][dof].real == pytest.approx((t[0] - t[1]) / (2 * h), rel=2e-4, abs=1e-6)


def test_the_screen_s_sigma_against_a_time_domain_run_in_a_small_sea():
    """The lift held in Hs 0.8 m, Tp 9 s (full scale) waves from astern: one seed, 40 s at the scenario's dt.
    The standard deviation of a response over 32 s (about 22 wave periods) is known to about 15 % (one seed);
    the hook load, the slings, the barge's pitch and the line's tension agree within 6 % here, so 15 % is
    the bound (the module's slow swing, period 2 s and barely damped, does not reach its stationary level in
    40 s and is not checked)."""
    doc, _, _ = _lift()
    waves = dataclasses.replace(doc.scenario.waves, hs=0.02, tp=9.0 / math.sqrt(40.0), heading=math.pi / 2)
    sc = dataclasses.replace(doc.scenario, waves=waves)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = cranes.build(sc)
        eq = model.equilibrium()
        w = np.linspace(0.3, 40.0, 800)
        r = scr.model_responses(model, "crane_2000", [waves.heading], w, eq, hanging=["module"])
        res = model.simulate(40.0, 0.005)
    st = scr.spectral_statistics(w, r.transfer[0], wv.jonswap(w, waves.hs, waves.tp, waves.gamma)[None], 100.0)
    keep = res.time > 8.0
    for name in ("hook.load", "sling_1.tension", "sling_4.tension", "crane_2000.pitch", "DF01.tension"):
        x = response_series(res, name, model, "crane_2000")[keep]
        assert x.std() == pytest.approx(st.sigma[r.names.index(name), 0], rel=0.15), name
    assert r.static[r.names.index("hook.load")] == pytest.approx(4.125 * 9.81, rel=1e-6)    # block + module


def test_the_barge_mass_is_the_multibody_s():
    """The screen's barge mass comes from the multibody model's own bodies. Without a slewing house it equals
    :func:`cranes.hydro.rao.vessel_mass_matrix`'s (with the simple added mass, as model_rao holds it) to 1e-9; with
    the lift's slewing house the latter's roll inertia about O is 24.2 kg m^2 against the bodies' 35.5 (less the
    rotational added mass), and the bodies' is what the time domain and Exudyn's modes have (the test above)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = cranes.build(cranes.load_scenario_file(cranes.example_path("moored_1200")))
        m.equilibrium()
    r = scr.model_rao(m, "crane_1200", 0.0, [1.0])
    np.testing.assert_allclose(scr.barge_mass(m, "crane_1200"), r.mass, rtol=1e-9, atol=1e-9 * np.abs(r.mass).max())
