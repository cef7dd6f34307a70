"""The Kim FEM line solver's hard cases (issue 8, section 1): each reproducer is right or clearly refused.

References are independent of the FEM: the closed-form elastic catenary (mooring.catenary, itself
checked against MoorPy in test_catenary.py), a two-piece closed form for a line resting between two
raised ends, the hanging weight w h of a slack line, and the node-by-node force balance of the
solution (friction never above mu times the normal force).
"""
import math
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest
from scipy.optimize import brentq

import mooring
from mooring import ConvergenceError, LineType, MooringInputError, MooringWarning, Seabed, catenary, solve_static


def rel(a, b, scale):
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / scale)


# --- 1. translation invariance ------------------------------------------------------------------

def test_far_from_the_origin_same_forces():
    """Reproducer: 690 m line, 300 elements, friction 0.5, at (5e5, 6.2e6) raised ConvergenceError."""
    lt = LineType(ea=500e6, submerged_weight=1000.0)
    bed = Seabed(depth=300, friction=0.5)
    far = solve_static(lt, length=690.0, anchor=(5e5 - 600, 6.2e6, -300), fairlead=(5e5, 6.2e6, 0),
                       n_elements=300, seabed=bed)
    near = solve_static(lt, length=690.0, anchor=(-600, 0, -300), fairlead=(0, 0, 0), n_elements=300, seabed=bed)
    t = near.fairlead_tension
    assert rel(far.fairlead_force, near.fairlead_force, t) < 1e-9
    assert rel(far.anchor_force, near.anchor_force, t) < 1e-9
    np.testing.assert_allclose(far.nodes - [5e5, 6.2e6, 0], near.nodes, atol=1e-6)


@pytest.mark.parametrize("x", [300.0, 1000.0, 1e6])
def test_short_fine_line_far_away(x):
    """Reproducer: a 2 m line of 200 elements converged at x <= 300 m and failed at 1000 m."""
    lt = LineType(ea=500e6, submerged_weight=1000.0)
    ref = solve_static(lt, length=2.0, anchor=(0, 0, -10), fairlead=(1.5, 0, -9), n_elements=200,
                       seabed=Seabed(depth=10))
    sol = solve_static(lt, length=2.0, anchor=(x, 0, -10), fairlead=(x + 1.5, 0, -9), n_elements=200,
                       seabed=Seabed(depth=10))
    t = ref.fairlead_tension
    assert rel(sol.fairlead_force, ref.fairlead_force, t) < 1e-9
    assert rel(sol.anchor_force, ref.anchor_force, t) < 1e-9


def test_warm_start_far_from_the_origin():
    line = mooring.CatenaryLine(LineType(ea=500e6, submerged_weight=1000.0), 690.0, 40, Seabed(depth=300))
    off = np.array([3e6, -2e6, 0.0])
    sol = line.solve(off + [-600, 0, -300], off)
    for k in range(1, 6):
        move = np.array([0.1 * k, -0.05 * k, 0.02 * k])
        warm = line.solve(off + [-600, 0, -300], off + move, initial=sol)
        cold = line.solve([-600, 0, -300], move)
        assert rel(warm.fairlead_force, cold.fairlead_force, cold.fairlead_tension) < 1e-8
        assert warm.iterations <= 4
        sol = warm


# --- 2. fairlead exactly above the anchor ---------------------------------------------------------

def test_fairlead_right_above_the_anchor_slack_on_the_seabed():
    """Reproducer (README line, fairlead=(0,0,0), anchor=(0,0,-300)): ConvergenceError before."""
    lt = LineType(ea=500e6, submerged_weight=1000.0)
    sol = solve_static(lt, length=690.0, anchor=(0, 0, -300), fairlead=(0, 0, 0), seabed=Seabed(depth=300))
    ref = catenary.solve(0.0, 300.0, 690.0, 500e6, 1000.0)
    assert ref.vertical_force == pytest.approx(299_910, rel=1e-5)
    assert -sol.fairlead_force[2] == pytest.approx(ref.vertical_force, rel=1e-5)
    assert math.hypot(sol.fairlead_force[0], sol.fairlead_force[1]) < 1e-6 * ref.vertical_force
    assert np.all(np.isfinite(sol.stiffness))


