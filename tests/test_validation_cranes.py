"""Short forms of the crane validation studies (free decay, uprighting), their reports and the full CLI report.

Tolerances, with their reasons (the measured values quoted were seen on this project's runs):

- heave free decay vs the closed form 2 pi sqrt((m + a33) / c33): 1.5 %. The Exudyn model applies
  the added mass at the barge body's centre of mass, which couples heave and pitch (up to 0.6 %,
  cranes.model docstring); the undamped period T_d sqrt(1 - zeta^2) carries the error of zeta from
  two or three extrema of a 30 %-damped decay (0.3 % in T_n); 40 steps per period. Measured 0.7 %.
- heave free decay vs Exudyn's eigen-analysis (which holds that coupling): 0.5 % (the last two).
- decay vs the independent 6-DOF linearisation, eigen vs linearisation: the study's own
  CONSISTENCY_TOLERANCE (2 %) and EIGEN_TOLERANCE (1.5 %), reasons in validation/free_decay.py.
- extracted damping of a 5 %-damped roll decay vs the assumed 5 %: 10 %. The model sets the damping
  coefficient from the uncoupled mass and stiffness; the coupled mode and the log-decrement fit on
  six extrema differ slightly (measured 0.8 %).
- the uprighting start: the study's START_TOLERANCE, REST_TOLERANCE, PREDICTION_TOLERANCE. Mean start
  tension of each crane's four lines vs its pretension: 0.5 %. A horizontal offset of a symmetric
  four-line pattern changes opposite lines by equal and opposite amounts to first order, so only the
  sinkage and heel of the equilibrium move the mean (measured -0.4 % for the 2000-ton crane, which
  sinks under its lines' and the wire's pull, 0.0 % for the springs).
"""
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("exudyn")
pytest.importorskip("matplotlib")

import cranes  # noqa: E402
from validation import free_decay
from validation import registry
from validation import uprighting


@pytest.fixture(scope="module")
def decay_result():
    return free_decay.run(free_decay.quick_config())


@pytest.fixture(scope="module")
def upright_result():
    return uprighting.run(uprighting.quick_config())


def _check_files(files, out_dir: Path, name: str):
    files = [Path(f) for f in files]
    assert out_dir / f"{name}.json" in files
    assert sum(f.suffix == ".png" for f in files) >= 3
    for f in files:
        assert f.is_file() and f.stat().st_size > 0, f
        assert f.parent == out_dir
    return json.loads((out_dir / f"{name}.json").read_text())      # strict JSON


# --- free decay --------------------------------------------------------------------------------

def test_measured_periods_are_the_papers():
    got = {(m.crane, m.dof): m.period for m in free_decay.load_measured()}
    assert got == {("crane_2000", "surge"): 18.11, ("crane_2000", "sway"): 19.81, ("crane_2000", "roll"): 1.36,
                   ("crane_2000", "pitch"): 1.60, ("crane_2000", "yaw"): 12.56,
                   ("crane_1200", "surge"): 13.41, ("crane_1200", "sway"): 14.73, ("crane_1200", "roll"): 1.38,
                   ("crane_1200", "pitch"): 1.25, ("crane_1200", "yaw"): 7.69}
    assert all("Section 5" in m.source for m in free_decay.load_measured())


@pytest.mark.parametrize("crane, scenario", [("crane_1200", "moored_1200"), ("crane_2000", "moored_2000")])
def test_heave_decay_matches_closed_form(decay_result, crane, scenario):
    model = cranes.build(cranes.load_scenario(scenario))
    model.equilibrium()
    analytic = model.hydrostatics(crane).natural_periods()[0]          # 2 pi sqrt((m + a33) / c33)
    r = decay_result.run_of(crane, "heave")
    assert r.undamped_period == pytest.approx(analytic, rel=0.015)
    assert r.undamped_period == pytest.approx(r.eigen_period, rel=0.005)
    # 30 % of critical assumed: the decay is heavily damped, the damped period 5 % longer
    assert r.damping_ratio == pytest.approx(r.assumed_damping_ratio, rel=0.1)
    assert r.simulated_period > 1.04 * r.undamped_period


