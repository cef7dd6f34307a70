"""mooring.System: free-point equilibrium, the body's 6x6 stiffness and offset curves against closed forms.

Independent references: a clump weight between two springs (the force balance solved by brentq);
two springs in series (axial k1 k2 / (k1 + k2), transverse T / (l1 + l2)); a symmetric spread of
suspended catenaries (K_xx = K_yy = n/2 (dH/dX + H/X), K_zz = n dV/dZ, K_yaw = n (r H + r^2 H / X),
with H, dH/dX, dV/dZ from the closed-form catenary); the 6x6 against central differences of the body
loads under exact rigid-body moves (rotation matrices, not the linearisation).
"""
import math
import warnings

import numpy as np
import pytest
from scipy.optimize import brentq

import mooring
from mooring import (BodyPoint, CatenaryLine, ConvergenceError, FixedPoint, FreePoint, LineType, MooringInputError,
                     Seabed, SpringLine, System, SystemLine)
from mooring import catenary

G = mooring.GRAVITY
CHAIN = LineType(ea=3.84243e8, mass_per_length=77.7066, diameter=0.09)


def skew(v):
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def fd_stiffness(system, solution, steps=(1e-3, 1e-3, 1e-3, 1e-6, 1e-6, 1e-6)):
    """-d(body load)/d(offset) by central differences of exact rigid-body moves."""
    k = np.zeros((6, 6))
    for j, h in enumerate(steps):
        e = np.zeros(6)
        e[j] = h
        fp = system.solve(e, initial=solution).body_force
        fm = system.solve(-e, initial=solution).body_force
        k[:, j] = -(fp - fm) / (2 * h)
    return k


# --------------------------------------------------------------------------- free points

def test_clump_between_two_springs_matches_the_force_balance():
    a, k, l0, m, vol, rho = 10.0, 2.0e4, 9.0, 500.0, 0.1, 1025.0
    sys = System(points={"left": FixedPoint((-a, 0, 0)), "right": FixedPoint((a, 0, 0)),
                         "clump": FreePoint((0.3, 0.2, -1.0), mass=m, volume=vol)},
                 lines={1: SystemLine(SpringLine(k, l0), "left", "clump"),
                        2: SystemLine(SpringLine(k, l0), "clump", "right")}, water_density=rho)
    sol = sys.solve()
    net = (m - rho * vol) * G

    def balance(s):                      # s = sag below the line of the fixed points
        length = math.hypot(a, s)
        return 2.0 * k * (length - l0) * s / length - net

    sag = brentq(balance, 1e-9, 50.0, xtol=1e-14)
    assert np.allclose(sol.position("clump"), [0.0, 0.0, -sag], rtol=0, atol=1e-9)
    tension = k * (math.hypot(a, sag) - l0)
    assert np.allclose(sol.end_b_tensions, tension, rtol=1e-10)
    assert np.allclose(sol.end_a_tensions, tension, rtol=1e-10)
    # anchor loads: each carries half the net weight, pulled inward
    assert np.allclose(sol.point_forces[0], [tension * a / math.hypot(a, sag), 0, -net / 2], rtol=1e-9)
    assert sol.iterations > 0 and sol.residual < mooring.system.TOLERANCE
    assert sol.line_nodes[0].shape == (2, 3) and np.allclose(sol.line_nodes[0][0], [-a, 0, 0])


def test_line_ends_may_be_given_either_way_round():
    """A line whose fixed end is its end B is solved from that end; the answer does not depend on it."""
    line = CatenaryLine(CHAIN, 300.0, 40, Seabed(200.0), 1025.0)
    pts = {"anchor": FixedPoint((250.0, 0, -200)), "fair": BodyPoint((5.0, 0, -10)),
           "clump": FreePoint((120.0, 0, -150), mass=2000.0)}
    one = System(points=pts, lines={1: SystemLine(line, "anchor", "clump"),
                                    2: SystemLine(CatenaryLine(CHAIN, 120.0, 40, Seabed(200.0)), "clump", "fair")})
    two = System(points=pts, lines={1: SystemLine(line, "clump", "anchor"),
                                    2: SystemLine(CatenaryLine(CHAIN, 120.0, 40, Seabed(200.0)), "fair", "clump")})
    s1, s2 = one.solve(), two.solve()
    assert np.allclose(s1.position("clump"), s2.position("clump"), rtol=0, atol=1e-6)
    assert np.allclose(s1.end_a_forces, s2.end_b_forces, rtol=1e-6)
    assert np.allclose(s1.body_force, s2.body_force, rtol=1e-6)
    assert np.allclose(s1.line_nodes[0], s2.line_nodes[0][::-1], atol=1e-6)
    assert np.allclose(one.body_stiffness(solution=s1).matrix, two.body_stiffness(solution=s2).matrix,
                       rtol=1e-5, atol=1e-6 * np.abs(one.body_stiffness(solution=s1).matrix).max())