# --- 3. a line resting on the seabed between two raised ends ---------------------------------------

def two_piece_reference(span, h_anchor, h_fairlead, length, ea, w):
    """Closed form for a frictionless line touching down between two raised ends.

    Each end hangs as a grounded elastic catenary from its own touchdown point; both share one
    horizontal force H. Splitting the line at a point of the grounded part, the anchor piece
    (length la, span xa) and the fairlead piece (length - la, span - xa) must give the same H.
    Returns (H, V_fairlead, V_anchor).
    """
    if span <= length - h_anchor - h_fairlead:
        return 0.0, w * h_fairlead, w * h_anchor     # slack: both ends hang straight down (H = 0)
    for la in np.linspace(0.2, 0.8, 13) * length:
        def mismatch(xa):
            a = catenary.solve(xa, h_anchor, la, ea, w)
            b = catenary.solve(span - xa, h_fairlead, length - la, ea, w)
            return a.horizontal_force - b.horizontal_force
        try:
            xa = brentq(mismatch, 1e-6 * span, span * (1 - 1e-6), xtol=1e-12)
        except (ValueError, ConvergenceError, MooringInputError):
            continue
        a = catenary.solve(xa, h_anchor, la, ea, w)
        b = catenary.solve(span - xa, h_fairlead, length - la, ea, w)
        if a.grounded_length > 0 and b.grounded_length > 0:
            return b.horizontal_force, b.vertical_force, a.vertical_force
    raise AssertionError("no split with both pieces grounded")


@pytest.mark.parametrize("length, n_fine, fine_bound", [(200.0, 50, 5e-3), (130.0, 50, 5e-3), (150.0, 400, 1e-3)])
def test_line_resting_between_two_raised_ends(length, n_fine, fine_bound):
    """Reproducer (L = 200 m, 50 elements): "singular tangent" in about a quarter of the runs.
    200 m is slack (H = 0: both ends hang vertically); 130 and 150 m lie taut on the seabed between
    them. At 150 m the bend radius H / w = 0.83 m is shorter than an element (3 m at 50 elements):
    1.6 % there, so the bound is checked at 400 elements."""
    lt = LineType(ea=1e9, submerged_weight=1000.0)
    bed = Seabed(depth=50.0)
    sols = [solve_static(lt, length=length, anchor=(0, 0, -40), fairlead=(100, 0, -5), n_elements=50, seabed=bed)
            for _ in range(12)]
    for s in sols[1:]:
        assert np.array_equal(s.fairlead_force, sols[0].fairlead_force)     # deterministic
    h, vf, va = two_piece_reference(100.0, 10.0, 45.0, length, 1e9, 1000.0)
    t = math.hypot(h, vf)
    assert rel(sols[0].fairlead_force, [-h, 0, -vf], t) < 2e-2
    sol = solve_static(lt, length=length, anchor=(0, 0, -40), fairlead=(100, 0, -5), n_elements=n_fine, seabed=bed)
    assert rel(sol.fairlead_force, [-h, 0, -vf], t) < fine_bound
    assert rel(sol.anchor_force, [h, 0, -va], t) < fine_bound
    assert sol.grounded_length > 0


# --- 4. slack lines near the seabed ----------------------------------------------------------------

def test_slack_line_one_metre_above_the_seabed_converges_to_w_h():
    """Reproducer: 100 m line, fairlead 1 m above the seabed, w = 100 N/m: 100 N expected, the FEM gave
    250, 125, 50, 83, 95 N at 20, 40, 100, 300, 1000 elements."""
    lt = LineType(ea=1e9, submerged_weight=100.0)
    ref = catenary.solve(50.0, 1.0, 100.0, 1e9, 100.0)
    assert ref.vertical_force == pytest.approx(100.0, rel=1e-6)
    table = {}
    for n in (20, 40, 100, 300, 1000):
        sol = solve_static(lt, length=100.0, anchor=(0, 0, -50), fairlead=(50, 0, -49), n_elements=n,
                           seabed=Seabed(depth=50.0))
        table[n] = -sol.fairlead_force[2]
        assert abs(sol.fairlead_force[0]) < 1e-6
    for n, v in table.items():
        assert v == pytest.approx(ref.vertical_force, rel=1e-3), table


