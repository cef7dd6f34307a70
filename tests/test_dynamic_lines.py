"""Dynamic lines (issue 11): MoorDyn's deck writer, its engine, the coupled crane and the scenario files.

Checks are against things this code did not compute: the Kim FEM (quasi-static statics of the same
line), MoorDyn's own step semantics, the project's MoorDyn reader, and the convergence of the
coupling with its step.
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("moordyn")

import cranes                                                    # noqa: E402
import mooring                                                   # noqa: E402
from cranes.loads.dynamic_lines import DynamicLines, dynamic_line_names, with_dynamic_lines  # noqa: E402
from cranes.scenario.file import ScenarioFileError, load_scenario_file  # noqa: E402
from mooring.moordyn.deck import parse_moordyn                        # noqa: E402
from mooring.moordyn.engine import MoorDynEngine                 # noqa: E402
from mooring.moordyn.writer import CHAIN, DeckLine, LineHydro, contact_damping, stable_time_step, write_deck  # noqa
from validation import dynamic_lines as study

SCENARIOS = Path(__file__).resolve().parents[1] / "validation" / "data" / "scenarios"


def _deck(case):
    ln = case.line
    return write_deck([DeckLine(ln.line_type, ln.length, ln.n_elements, case.anchor, case.fairlead, case.hydro)],
                      water_density=ln.water_density, depth=ln.seabed.depth)


def _provider(model):
    return next(p for p in model._loads if isinstance(p, DynamicLines))


# ------------------------------------------------------------------ writer and engine
def test_written_deck_reads_back_with_the_projects_reader():
    case = study.model_line()
    text = _deck(case)
    deck = parse_moordyn(text, source="written.dat", free_points=False)
    lt = deck.line_types["type1"]
    assert lt.ea == case.line.line_type.ea and lt.mass_per_length == case.line.line_type.mass_per_length
    assert lt.diameter == case.line.line_type.diameter
    h = deck.line_type_hydro["type1"]
    assert (h.normal_drag, h.normal_added_mass, h.axial_drag, h.axial_added_mass, h.damping) == \
        (CHAIN.cd, CHAIN.ca, CHAIN.cd_axial, CHAIN.ca_axial, CHAIN.damping)
    (spec,) = deck.lines
    assert spec.length == case.line.length and spec.n_segments == case.line.n_elements
    np.testing.assert_array_equal(deck.point(spec.end_a).position, case.anchor)
    assert deck.point(spec.end_b).attachment == "vessel"          # MoorDyn's Coupled point
    assert deck.water_depth == 3.2 and deck.water_density == 1000.0
    assert text.rstrip().endswith("need this line -------------------------------------")


def test_contact_and_time_step_follow_the_line_scale():
    model, chain = study.model_line(), study.full_scale_chain()
    for case in (model, chain):
        dl = [DeckLine(case.line.line_type, case.line.length, case.line.n_elements, case.anchor, case.fairlead)]
        lt, rho = case.line.line_type, case.line.water_density
        m, d = lt.mass_in_air(rho), lt.diameter
        # critical damping of a node on the seabed: c / (2 sqrt(k m)) per unit length = 1
        assert contact_damping(dl, rho) * d / (2 * math.sqrt(3e6 * d * m)) == pytest.approx(1.0)
        dt = stable_time_step(dl, rho)
        assert dt <= 0.5 * case.line.length / case.line.n_elements / math.sqrt(lt.ea / m) + 1e-15
        assert dt <= 0.2 / math.sqrt(3e6 * d / m) + 1e-15
    with pytest.raises(mooring.MooringInputError, match="finite EA"):
        write_deck([DeckLine(mooring.LineType(ea=math.inf, mass_per_length=1.0, diameter=0.01), 10.0, 5,
                             (0, 0, -5), (8, 0, 0))], water_density=1000.0, depth=5.0)
    with pytest.raises(mooring.MooringInputError, match="cd"):
        LineHydro(cd=-1.0)


def test_moordyn_step_semantics_and_files_stay_in_the_folder(tmp_path, monkeypatch):
    """Step(x, v, t, dt) takes the START position and moves the point to x + v dt; advance() therefore
    lands exactly on x_end. MoorDyn's files go to the engine's folder, nothing to the cwd."""
    work = tmp_path / "cwd"
    work.mkdir()
    monkeypatch.chdir(work)
    case = study.model_line()
    folder = tmp_path / "run" / "moordyn"
    with MoorDynEngine(_deck(case), folder, name="lines") as eng:
        x0 = np.array([case.fairlead])
        eng.initialise(x0)
        eng.step(x0, [0.1, 0.0, 0.0], 0.1)
        np.testing.assert_allclose(eng._md.GetPointPos(eng._coupled[0]), x0[0] + [0.01, 0, 0], atol=1e-12)
        x1 = x0 + [0.01, 0, 0]
        eng.advance(x1, x1 + [0.0, 0.02, 0.0], 0.05)
        np.testing.assert_allclose(eng._md.GetPointPos(eng._coupled[0]), x1[0] + [0, 0.02, 0], atol=1e-12)
        assert eng.time == pytest.approx(0.15)
        assert eng.line_nodes(0).shape == (case.line.n_elements + 1, 3)
        with pytest.raises(mooring.MooringInputError, match="3 finite numbers"):
            eng.step([0.0, 0.0], [0.0, 0.0, 0.0], 0.01)
    assert list(work.iterdir()) == []
    assert {p.name for p in folder.iterdir()} >= {"lines.dat", "lines.console.txt"}
    assert "MoorDyn" in (folder / "lines.console.txt").read_text()


@pytest.mark.parametrize("make", [study.model_line, study.full_scale_chain])
def test_initial_tension_matches_the_fem_and_the_slow_limit_is_quasi_static(make):
    """MoorDyn's static solve = the Kim FEM within 0.5 %; moved at 10x its transverse period the line's
    dynamic tension = the FEM's within 1 % at every instant after the first period."""
    case = make()
    t1 = study.transverse_period(case)
    assert 0.5 < t1 < (5.0 if case is None or "model" in case.name else 60.0)
    run = study.forced(case, 10.0 * t1, steps_per_period=40, n_periods=2)
    assert run.ic_difference < study.IC_TOLERANCE
    assert run.worst_after_transient < study.SLOW_TOLERANCE
    # the motion is not trivial: the quasi-static tension swings by several percent
    assert np.ptp(run.quasi_static) > 0.03 * np.mean(run.quasi_static)


