"""Current drag and constant distributed loads on the Kim FEM line (mooring.current, issue 10).

References we did not write: the closed-form elastic catenary (mooring.catenary, Irvine 1981) in the
rotated frame of weight plus a uniform load; MoorPy 1.3's current model (its Line.staticSolve);
central finite differences of the FEM's own forces and residual.
"""
import math

import numpy as np
import pytest

import mooring
from mooring.kernel import newton as _kernel
from mooring.kernel import current as _kernel_current
from mooring.current import Current, drag_per_length, uniform_load_catenary, with_current

LT = mooring.LineType(ea=5.0e8, mass_per_length=80.0, diameter=0.09)
ANCHOR = np.array((0.0, 0.0, -200.0))
FAIRLEAD = np.array((380.0, 40.0, 0.0))
LENGTH = 500.0


def _fd_stiffness(line, a, b, h=1e-3):
    cols = [(line.solve(a, b + h * e).fairlead_force - line.solve(a, b - h * e).fairlead_force) / (2 * h)
            for e in np.eye(3)]
    return np.column_stack(cols)


# ------------------------------------------------------------------ (1) exact: a uniform load per length

@pytest.mark.parametrize("lt, load", [
    (LT, (150.0, -300.0, 100.0)),
    # a soft line (strain ~1 %): the load is per unstretched length, like the weight
    (mooring.LineType(ea=3.0e7, mass_per_length=80.0, diameter=0.09), (400.0, 250.0, -50.0)),
])
def test_uniform_load_is_the_catenary_of_the_rotated_frame_converging_as_n_minus_2(lt, load):
    w = lt.weight_in_water(1025.0)
    exact_f, exact_a = uniform_load_catenary(ANCHOR, FAIRLEAD, LENGTH, lt.ea, w, load)
    # the exact solution's own balance: the ends carry the whole load
    total = (np.array(load) + (0.0, 0.0, -w)) * LENGTH
    np.testing.assert_allclose(exact_f + exact_a, total, rtol=1e-10, atol=1e-9 * np.abs(total).max())
    errors = []
    for n in (10, 20, 40, 80):
        sol = mooring.CatenaryLine(lt, LENGTH, n, distributed_load=load).solve(ANCHOR, FAIRLEAD)
        scale = np.linalg.norm(exact_f)
        errors.append(max(np.abs(sol.fairlead_force - exact_f).max(), np.abs(sol.anchor_force - exact_a).max()) / scale)
    rates = [math.log2(errors[i] / errors[i + 1]) for i in range(3)]
    assert all(1.9 < r < 2.1 for r in rates), (errors, rates)
    assert errors[-1] < 5e-5, errors


def test_exact_solution_without_load_is_the_plain_catenary():
    w = LT.weight_in_water(1025.0)
    f, _ = uniform_load_catenary(ANCHOR, FAIRLEAD, LENGTH, LT.ea, w)
    cat = mooring.catenary.solve(math.hypot(380.0, 40.0), 200.0, LENGTH, LT.ea, w, seabed=False)
    assert math.isclose(math.hypot(f[0], f[1]), cat.horizontal_force, rel_tol=1e-12)
    assert math.isclose(-f[2], cat.vertical_force, rel_tol=1e-12)


# ------------------------------------------------------------------ (2) MoorPy's current model

def _moorpy_line(current, n_nodes=101):
    mp = pytest.importorskip("moorpy")
    rho, g = 1025.0, mooring.GRAVITY
    ms = mp.System(depth=1000.0, rho=rho, g=g, current=np.array(current))
    d, m = LT.diameter, LT.mass_per_length
    ms.lineTypes["t"] = dict(name="t", d_vol=d, m=m, EA=LT.ea, w=(m - np.pi / 4 * d * d * rho) * g,
                             Cd=LT.cd_normal, CdAx=LT.cd_tangential, MBL=1e9)
    ms.addPoint(1, ANCHOR)
    ms.addPoint(1, FAIRLEAD)
    ms.addLine(LENGTH, "t", nSegs=n_nodes - 1)
    ms.pointList[0].attachLine(1, 0)
    ms.pointList[1].attachLine(1, 1)
    ms.initialize()
    line = ms.lineList[0]
    # MoorPy lags the drag by one solve (it evaluates it on the last shape): iterate to its fixed point
    previous = None
    for _ in range(50):
        line.staticSolve(tol=1e-10)
        if previous is not None and np.abs(line.fCurrent - previous).max() < 1e-9 * np.abs(previous).max():
            break
        previous = line.fCurrent.copy()
    return line


