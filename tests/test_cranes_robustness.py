"""Simulation robustness (issue #5): failed steps, interruptions, checkpoints and sanity warnings."""
import numpy as np
import pytest

import cranes
import mooring


@pytest.fixture()
def model():
    m = cranes.build(cranes.load_scenario("moored_2000"))
    m.equilibrium()
    return m


def _fail_after(model, calls, exc):
    """Make the first catenary line's solver raise ``exc`` from its ``calls``-th solve on."""
    ln = next(ln for ln in model._lines if isinstance(ln["spec"].line, mooring.CatenaryLine))
    real = ln["spec"].line

    class Failing:
        n = 0

        def solve(self, anchor, fairlead, initial=None):
            Failing.n += 1
            if Failing.n >= calls:
                raise exc
            return real.solve(anchor, fairlead, initial)

    spec = ln["spec"]
    object.__setattr__(spec, "line", Failing())     # the frozen spec is rebuilt per test
    return spec, real


def test_failed_line_solve_names_time_and_cause_and_keeps_results(model, tmp_path):
    spec, real = _fail_after(model, 101, mooring.ConvergenceError("line solve failed: test", residual=1.0,
                                                                   iterations=3))
    ck = tmp_path / "run.npz"
    try:
        with pytest.raises(cranes.SimulationError) as err:
            model.simulate(5.0, 0.01, record_interval=0.0, checkpoint=ck)
    finally:
        object.__setattr__(spec, "line", real)
    e = err.value
    # solve 1 is the initial linearisation at t = 0, solve k follows the step ending at (k - 1) dt
    assert "ConvergenceError" in str(e) and "t=1 s" in str(e) and str(ck) in str(e)
    assert e.time == pytest.approx(1.0, abs=1e-9)
    assert e.results.time[-1] == pytest.approx(0.99, abs=1e-9)      # the last accepted step
    saved = cranes.Results.from_npz(ck)
    np.testing.assert_array_equal(saved.time, e.results.time)
    np.testing.assert_array_equal(saved.fairlead_tension, e.results.fairlead_tension)


def test_interrupt_writes_the_checkpoint(model, tmp_path):
    spec, real = _fail_after(model, 51, KeyboardInterrupt())
    ck = tmp_path / "run.npz"
    try:
        with pytest.raises(KeyboardInterrupt):
            model.simulate(5.0, 0.01, record_interval=0.0, checkpoint=ck)
    finally:
        object.__setattr__(spec, "line", real)
    saved = cranes.Results.from_npz(ck)
    assert saved.time[-1] == pytest.approx(0.49, abs=1e-9)          # interrupted after the step to 0.50


def test_checkpoint_of_a_finished_run_equals_its_results(model, tmp_path):
    ck = tmp_path / "run.npz"
    res = model.simulate(0.5, 0.01, checkpoint=ck, checkpoint_interval=1e-3)
    saved = cranes.Results.from_npz(ck)
    np.testing.assert_array_equal(saved.time, res.time)
    np.testing.assert_allclose(saved.motion, res.motion)
    assert not list(tmp_path.glob("*.tmp.npz"))


def test_deck_under_water_warns_with_numbers(model):
    model.displace("crane_2000", heave=-0.2)           # freeboard 0.175 m: the deck goes under
    with pytest.warns(cranes.CraneWarning, match=r"deck edge [0-9.]+ m under water at t=0 s"):
        model.simulate(0.05, 0.01)


def test_checkpoint_folder_must_exist(model, tmp_path):
    with pytest.raises(cranes.CraneInputError, match="checkpoint"):
        model.simulate(0.1, 0.01, checkpoint=tmp_path / "missing" / "run.npz")


def test_slack_wire_warns_once_with_its_time():
    """Pay the 1200-ton crane's tag line out by 5 cm over 1 s: it goes slack and says when."""
    from dataclasses import replace
    sc = cranes.load_scenario("uprighting")
    wires = tuple(replace(w, length_change=cranes.Schedule((0.0, 1.0), (0.0, 0.05))) if w.name == "wire_1200" else w
                  for w in sc.wires)
    m = cranes.build(replace(sc, wires=wires))
    m.equilibrium()
    with pytest.warns(cranes.CraneWarning, match=r"wire 'wire_1200' went slack at t=0\.\d+ s") as rec:
        res = m.simulate(1.5, 0.01, record_interval=0.05)
    assert sum("went slack" in str(w.message) for w in rec) == 1
    assert res.wire_tension[res.wire_names.index("wire_1200"), -1] == 0.0


def test_overloaded_barge_fails_fast_instead_of_hanging(tmp_path):
    """The documented example with a 200 t boom on its 90 m barge has no static equilibrium.

    Exudyn's load stepping used to shrink its step down to 1e-8 and run for minutes; now the
    equilibrium gives up with a clear EquilibriumError.
    """
    import re
    from pathlib import Path

    doc = (Path(__file__).resolve().parents[1] / "docs" / "scenario_format.md").read_text()
    # the complete example (the format's other blocks show single sections, e.g. [waves])
    (example,) = [b for b in re.findall(r"```toml\n(.*?)```", doc, re.S) if "[scenario]" in b]
    assert "mass = 6.0e4" in example
    path = tmp_path / "heavy.toml"
    path.write_text(example.replace("mass = 6.0e4", "mass = 2.0e5"))
    m = cranes.build(cranes.load_scenario_file(path))
    with pytest.raises(cranes.EquilibriumError, match="no equilibrium found"):
        m.equilibrium()


