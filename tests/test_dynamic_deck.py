"""cranes.loads.dynamic_deck: the decks the quasi-static importer refuses, run by MoorDyn and coupled to a crane.

The 2000-ton crane with its line DF01 (shortened to 9.45 m, so that the equilibrium moves) given as a
MoorDyn deck with one feature at a time, its other three lines the Kim FEM's. Each deck is checked
against something the coupling did not compute: MoorDyn's own plain line at the same 20 segments where the
feature is the same line (a massless free/connect point inside it, a linear EA table: MoorDyn keeps its
touchdown on a node, the Kim FEM's moves, so at 20 segments the two lines part by 0.55 % in the offset; they
meet at 80, a slow test), the same crane with DF01 as a Kim FEM line (its own discrete tangent) for a fixed
rod's end as the anchor, else
the network solve mooring.System at the coupled equilibrium's fairlead (a clump on a free point or on a
free body). And the coupled run: a surge decay with the massless free point = the same decay with DF01
a dynamic line of cranes.loads.dynamic_lines (the same MoorDyn line, the FEM's tangent as predictor).
"""
from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("moordyn")

import cranes                                                    # noqa: E402
import mooring                                                   # noqa: E402
from cranes.loads.dynamic_deck import DynamicDeck                      # noqa: E402
from cranes.loads.dynamic_lines import with_dynamic_lines              # noqa: E402
from mooring.moordyn.writer import CHAIN, DeckLine, write_deck   # noqa: E402

LENGTH = 9.45
SC = cranes.load_scenario("moored_2000")
DF01 = SC.lines[0]
LINE = replace(DF01.line, length=LENGTH)
DRAFT = SC.barges[0].hull.draft
REL = tuple(float(v) for v in np.array(DF01.fairlead) - [0.0, 0.0, DRAFT])   # the coupled point, from the vessel origin
MASS, EA = LINE.line_type.mass_in_air(LINE.water_density), LINE.line_type.ea


def _deck(line=LINE, anchor=DF01.anchor):
    """DF01 as MoorDyn's deck (mooring.moordyn.writer): point 1 its anchor, point 2 its coupled fairlead."""
    return write_deck([DeckLine(line.line_type, line.length, line.n_elements, tuple(anchor), REL, CHAIN)],
                      water_density=line.water_density, depth=line.seabed.depth, friction=line.seabed.friction)


def _split(text, kind="Free", mass=0.0, point=None, extra=""):
    """The line split at its middle node by point 3 (``kind``, ``mass`` kg), 10 + 10 segments; legacy dynamic
    relaxation for the initial conditions (MoorDyn-C 2.7.2's stationary solver stops short with free points)."""
    mid = _mid()
    row = point or f"3    {kind}     {mid[0]!r} {mid[1]!r} {mid[2]!r} {mass!r} 0 0 0\n"
    head, rest = text.split("---------------------- LINES")
    lines_head = "---------------------- LINES" + "\n".join(rest.split("\n")[:3]) + "\n"
    tail = rest.split("---------------------- OPTIONS")[1]
    half = LENGTH / 2
    return (head.replace("---------------------- POINTS", extra + "---------------------- POINTS") + row
            + lines_head + f"1    type1    1 3 {half!r} 10 -\n2    type1    3 2 {half!r} 10 -\n"
            + "---------------------- OPTIONS" + tail.replace("0                        writeLog",
                                                                "0                        writeLog\n1 ICgenDynamic"))