# --------------------------------------------------------------------------- stiffness

def _series_system():
    k1, k2, l01, l02 = 3.0e4, 5.0e4, 9.5, 9.8
    return System(points={"fair": BodyPoint((0.0, 0, 0)), "mid": FreePoint((10.0, 0, 0)),
                          "anchor": FixedPoint((20.0, 0, 0))},
                  lines={"body side": SystemLine(SpringLine(k1, l01), "fair", "mid"),
                         "anchor side": SystemLine(SpringLine(k2, l02), "mid", "anchor")}), k1, k2, l01, l02


def test_series_springs_condense_to_the_series_stiffness():
    sys, k1, k2, l01, l02 = _series_system()
    sol = sys.solve()
    kx = k1 * k2 / (k1 + k2)
    tension = kx * (20.0 - l01 - l02)
    assert np.isclose(sol.body_force[0], tension, rtol=1e-10)
    st = sys.body_stiffness(solution=sol)
    K = np.asarray(st.matrix)
    assert np.isclose(K[0, 0], kx, rtol=1e-10)
    # transverse: the two springs act as one string of length 20 m under the tension T
    assert np.isclose(K[1, 1], tension / 20.0, rtol=1e-10) and np.isclose(K[2, 2], tension / 20.0, rtol=1e-10)
    # held in place, the free point leaves only the body-side spring: k1 axially, T / l1 transversely
    l1 = sol.position("mid")[0]
    assert np.isclose(st.held_matrix[0, 0], k1, rtol=1e-10)
    assert np.isclose(st.held_matrix[1, 1], tension / l1, rtol=1e-10)
    # a yaw about the fairlead (arm 0) costs nothing; the matrix is that of a point load at the origin
    assert np.allclose(K[3:, :], 0.0, atol=1e-9) and np.allclose(K[:, 3:], 0.0, atol=1e-9)


def test_offset_curve_of_series_springs_is_the_linear_law():
    sys, k1, k2, l01, l02 = _series_system()
    curve = sys.offset_curve((1, 0, 0, 0, 0, 0), np.linspace(-0.5, 0.5, 5))
    kx = k1 * k2 / (k1 + k2)
    expected = kx * (20.0 - curve.offsets - l01 - l02)
    assert np.allclose(curve.body_forces[:, 0], expected, rtol=1e-10)
    assert np.allclose(curve.restoring_force, -expected, rtol=1e-10)
    assert curve.free_positions.shape == (5, 1, 3) and curve.end_b_tensions.shape == (5, 2)
    assert np.allclose(curve.end_a_tensions[:, 0], expected, rtol=1e-10)