@pytest.mark.parametrize("current", [(1.0, 0.0, 0.0), (0.0, 1.5, 0.0), (1.0, 1.0, 0.0)])
def test_against_moorpy_current_model(current):
    ref = _moorpy_line(current)
    # the drag formula (ours and the kernel's) on MoorPy's own converged nodes gives MoorPy's total drag
    nodes = np.column_stack([ref.Xs, ref.Ys, ref.Zs])
    d = np.diff(nodes, axis=0)
    ours = sum(drag_per_length(di, current, LT) * np.linalg.norm(di) for di in d)
    load = mooring.CatenaryLine(LT, LENGTH, 10, current=Current(current))._load.copy()
    kernel = sum(_kernel_current.element_drag(nodes[i], nodes[i + 1], load, np.empty((3, 3)), np.empty(3), np.empty(3))
                 for i in range(len(d)))
    for total in (ours, kernel):
        assert np.abs(total - ref.fCurrent).max() < 1e-12 * np.abs(ref.fCurrent).max()
    # MoorPy spreads the total drag uniformly along the line (fCurrent / L in its rotated catenary):
    # the FEM under that same uniform load matches MoorPy's end forces to discretisation error
    avg = mooring.CatenaryLine(LT, LENGTH, 100, distributed_load=ref.fCurrent / LENGTH).solve(ANCHOR, FAIRLEAD)
    assert np.abs(avg.fairlead_force - ref.fB).max() < 5e-5 * np.linalg.norm(ref.fB)
    assert np.abs(avg.anchor_force - ref.fA).max() < 5e-5 * np.linalg.norm(ref.fA)
    # the FEM's local drag (per element, by its direction) differs from MoorPy's average by what the
    # averaging moves: 0.3-1.3 % of the fairlead force, 0.5-2.4 % of the anchor force here; the total
    # drag on the two shapes agrees within 0.7 %
    sol = mooring.CatenaryLine(LT, LENGTH, 100, current=Current(current)).solve(ANCHOR, FAIRLEAD)
    assert np.abs(sol.fairlead_force - ref.fB).max() < 0.02 * np.linalg.norm(ref.fB)
    assert np.abs(sol.anchor_force - ref.fA).max() < 0.03 * np.linalg.norm(ref.fA)
    fem_total = sum(drag_per_length(di, current, LT) * np.linalg.norm(di) for di in np.diff(sol.nodes, axis=0))
    assert np.abs(fem_total - ref.fCurrent).max() < 0.01 * np.abs(ref.fCurrent).max()


def test_drag_solution_converges_as_n_minus_2():
    # no closed form with direction-dependent drag: against a 1280-element solution (measured 1.5e-3, 3.7e-4,
    # 9.3e-5, 2.3e-5 at 10..80 elements, rates 2.00; on the seabed the touchdown makes it about N^-1, as in
    # still water)
    cur = Current((1.0, 1.0, 0.0), profile=((-200.0, 0.3), (0.0, 1.0)))
    ref = mooring.CatenaryLine(LT, LENGTH, 1280, current=cur).solve(ANCHOR, FAIRLEAD).fairlead_force
    errors = [np.abs(mooring.CatenaryLine(LT, LENGTH, n, current=cur).solve(ANCHOR, FAIRLEAD).fairlead_force
                     - ref).max() / np.linalg.norm(ref) for n in (10, 20, 40, 80)]
    rates = [math.log2(errors[i] / errors[i + 1]) for i in range(3)]
    assert all(1.9 < r < 2.1 for r in rates), (errors, rates)


