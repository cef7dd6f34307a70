"""The scenario's current on dynamic (MoorDyn) lines: the current file MoorDyn reads, a single MoorDyn line at
rest in a current against the Kim FEM under the same current, the coupled crane's offset in a current with
dynamic lines against the same scenario with quasi-static lines, and the errors.

What MoorDyn-C 2.7 does (its source, read for this): ``Currents = 1`` reads ``current_profile.txt`` next to
the input (3 header lines, rows ``z ux uy uz``, linear in z, held beyond the ends); drag per length
rho Cd d |v_n| v_n / 2 + rho CdAx pi d |v_t| v_t / 2 (Line.cpp), the Kim FEM's form, but per *unstretched*
segment length where the FEM takes the stretched one, so MoorDyn's drag is smaller by the strain (1 + eps);
its initial-condition solve runs without the current, so the lines are stepped to rest in it
(``MoorDynEngine.settle``).

The exact solution for weight plus a uniform load per length (``mooring.current.uniform_load_catenary``) does
not apply here: a current's drag depends on the local direction of the line, so it is not a uniform load
(the FEM's distributed-load path is checked against it in tests/test_line_current.py; MoorDyn has no
constant distributed load).

Tolerances (measured values in brackets):
* a stiff suspended line (strain 1e-5) at 20 segments, uniform oblique current with axial drag, its drag
  diameter 1.5 times its diameter: 2e-5 of the fairlead force [5.9e-6]: MoorDyn lumps drag at nodes with the
  node's direction, the FEM per element (tests/test_line_current_moordyn.py: 4e-5 - 1.1e-4 at 20 segments,
  falling as N^-2); the settle stops at 1e-9 of the force per window;
* the same line in a sheared profile whose deepest point is below the water: 3e-4 [1.8e-4] (MoorDyn takes the
  current at the nodes, the FEM at element midpoints: the profile's slope enters; 4.3e-5 at 40 segments);
* the paper's model line (strain 0.6 %): the strain convention, eps_max times the current's effect on the
  force [8.5e-4 against 9.5e-4], plus 1e-4; the FEM with its drag divided by (1 + mean strain): 1.5e-4 [6e-5].
"""
from __future__ import annotations

import math
import warnings
from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("moordyn")

import cranes                                                    # noqa: E402
import mooring                                                   # noqa: E402
from cranes.hydro import waves
from cranes.loads.dynamic_lines import DynamicLines, with_dynamic_lines  # noqa: E402
from mooring.current import Current                              # noqa: E402
from mooring.moordyn.engine import MoorDynEngine                 # noqa: E402
from mooring.moordyn.writer import (CHAIN, CURRENT_FILE, DeckLine, current_profile, hydro_from_line_type,
                                    line_type_with_hydro_drag, write_deck)

RHO = 1000.0
DEPTH = 20.0                                   # MoorDyn's water: no seabed contact for the line below
ANCHOR, FAIRLEAD, LENGTH = (0.0, 0.0, -3.0), (8.0, 1.0, -0.1), 9.0
STIFF = mooring.LineType(ea=4.0e6, mass_per_length=3.0, diameter=0.02, cd_normal=1.2, cd_tangential=0.3,
                         drag_diameter=0.03)
MODEL = mooring.LineType(ea=4040.0, mass_per_length=0.304, diameter=0.00702, cd_normal=1.333, cd_tangential=0.639)
UNIFORM = Current.from_heading(0.5, math.radians(60.0))
SHEARED = Current.from_heading(0.5, math.radians(60.0), ((-25.0, 0.1), (-2.0, 0.4), (0.0, 1.0)))


def _moordyn_at_rest(lt, current, n, rtol=1e-9):
    """MoorDyn's fairlead force (N) of the line at rest in ``current``, the coefficients the line type's."""
    deck = write_deck([DeckLine(lt, LENGTH, n, ANCHOR, FAIRLEAD, hydro_from_line_type(lt, RHO))],
                      water_density=RHO, depth=DEPTH, current=True)
    with MoorDynEngine(deck, texts={CURRENT_FILE: current_profile(current, DEPTH)}) as eng:
        eng.initialise(np.array([FAIRLEAD]))
        f, t, change = eng.settle(np.array([FAIRLEAD]), window=math.sqrt(LENGTH / 9.81), rtol=rtol, t_max=400.0)
    assert change < rtol, (t, change)
    return f[0]


def _fem(lt, n, current=None):
    return mooring.CatenaryLine(lt, LENGTH, n, water_density=RHO, current=current).solve(ANCHOR, FAIRLEAD)