def test_single_line_six_by_six_is_the_three_by_three_transported_by_hand():
    """K6 = [[-K3, K3 S(r)], [-S(r) K3, S(r) K3 S(r) - S(f) S(r)]] for one fairlead at arm r, and both
    agree with central differences of the body loads under exact rigid-body moves."""
    line = CatenaryLine(CHAIN, 520.0, 60, None, 1025.0)        # suspended: smooth in every direction
    r_rel = np.array([6.0, -3.0, -12.0])
    sys = System(points={"anchor": FixedPoint((380.0, 120.0, -250.0)), "fair": BodyPoint(r_rel)},
                 lines={1: SystemLine(line, "anchor", "fair")}, reference=(1.0, 2.0, 3.0))
    sol = sys.solve()
    ls = line.solve((380.0, 120.0, -250.0), np.array([1.0, 2.0, 3.0]) + r_rel)
    K3, f, S = ls.stiffness, ls.fairlead_force, skew(r_rel)
    hand = np.block([[-K3, K3 @ S], [-S @ K3, S @ K3 @ S - skew(f) @ S]])
    K = np.asarray(sys.body_stiffness(solution=sol).matrix)
    assert np.allclose(K, hand, rtol=1e-12, atol=1e-9 * np.abs(hand).max())
    fd = fd_stiffness(sys, sol)
    scale = np.sqrt(np.abs(np.outer(np.diag(K), np.diag(K))))
    assert np.max(np.abs(K - fd) / scale) < 1e-5
    # the moment arm's term makes the rotational block non-symmetric by exactly -S(f) S(r)'s asymmetry
    asym = K[3:, 3:] - K[3:, 3:].T
    assert np.allclose(asym, -(skew(f) @ S - (skew(f) @ S).T), atol=1e-6 * np.abs(K[3:, 3:]).max())


def test_six_by_six_with_free_points_matches_finite_differences():
    """Delta (crowfoot) lines from a free connection point, all suspended: the condensed 6x6 equals
    central differences of the body loads with the free point re-solved at every move."""
    lt = CHAIN
    pts = {"anchor": FixedPoint((-500.0, 0.0, -300.0)), "node": FreePoint((-30.0, 0.0, -60.0), mass=800.0),
           "f1": BodyPoint((-4.5, 2.6, -50.0)), "f2": BodyPoint((-4.5, -2.6, -50.0))}
    lines = {1: SystemLine(CatenaryLine(lt, 600.0, 40, None), "anchor", "node"),
             2: SystemLine(CatenaryLine(lt, 27.0, 10, None), "node", "f1"),
             3: SystemLine(CatenaryLine(lt, 27.0, 10, None), "node", "f2")}
    sys = System(points=pts, lines=lines)
    sol = sys.solve()
    K = np.asarray(sys.body_stiffness(solution=sol).matrix)
    # steps large enough that the re-solved free point's convergence noise (~1e-7 of the tensions) stays
    # below the truncation error (5e-6 at these steps, 1e-2 at 1 mm)
    fd = fd_stiffness(sys, sol, steps=(0.1, 0.1, 0.1, 1e-3, 1e-3, 1e-3))
    scale = np.sqrt(np.abs(np.outer(np.diag(K), np.diag(K))))
    assert np.max(np.abs(K - fd) / scale) < 1e-4
    held = np.asarray(sys.body_stiffness(solution=sol).held_matrix)
    assert held[0, 0] > K[0, 0] * 1.5         # holding the node stiffens surge (the main line's sag does not act)


def test_six_by_six_with_a_seabed_touching_line_between_two_moving_points():
    """A buoy on a short riser holds a line that sags onto the seabed before rising to the fairlead: the
    line has two moving ends and touches the seabed, so its cross blocks come from central differences of
    the line solve; the condensed 6x6 still matches central differences of the body loads."""
    bed = Seabed(150.0)
    pts = {"anchor": FixedPoint((-300.0, 0, -150)), "buoy": FreePoint((-250.0, 0, -100), volume=8.0),
           "fair": BodyPoint((-10.0, 0, -8)), "a2": FixedPoint((400.0, 30, -150)), "f2": BodyPoint((10.0, 0, -8))}
    # the discrete touchdown tangent: the exact derivative of the forces the differences see
    lines = {1: SystemLine(CatenaryLine(CHAIN, 60.0, 20, bed, touchdown_tangent="discrete"), "anchor", "buoy"),
             2: SystemLine(CatenaryLine(CHAIN, 420.0, 80, bed, touchdown_tangent="discrete"), "buoy", "fair"),
             3: SystemLine(CatenaryLine(CHAIN, 430.0, 80, bed, touchdown_tangent="discrete"), "a2", "f2")}
    sys = System(points=pts, lines=lines)
    sol = sys.solve()
    assert sol.residual < mooring.system.TOLERANCE
    assert sol._raw[1].grounded_length > 100.0 and sol.position("buoy")[2] > -150.0 + 40.0
    K = np.asarray(sys.body_stiffness(solution=sol).matrix)
    # steps of 3 mm: the moving touchdown (issue 26) bends the forces within a few cm where a node lifts off,
    # and 3 cm differences were 1.4e-4 off (1.2e-4 at 9 mm, 7.1e-6 at 3 mm, 7.6e-7 at 0.9 mm: truncation)
    fd = fd_stiffness(sys, sol, steps=(0.003, 0.003, 0.003, 3e-5, 3e-5, 3e-5))
    scale = np.sqrt(np.abs(np.outer(np.diag(K), np.diag(K))))
    assert np.max(np.abs(K - fd) / scale) < 1e-4          # measured 7e-6