def test_end_forces_carry_weight_and_every_elements_drag():
    cur = Current((2.0, 1.0, 0.0), profile=((-200.0, 0.3), (0.0, 1.0)))
    line = mooring.CatenaryLine(LT, LENGTH, 30, current=cur, distributed_load=(0.0, 50.0, 0.0))
    sol = line.solve(ANCHOR, FAIRLEAD)
    d = np.diff(sol.nodes, axis=0)
    mid = 0.5 * (sol.nodes[1:] + sol.nodes[:-1])
    drag = sum(drag_per_length(di, cur.velocity_at(zi), LT) * np.linalg.norm(di) for di, zi in zip(d, mid[:, 2]))
    total = drag + np.array((0.0, 50.0, -line.weight)) * LENGTH
    np.testing.assert_allclose(sol.fairlead_force + sol.anchor_force, total, atol=1e-8 * np.abs(total).max())


def test_drag_far_above_the_weight_converges_by_load_continuation(monkeypatch):
    # drag ~ 23 times the weight of a line over a seabed: Newton from the still-water catenary fails; the
    # load ramp gets there, and a warm re-solve confirms the equilibrium
    lt = mooring.LineType(ea=3.0e7, submerged_weight=20.0, diameter=0.3)
    cur = Current.from_heading(2.5, 1.6)
    line = mooring.CatenaryLine(lt, 900.0, 40, mooring.Seabed(320, friction=0.5), current=cur)
    a, b = (0.0, 0.0, -320.0), (800.0, 30.0, -10.0)
    ramps = []
    original = mooring.CatenaryLine._load_ramp
    monkeypatch.setattr(mooring.CatenaryLine, "_load_ramp",
                        lambda self, *args: ramps.append(1) or original(self, *args))
    sol = line.solve(a, b)
    assert ramps                                                    # it did need the ramp
    again = line.solve(a, b, initial=sol)
    assert again.iterations == 0 and np.array_equal(again.fairlead_force, sol.fairlead_force)
    assert sol.grounded_length == 0.0                               # lifted off the seabed: all of it drags
    d = np.diff(sol.nodes, axis=0)
    total = sum(drag_per_length(di, cur.velocity, lt) * np.linalg.norm(di) for di in d) + (0.0, 0.0, -20.0 * 900.0)
    np.testing.assert_allclose(sol.fairlead_force + sol.anchor_force, total, atol=1e-8 * np.abs(total).max())


def test_a_suspended_line_under_load_starts_from_its_rotated_catenary():
    # the start in the rotated frame of weight + load (+ mean drag): the exact shape for a constant load, a
    # close one for drag 20 times the weight
    load = mooring.CatenaryLine(LT, LENGTH, 40, distributed_load=(150.0, -300.0, 100.0)).solve(ANCHOR, FAIRLEAD)
    assert load.iterations <= 2
    lt = mooring.LineType(ea=1.0e8, submerged_weight=50.0, diameter=0.2)
    for heading in (0.0, 1.2, 2.5):
        drag = mooring.CatenaryLine(lt, 900.0, 40, current=Current.from_heading(4.0, heading)).solve(
            (0.0, 0.0, -320.0), (800.0, 30.0, -10.0))
        assert drag.iterations <= 6                                 # 29 and 56 from the still-water catenary