# ------------------------------------------------------------------ the file MoorDyn reads
def test_current_file_is_the_currents_field():
    """Rows in increasing z, three header lines; MoorDyn's rule (linear, held beyond the ends) on them gives
    the Current's velocity at every height, beyond the profile's ends too; a uniform current and a one-point
    profile get two rows (MoorDyn indexes a row below the one it interpolates)."""
    for cur in (UNIFORM, SHEARED, Current((0.1, -0.2, 0.05), ((-1.0, 0.5),))):
        lines = current_profile(cur, DEPTH).splitlines()
        rows = np.array([[float(x) for x in ln.split()] for ln in lines[3:]])
        assert rows.shape[1] == 4 and rows.shape[0] >= 2 and np.all(np.diff(rows[:, 0]) > 0)
        for z in (-40.0, -25.0, -12.0, -2.0, -1.0, -0.3, 0.0, 2.0):
            moordyn = [np.interp(z, rows[:, 0], rows[:, k]) for k in (1, 2, 3)]
            np.testing.assert_allclose(moordyn, cur.velocity_at(z), rtol=1e-14, atol=1e-15)
    deck = write_deck([DeckLine(STIFF, LENGTH, 10, ANCHOR, FAIRLEAD)], water_density=RHO, depth=DEPTH)
    assert "Currents" not in deck                                  # still water: the deck of before
    assert write_deck([DeckLine(STIFF, LENGTH, 10, ANCHOR, FAIRLEAD)], water_density=RHO, depth=DEPTH,
                      current=True).replace("1                        Currents\n", "") == deck


def test_drag_coefficients_carry_over_between_the_diameters():
    """MoorDyn's Cd refers to its diameter d, the FEM's to the drag diameter D: the drag per length is kept."""
    h = hydro_from_line_type(STIFF, RHO)
    assert h.cd * 0.02 == pytest.approx(1.2 * 0.03, rel=1e-14) and h.cd_axial * 0.02 == pytest.approx(0.3 * 0.03)
    assert (h.ca, h.ca_axial, h.damping) == (CHAIN.ca, CHAIN.ca_axial, CHAIN.damping)
    back = line_type_with_hydro_drag(STIFF, h, RHO)
    assert back.cd_normal * back.drag_width == pytest.approx(STIFF.cd_normal * STIFF.drag_width, rel=1e-14)
    assert back.cd_tangential * back.drag_width == pytest.approx(STIFF.cd_tangential * STIFF.drag_width, rel=1e-14)


# ------------------------------------------------------------------ one line at rest in a current
def test_single_line_in_a_uniform_current_against_the_fem():
    moordyn = _moordyn_at_rest(STIFF, UNIFORM, 20)
    fem = _fem(STIFF, 20, UNIFORM).fairlead_force
    calm = _fem(STIFF, 20).fairlead_force
    assert np.linalg.norm(moordyn - calm) > 0.03 * np.linalg.norm(fem)        # the current matters (5.7 %)
    assert np.linalg.norm(moordyn - fem) < 2e-5 * np.linalg.norm(fem)


def test_single_line_in_a_profile_reaching_below_the_water_against_the_fem():
    """The profile's deepest point (-25 m) is below MoorDyn's 20 m of water: MoorDyn's grid holds it as the
    Current does (no error: its format expresses it)."""
    moordyn = _moordyn_at_rest(STIFF, SHEARED, 20)
    fem = _fem(STIFF, 20, SHEARED).fairlead_force
    assert np.linalg.norm(moordyn - _fem(STIFF, 20).fairlead_force) > 0.01 * np.linalg.norm(fem)   # 2.0 %
    assert np.linalg.norm(moordyn - fem) < 3e-4 * np.linalg.norm(fem)


def test_model_line_the_difference_is_the_strain_convention():
    """The paper's model line stretches 0.5-0.6 %: MoorDyn's drag per unstretched length is that much below
    the FEM's per stretched length. The difference is within eps_max times the current's effect (plus the
    discretisation's 1e-4), and the FEM with its drag divided by (1 + mean strain) closes it."""
    moordyn = _moordyn_at_rest(MODEL, UNIFORM, 20)
    sol = _fem(MODEL, 20, UNIFORM)
    fem, calm = sol.fairlead_force, _fem(MODEL, 20).fairlead_force
    strain = np.linalg.norm(np.diff(sol.nodes, axis=0), axis=1) / (LENGTH / 20) - 1.0
    scale = np.linalg.norm(fem)
    effect = np.linalg.norm(fem - calm) / scale                                  # 15 %
    assert 0.004 < strain.min() and strain.max() < 0.007
    assert np.linalg.norm(moordyn - fem) / scale < strain.max() * effect + 1e-4
    s = 1.0 / (1.0 + strain.mean())
    per_unstretched = replace(MODEL, cd_normal=MODEL.cd_normal * s, cd_tangential=MODEL.cd_tangential * s)
    assert np.linalg.norm(moordyn - _fem(per_unstretched, 20, UNIFORM).fairlead_force) < 1.5e-4 * scale