def test_slack_spring_lines_pull_nothing():
    """The 1200-ton spring lines stretch 0.53 m at their pretension: 1 m of surge slackens the fore pair.

    The springs are Exudyn connectors switched off while slack. From the same displaced start, the
    run with all four lines must then move exactly as the run without the fore pair.
    """
    from dataclasses import replace

    sc = cranes.without_damping(cranes.load_scenario("moored_1200"))   # damping depends on the line set
    runs = []
    for lines in (sc.lines, tuple(ln for ln in sc.lines if ln.name in ("MF03", "MF04"))):
        m = cranes.build(replace(sc, lines=lines))
        m.displace("crane_1200", surge=1.0)
        runs.append(m.simulate(0.3, 0.01, record_interval=0.0))
    full, aft_only = runs
    fore = [full.line_names.index(n) for n in ("MF01", "MF02")]
    assert np.all(full.fairlead_tension[fore] == 0.0)
    assert np.all(aft_only.fairlead_tension > 15.0)
    np.testing.assert_allclose(full.body_motion("crane_1200"), aft_only.body_motion("crane_1200"), atol=1e-12)


def test_t_end_not_a_whole_number_of_steps_warns_with_the_end_time(model):
    """Reproducer (issue 8): t_end = 1, dt = 0.4 silently stopped at 0.8 s."""
    with pytest.warns(cranes.CraneWarning, match=r"t_end = 1.0 s is not a whole number of time steps dt = 0.4 s "
                                                 r"\(t_end / dt = 2.5\).*the run ends at 0.8 s"):
        res = model.simulate(1.0, 0.4)
    assert res.time[-1] == pytest.approx(0.8)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model.simulate(0.3, 0.1)                    # 0.3 / 0.1 = 2.9999999999999996: a whole number of steps


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    m = cranes.build(cranes.load_scenario("moored_2000"))
    m.equilibrium()
    res = m.simulate(0.05, 0.01, record_interval=0.0)      # 6 records
    path = tmp_path_factory.mktemp("npz") / "good.npz"
    res.to_npz(path)
    return res, path


def test_results_round_trip(saved):
    res, path = saved
    back = cranes.Results.from_npz(path)
    np.testing.assert_array_equal(back.motion, res.motion)
    assert back.line_names == res.line_names and back.wall_seconds == res.wall_seconds


def test_damaged_results_files_are_clear_errors(saved, tmp_path):
    """Reproducer (issue 8): a truncated, damaged or foreign file raised raw BadZipFile / EOFError / KeyError."""
    from cranes.errors import ResultsFileError

    _, good = saved
    data = good.read_bytes()
    cases = {"empty.npz": b"", "truncated.npz": data[: len(data) // 2], "text.npz": b"time,motion\n0,1\n",
             "flipped.npz": data[:200] + bytes(b ^ 0xFF for b in data[200:400]) + data[400:]}
    for name, content in cases.items():
        (tmp_path / name).write_bytes(content)
    np.savez(tmp_path / "foreign.npz", a=np.arange(3))
    np.save(tmp_path / "single.npy", np.arange(3))
    with np.load(good) as f:
        arrays = {k: f[k] for k in f.files}
    np.savez(tmp_path / "short.npz", **{**arrays, "motion": arrays["motion"][:, :2]})
    expected = {"empty.npz": "damaged or truncated", "truncated.npz": "damaged or truncated",
                "text.npz": "damaged or truncated", "flipped.npz": "damaged or truncated",
                "foreign.npz": "not a results file: it has no time, body_names",
                "single.npy": "single .npy array", "short.npz": "motion has shape (3, 2, 6), expected (3, 6, 6) for 6 records"}
    for name, words in expected.items():
        with pytest.raises(ResultsFileError) as err:
            cranes.Results.from_npz(tmp_path / name)
        assert isinstance(err.value, ValueError)
        assert str(tmp_path / name) in str(err.value) and words in str(err.value), (name, str(err.value))
    with pytest.raises(FileNotFoundError, match="no results file"):
        cranes.Results.from_npz(tmp_path / "missing.npz")


def test_to_npz_is_atomic(saved, tmp_path, monkeypatch):
    """A write that dies half-way (a kill, a full disk) leaves the previous results file intact."""
    import shutil

    res, good = saved
    target = tmp_path / "results.npz"
    shutil.copy(good, target)

    def dies(path, **arrays):
        open(path, "wb").write(b"PK\x03\x04 half a zip")
        raise OSError("No space left on device")

    monkeypatch.setattr(np, "savez_compressed", dies)
    with pytest.raises(OSError, match="No space"):
        res.to_npz(target)
    np.testing.assert_array_equal(cranes.Results.from_npz(target).motion, res.motion)