def test_nodes_resting_on_the_seabed_shed_their_drag_to_it():
    seabed = mooring.Seabed(320, friction=0.5)
    cur = Current((0.0, 0.5, 0.0))
    line = mooring.CatenaryLine(LT, 900.0, 60, seabed, current=cur)
    a, b = np.array((0.0, 0.0, -320.0)), np.array((800.0, 30.0, -10.0))
    sol = line.solve(a, b)
    assert sol.grounded_length > 150.0
    # the drag the kernel lumps on each free node at the solution: none on the resting nodes (the seabed
    # holds them, as it holds their weight), the element's drag on the hanging ones
    n = line._n_unknowns
    u = sol.state[7:7 + n]
    load = line._load.copy()
    load[8] = a[2]
    r = np.zeros(n)
    dummy = np.empty((1, 1)), np.empty((1, 3)), np.empty((1, 3))
    zc = line._contact_parameters[0] - a[2]
    # (issue 26: friction holds a resting node's drag up to mu N; here 14 N/m of drag against mu w = 360 N/m)
    _kernel_current.add_loads(u, np.zeros(3), b - a, line._s0, load, zc, r, *dummy, False, line.weight,
                              seabed.friction)
    lumped = np.array([r[4 * i - 3:4 * i] for i in range(1, 60)])
    height = sol.nodes[1:-1, 2] - (zc + a[2])
    resting = height <= 0.0
    clear = height >= _kernel_current.RESTING_BAND * line._s0[0]
    assert resting.sum() > 10 and clear.sum() > 30
    assert np.all(lumped[resting, :2] == 0.0)     # (the vertical part is the line's since issue 26: the contact
    #                                               holds a node pushed down)
    # the last resting node holds half the vertical drag of the element rising from it (0.021 N here: with the
    # moving touchdown it rests until the arc reaches it, its element steeper than when the old lumping lifted
    # it); the others lie between flat elements, with next to no vertical drag
    last = int(np.flatnonzero(resting).max())
    nodes = np.vstack([np.zeros(3), sol.nodes[1:-1] - a, b - a])
    rising = _kernel_current.element_drag(nodes[last + 1], nodes[last + 2], load, np.empty((3, 3)), np.empty(3),
                                          np.empty(3))
    assert abs(lumped[last, 2]) <= 0.5 * abs(rising[2]) + 0.011
    assert np.all(np.abs(np.delete(lumped[:, 2], last)[np.delete(resting, last)]) < 0.011)
    assert np.all(np.abs(lumped[clear, 1]) > 0.1)
    plain = mooring.CatenaryLine(LT, 900.0, 60, seabed).solve(a, b)
    assert sol.fairlead_force[1] > plain.fairlead_force[1] + 1e3     # the current pushes the line along +y


# ------------------------------------------------------------------ (3) no load: the unloaded path

@pytest.mark.parametrize("extra", [dict(current=Current((0.0, 0.0, 0.0))), dict(current=None),
                                   dict(distributed_load=(0.0, 0.0, 0.0)),
                                   dict(current=Current((1.0, 0.0, 0.0), profile=((-300.0, 0.0), (0.0, 0.0))))])
def test_zero_current_is_bit_for_bit_the_plain_line(extra):
    seabed = mooring.Seabed(320, friction=0.6)
    plain = mooring.CatenaryLine(LT, 900.0, 40, seabed)
    other = mooring.CatenaryLine(LT, 900.0, 40, seabed, **extra)
    for a, b in (((0, 0, -320.0), (800, 30, -10.0)), ((800, 30, -10.0), (0, 0, -320.0))):
        p, o = plain.solve(a, b), other.solve(a, b)
        for name in ("nodes", "tensions", "fairlead_force", "anchor_force", "stiffness", "state"):
            assert np.array_equal(getattr(p, name), getattr(o, name)), name


def test_no_drag_without_a_drag_diameter():
    lt = mooring.LineType(ea=5.0e8, submerged_weight=700.0)      # no diameter given
    a = mooring.CatenaryLine(lt, LENGTH, 20).solve(ANCHOR, FAIRLEAD)
    b = mooring.CatenaryLine(lt, LENGTH, 20, current=Current((2.0, 0.0, 0.0))).solve(ANCHOR, FAIRLEAD)
    assert np.array_equal(a.fairlead_force, b.fairlead_force)
    lt_d = mooring.LineType(ea=5.0e8, submerged_weight=700.0, drag_diameter=0.1)
    c = mooring.CatenaryLine(lt_d, LENGTH, 20, current=Current((2.0, 0.0, 0.0))).solve(ANCHOR, FAIRLEAD)
    assert c.fairlead_force[0] > a.fairlead_force[0] + 1e3          # pushed downstream (+x), less pull to -x


# ------------------------------------------------------------------ (4) consistent tangent