def test_wave_frequency_motion_amplifies_the_tension():
    """Well above the transverse frequency the line's drag and inertia add to the quasi-static swing."""
    run = study.forced(study.model_line(), 0.5, steps_per_period=40, n_periods=3)
    assert run.amplification > 2.0


# ------------------------------------------------------------------ coupled to the crane
def test_coupled_crane_starts_in_equilibrium_and_records_every_line():
    sc = with_dynamic_lines(cranes.load_scenario("moored_2000"))
    assert dynamic_line_names(sc) == ("DF01", "DF02", "DF03", "DF04")
    m = cranes.build(sc)
    eq = m.equilibrium()
    ref = cranes.build(cranes.load_scenario("moored_2000")).equilibrium()
    assert m.mooring_stiffness("crane_2000")[0, 0] > 10.0
    np.testing.assert_allclose(eq.fairlead_tension, ref.fairlead_tension, rtol=1e-9)   # statics: the FEM
    ref_model = cranes.build(cranes.load_scenario("moored_2000"))
    ref_model.equilibrium()
    np.testing.assert_allclose(m.mooring_stiffness("crane_2000"), ref_model.mooring_stiffness("crane_2000"),
                               rtol=1e-8, atol=1e-9)
    np.testing.assert_allclose(m.natural_periods(), ref_model.natural_periods(), rtol=1e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")                    # no IC mismatch warning
        r = m.simulate(2.0, 0.01, record_interval=0.01)
    p = _provider(m)
    assert type(p._qs).__name__ == "MooringCoupling"
    assert max(p.ic_differences) < 0.005
    assert r.line_names == ("DF01", "DF02", "DF03", "DF04") and r.fairlead_tension.shape == (4, 201)
    # at rest in equilibrium the dynamic lines stay there (MoorDyn's IC = the FEM's statics)
    np.testing.assert_allclose(r.fairlead_tension[:, -1], eq.fairlead_tension, rtol=2e-3)
    assert np.max(np.abs(r.motion[0, :, :3] - r.motion[0, :1, :3])) < 1e-5     # no drift from the equilibrium
    assert p.engine is not None and p.engine.folder != Path.cwd()


def test_moordyn_files_go_to_the_run_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    m = cranes.build(with_dynamic_lines(cranes.load_scenario("moored_2000")))
    out = tmp_path / "run" / "moordyn"
    _provider(m).folder = out                     # what a run with an output folder sets
    m.equilibrium()
    m.displace("crane_2000", surge=0.02)
    first = m.simulate(0.3, 0.01)
    again = m.simulate(0.3, 0.01)                 # a second run starts its own MoorDyn system afresh
    np.testing.assert_array_equal(first.fairlead_tension, again.fairlead_tension)
    assert np.ptp(first.fairlead_tension[0]) > 0.01
    assert (out / "moordyn_lines.dat").is_file() and (out / "moordyn_lines.console.txt").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]