def test_decay_agrees_with_both_linearisations(decay_result):
    """The decay, the 6-DOF linearisation of the FEM's forces and Exudyn's eigen-analysis with the FEM's
    discrete touchdown tangent agree (the model's default tangent is the continuum line's: issue 8)."""
    r = decay_result
    assert r.all_consistent and r.eigen_consistent
    for c in r.cranes:
        assert len(c.eigen_periods) == 6                                 # six rigid modes, moored
        for run in c.runs:
            k = free_decay.DOF_NAMES.index(run.dof)
            assert run.undamped_period == pytest.approx(run.linearised_period, rel=free_decay.CONSISTENCY_TOLERANCE)
            assert c.eigen_discrete_matched[k] == pytest.approx(run.linearised_period, rel=free_decay.EIGEN_TOLERANCE)
            assert run.spectral_period == pytest.approx(run.simulated_period, rel=0.02)
            assert run.n_cycles >= 1
        assert all(p > 0.98 for p in c.participation)                   # nearly uncoupled modes


def test_roll_damping_is_the_assumed_ratio(decay_result):
    for crane in ("crane_1200", "crane_2000"):
        r = decay_result.run_of(crane, "roll")
        assert r.damping_ratio == pytest.approx(0.05, rel=0.1)


def test_comparison_with_the_measurement_is_reported_honestly(decay_result):
    for c in decay_result.cranes:
        for r in c.runs:
            if r.dof == "heave":
                assert math.isnan(r.measured_period) and not r.validated
                continue
            assert r.error_percent == pytest.approx(100 * (r.simulated_period / r.measured_period - 1))
            assert r.identified_from_measurement == "" and r.prediction     # predictions, nothing fitted
            # validated only when the prediction lands within 10 % of the basin's period
            assert r.validated == r.within_tolerance == (abs(r.error_percent) <= 10.0)
    # the assumed catenary geometry makes the 2000-ton mooring far stiffer than the basin's
    assert decay_result.run_of("crane_2000", "surge").error_percent < -20.0
    ident = {(c.crane, i.dof): i for c in decay_result.cranes for i in c.identified}
    assert ident[("crane_2000", "surge")].factor < 1.0                    # a lower pretension would do
    assert ident[("crane_1200", "surge")].factor > 1.0                    # stiffer springs would do


def test_sensitivity_follows_the_physics(decay_result):
    c12 = decay_result.crane("crane_1200")
    base = np.asarray(c12.linear_periods)
    by = {(s.parameter.split(" (")[0], s.factor): np.asarray(s.periods) / base - 1.0 for s in c12.sensitivity}
    # +20 % spring constant: T ~ k^-1/2 would give -8.7 %; the pretension's geometric stiffness T/L
    # does not scale, so the change is somewhat smaller
    surge = by[("spring constant", 1.2)][0]
    assert -0.087 < surge < -0.06
    # a larger radius of gyration lengthens only its own rotation's period
    roll = by[("roll radius of gyration", 1.2)]
    assert roll[3] > 0.05 and np.all(np.abs(np.delete(roll, 3)) < 1e-3)
    assert by[("added mass", 0.8)][2] < -0.05                   # heave is added-mass dominated
    # Table 3 as printed (aft lines crossing): the horizontal pattern changes, the hydrostatics do not
    printed = by[(free_decay.PRINTED_TABLE3.split(" (")[0], 1.0)]
    assert abs(printed[5]) > 0.05 and abs(printed[2]) < 1e-3


def test_free_decay_report(decay_result, tmp_path):
    files = free_decay.report(decay_result, tmp_path)
    data = _check_files(files, tmp_path, "free_decay")
    assert tmp_path / "free_decay_sensitivity.png" in files
    for crane in ("crane_1200", "crane_2000"):
        assert (tmp_path / f"free_decay_{crane}.png") in files
        row = data["periods"][crane]["surge"]
        assert set(row) >= {"simulated_period_s", "linearised_period_s", "measured_period_s", "damping_ratio"}
    assert data["periods"]["crane_2000"]["surge"]["measured_period_s"] == 18.11
    tables = free_decay.tables(decay_result)
    assert len(tables[0].rows) == len(free_decay.quick_config().dofs) * 2