CASES = {
    "suspended": (mooring.CatenaryLine(LT, LENGTH, 30, current=Current((4.0, 2.0, 0.0))), ANCHOR, FAIRLEAD),
    "profile": (mooring.CatenaryLine(LT, LENGTH, 30, current=Current((2.0, 1.0, 0.5),
                                                                      profile=((-200, 0.2), (-100, 0.7), (0, 1.0)))),
                ANCHOR, FAIRLEAD),
    "seabed_friction": (mooring.CatenaryLine(LT, 900.0, 40, mooring.Seabed(320, friction=0.6),
                                             current=Current((0.0, 1.5, 0.0))), (0, 0, -320.0), (800, 30, -10.0)),
    "seabed_flipped": (mooring.CatenaryLine(LT, 900.0, 40, mooring.Seabed(320, friction=0.6),
                                            current=Current((1.0, 1.0, 0.0))), (800, 30, -10.0), (0, 0, -320.0)),
}


@pytest.mark.parametrize("name", CASES)
def test_fairlead_stiffness_with_current_matches_finite_differences(name):
    line, a, b = CASES[name]
    a, b = np.asarray(a, float), np.asarray(b, float)
    sol = line.solve(a, b)
    fd = _fd_stiffness(line, a, b)
    assert np.abs(sol.stiffness - fd).max() < 1e-6 * np.abs(fd).max()
    # the current changes the tangent (the check is not of the unloaded line's)
    plain = mooring.CatenaryLine(line.line_type, line.length, line.n_elements, line.seabed).solve(a, b)
    assert np.abs(plain.stiffness - sol.stiffness).max() > 1e-3 * np.abs(fd).max()


@pytest.mark.parametrize("name", ["profile", "seabed_friction", "seabed_flipped"])
def test_warm_start_after_a_move_gives_the_cold_solution(name):
    line, a, b = CASES[name]
    a, b = np.asarray(a, float), np.asarray(b, float)
    first = line.solve(a, b)
    moved = b + ((1.5, -1.0, 0.5) if name != "seabed_flipped" else (1.5, -1.0, 0.0))   # the flipped one on the seabed
    warm, cold = line.solve(a, moved, initial=first), line.solve(a, moved)
    # a move of 1.9 m shifts the touchdown by several elements; the moving touchdown's arc length grows as the
    # square root of the first raised node's height, which Newton linearises less well than the touchdown on a
    # node: 5 and 8 iterations on the seabed lines (3 and 4 before issue 26 item 1; 2 here for the profile line)
    assert warm.iterations <= (4 if name == "profile" else 8)
    scale = np.abs(cold.fairlead_force).max()
    np.testing.assert_allclose(warm.fairlead_force, cold.fairlead_force, atol=1e-8 * scale)
    np.testing.assert_allclose(warm.stiffness, cold.stiffness, atol=1e-6 * np.abs(cold.stiffness).max())


# the 2000-ton crane's model-scale line DF01 (cranes data: 1:40, fresh water), resting on the seabed
MODEL_LT = mooring.LineType(ea=4040.0, mass_per_length=0.304, diameter=0.00702)
MODEL_ANCHOR = (7.100393916320276, -5.925393916320277, -3.2)
MODEL_FAIRLEAD = (1.0, 0.175, -0.075)


def _model_line(n, current):
    return mooring.CatenaryLine(MODEL_LT, 9.55, n, mooring.Seabed(3.2), 1000.0, current=current)