@pytest.mark.parametrize("n_lines", [3, 4, 5])
def test_symmetric_spread_stiffness_identities(n_lines):
    """n identical suspended lines at equal headings: K_xx = K_yy = n/2 (dH/dX + H/X), K_zz = n dV/dZ,
    K_yaw = n (r H + r^2 H / X), no x-y or heave-yaw coupling; H, dH/dX, dV/dZ from the closed form."""
    depth, radius, span, z_f, length = 400.0, 8.0, 500.0, -15.0, 680.0
    points, lines = {}, {}
    for i in range(n_lines):
        h = 2 * math.pi * i / n_lines + 0.3
        e = np.array([math.cos(h), math.sin(h), 0.0])
        points[f"a{i}"] = FixedPoint((radius + span) * e + [0, 0, -depth])
        points[f"f{i}"] = BodyPoint(radius * e + [0, 0, z_f])
        lines[i] = SystemLine(CatenaryLine(CHAIN, length, 80, None), f"a{i}", f"f{i}")
    sys = System(points=points, lines=lines)
    K = np.asarray(sys.body_stiffness().matrix)
    w, zspan = CHAIN.weight_in_water(1025.0), depth + z_f

    def forces(x, z):
        s = catenary.solve(x, z, length, CHAIN.ea, w, seabed=False)
        return s.horizontal_force, s.vertical_force

    H, V = forces(span, zspan)
    d = 1e-4
    dH_dX = (forces(span + d, zspan)[0] - forces(span - d, zspan)[0]) / (2 * d)
    dV_dZ = (forces(span, zspan + d)[1] - forces(span, zspan - d)[1]) / (2 * d)
    tol = 2e-4                       # the FEM's discretisation error at 80 elements (O(N^-2))
    assert np.isclose(K[0, 0], n_lines / 2 * (dH_dX + H / span), rtol=tol)
    assert np.isclose(K[1, 1], K[0, 0], rtol=1e-9)
    assert np.isclose(K[2, 2], n_lines * dV_dZ, rtol=tol)
    assert np.isclose(K[5, 5], n_lines * (radius * H + radius ** 2 * H / span), rtol=tol)
    assert abs(K[0, 1]) < 1e-9 * K[0, 0] and abs(K[2, 5]) < 1e-9 * K[5, 5]
    assert np.isclose(K[3, 3], K[4, 4], rtol=1e-9)


# --------------------------------------------------------------------------- physical failures

def test_free_point_without_a_line_is_refused():
    with pytest.raises(MooringInputError, match=r"free point 'buoy' has no line: nothing holds it \(its net "
                                                r"buoyancy 100552 N would lift it away\)"):
        System(points={"a": FixedPoint((0, 0, -100)), "f": BodyPoint((0, 0, 0)), "buoy": FreePoint((5, 5, -50),
                                                                                                    volume=10.0)},
               lines={1: SystemLine(SpringLine(1e4, 90.0), "a", "f")})


def test_free_points_joined_only_to_each_other_are_refused():
    with pytest.raises(MooringInputError, match=r"free points \['p', 'q'\] are joined only to each other"):
        System(points={"a": FixedPoint((0, 0, -100)), "f": BodyPoint((0, 0, 0)),
                       "p": FreePoint((1, 0, -50)), "q": FreePoint((2, 0, -50))},
               lines={1: SystemLine(SpringLine(1e4, 90.0), "a", "f"), 2: SystemLine(SpringLine(1e4, 0.5), "p", "q")})