def test_free_decay_status_counts_the_measured_periods(decay_result):
    """Reproducer: the study read "ok" while most measured periods fell outside their bands."""
    runs = [r for c in decay_result.cranes for r in c.runs if not math.isnan(r.measured_period)]
    assert len(runs) == 4                               # quick form: surge and roll of both cranes
    close = sum(abs(r.simulated_period / r.measured_period - 1.0) <= 0.10 for r in runs)
    in_band = sum(r.band[0] <= r.measured_period <= r.band[1] for r in runs)
    st = free_decay.status(decay_result)
    assert st.summary.startswith(f"{close}/4 measured periods within 10 % of the simulated decay "
                                 f"({in_band}/4 inside the band of the unknowns)")
    # the 2000-ton surge misses by more than 20 % (test above): not validated, the model itself consistent
    assert close < 4 and not st.passed and st.label == "not validated"
    assert "decay vs 6-DOF linearisation 6/6 within 2 %" in st.summary


def test_uprighting_status_says_there_is_no_measured_data(upright_result):
    st = uprighting.status(upright_result)
    assert st.passed and st.label == "ok (no measured data)"
    assert st.summary.startswith("consistency only, no measured data available: 8/8 lines start in equilibrium")


def test_free_decay_bad_config():
    with pytest.raises(ValueError, match="dofs"):
        free_decay.Config(dofs=("wobble",))
    with pytest.raises(ValueError, match="cycles"):
        free_decay.Config(cycles=1.0)


# --- uprighting --------------------------------------------------------------------------------

def test_uprighting_starts_in_equilibrium_at_the_pretensions(upright_result):
    r = upright_result
    assert len(r.starts) == 8 and r.all_start_checks
    for s in r.starts:
        assert s.start_tension == pytest.approx(s.equilibrium_tension, rel=uprighting.START_TOLERANCE)
        assert s.rest_drift <= uprighting.REST_TOLERANCE
        assert abs(s.start_tension - s.predicted_tension) <= uprighting.PREDICTION_TOLERANCE * s.pretension
    for crane, pretension in (("crane_2000", 24.515), ("crane_1200", 8.24)):
        t0 = [s.start_tension for s in r.starts if s.crane == crane]
        assert len(t0) == 4 and all(s.pretension == pretension for s in r.starts if s.crane == crane)
        assert np.mean(t0) == pytest.approx(pretension, rel=0.005)
    assert r.first_control_time == pytest.approx(5.0)           # 100 s moved 95 s earlier


def test_uprighting_short_form_moves_the_tower(upright_result):
    r = upright_result
    assert r.tower_pitch_change_deg < -0.5                      # uprighting: pitch decreases
    i_wire = r.wire_names.index("wire_2000")
    # the main wire carries the tower: 8 kg x 9.81 x 0.75 m / 1.2 m = 49 N for a vertical wire; it
    # leans a few degrees and the tag line holds 0.5 N: within 2 %
    assert r.wire_tension[i_wire][0] == pytest.approx(8.0 * 9.81 * 0.75 / 1.2, rel=0.02)
    assert len(r.snapshots) == 3 and r.snapshots[-1].time == pytest.approx(30.0)
    assert set(r.controls) >= {"crane_2000.boom_angle", "crane_1200.backstay_angle", "wire_2000.length_change"}


def test_fit_pose_recovers_a_rigid_transform():
    from cranes.engine.kinematics import rot_z, rot_x
    local = np.array([[1.0, 0.6, 0.08], [1.0, -0.6, 0.08], [-1.0, 0.6, 0.08], [-1.0, -0.6, 0.3]])
    R = rot_z(0.7) @ rot_x(0.01)
    origin, R_fit = uprighting.fit_pose(local, np.array([1.0, 2.0, -0.1]) + local @ R.T)
    assert origin == pytest.approx([1.0, 2.0, -0.1]) and R_fit == pytest.approx(R)


def test_uprighting_report(upright_result, tmp_path):
    files = uprighting.report(upright_result, tmp_path)
    data = _check_files(files, tmp_path, "uprighting")
    for name in ("controls", "tower_motion", "wire_tension", "lines_crane_2000", "lines_crane_1200",
                 "line_shapes", "3d"):
        assert tmp_path / f"uprighting_{name}.png" in files
    assert data["all_start_checks"] is True and len(data["starts"]) == 8