@pytest.mark.parametrize("speed, heading, tol", [(0.05, 0.0, 0.003), (0.1, 1.57, 0.01), (0.2, 0.0, 0.1)])
def test_touchdown_tangent_in_a_current(speed, heading, tol):
    # below CLOSED_FORM_LOAD_RATIO (0.1 m/s here) the closed-form touchdown tangent at the loaded force is
    # reported, within 0.7 % of a 640-element line's; above it the FEM's own (0.05-0.18 % off the 640-element
    # line's over +-8 cm at 0.2 m/s with the moving touchdown; a saw-tooth of 6-7 % while it sat on a node)
    cur = Current.from_heading(speed, heading)
    a, b = np.array(MODEL_ANCHOR), np.array(MODEL_FAIRLEAD)
    fine = _model_line(640, cur)
    h = 0.02
    smooth = np.column_stack([(fine.solve(a, b + h * e).fairlead_force - fine.solve(a, b - h * e).fairlead_force)
                              / (2 * h) for e in np.eye(3)])
    line = _model_line(20, cur)
    sol = line.solve(a, b)
    assert sol.grounded_length > 1.0
    assert line._closed_form_applies == (speed <= 0.1)
    assert np.abs(sol.stiffness - smooth).max() < tol * np.abs(smooth).max()
    if speed <= 0.1:
        # and it joins the still-water tangent continuously
        calm = _model_line(20, None).solve(a, b).stiffness
        slow = _model_line(20, Current.from_heading(0.01, heading)).solve(a, b).stiffness
        assert np.abs(slow - calm).max() < 1e-3 * np.abs(calm).max()


def _residual(line, u, lo, hi):
    n = u.shape[0]
    zc, kc, onset, mu, ks, _ = line._contact_parameters
    rel = hi - lo
    ex = np.array((rel[0], rel[1], 0.0)) / math.hypot(rel[0], rel[1])
    load = line._load.copy()
    load[8] = lo[2]
    r, ab, acol, bcol = np.empty(n), np.empty((n, _kernel.LDAB)), np.empty((n, 3)), np.empty((n, 3))
    args = (u, np.zeros(3), rel, line._s0)
    _kernel.assemble(*args, line.weight, line._ea_inv, zc - lo[2], kc, onset, mu, ex, math.hypot(rel[0], rel[1]),
                     ks, r, ab, acol, bcol, True)
    _kernel_current.add_loads(*args, load, zc - lo[2], r, ab, acol, bcol, True)
    dense = np.zeros((n, n))
    for j in range(n):
        for i in range(max(0, j - _kernel.KL), min(n, j + _kernel.KU + 1)):
            dense[i, j] = ab[j, _kernel.KV + i - j]
    return r, dense


def test_newton_tangent_is_consistent_and_convergence_quadratic():
    line, a, b = CASES["profile"]
    line = mooring.CatenaryLine(LT, LENGTH, 12, current=line.current)
    sol = line.solve(a, b)
    n = line._n_unknowns
    u = sol.state[7:7 + n].copy()
    free = np.arange(n) % 4 != 0
    u[free] += np.random.default_rng(1).normal(0.0, 2.0, free.sum())     # 2 m off the solution
    _, jac = _residual(line, u, a, b)
    fd = np.empty((n, n))
    for j in range(n):
        h = 1e-6 * max(1.0, abs(u[j]))
        e = np.zeros(n)
        e[j] = h
        fd[:, j] = (_residual(line, u + e, a, b)[0] - _residual(line, u - e, a, b)[0]) / (2 * h)
    assert np.abs(jac - fd).max() < 1e-7 * np.abs(fd).max()
    norms = []
    for _ in range(5):
        r, jac = _residual(line, u, a, b)
        norms.append(np.abs(r).max())
        u = u - np.linalg.solve(jac, r)
    # plain Newton from 2 m off: 5.6e4, 4.1e3, 1.4e2, 9.8e-2, 4.9e-8 N; the last two steps square the error
    ratios = [norms[k + 1] / norms[k] ** 2 for k in (2, 3)]
    assert norms[-1] < 1e-6 * norms[0] and max(ratios) < 1e-4 and max(ratios) / min(ratios) < 10, norms


def test_profile_factor_matches_the_current_table():
    cur = Current((1.0, 2.0, 0.0), profile=((-100.0, 0.2), (-40.0, 0.5), (0.0, 1.0)))
    load = mooring.CatenaryLine(LT, LENGTH, 10, current=cur)._load
    for z in (-150.0, -100.0, -70.0, -40.0, -10.0, 0.0, 5.0):
        f, _ = _kernel_current.profile_factor(load, z)
        np.testing.assert_allclose(cur.velocity_at(z), np.array(cur.velocity) * f, rtol=1e-15)
    assert np.allclose(cur.velocity_at(-70.0), (0.35, 0.7, 0.0))
    fast = Current.from_heading(1.0, math.pi / 2, profile=((-50.0, 0.4), (0.0, 1.2)))
    np.testing.assert_allclose(fast.velocity_at(-25.0), (0.0, 0.8, 0.0), atol=1e-15)