@pytest.mark.parametrize("n", [10, 37, 200])
def test_vertical_hang_onto_the_seabed(n):
    """A slack line hanging straight down onto the seabed: the fairlead carries w h exactly (no
    hanging half element left on the seabed), whatever the element length."""
    lt = LineType(ea=math.inf, submerged_weight=50.0)
    sol = solve_static(lt, length=80.0, anchor=(0, 0, -30), fairlead=(20, 0, -7.3), n_elements=n,
                       seabed=Seabed(depth=30.0))
    assert -sol.fairlead_force[2] == pytest.approx(50.0 * 22.7, rel=1e-4)


# --- 5. friction ------------------------------------------------------------------------------------

def friction_ratio(sol, w, s0, mu):
    """Largest |friction| / (mu N) over the grounded interior nodes, from the node force balance
    (element tensions along the chords, the lumped weight w s0 and the seabed's reaction). Where a
    line leaves the seabed at a kink the FEM moves part of the resting node's weight up the line, so
    its own normal force there is smaller than this one: the check is on the safe side."""
    x, t = sol.nodes, sol.tensions
    worst = 0.0
    weight = w * s0
    for i in range(1, len(t)):
        e1 = (x[i + 1] - x[i]) / np.linalg.norm(x[i + 1] - x[i])
        e0 = (x[i] - x[i - 1]) / np.linalg.norm(x[i] - x[i - 1])
        f = t[i] * e1 - t[i - 1] * e0
        normal = weight - f[2]
        if normal > 1e-6 * weight:
            worst = max(worst, math.hypot(f[0], f[1]) / (mu * normal))
    return worst


@pytest.mark.parametrize("anchor, fairlead, depth, length, mu, n", [
    # found by a random search; the old kernel mobilised 2.66x and 1.04x mu N here
    ((-48.42186791016199, 0.0, -99.38159048656138), (-33.83641777729777, 0.0, -43.036248980532946),
     99.38159048656138, 128.9081880087294, 0.3, 20),
    ((-78.60765417032103, 0.0, -270.7334682975849), (-32.27642382311966, 0.0, -115.53411443877249),
     270.7334682975849, 383.6062208342805, 1.23, 50),
])
def test_friction_never_exceeds_mu_times_normal_force(anchor, fairlead, depth, length, mu, n):
    lt = LineType(ea=1e9, submerged_weight=1000.0)
    bed = Seabed(depth=depth, friction=mu)
    sol = solve_static(lt, length=length, anchor=anchor, fairlead=fairlead, n_elements=n, seabed=bed)
    assert friction_ratio(sol, 1000.0, length / n, mu) <= 1.0 + 1e-6
    # the same after a warm-started move of the fairlead back toward the anchor
    moved = np.asarray(fairlead) + [-0.05 * length, 0.0, 0.01 * depth]
    warm = solve_static(lt, length=length, anchor=anchor, fairlead=moved, n_elements=n, seabed=bed, initial=sol)
    assert friction_ratio(warm, 1000.0, length / n, mu) <= 1.0 + 1e-6


def touchdown_at_anchor_line():
    """A catenary that leaves the seabed tangentially at the anchor (inextensible geometry; EA = 1e9
    grounds 3.7 m of it)."""
    w, h, xf = 1000.0, 2e5, 600.0
    zf = h / w * (math.cosh(w * xf / h) - 1)
    length = h / w * math.sinh(w * xf / h)
    return xf, zf, length, 1e9, w