@pytest.mark.slow
@pytest.mark.parametrize("current, ratio", [(UNIFORM, 0.8), (SHEARED, 0.35)])
def test_single_line_difference_falls_with_the_segments(current, ratio):
    """The stiff line at 40 segments: the node/element difference falls (sheared about N^-2: 1.8e-4 -> 4.3e-5;
    uniform 5.9e-6 -> 3.8e-6, where the remaining strain convention, 4e-6, is left)."""
    d = []
    for n in (20, 40):
        fem = _fem(STIFF, n, current).fairlead_force
        d.append(np.linalg.norm(_moordyn_at_rest(STIFF, current, n) - fem) / np.linalg.norm(fem))
    assert d[1] < ratio * d[0]


# ------------------------------------------------------------------ the coupled crane
def _scenarios(current, segments=None):
    """(calm, in the current, in the current with MoorDyn's lines) of moored_2000; ``segments``: each line's
    element count (the scenario's 20 if None)."""
    sc0 = cranes.load_scenario("moored_2000")
    if segments is not None:
        sc0 = replace(sc0, lines=tuple(replace(ln, line=replace(ln.line, n_elements=segments)) for ln in sc0.lines))
    sc = replace(sc0, current=current)
    hydro = hydro_from_line_type(sc.lines[0].line.line_type, sc.water_density)
    return sc0, sc, with_dynamic_lines(sc, hydro=hydro)


def _provider(model):
    return next(p for p in model._loads if isinstance(p, DynamicLines))


# 0.1 m/s towards 60 deg (0.63 m/s at full scale), vanishing over the lowest 0.4 m, where the lines rest on the
# seabed: there the FEM sheds a node's drag to the seabed and MoorDyn's frictionless seabed does not (below)
BOUNDARY_LAYER = waves.Current(0.1, math.radians(60.0), (0.0, 2.8, 3.0), (1.0, 1.0, 0.0))


@pytest.mark.slow
def test_coupled_crane_stays_at_the_quasi_static_offset():
    """(1 min.) Started at the equilibrium in the current (the FEM's, with MoorDyn's drag coefficients = the line
    type's, so the same equilibrium as the quasi-static scenario), MoorDyn's lines at rest in the current hold
    the barge there: over 10 s (the first peak of a step response is at half the 11.6 s surge period) it moves
    by under 1 % of the current's offset. MoorDyn without the current would move it by the lines' share of the
    load over the stiffness, more than 10 % of the offset. The lines in 80 segments: at the scenario's 20,
    MoorDyn's settled start is 3.6e-3 from the FEM's statics (its touchdown sits on a node, the FEM's moves
    inside an element, issue 26), at 80 within the 5e-4 asked. The single lines above are its short form."""
    sc0, sc, dyn_sc = _scenarios(BOUNDARY_LAYER, 80)
    qs = cranes.build(sc)
    eq = qs.equilibrium()
    calm = cranes.build(sc0).equilibrium()
    with warnings.catch_warnings():
        warnings.simplefilter("error", cranes.CraneWarning)
        warnings.filterwarnings("ignore", message=".*stated transverse GM")          # the scenario's own note
        dyn = cranes.build(dyn_sc)
        eqd = dyn.equilibrium()
        np.testing.assert_allclose(eqd.motion, eq.motion, rtol=0, atol=1e-12)
        r = dyn.simulate(10.0, 0.01, record_interval=0.1)
    p = _provider(dyn)
    assert p.settle_time > 0.0 and max(p.ic_differences) < 5e-4
    offset = np.linalg.norm(eq.motion[0, :2] - calm.motion[0, :2])
    assert offset > 0.01                                                          # 11.6 mm
    drift = np.max(np.linalg.norm(r.motion[0, :, :2] - eq.motion[0, :2], axis=1))
    assert drift < 0.01 * offset
    # the lines' share of the current's load on the barge, at the equilibrium's fairleads
    share = sum(ln.line.solve(np.array(ln.anchor), x).fairlead_force
                - replace(ln.line, current=None).solve(np.array(ln.anchor), x).fairlead_force
                for ln, x in zip(qs.scenario.lines, eq.fairlead_position))
    assert np.linalg.norm(share[:2]) / qs.mooring_stiffness("crane_2000")[0, 0] > 0.1 * offset
    assert np.ptp(r.fairlead_tension, axis=1).max() < 2e-3 * r.fairlead_tension.max()