def test_buoy_on_a_too_long_line_floats_out_and_says_so():
    """A 10 m^3 buoy tied to the seabed (100 m down) by a 120 m spring rises above the water; started
    where the spring is slack, nothing holds it at all."""
    line = {1: SystemLine(SpringLine(1e5, 120.0), "anchor", "buoy")}
    sys = System(points={"anchor": FixedPoint((0, 0, -100)), "buoy": FreePoint((0, 0, 25), volume=10.0)}, lines=line)
    with pytest.raises(ConvergenceError, match=r"free point 'buoy' floats at z = 21\.0\d+ m, above the still-water "
                                               r"level.*buoyancy 100552 N lifts it out of the water"):
        sys.solve()
    slack = System(points={"anchor": FixedPoint((0, 0, -100)), "buoy": FreePoint((0, 0, -30), volume=10.0)},
                   lines=line)
    with pytest.raises(ConvergenceError, match=r"the lines hold free point 'buoy' in no direction against its net "
                                               r"force \[0\.0, 0\.0, 100552\.5\] N \(its lines are slack"):
        slack.solve()


def test_buoy_held_below_the_surface_is_solved():
    """The same buoy on an 80 m spring: it stretches the spring by its net buoyancy / k."""
    sys = System(points={"anchor": FixedPoint((0, 0, -100)), "buoy": FreePoint((3, 0, -15), volume=10.0, mass=2e3)},
                 lines={1: SystemLine(SpringLine(1e5, 80.0), "anchor", "buoy")})
    sol = sys.solve()
    lift = (1025.0 * 10.0 - 2e3) * G
    assert np.allclose(sol.position("buoy"), [0.0, 0.0, -100.0 + 80.0 + lift / 1e5], atol=1e-9)


def test_clump_on_slack_springs_has_a_singular_tangent_named():
    sys = System(points={"l": FixedPoint((-10, 0, 0)), "r": FixedPoint((10, 0, 0)), "c": FreePoint((0, 0, -1),
                                                                                                  mass=100.0)},
                 lines={1: SystemLine(SpringLine(1e4, 30.0), "l", "c"), 2: SystemLine(SpringLine(1e4, 30.0), "c", "r")})
    with pytest.raises(ConvergenceError, match=r"the tangent is singular.*free point 'c' in no direction against its "
                                               r"net force \[0\.0, 0\.0, -981\.0\] N"):
        sys.solve()


# --------------------------------------------------------------------------- inputs

def test_bad_inputs_name_the_parameter_and_value():
    ok = {"a": FixedPoint((0, 0, -100)), "f": BodyPoint((0, 0, 0))}
    line = SystemLine(SpringLine(1e4, 90.0), "a", "f")
    sys = System(points=ok, lines={1: line})
    with pytest.raises(MooringInputError, match=r"offset must be 6 finite numbers .*got \[1, 2, 3\]"):
        sys.solve([1, 2, 3])
    with pytest.raises(MooringInputError, match=r"offset must be 6 finite numbers .*nan"):
        sys.solve([0, 0, 0, 0, 0, float("nan")])
    with pytest.raises(MooringInputError, match=r"line 1 end_b='g' is not a point of the system"):
        System(points=ok, lines={1: SystemLine(SpringLine(1e4, 90.0), "a", "g")})
    with pytest.raises(MooringInputError, match=r"model must be a mooring.CatenaryLine or mooring.SpringLine, got 3"):
        SystemLine(3, "a", "f")
    with pytest.raises(MooringInputError, match=r"end_a = end_b = 'a'"):
        SystemLine(SpringLine(1e4, 90.0), "a", "a")
    with pytest.raises(MooringInputError, match=r"point 'x' must be a FixedPoint, FreePoint or BodyPoint, got"):
        System(points={**ok, "x": (1, 2, 3)}, lines={1: line})
    with pytest.raises(MooringInputError, match=r"mass must be non-negative, got -1"):
        FreePoint((0, 0, 0), mass=-1)
    with pytest.raises(MooringInputError, match=r"position must have 3 coordinates"):
        FixedPoint((0, 0))
    with pytest.raises(MooringInputError, match=r"direction must not be zero"):
        sys.offset_curve(np.zeros(6), [0.0, 1.0])
    with pytest.raises(MooringInputError, match=r"offsets must be one or more finite numbers"):
        sys.offset_curve((1, 0, 0, 0, 0, 0), [0.0, math.inf])
    no_body = System(points={"a": FixedPoint((0, 0, -100)), "b": FixedPoint((0, 0, 0))}, lines={1: SystemLine(
        SpringLine(1e4, 90.0), "a", "b")})
    with pytest.raises(MooringInputError, match=r"the system has no BodyPoint"):
        no_body.body_stiffness()
    with pytest.raises(MooringInputError, match=r"initial must be a SystemSolution or None, got 5"):
        sys.solve(initial=5)
    with pytest.raises(MooringInputError, match=r"point 'q' is not in the system"):
        sys.solve().position("q")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(mooring.MooringWarning, match=r"water_density=1000.0 kg/m\^3 .* differs from the catenary "
                                                         r"lines' \[1025.0\]"):
            System(points=ok, lines={1: SystemLine(CatenaryLine(CHAIN, 120.0, 10), "a", "f")}, water_density=1000.0)