def test_quasi_static_scenarios_are_untouched():
    m = cranes.build(cranes.load_scenario("moored_2000"))
    p = _provider(m)
    assert p.lines == [] and p.names() == {} and p.record(None) == {}
    m.equilibrium()
    m.simulate(0.1, 0.01)
    assert p.engine is None


def test_halving_the_coupling_step_changes_the_tensions_by_under_one_percent():
    """The exchange converges: a surge decay's dynamic tension histories at dt = 0.02 and 0.01 s differ by
    < 1 % of the peak tension (RMS)."""
    assert study.coupling_convergence(4.0, 0.02) < study.COUPLING_TOLERANCE


def test_without_the_tangent_the_lag_is_a_negative_damper_of_closed_form_size():
    """The reason for the quasi-static predictor: MoorDyn's force applied explicitly (one step late, no
    tangent in Newton) is the spring plus a negative damper k dt, which lowers a mode's damping ratio by
    k dt / (2 sqrt(k M)) = pi dt / T. Measured on the 2000-ton crane's surge decay at dt = 0.04 s (0.0112
    at 40 s; 0.0056 at dt = 0.02 s), within 3 % of that closed form; with the predictor it is not there."""
    from validation import decay

    dt, out = 0.04, {}
    for predictor in ("quasi_static", "none"):
        m = cranes.build(with_dynamic_lines(cranes.load_scenario("moored_2000")))
        _provider(m).predictor = predictor
        m.equilibrium()
        m.displace("crane_2000", surge=0.05)
        r = m.simulate(40.0, dt)
        out[predictor] = decay.analyse(r.time, r.motion[0, :, 0], mean=0.0)
    lost = out["quasi_static"].damping_ratio - out["none"].damping_ratio
    assert lost == pytest.approx(math.pi * dt / out["quasi_static"].undamped_period, rel=0.03)
    with pytest.raises(mooring.MooringInputError, match="predictor"):
        DynamicLines(predictor="explicit")