def _mid():
    """DF01's middle node at the nominal pose (the FEM's), plain floats."""
    return [float(v) for v in np.asarray(LINE.solve(DF01.anchor, _nominal_fairlead()).nodes)[LINE.n_elements // 2]]


def _nominal_fairlead():
    b = SC.barges[0]
    c, s = np.cos(b.heading), np.sin(b.heading)
    x, y, z = DF01.fairlead
    return np.array([b.position[0] + c * x - s * y, b.position[1] + s * x + c * y, z - DRAFT])


def _coupled(text, **kw):
    deck = DynamicDeck(text, "crane_2000", **kw)
    m = cranes.Model(replace(SC, lines=SC.lines[1:]), extra_loads=[deck])
    return m, deck, m.equilibrium()


def _fem(line=LINE, anchor=DF01.anchor):
    """The same crane with DF01 as a Kim FEM line with its discrete (consistent) tangent."""
    m = cranes.build(replace(SC, lines=(replace(DF01, line=replace(line, touchdown_tangent="discrete"),
                                                anchor=tuple(anchor)),) + SC.lines[1:]))
    return m, m.equilibrium()


def _same_statics(m, eq, ref, eq_ref, *, rtol=1e-3, ptol=1e-3):
    """Equilibrium pose (surge, sway, yaw: the offset the short line causes), DF01's tension, natural periods."""
    off, off_ref = eq.motion[0][[0, 1, 5]], eq_ref.motion[0][[0, 1, 5]]
    assert np.min(np.abs(off_ref)) > 0.01                              # the short line moves the barge
    np.testing.assert_allclose(off, off_ref, rtol=rtol)
    deck = next(p for p in m._loads if isinstance(p, DynamicDeck))
    assert np.linalg.norm(deck.forces[0]) == pytest.approx(eq_ref.fairlead_tension[0], rel=rtol)
    np.testing.assert_allclose(m.natural_periods()[:3], ref.natural_periods()[:3], rtol=ptol)


@pytest.fixture(scope="module")
def fem_reference():
    return _fem()


def _same_as_deck(m, deck, eq, ref, *, rtol=1e-3, ptol=1e-3):
    """Two MoorDyn-coupled cranes (``ref``: the (model, deck, equilibrium) of the plain deck): the same
    equilibrium pose (surge, sway, yaw), DF01's force and natural periods."""
    m_ref, deck_ref, eq_ref = ref
    off, off_ref = eq.motion[0][[0, 1, 5]], eq_ref.motion[0][[0, 1, 5]]
    assert np.min(np.abs(off_ref)) > 0.01                              # the short line moves the barge
    np.testing.assert_allclose(off, off_ref, rtol=rtol)
    assert np.linalg.norm(deck.forces[0]) == pytest.approx(np.linalg.norm(deck_ref.forces[0]), rel=rtol)
    np.testing.assert_allclose(m.natural_periods()[:3], m_ref.natural_periods()[:3], rtol=ptol)


@pytest.fixture(scope="module")
def moordyn_reference():
    """The plain deck (DF01 in 20 segments, no free point, its constant EA), MoorDyn-coupled."""
    return _coupled(_deck())


def test_free_and_connect_points_in_the_line(moordyn_reference):
    """A massless free point at the line's middle node = the same MoorDyn line without it (pose and force within
    0.1 %; natural periods within 0.2 %: with a free point MoorDyn-C 2.7.2's initial-condition solve needs its
    dynamic relaxation, which stops while the force's slope is still 0.5 % off and asymmetric, moving the
    periods by 0.05-0.10 %). The reference is MoorDyn's own line at the same 20 segments: its lumped masses keep
    the touchdown on a node, where the Kim FEM's now moves inside an element (issue 26), so the two part by
    0.55 % in the equilibrium's surge at 20 segments and agree at 80 (test_moordyn_and_the_fem_converge_together).
    MoorDyn v1's name Connect is the same point (its kind, its static force)."""
    m, deck, eq = _coupled(_split(_deck(), "Free"))
    _same_as_deck(m, deck, eq, moordyn_reference, ptol=2e-3)
    assert deck.ic_solves >= 1 + 3 + 6                 # the nominal tangent, forces, the equilibrium's tangent
    x = deck._static[0]
    connect = DynamicDeck(_split(_deck(), "Connect"), "crane_2000")
    from mooring.moordyn.engine import MoorDynEngine
    with MoorDynEngine(connect.text) as eng:
        assert eng.point_kinds() == ("fixed", "coupled", "free")
    np.testing.assert_allclose(connect.static_forces(x), deck.static_forces(x), rtol=1e-9)


@pytest.mark.slow
def test_clump_on_a_free_point_and_on_a_free_body_against_the_network_solve(tmp_path, fem_reference):
    """(34 s: the clump's initial-condition solves take 0.6-0.9 s each.) A 0.05 kg clump (on a free point; on a
    free body of that mass): at the coupled equilibrium, MoorDyn's
    fairlead force = mooring.System's (the Kim FEM lines with the clump's equilibrium) within 0.5 %."""
    clump = _split(_deck(), mass=0.05)
    m, deck, eq = _coupled(clump)
    x = deck._static[0][0]
    (tmp_path / "clump.dat").write_text(clump)
    system = mooring.System.from_moordyn(tmp_path / "clump.dat", reference=x - np.array(REL))
    ours = system.solve().point_forces[list(system.points).index(2)]
    np.testing.assert_allclose(deck.forces[0], ours, rtol=0, atol=5e-3 * np.linalg.norm(ours))
    eq_ref = fem_reference[1]
    assert abs(eq.motion[0][0] - eq_ref.motion[0][0]) > 1e-3        # the clump moves the barge
    body = ("---------------------- BODIES ---------------------------------------\n"
            "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca\n"
            "(#) (word) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n")
    mid = _mid()
    body += f"1 Free {mid[0]!r} {mid[1]!r} {mid[2]!r} 0 0 0 0.05 0 1e-4 0 0 0\n"
    m2, deck2, eq2 = _coupled(_split(_deck(), point="3    Body1    0 0 0 0 0 0 0\n", extra=body))
    np.testing.assert_allclose(deck2.forces[0], ours, rtol=0, atol=5e-3 * np.linalg.norm(ours))
    np.testing.assert_allclose(eq2.motion[0][[0, 1, 5]], eq.motion[0][[0, 1, 5]], rtol=5e-3)


def test_nonlinear_ea_table(tmp_path):
    """An EA table (linear, twice DF01's EA) = MoorDyn's line with that constant EA (the same 20 segments: see
    the free point's test for why not the FEM's). MoorDyn-C 2.7.2 needs BA in N s with a table (it takes EA = 0
    for a -zeta), and a finely spaced table over the operating strains."""
    strains = np.linspace(0.0, 0.006, 31)
    table = tmp_path / "ea.txt"
    table.write_text("strain tension\n(-) (N)\n" + "\n".join(f"{float(e)!r} {float(2 * EA * e)!r}" for e in strains))
    text = _deck()
    row = next(r for r in text.split("\n") if r.startswith("type1"))
    parts = row.split()
    parts[3], parts[4] = "ea.txt", repr(float(0.8 * LENGTH / LINE.n_elements * np.sqrt(2 * EA * MASS)))
    m, deck, eq = _coupled(text.replace(row, " ".join(parts)), extra_files={"ea.txt": table})
    stiff = replace(LINE, line_type=replace(LINE.line_type, ea=2 * EA))
    _same_as_deck(m, deck, eq, _coupled(_deck(stiff)))


@pytest.mark.slow
def test_moordyn_and_the_fem_converge_together():
    """(2 min: MoorDyn's initial conditions at 80 segments.) DF01 at 80 segments, MoorDyn-coupled, = the Kim FEM
    line at 80 elements: equilibrium pose and force within 0.1 % [surge 2.8e-4], periods within 1e-3 [2e-5]. At
    20 segments they part by 0.55 % in surge (MoorDyn 0.034051 m, the FEM 0.033864 m; MoorDyn at 40 segments
    0.034241 m, the FEM 0.034091 m): MoorDyn's touchdown sits on a node, the FEM's moves (issue 26)."""
    line = replace(LINE, n_elements=80)
    m, deck, eq = _coupled(_deck(line))
    _same_statics(m, eq, *_fem(line))


def test_fixed_rod_end_as_the_anchor():
    """ROD TYPES / RODS: the line on the top end of a fixed 0.2 m pile = the FEM line anchored there."""
    a = [float(v) for v in DF01.anchor]
    top = [a[0], a[1], a[2] + 0.2]
    rods = ("---------------------- ROD TYPES ------------------------------------\n"
            "TypeName Diam Mass/m Cd Ca CdEnd CaEnd\n(name) (m) (kg/m) (-) (-) (-) (-)\n"
            "pile 0.02 1.0 0.6 1.0 0.6 1.0\n"
            "---------------------- RODS ----------------------------------------\n"
            "ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs\n"
            "(#) (name) (word/ID) (m) (m) (m) (m) (m) (m) (-) (-)\n"
            f"1 pile Fixed {a[0]!r} {a[1]!r} {a[2]!r} {top[0]!r} {top[1]!r} {top[2]!r} 2 -\n")
    text = _deck(anchor=top).replace("---------------------- POINTS", rods + "---------------------- POINTS")
    text = text.replace("1    type1    1 2", "1    type1    R1B 2")
    m, deck, eq = _coupled(text)
    _same_statics(m, eq, *_fem(anchor=top))


@pytest.mark.slow
def test_coupled_decay_with_a_free_point_is_the_dynamic_lines_decay():
    """(17 s.) A surge decay, 8 s: the deck with the massless free point against DF01 as a cranes.loads.dynamic_lines line
    (the same MoorDyn line in one piece; the FEM's tangent as its predictor): the same motion and force."""
    m, deck, _ = _coupled(_split(_deck(), "Free"))
    sc = with_dynamic_lines(replace(SC, lines=(replace(DF01, line=LINE),) + SC.lines[1:]), ["DF01"])
    ref = cranes.build(sc)
    ref.equilibrium()
    out = []
    for model in (m, ref):
        model.displace("crane_2000", surge=0.05)
        out.append(model.simulate(8.0, 0.01))
    a, b = out[0].motion[0, :, 0], out[1].motion[0, :, 0]
    assert np.ptp(b) > 0.05
    assert np.sqrt(np.mean((a - b) ** 2)) < 5e-3 * np.max(np.abs(b))
    t_deck = np.linalg.norm(np.array(deck.history["forces"])[:, 0], axis=1)
    t_ref = np.interp(deck.history["t"], out[1].time, out[1].fairlead_tension[0])
    assert len(t_deck) >= 800 and np.sqrt(np.mean((t_deck - t_ref) ** 2)) < 5e-3 * np.max(t_ref)


def test_refused_decks_are_clear_errors(tmp_path):
    body = ("---------------------- BODIES ---------------------------------------\n"
            "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca\n"
            "(#) (word) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n"
            "1 Coupled 0 0 0 0 0 0 0 0 0 0 0 0\n")
    text = _deck().replace("---------------------- POINTS", body + "---------------------- POINTS")
    text = text.replace("2    Coupled", "2    Body1  ")
    with pytest.raises(cranes.CraneInputError, match="couples bodies or rods"):
        _coupled(text)
    with pytest.raises(cranes.CraneInputError, match="no Coupled"):
        _coupled(_deck().replace("2    Coupled", "2    Fixed  "))
    with pytest.raises(cranes.CraneInputError, match="deck must be"):
        DynamicDeck("", "crane_2000")
    with pytest.raises(cranes.CraneInputError, match="relinearisation"):
        DynamicDeck(_deck(), "crane_2000", relinearisation=0.0)
    # two fairleads on one free point: joined through the deck
    mid = _mid()
    other = [float(v) for v in np.array(SC.lines[1].fairlead) - [0.0, 0.0, DRAFT]]
    joined = _split(_deck()).replace("---------------------- LINES",
                                     f"4    Coupled  {other[0]!r} {other[1]!r} {other[2]!r} 0 0 0 0\n"
                                     "---------------------- LINES")
    span = float(np.linalg.norm(np.array(mid) - _nominal_fairlead())) + 1.0
    joined = joined.replace("---------------------- OPTIONS", f"3    type1    3 4 {span!r} 10 -\n"
                            "---------------------- OPTIONS")
    with pytest.raises(cranes.CraneInputError, match="joined through the deck"):
        _coupled(joined)


def test_a_scenario_file_runs_a_refused_deck_dynamic_as_the_python_api_does(tmp_path):
    """[mooring_deck] with model = "dynamic" naming a deck the importer refuses (an EA table here): the file's
    scenario carries it (cranes.MoorDynDeck, with the table it names) and builds the same DynamicDeck model as
    Model(extra_loads=[DynamicDeck(...)]): the same equilibrium. Quasi-static, the file is refused with a hint;
    the scenario writer names the deck and reads back to the same scenario."""
    from cranes.scenario.file import ScenarioFileError, dump_scenario_file, load_scenario_file

    strains = np.linspace(0.0, 0.006, 31)
    (tmp_path / "ea.txt").write_text("strain tension\n(-) (N)\n"
                                     + "\n".join(f"{float(e)!r} {float(2 * EA * e)!r}" for e in strains))
    text = _deck()
    row = next(r for r in text.split("\n") if r.startswith("type1"))
    parts = row.split()
    parts[3], parts[4] = "ea.txt", repr(float(0.8 * LENGTH / LINE.n_elements * np.sqrt(2 * EA * MASS)))
    text = text.replace(row, " ".join(parts))
    (tmp_path / "deck.dat").write_text(text)
    base = dump_scenario_file(replace(SC, lines=SC.lines[1:]), tmp_path / "base.toml")
    scen = tmp_path / "s.toml"
    scen.write_text(base.read_text() + '\n[mooring_deck]\nfile = "deck.dat"\nbarge = "crane_2000"\nmodel = "dynamic"\n')
    sc = load_scenario_file(scen)
    assert len(sc.decks) == 1 and sc.decks[0].barge == "crane_2000"
    assert sc.decks[0].extra_files == (("ea.txt", str(tmp_path / "ea.txt")),)
    m = cranes.build(sc)
    assert [type(p).__name__ for p in m._loads].count("DynamicDeck") == 1
    eq = m.equilibrium()
    _, _, eq_api = _coupled(text, extra_files={"ea.txt": tmp_path / "ea.txt"})
    np.testing.assert_allclose(eq.motion, eq_api.motion, rtol=0, atol=1e-12)
    np.testing.assert_allclose(eq.fairlead_tension, eq_api.fairlead_tension, rtol=1e-12)
    scen.write_text(scen.read_text().replace('model = "dynamic"\n', ""))
    with pytest.raises(ScenarioFileError, match="model = 'dynamic' MoorDyn runs such a deck"):
        load_scenario_file(scen)
    again = load_scenario_file(dump_scenario_file(sc, tmp_path / "again.toml"))
    assert again == sc


def test_a_deck_run_as_it_stands_warns_that_the_scenario_current_does_not_reach_its_lines():
    from cranes.hydro.waves import Current

    sc = replace(SC, lines=SC.lines[1:], current=Current(speed=0.05, heading=0.3))
    with pytest.warns(cranes.CraneWarning, match=r"current \(speed 0.05 m/s\) acts on the hulls"):
        cranes.Model(sc, extra_loads=[DynamicDeck(_deck(), "crane_2000")])
    with warnings.catch_warnings(record=True) as caught:           # in still water: no such warning
        warnings.simplefilter("always")
        cranes.Model(replace(SC, lines=SC.lines[1:]), extra_loads=[DynamicDeck(_deck(), "crane_2000")])
    assert not [w for w in caught if "acts on the hulls" in str(w.message)]