# --------------------------------------------------------------------------- MoorDyn decks

DECK = """--------------------- MoorDyn Input File ------------------------------------
a clump weight between two anchors and a fairlead
---------------------- LINE TYPES ----------------------------------------------
Name     Diam     MassDen   EA        BA/-zeta  EI   Cd   Ca   CdAx  CaAx
(-)      (m)      (kg/m)    (N)       (N-s/-)   (-)  (-)  (-)  (-)   (-)
chain    0.09     77.7066   3.84e8    -1.0      0    1.0  1.0  0.0   0.0
---------------------- POINTS --------------------------------------------------
ID  Attachment  X        Y      Z       M       V      CdA  CA
(-) (-)         (m)      (m)    (m)     (kg)    (m^3)  (m^2) (-)
1   Fixed       -400     0      -200    0       0      0    0
2   Connect     -100     0      -120    3000    0.5    0    0
3   Vessel      -5       0      -10     0       0      0    0
---------------------- LINES ---------------------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs
(-) (-)       (-)      (-)      (m)       (-)      (-)
1   chain     1        2        330       30       -
2   chain     2        3        140       20       -
---------------------- OPTIONS -------------------------------------------------
200      WtrDpth
1025     WtrDnsty
---------------------- OUTPUTS -------------------------------------------------
END
"""


def test_moordyn_free_points_become_a_system(tmp_path):
    p = tmp_path / "clump.dat"
    p.write_text(DECK)
    deck = mooring.read_moordyn(p, free_points=True)
    assert deck.point(2).attachment == "free" and deck.point(2).mass == 3000.0 and deck.point(2).volume == 0.5
    sys = System.from_moordyn(p)
    assert sys.free_names == (2,) and sys.body_names == (3,) and sys.line_names == (1, 2)
    assert [ln.model.n_elements for ln in sys.lines.values()] == [30, 20]
    assert isinstance(sys.lines[1].model.seabed, Seabed) and sys.lines[1].model.seabed.depth == 200.0
    sol = sys.solve()
    # the same system built in Python
    by_hand = System(points={1: FixedPoint((-400, 0, -200)),
                             2: FreePoint((-100, 0, -120), mass=3000, volume=0.5), 3: BodyPoint((-5, 0, -10))},
                     lines={1: SystemLine(CatenaryLine(deck.line_types["chain"], 330.0, 30, Seabed(200.0)), 1, 2),
                            2: SystemLine(CatenaryLine(deck.line_types["chain"], 140.0, 20, Seabed(200.0)), 2, 3)})
    ref = by_hand.solve()
    assert np.allclose(sol.positions, ref.positions, atol=1e-9)
    # force balance of the clump: the two lines carry its net weight
    net = (3000 - 1025 * 0.5) * G
    assert np.allclose(sol.end_b_forces[0] + sol.end_a_forces[1], [0, 0, net], atol=1e-6 * net)
    # the vessel's reference point moves vessel points: at reference (10, 0, 0) the fairlead is at x = 5
    moved = System.from_moordyn(p, reference=(10.0, 0.0, 0.0), n_elements=10)
    assert np.allclose(moved.solve().position(3), [5.0, 0.0, -10.0])