def test_system_passes_the_current_through():
    line = mooring.CatenaryLine(LT, 300.0, 20)
    points = {"a": mooring.FixedPoint((-250.0, 0.0, -200.0)), "b": mooring.FixedPoint((250.0, 0.0, -200.0)),
              "buoy": mooring.FreePoint((0.0, 0.0, -60.0), mass=1e3, volume=40.0)}
    system = mooring.System(points=points, lines={"1": mooring.SystemLine(line, "a", "buoy"),
                                                  "2": mooring.SystemLine(line, "b", "buoy")})
    cur = Current((0.0, 1.0, 0.0))
    wet = with_current(system, cur)
    assert all(ln.model.current == cur and ln.newton_model.current == cur for ln in wet.lines.values())
    calm, sol = system.solve(), wet.solve()
    buoy = sol.position("buoy")
    assert buoy[1] > calm.position("buoy")[1] + 1.0                   # the current pushes the buoy along +y
    # each line, solved on its own with the current between the solved points, gives the system's forces
    for k, (name, end) in enumerate((("1", "a"), ("2", "b"))):
        direct = mooring.CatenaryLine(LT, 300.0, 20, current=cur).solve(sol.position(end), buoy)
        np.testing.assert_allclose(sol.end_b_forces[k], direct.fairlead_force, rtol=1e-9,
                                   atol=1e-9 * np.abs(direct.fairlead_force).max())
    assert sol.residual < 1e-6


# ------------------------------------------------------------------ (5) bad input

@pytest.mark.parametrize("make, words", [
    (lambda: Current((math.nan, 0.0, 0.0)), "velocity"),
    (lambda: Current((1.0, 0.0)), "velocity"),
    (lambda: Current((1.0, 0.0, 0.0), profile=((0.0, 1.0), (-10.0, 0.5))), "profile heights must increase"),
    (lambda: Current((1.0, 0.0, 0.0), profile=((0.0, math.inf),)), "profile[0] factor"),
    (lambda: Current((1.0, 0.0, 0.0), profile=((0.0, 1.0, 2.0),)), "profile"),
    (lambda: Current.from_heading(math.nan, 0.0), "speed"),
    (lambda: mooring.LineType(ea=1e8, submerged_weight=100.0, cd_normal=-1.2), "cd_normal"),
    (lambda: mooring.LineType(ea=1e8, submerged_weight=100.0, cd_tangential=math.nan), "cd_tangential"),
    (lambda: mooring.LineType(ea=1e8, submerged_weight=100.0, drag_diameter=-0.1), "drag_diameter"),
    (lambda: mooring.CatenaryLine(LT, 100.0, current=(1.0, 0.0, 0.0)), "current"),
    (lambda: mooring.CatenaryLine(LT, 100.0, distributed_load=(1.0, math.nan, 0.0)), "distributed_load"),
    (lambda: drag_per_length((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), LT), "tangent"),
])
def test_bad_input_names_the_parameter(make, words):
    with pytest.raises(mooring.MooringInputError, match=words.replace("[", r"\[").replace("]", r"\]")):
        make()


def test_the_docs_example_runs_and_says_what_it_prints(capsys):
    import re
    from pathlib import Path
    text = (Path(__file__).resolve().parents[1] / "docs" / "current.md").read_text()
    scope = {}
    exec(re.findall(r"```python\n(.*?)```", text, re.S)[0], scope)
    assert scope["wet"].fairlead_force[1] > scope["calm"].fairlead_force[1] + 1e3     # pushed toward +y
    err = float(capsys.readouterr().out.split()[-1])
    assert 1.0e-4 < err < 1.2e-4                                                      # "1.1e-4 at 40 elements"