def test_keeping_the_tangent_between_relinearisations_changes_nothing_visible():
    """The FEM tangent only predicts the force's change within a step: re-solving it after 1e-3 of the
    line length of fairlead travel (the default) instead of every step leaves the tensions as they were."""
    hist = []
    for relinearisation in (0.0, 1e-3):
        m = cranes.build(with_dynamic_lines(cranes.load_scenario("moored_2000")))
        p = _provider(m)
        p.relinearisation = relinearisation
        m.equilibrium()
        m.displace("crane_2000", surge=0.05)
        hist.append((m.simulate(3.0, 0.01).fairlead_tension, p.fem_solves))
    (every, n_every), (kept, n_kept) = hist
    assert n_every == 4 * 300 and n_kept < n_every / 10
    assert np.sqrt(np.mean((kept - every) ** 2)) < 1e-5 * np.max(every)


def test_a_current_reaches_the_dynamic_lines_and_a_distributed_load_is_refused():
    """A current on every dynamic line goes to MoorDyn (tests/test_dynamic_current.py checks its forces); a
    constant distributed load, which MoorDyn has no input for, is refused by name."""
    from dataclasses import replace

    from mooring.current import Current

    sc = with_dynamic_lines(cranes.load_scenario("moored_2000"), hydro=LineHydro(cd=1.2, cd_axial=0.008))
    cur = Current((0.1, 0.0, 0.0))
    lines = tuple(replace(ln, line=replace(ln.line, current=cur)) for ln in sc.lines)
    p = _provider(cranes.build(replace(sc, lines=lines)))
    from cranes.loads._dynamic_current import shared_current

    assert [ln["spec"].line.current for ln in p.lines] == [cur] * 4
    assert shared_current([ln["spec"] for ln in p.lines]) == cur
    lines = (replace(sc.lines[0], line=replace(sc.lines[0].line, distributed_load=(0.0, 0.1, 0.0))),) + sc.lines[1:]
    with pytest.raises(cranes.CraneInputError, match="DF01.*distributed_load.*cannot be passed to MoorDyn"):
        cranes.build(replace(sc, lines=lines))


def test_dynamic_lines_only_on_catenary_lines():
    sc = cranes.load_scenario("moored_1200")
    with pytest.raises(cranes.CraneInputError, match="catenary"):
        from dataclasses import replace
        replace(sc.lines[0], model="dynamic")
    with pytest.raises(cranes.CraneInputError, match="model"):
        from dataclasses import replace
        replace(sc.lines[0], model="fast")
    assert dynamic_line_names(with_dynamic_lines(sc)) == ()      # springs stay quasi-static
    with pytest.raises(cranes.CraneInputError, match="nope"):
        with_dynamic_lines(sc, ["nope"])