@pytest.mark.slow
def test_coupled_crane_in_a_uniform_current_carries_the_grounded_drag_as_moordyn():
    """A current down to the seabed: MoorDyn drags the nodes resting on its frictionless seabed, and so does the
    FEM since issue 26 (friction holds a resting node's drag up to mu N, here mu = 0: the line carries it all;
    before, the FEM shed it to the seabed and the lines' net horizontal force on the barge differed from
    MoorDyn's by 0.041 N, the drag on the grounded length). Now the uniform current's difference is of the size
    of the boundary-layer case's, whose current vanishes over the lowest 0.4 m so that no grounded drag exists
    (measured: 0.0019 N against 0.0009 N; the old code's 0.041 N is 45 times the latter), and both stay under
    the loose bound of the grounded length's whole drag (0.42 N)."""
    forces = {}
    for name, cur in (("uniform", waves.Current(0.1, math.radians(60.0))), ("boundary layer", BOUNDARY_LAYER)):
        _, sc, dyn_sc = _scenarios(cur)
        dyn = cranes.build(dyn_sc)
        eq = dyn.equilibrium()
        dyn.simulate(0.01, 0.01)
        p = _provider(dyn)
        forces[name] = sum(ln["force"] - ln["solution"].fairlead_force for ln in p.lines)
        if name == "uniform":
            lt = p.lines[0]["spec"].line.line_type
            per_length = 0.5 * sc.water_density * max(lt.cd_normal, math.pi * lt.cd_tangential) * lt.drag_width * 0.01
            bound = sum(ln["solution"].grounded_length for ln in p.lines) * per_length
            assert np.linalg.norm(forces[name][:2]) < bound
    # horizontal (what moves the barge; the vertical differences, 5e-3 N, are the still-water IC's 7e-5)
    assert np.linalg.norm(forces["uniform"][:2]) < 5.0 * np.linalg.norm(forces["boundary layer"][:2])


# ------------------------------------------------------------------ what MoorDyn cannot take
def test_what_moordyn_cannot_take_is_refused_by_name():
    sc0 = with_dynamic_lines(cranes.load_scenario("moored_2000"))
    first = sc0.lines[0]
    loaded = replace(first, line=replace(first.line, distributed_load=(0.1, 0.0, 0.0)))
    with pytest.raises(cranes.CraneInputError, match=r"DF01.*distributed_load = \(0\.1, 0\.0, 0\.0\)"):
        cranes.build(replace(sc0, lines=(loaded,) + sc0.lines[1:]))
    # one MoorDyn system has one current field: lines with different currents (Python API) are refused
    own = replace(first, line=replace(first.line, current=Current((0.1, 0.0, 0.0))))
    with pytest.raises(cranes.CraneInputError, match="DF01.*DF02.*different currents"), warnings.catch_warnings():
        warnings.simplefilter("ignore", cranes.CraneWarning)              # the drag-coefficient note on DF01
        cranes.build(replace(sc0, lines=(own,) + sc0.lines[1:]))
    with pytest.raises(mooring.MooringInputError, match="current must be a mooring.Current"):
        current_profile(waves.Current(0.1), DEPTH)
    with pytest.raises(mooring.MooringInputError, match="depth"):
        current_profile(UNIFORM, -1.0)
    with pytest.raises(mooring.MooringInputError, match="settle_tolerance"):
        DynamicLines(settle_tolerance=0.0)
    deck = write_deck([DeckLine(STIFF, LENGTH, 4, ANCHOR, FAIRLEAD)], water_density=RHO, depth=DEPTH)
    with MoorDynEngine(deck) as eng:
        eng.initialise(np.array([FAIRLEAD]))
        with pytest.raises(mooring.MooringInputError, match="window"):
            eng.settle(np.array([FAIRLEAD]), window=0.0, rtol=1e-6, t_max=1.0)


def test_line_types_drag_differing_from_moordyns_is_a_warning_and_the_fem_takes_moordyns():
    """With the default chain coefficients (1.333 / 0.639) and the line type's wire-like defaults (1.2 / 0.008)
    a CraneWarning quotes both; the dynamic line's FEM statics then carry MoorDyn's drag: the equilibrium is
    the quasi-static scenario's whose line types have MoorDyn's coefficients."""
    sc0 = cranes.load_scenario("moored_2000")
    sc = replace(sc0, current=BOUNDARY_LAYER)
    with pytest.warns(cranes.CraneWarning, match=r"DF01.*hydro cd = 1\.333.*cd_normal = 1\.2"):
        dyn = cranes.build(with_dynamic_lines(sc))
    lines = tuple(replace(ln, line=replace(ln.line, line_type=line_type_with_hydro_drag(ln.line.line_type, CHAIN,
                                                                                         sc.water_density)))
                  for ln in sc.lines)
    ref = cranes.build(replace(sc, lines=lines)).equilibrium()
    plain = cranes.build(sc).equilibrium()
    eq = dyn.equilibrium()
    np.testing.assert_allclose(eq.motion, ref.motion, rtol=0, atol=1e-12)
    assert np.abs(eq.motion - plain.motion).max() > 1e-5                 # the coefficients matter