def test_friction_touchdown_at_anchor_default_contact_bias_shrinks():
    """Friction 1.23, touchdown at the anchor: the 1e-4 depth contact layer lowered the anchor tension
    by percents at 300 and 1000 elements (the smeared touchdown mobilises friction). With the default
    contact the bias against a 100x stiffer contact falls with N and stays below the FEM's own
    error against the closed form. Since the moving touchdown (issue 26: the touchdown no longer sits on a
    node that the contact layer smears) the bias is at a floor of about 2.5e-7 at both N (a 10x stiffer
    reference contact changes it by 1 %), where it was 5.1e-6 at 300 and 1.8e-7 at 1000 elements."""
    xf, zf, length, ea, w = touchdown_at_anchor_line()
    mu = 1.23
    ref = catenary.solve(xf, zf, length, ea, w, friction=mu)
    lt = LineType(ea=ea, submerged_weight=w)
    biases, errors = [], []
    for n, bound in ((300, 5e-4), (1000, 5e-5)):      # was -1.8 % and -1.6 % with the 1e-4 depth layer
        line = mooring.CatenaryLine(lt, length, n, Seabed(depth=zf, friction=mu))
        stiff = mooring.CatenaryLine(lt, length, n, Seabed(depth=zf, friction=mu, penetration=line._penetration / 100))
        a = line.solve((0, 0, -zf), (xf, 0, 0))
        b = stiff.solve((0, 0, -zf), (xf, 0, 0))
        errors.append(abs(a.anchor_tension / ref.anchor_tension - 1))
        biases.append(abs(a.anchor_tension - b.anchor_tension) / ref.anchor_tension)
        assert errors[-1] < bound
        assert biases[-1] < errors[-1]
    assert max(biases) < 1e-6          # the old code's 5.1e-6 at 300 elements fails this


def test_default_contact_bias_below_discretisation_error_frictionless():
    # the paper's Case 1 line: the 1e-4 depth layer biased its forces by 1.2e-3 at 300 and 1000 elements
    ref = catenary.solve(600.0, 300.0, 690.0, 500e6, 1000.0)
    for n in (100, 300, 1000):
        sol = solve_static(LineType(ea=500e6, submerged_weight=1000.0), length=690.0, anchor=(0, 0, -300),
                           fairlead=(600, 0, 0), n_elements=n, seabed=Seabed(depth=300))
        err = rel(sol.fairlead_force, [-ref.horizontal_force, 0, -ref.vertical_force], ref.fairlead_tension)
        assert err < 1e-4, (n, err)


# --- 6. ZeroDivisionError reproducer -----------------------------------------------------------------

ZERO_DIV = dict(length=0.6, anchor=(1000.0, 0, -7.0), fairlead=(1000.0000000000001, 0, -6.75), n_elements=20)


def test_nearly_vertical_short_line_on_the_seabed():
    """Reproducer: ZeroDivisionError (NaN anchor forces with the JIT off)."""
    sol = solve_static(LineType(ea=1e6, submerged_weight=800.0), seabed=Seabed(depth=7.0), **ZERO_DIV)
    # hangs 0.25 m straight down onto the seabed: V = w h (the stretch under 200 N is 2e-4)
    assert -sol.fairlead_force[2] == pytest.approx(800.0 * 0.25, rel=1e-3)
    assert np.all(np.isfinite(sol.anchor_force)) and np.all(np.isfinite(sol.stiffness))


def test_nearly_vertical_short_line_without_jit():
    code = ("import numpy as np\n"
            "from mooring import LineType, Seabed, solve_static\n"
            f"s = solve_static(LineType(ea=1e6, submerged_weight=800.0), seabed=Seabed(depth=7.0), **{ZERO_DIV!r})\n"
            "assert np.all(np.isfinite(s.anchor_force)) and np.all(np.isfinite(s.fairlead_force))\n"
            "assert np.all(np.isfinite(s.stiffness))\n"
            "print(-s.fairlead_force[2])\n")
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert float(out.stdout.split()[-1]) == pytest.approx(200.0, rel=1e-3)


# --- 7. very large EA ----------------------------------------------------------------------------------

@pytest.mark.parametrize("ea", [1e22, 1e30, 1e300])
def test_huge_ea_behaves_like_infinite(ea):
    """Reproducer: EA >= 1e22 failed to converge while ea=math.inf worked."""
    kw = dict(length=690.0, anchor=(-600, 0, -300), fairlead=(0, 0, 0), seabed=Seabed(depth=300, friction=0.5))
    big = solve_static(LineType(ea=ea, submerged_weight=1000.0), **kw)
    inf = solve_static(LineType(ea=math.inf, submerged_weight=1000.0), **kw)
    np.testing.assert_array_equal(big.fairlead_force, inf.fairlead_force)
    with pytest.raises(MooringInputError, match="ea="):
        solve_static(LineType(ea=ea, submerged_weight=1000.0), length=690.0, anchor=(-600, 0, -300),
                     fairlead=(600, 0, 0), seabed=Seabed(depth=300))