# ------------------------------------------------------------------ scenario files
def test_scenario_file_dynamic_line_and_deck(tmp_path):
    src = (SCENARIOS / "moored_2000.toml").read_text()
    text = src.replace('model = "catenary"', 'model = "dynamic"', 1).replace(
        "elements = 20\n", "elements = 20\nhydro = {cd = 2.0, damping = -0.5}\n", 1)
    (tmp_path / "d.toml").write_text(text)
    sc = load_scenario_file(tmp_path / "d.toml")
    assert [ln.model for ln in sc.lines] == ["dynamic", "quasi_static", "quasi_static", "quasi_static"]
    assert sc.lines[0].hydro == LineHydro(cd=2.0, damping=-0.5)
    m = cranes.build(sc)                          # one dynamic line among three quasi-static ones, end to end
    m.equilibrium()
    r = m.simulate(0.05, 0.01)
    p = _provider(m)
    assert [ln["spec"].name for ln in p.lines] == ["DF01"] and p.ic_differences[0] < 0.005
    assert r.line_names == ("DF01", "DF02", "DF03", "DF04") and np.all(r.fairlead_tension > 20.0)
    (tmp_path / "bad.toml").write_text(text.replace("cd = 2.0", "cd = -2.0, cx = 1"))
    bad = r"lines\[0\]\.hydro\.cx: unknown key[\s\S]*hydro\.cd: must be non-negative"
    with pytest.raises(ScenarioFileError, match=bad):
        load_scenario_file(tmp_path / "bad.toml")
    # a whole deck made dynamic: the deck's own coefficients
    deck = write_deck([DeckLine(sc.lines[1].line.line_type, 9.55, 20, (7.1, -5.9, -3.2), (1.125, 0.0, 0.0),
                                LineHydro(cd=1.7, ca=0.9, cd_axial=0.3, ca_axial=0.2, damping=-0.6))],
                      water_density=1000.0, depth=3.2)
    (tmp_path / "lines.dat").write_text(deck.replace("Coupled", "Vessel"))
    head = src.split("[[lines]]")[0].replace("[line_types.type_1]", "[line_types.unused]")
    (tmp_path / "deck.toml").write_text(head + '[mooring_deck]\nfile = "lines.dat"\nmodel = "dynamic"\n'
                                        'vessel_origin = [0.0, 0.0, 0.05]\n')
    sc2 = load_scenario_file(tmp_path / "deck.toml")
    (ln,) = sc2.lines
    assert ln.model == "dynamic" and ln.hydro == LineHydro(cd=1.7, ca=0.9, cd_axial=0.3, ca_axial=0.2, damping=-0.6)
    (tmp_path / "free.dat").write_text(deck.replace("Coupled", "Vessel").replace("1    Fixed", "1    Free"))
    (tmp_path / "deck3.toml").write_text(head + '[mooring_deck]\nfile = "free.dat"\nmodel = "dynamic"\n')
    # a deck the importer refuses (a free point) goes to MoorDyn as it stands when dynamic (tests/test_dynamic_deck.py
    # runs one), and is refused with that hint when quasi-static
    sc3 = load_scenario_file(tmp_path / "deck3.toml")
    assert sc3.lines == () and len(sc3.decks) == 1 and sc3.decks[0].text == (tmp_path / "free.dat").read_text()
    (tmp_path / "deck4.toml").write_text(head + '[mooring_deck]\nfile = "free.dat"\n')
    with pytest.raises(ScenarioFileError, match="free.*with model = 'dynamic' MoorDyn runs such a deck"):
        load_scenario_file(tmp_path / "deck4.toml")
    (tmp_path / "deck2.toml").write_text(head + '[mooring_deck]\nfile = "lines.dat"\nmodel = "fast"\n')
    with pytest.raises(ScenarioFileError, match="mooring_deck.model"):
        load_scenario_file(tmp_path / "deck2.toml")


# ------------------------------------------------------------------ the study
def test_study_short_form_numbers():
    """The coupled decay at the study's 80 segments per line (study.DECAY_SEGMENTS): at 20, MoorDyn's touchdown on
    a node gives the dynamic surge period +2.98 % where the lines' inertia explains +1.49 %."""
    r = study.run(study.quick_config())
    assert r.config.decay_segments == study.DECAY_SEGMENTS == 80
    assert study.status(r).passed, study.status(r).summary
    (d,) = r.decays
    assert abs(d.inertia_difference) < study.PERIOD_TOLERANCE
    assert abs(d.period_difference) < study.PERIOD_TOLERANCE      # surge: +1.6 % even without the inertia
    assert 9.0 < d.period_quasi_static < 13.0                      # surge of the 2000-ton crane (~11 s)
    assert [t.title for t in study.tables(r)][0] == "Slow limit and initial conditions"


@pytest.mark.slow
def test_study_full_form(tmp_path):
    """Every check passes; the periods are longer with dynamic lines (their inertia, which the quasi-static
    model lacks: yaw +4.4 %, converged in dt), and the quasi-static model with the lines' effective mass
    predicts them within 2 % (measured within 0.25 %)."""
    r = study.run(study.Config())
    failed = [name for name, ok in study._checks(r) if not ok]
    assert failed == [], failed
    for d in r.decays:
        assert 0.0 < d.period_difference < 0.06 and d.added_damping > 0.0, d
        assert d.inertia_ratio > 1.0 and abs(d.inertia_difference) < abs(d.period_difference), d
    files = study.report(r, tmp_path)
    assert all(Path(f).exists() for f in files)
