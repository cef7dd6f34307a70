"""Closed-form elastic catenary: internal consistency and MoorPy 1.3 as the peer code."""
import math

import numpy as np
import pytest

from mooring import MooringInputError, catenary

# (horizontal span, vertical span, length, EA, w, friction) -- suspended and grounded lines
CASES = [
    (600.0, 300.0, 690.0, 500e6, 1000.0, 0.0),      # paper Case 1 geometry, suspended, touching
    (866.0, 500.0, 1026.0, 700e6, 1000.0, 0.0),     # paper Case 2 geometry
    (400.0, 100.0, 450.0, 1e9, 1000.0, 0.0),        # grounded
    (400.0, 100.0, 450.0, 1e9, 1000.0, 0.5),        # grounded with friction
    (800.0, 300.0, 1000.0, 1e9, 3000.0, 1.0),       # friction drives the anchor tension to zero
    (300.0, 200.0, 420.0, 1e7, 1000.0, 0.3),        # soft line, 1 % strain
    (100.0, 60.0, 120.0, 1e12, 100.0, 0.0),         # nearly inextensible
]


@pytest.mark.parametrize("xf, zf, L, ea, w, cb", CASES)
def test_matches_moorpy(xf, zf, L, ea, w, cb):
    mp = pytest.importorskip("moorpy.Catenary")
    sol = catenary.solve(xf, zf, L, ea, w, friction=cb)
    f_ah, f_av, f_bh, f_bv, info = mp.catenary(xf, zf, L, ea, w, CB=cb, Tol=1e-12, MaxIter=500)
    t = sol.fairlead_tension
    # MoorPy's signs: (fAH, fAV) = (H_A, V_A) at the anchor, (fBH, fBV) = -(H, V) at the fairlead.
    assert abs(sol.horizontal_force + f_bh) < 1e-7 * t
    assert abs(sol.vertical_force + f_bv) < 1e-7 * t
    assert abs(sol.anchor_horizontal_force - f_ah) < 1e-7 * t
    assert abs(sol.anchor_vertical_force - f_av) < 1e-7 * t
    assert sol.grounded_length == pytest.approx(info.get("LBot", 0.0), abs=1e-6 * L)


@pytest.mark.parametrize("xf, zf, L, ea, w, cb", CASES)
def test_profile_closes_and_balances(xf, zf, L, ea, w, cb):
    sol = catenary.solve(xf, zf, L, ea, w, friction=cb)
    x, z, t = sol.profile(np.array([0.0, L]))
    assert x[1] == pytest.approx(xf, abs=1e-9 * L)
    assert z[1] == pytest.approx(zf, abs=1e-9 * L)
    assert t[1] == pytest.approx(sol.fairlead_tension, rel=1e-12)
    assert t[0] == pytest.approx(sol.anchor_tension, rel=1e-9, abs=1e-9 * w * L)
    # vertical balance: V_fairlead - V_anchor = weight of the suspended part
    assert sol.vertical_force - sol.anchor_vertical_force == pytest.approx(
        w * (L - sol.grounded_length), rel=1e-12)
    # stretched arc length of the profile matches L (1 + T/EA) integrated
    s = np.linspace(0.0, L, 20001)
    xs, zs, ts = sol.profile(s)
    arc = np.sum(np.hypot(np.diff(xs), np.diff(zs)))
    stretched = np.trapezoid(1.0 + ts / ea, s)
    assert arc == pytest.approx(stretched, rel=1e-6)


def test_inextensible_limit():
    """EA -> inf: the elastic solution tends to the inextensible one, which is exact for EA = inf."""
    exact = catenary.solve(100.0, 60.0, 120.0, math.inf, 100.0, seabed=False)
    # inextensible catenary identity: L^2 - zf^2 = (2 H / w sinh(w xf / (2 H)))^2
    h = exact.horizontal_force
    assert math.sqrt(120.0 ** 2 - 60.0 ** 2) == pytest.approx(2 * h / 100.0 * math.sinh(100.0 * 100.0 / (2 * h)),
                                                              rel=1e-10)
    near = catenary.solve(100.0, 60.0, 120.0, 1e14, 100.0, seabed=False)
    assert near.horizontal_force == pytest.approx(h, rel=1e-8)


def test_slack_on_seabed_has_no_horizontal_force():
    sol = catenary.solve(300.0, 100.0, 500.0, 1e9, 1000.0)
    assert sol.horizontal_force == 0.0
    assert sol.vertical_force == pytest.approx(1000.0 * 100.0, rel=1e-4)


@pytest.mark.parametrize("kwargs, name", [
    (dict(horizontal_span=-1.0), "horizontal_span"),
    (dict(length=0.0), "length"),
    (dict(ea=-5.0), "ea"),
    (dict(weight=float("nan")), "weight"),
    (dict(friction=-0.1), "friction"),
])
def test_bad_input(kwargs, name):
    args = dict(horizontal_span=100.0, vertical_span=50.0, length=150.0, ea=1e9, weight=100.0)
    args.update(kwargs)
    with pytest.raises(MooringInputError, match=name):
        catenary.solve(**args)


def test_inextensible_shorter_than_chord():
    with pytest.raises(MooringInputError, match="chord"):
        catenary.solve(100.0, 50.0, 100.0, math.inf, 100.0)