def test_uprighting_report_has_range_graphs_and_a_replay(upright_result, tmp_path):
    r = upright_result
    # shapes every 1 s over the 30 s quick run: 31 instants, one envelope per line
    assert [e.name for e in r.envelopes] == list(r.line_names)
    assert all(len(e.time) == 31 for e in r.envelopes)
    for k, e in enumerate(r.envelopes):
        # the fairlead element's tension within the fairlead node's weight of the recorded tension
        idx = [int(np.argmin(np.abs(np.asarray(r.time) - t))) for t in e.time]
        recorded = np.asarray(r.fairlead_tension[k])[idx]
        assert np.all(np.abs(e.tension[:, -1] - recorded) <= r.fairlead_node_weight[k] + 1e-9)
    env_table = [t for t in uprighting.tables(r) if t.title == "Tension range along the lines"]
    assert env_table and all(row[-1] is True for row in env_table[0].rows)
    files = uprighting.report(r, tmp_path)
    assert tmp_path / "uprighting_tension_envelope.png" in files
    replay = tmp_path / "uprighting_replay.html"
    assert replay in files and 3e6 < replay.stat().st_size < 8e6
    assert "60 of the 301 records, evenly spread" in replay.read_text(encoding="utf-8")
    data = json.loads((tmp_path / "uprighting.json").read_text())
    assert len(data["tension_envelope"]) == 8 and len(data["tension_envelope"][4]["max_N"]) == 20


# --- the whole report --------------------------------------------------------------------------

def test_registry_lists_the_crane_studies():
    assert {"free_decay", "uprighting"} <= set(registry.names())


def test_quick_report_writes_every_file_its_index_lists(quick_report):
    out, proc = quick_report
    assert proc.returncode == 0, proc.stderr
    page = (out / "index.html").read_text()
    linked = set(re.findall(r"(?:src|href)='([^'#]+)'", page))
    assert linked, "the index links no files"
    for rel in linked:
        assert (out / rel).is_file(), rel
    for name in registry.names():
        assert (out / f"{name}.json").is_file() and f"{name}.json" in linked
        assert f"[{registry.names().index(name) + 1}/{len(registry.names())}] {name}" in proc.stderr  # progress
    for png in ("free_decay_periods.png", "uprighting_3d.png", "uprighting_lines_crane_2000.png"):
        assert png in linked
    # the uprighting's interactive replay is linked (and framed) from its section of the index
    assert "uprighting_replay.html" in linked and "uprighting_tension_envelope.png" in linked
    assert "<iframe src='uprighting_replay.html'" in page
    assert "exudyn" in page and "Parameters" in page and "run (s)" in page
    # each study's status and warnings are in its JSON; the free decay does not read as validated
    decay = json.loads((out / "free_decay.json").read_text())
    assert decay["status"]["label"] == "not validated" and "/4 measured periods within 10 %" in decay["status"]["summary"]
    assert "not validated</span>" in page
    # the decays run a whole number of steps: no end-time warnings
    assert not [w for w in decay["warnings"] if "whole number of time steps" in w["message"]]
    # warnings are recorded in the report, not printed (the static examples' deliberately soft lines)
    static = json.loads((out / "static_examples.json").read_text())
    strained = [w for w in static["warnings"] if w["category"] == "MooringWarning" and "strained" in w["message"]]
    assert strained and all(w["expected"] for w in strained)
    assert "Warning:" not in proc.stderr and "warnings recorded in the report" in proc.stderr
    assert "Warnings recorded" in page


# --- long forms --------------------------------------------------------------------------------

@pytest.mark.slow
def test_free_decay_full_form():
    r = free_decay.run(free_decay.Config())
    assert r.all_consistent and r.eigen_consistent
    assert {run.dof for c in r.cranes for run in c.runs} == set(free_decay.DOF_NAMES)
    for c in r.cranes:
        for run in c.runs:
            if run.dof != "heave":
                assert run.damping_ratio == pytest.approx(run.assumed_damping_ratio, rel=0.15)


@pytest.mark.slow
def test_uprighting_full_form():
    r = uprighting.run(uprighting.Config())
    assert r.all_start_checks
    assert r.first_control_time == pytest.approx(100.0)
    assert r.tower_pitch_change_deg < -30.0
