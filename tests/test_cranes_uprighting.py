"""The two-crane flare-tower uprighting (paper Section 5): data, rest from equilibrium, the operation."""
import math

import numpy as np
import pytest

import cranes


def test_mooring_data_is_consistent_with_table3():
    sc = cranes.load_scenario("moored_2000")
    barge = sc.barges[0]
    Rh = np.array([[math.cos(barge.heading), -math.sin(barge.heading)], [math.sin(barge.heading), math.cos(barge.heading)]])
    for ln in sc.lines:
        fl = np.append(np.array(barge.position) + Rh @ np.array(ln.fairlead[:2]), ln.fairlead[2] - barge.hull.draft)
        d = np.array(ln.anchor) - fl
        # Table 3 directions: 45 degree diagonals; anchors on the 3.2 m deep floor
        assert abs(d[0]) == pytest.approx(abs(d[1]), rel=1e-3)
        assert ln.anchor[2] == pytest.approx(-3.2)
        # the stated pretension at the nominal pose (Section 5: 24.515 N)
        assert ln.line.solve(ln.anchor, fl).fairlead_tension == pytest.approx(24.515, rel=1e-6)
    sc = cranes.load_scenario("moored_1200")
    for ln in sc.lines:
        assert ln.line.stiffness == 15.625
        fl = np.array(ln.fairlead) + np.array([-3.1, 0.0, -0.1])
        stretch = np.linalg.norm(np.array(ln.anchor) - fl) - ln.line.unstretched_length
        assert ln.line.stiffness * stretch == pytest.approx(8.24)


def test_two_crane_system_stays_at_rest_from_equilibrium():
    # the schedules start at 100 s: the first 60 s have no control input
    sc = cranes.load_scenario("uprighting")
    m = cranes.build(sc)
    eq = m.equilibrium()
    assert np.all(eq.wire_tension > 0)
    res = m.simulate(60.0, 0.01, record_interval=0.5)
    drift = res.motion - res.motion[:, :1, :]
    assert np.max(np.abs(drift[:, :, :3])) < 1e-3                       # m
    assert np.max(np.abs(drift[:, :, 3:])) < math.radians(0.01)          # rad
    assert res.fairlead_tension == pytest.approx(np.repeat(eq.fairlead_tension[:, None], len(res.time), 1),
                                                 rel=1e-3)


def test_uprighting_short_form_runs_and_exports(tmp_path):
    # the operation moved 95 s earlier: the 2000-ton crane's wire and boom start at t = 5 s
    sc = cranes.load_scenario("uprighting", time_offset=95.0)
    m = cranes.build(sc)
    m.equilibrium()
    res = m.simulate(25.0, 0.01, record_interval=0.1)
    tower = res.body_motion("tower")
    # records from the initial state to t_end at the requested interval, no duplicates
    assert res.time[0] == 0.0 and res.time[-1] == pytest.approx(25.0)
    assert np.diff(res.time) == pytest.approx(np.full(len(res.time) - 1, 0.1))
    assert np.max(np.abs(np.diff(res.wire_tension, axis=1))) < 1.0          # no jump at either end
    assert np.all(np.isfinite(res.motion)) and np.all(np.isfinite(res.fairlead_tension))
    assert tower[-1, 4] < tower[0, 4] - math.radians(0.5)       # uprighting: pitch decreases (nose up)
    boom = res.body_motion("crane_2000.boom")
    expected = -(sc.barge("crane_2000").member("boom").angle(25.0) - sc.barge("crane_2000").member("boom").angle(0.0))
    # the boom follows its schedule relative to the (slightly trimming) barge
    assert boom[-1, 4] - res.body_motion("crane_2000")[-1, 4] == pytest.approx(expected, abs=1e-6)
    assert np.all(res.wire_tension[0] > 10.0)                  # the main wire stays taut
    for name, shape in zip(res.line_names, res.line_shapes):
        nodes = 2 if name.startswith("MF") else 21                # springs: two ends; catenaries: 20 elements
        assert shape.shape == (len(res.shape_time), nodes, 3)
    files = res.to_csv(tmp_path)
    assert {f.name for f in files} == {"motions.csv", "lines.csv", "wires.csv"}
    rows = (tmp_path / "motions.csv").read_text().splitlines()
    assert len(rows) == len(res.time) + 1 and rows[0].startswith("time_s,crane_1200.surge_m")
    path = res.to_npz(tmp_path / "run.npz")
    with np.load(path) as z:
        assert z["motion"].shape == res.motion.shape
        assert list(z["wire_names"]) == ["wire_2000", "wire_1200"]


@pytest.mark.slow
def test_full_uprighting_600s():
    sc = cranes.load_scenario("uprighting")
    m = cranes.build(sc)
    m.equilibrium()
    res = m.simulate(600.0, 0.01, record_interval=0.1)
    tower = res.body_motion("tower")
    assert np.all(np.isfinite(res.motion))
    # from about 23 deg (equilibrium) toward the 75 deg nominal target of uprighting.toml
    assert tower[-1, 4] - tower[0, 4] < -math.radians(30.0)
    assert np.all(res.wire_tension[0] > 0.0)


def test_slack_wire_carries_nothing():
    # paying out 0.5 m of the tag line at t = 0 makes it slack: the equilibrium is then the one
    # without that wire at all (tension-only wire)
    from dataclasses import replace
    sc = cranes.load_scenario("uprighting")
    slack = replace(sc.wires[1], length_change=cranes.Schedule.constant(0.5))
    eq_slack = cranes.build(replace(sc, wires=(sc.wires[0], slack))).equilibrium()
    eq_none = cranes.build(replace(sc, wires=sc.wires[:1])).equilibrium()
    assert eq_slack.wire_tension[1] == 0.0
    assert eq_slack.wire_tension[0] == pytest.approx(eq_none.wire_tension[0], rel=1e-9)
    assert eq_slack.motion == pytest.approx(eq_none.motion, abs=1e-10)


def test_model_input_errors_and_progress(capsys):
    m = cranes.build(cranes.load_scenario("moored_1200"))
    with pytest.raises(cranes.CraneInputError, match="dt"):
        m.simulate(1.0, 0.0)
    with pytest.raises(cranes.CraneInputError, match="spectral_radius"):
        m.simulate(1.0, 0.01, spectral_radius=1.5)
    with pytest.raises(cranes.CraneInputError, match="no barge"):
        m.displace("crane_9999", heave=0.01)
    with pytest.raises(cranes.CraneInputError, match="Scenario"):
        cranes.build("moored_1200")
    m.equilibrium()
    m.simulate(0.2, 0.01, progress=True)
    assert "moored_1200: t =" in capsys.readouterr().err