def test_large_but_meaningful_ea_still_stretches():
    # w L / EA = 6.9e-13: far above round-off, a taut line stretched to its chord still solves
    sol = solve_static(LineType(ea=1e18, submerged_weight=1000.0), length=690.0, anchor=(-600, 0, -300),
                       fairlead=(90.0, 0, 0), seabed=Seabed(depth=300))
    chord = math.hypot(690.0, 300.0)
    assert sol.tensions.max() == pytest.approx(1e18 * (chord / 690.0 - 1), rel=1e-3)


# --- 8. element counts -----------------------------------------------------------------------------------

def test_absurd_element_count_is_refused():
    lt = LineType(ea=1e9, submerged_weight=100.0)
    with pytest.raises(MooringInputError, match=r"n_elements=100000000\b"):
        mooring.CatenaryLine(lt, 690.0, 100_000_000)
    with pytest.raises(MooringInputError, match=r"n_elements=100001\b"):
        mooring.CatenaryLine(lt, 690.0, mooring.fem.MAX_ELEMENTS + 1)
    mooring.CatenaryLine(lt, 690.0, mooring.fem.MAX_ELEMENTS)        # the limit itself is accepted


def test_length_typed_in_mm_warns_with_numbers():
    """A length in mm gave 637.6 N with 20 elements and 6.35 N with 2000, silently."""
    lt = LineType(ea=1e9, submerged_weight=100.0)
    with pytest.warns(MooringWarning, match=r"element length 3\.188e\+04 m.*water depth 300 m"):
        line = mooring.CatenaryLine(lt, 637_600.0, 20, Seabed(depth=300.0))
    with pytest.warns(MooringWarning, match=r"anchor-fairlead distance 670\.8 m"):
        line.solve((-600, 0, -300), (0, 0, 0))


def test_ordinary_line_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        solve_static(LineType(ea=500e6, submerged_weight=1000.0), length=690.0, anchor=(-600, 0, -300),
                     fairlead=(0, 0, 0), n_elements=20, seabed=Seabed(depth=300))


# --- the random survey (bench/survey_lines.py) ------------------------------------------------------

def _survey():
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "bench" / "survey_lines.py"
    spec = importlib.util.spec_from_file_location("survey_lines", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module          # dataclasses look their module up while the class is built
    spec.loader.exec_module(module)
    return module


def check_survey(n_cases, seed):
    survey = _survey()
    rows, _ = survey.run(n_cases, seed)
    s = survey.summary(rows)
    assert s["total"] == n_cases
    assert s["wrong_at_40"] == 0, [r for r in rows if r[1] == "wrong" and r[0].n_elements >= 40][:3]
    assert s["nan"] == 0
    assert s["undocumented"] == 0, [r for r in rows if r[1] == "undocumented exception"][:3]
    # every ConvergenceError has a physical cause the survey can name
    causes = [r[2] for r in rows if r[2].startswith("ConvergenceError")]
    assert all("none of the listed features" not in c for c in causes), causes
    assert len(causes) <= 0.01 * n_cases
    assert s["by_class"].get("ok", 0) >= 0.7 * n_cases
    return s


def test_survey_short_form():
    """~200 random lines of every kind (the slow test runs the full 10,000)."""
    check_survey(216, seed=1)


@pytest.mark.slow
def test_survey_full():
    check_survey(10_000, seed=8)


def test_weight_transfer_gradient_ignores_scratch_garbage():
    """The kernel's scratch buffers come from np.empty: a side of the kink weight transfer that is not
    computed (its node clear of the seabed) must not read them (0 * NaN made the tangent NaN and a cold
    solve fail at random: a CI run lost moored_2000's anchor placement to it)."""
    from mooring.kernel import newton as _kernel
    pa, pb = np.array([0.0, 0.0, 0.5]), np.array([0.3, 0.0, -1e-5])   # a clear, b resting on the seabed
    out = {}
    for garbage in (np.nan, np.inf, 0.0):
        t, g = _kernel.weight_transfer(pa, pb, 1.0, 100.0, 0.0, 1e-4, True, np.full(6, garbage),
                                       np.full(12, garbage))
        out[garbage] = (t, g.copy())
    for t, g in out.values():
        assert np.all(np.isfinite(g)) and t == out[0.0][0]
        np.testing.assert_array_equal(g, out[0.0][1])