def test_moordyn_reader_still_refuses_free_points_by_default(tmp_path):
    p = tmp_path / "clump.dat"
    p.write_text(DECK)
    with pytest.raises(mooring.moordyn.deck.MoorDynFormatError,
                       match=r"clump.dat:11: free \(Connect\) points are not supported: a point joining lines needs a "
                             r"network solve \(mooring.System.from_moordyn, or read_moordyn\(..., free_points=True\)\)"):
        mooring.read_moordyn(p)
    with pytest.raises(MooringInputError, match=r"free_points must be True or False, got 'yes'"):
        mooring.read_moordyn(p, free_points="yes")
    p.write_text(DECK.replace("2   Connect", "2   Hook   "))
    with pytest.raises(mooring.moordyn.deck.MoorDynFormatError, match=r"unknown point attachment.*Free/Connect/Con/Point"):
        mooring.read_moordyn(p, free_points=True)


def test_moordyn_deck_with_two_vessels_is_refused(tmp_path):
    p = tmp_path / "two.dat"
    p.write_text(DECK.replace("3   Vessel  ", "3   Vessel2 ").replace("1   Fixed ", "1   Vessel1"))
    with pytest.raises(MooringInputError, match=r"vessel points of several vessels \[1, 2\]; a System has one body"):
        System.from_moordyn(p)


V1_DECK = """MoorDyn v1 input file: two lines joined at a connect node
----------------------- LINE DICTIONARY ---------------------------------------
LineType  Diam    MassDenInAir  EA        BA/-zeta  Can  Cat  Cdn  Cdt
(-)       (m)     (kg/m)        (N)       (Pa-s/-)  (-)  (-)  (-)  (-)
chain     0.09    77.7066       3.84e8    -0.8      1.0  0.0  1.6  0.1
----------------------- NODE PROPERTIES ---------------------------------------
Node  Type     X       Y     Z      M      V     FX  FY  FZ  CdA  CA
(-)   (-)      (m)     (m)   (m)    (kg)   (m^3) (N) (N) (N) (m2) (-)
1     Fixed    -400    0     -200   0      0     0   0   0   0    0
2     {kind}  -100    0     -120   3000   0.5   0   0   0   0    0
3     {vessel}    -5      0     -10    0      0     0   0   0   0    0
----------------------- LINE PROPERTIES ---------------------------------------
Line  LineType  UnstrLen  NumSegs  NodeAnch  NodeFair  Flags/Outputs
(-)   (-)       (m)       (-)      (-)       (-)       (-)
1     chain     330       30       1         2         -
2     chain     140       20       2         3         -
----------------------- SOLVER OPTIONS ----------------------------------------
200      WtrDpth
---------------------- OUTPUTS -----------------------------------------------
END
"""


@pytest.mark.parametrize("kind, vessel", [("Connect", "Vessel"), ("Con    ", "Ves   "), ("Point  ", "Fairlead"),
                                          ("Free   ", "Coupled")])
def test_moordyn_v1_connect_nodes_and_every_free_and_vessel_spelling(tmp_path, kind, vessel):
    """MoorDyn-C 2.7 reads POINT/CONNECT/CON/FREE as free points and VES as a vessel point (its Point
    parser); the v1 layout's NODE PROPERTIES keep mass and volume in columns M and V."""
    p = tmp_path / "v1.dat"
    p.write_text(V1_DECK.format(kind=kind, vessel=vessel))
    deck = mooring.read_moordyn(p, free_points=True)
    assert [pt.attachment for pt in deck.points] == ["fixed", "free", "vessel"]
    sys = System.from_moordyn(deck)
    ref = System.from_moordyn(tmp_path / "v1.dat")
    assert np.allclose(sys.solve().positions, ref.solve().positions, atol=0)
    clump = sys.points[2]
    assert (clump.mass, clump.volume) == (3000.0, 0.5)
    # the same clump as the v2 deck above: same equilibrium (the v1 deck's BA and Cdn columns do not matter)
    v2 = tmp_path / "v2.dat"
    v2.write_text(DECK)
    assert np.allclose(sys.solve().position(2), System.from_moordyn(v2).solve().position(2), atol=1e-9)
    with pytest.raises(mooring.moordyn.deck.MoorDynFormatError, match=r"free \(Connect\) points are not supported"):
        mooring.read_moordyn(p)
