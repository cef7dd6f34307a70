"""Property-based robustness of the line solver (issue #5): random geometries, stiffnesses and meshes.

Every converged answer must balance forces and agree with the closed-form catenary; every failure
must be a clear MooringInputError or ConvergenceError, never a NaN or another exception.
"""
import math

import numpy as np
import pytest

hyp = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from mooring import ConvergenceError, LineType, MooringInputError, Seabed, catenary, solve_static  # noqa: E402

SETTINGS = settings(max_examples=150, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


def closed_form_error(sol, ref):
    fair = np.array([-ref.horizontal_force, 0.0, -ref.vertical_force])
    return np.linalg.norm(sol.fairlead_force - fair) / ref.fairlead_tension


def discretisation_bound(n, ref, length, weight):
    """What the FEM may miss by: 2e-3 + 1.5 s0 / R + 0.4 / N^2, with R = H / w the smallest bend radius.

    Smooth lines converge as (s0 / R)^2, but a bend sharper than an element (a touchdown, the
    vertex of a U) is cut at a node, an O(s0 / R) error. A taut line, whose tension is set by the
    balance of elastic stretch and sag, T^3 ~ EA (w L)^2 / 24, inherits the lumped chain's sag
    deficit (1 - 1/N^2) as a tension error of 1 / (3 N^2). Surveyed on 3000 random lines (N = 2 to
    1000, EA 1e3 to 1e13 N): the largest error / (s0 / R) was 1.09.
    """
    return 2e-3 + 1.5 * (length / n) / max(ref.horizontal_force / weight, 1e-12) + 0.4 / n ** 2


lines = st.fixed_dictionaries(dict(
    depth=st.floats(10.0, 500.0),
    span_ratio=st.floats(0.05, 4.0),          # horizontal span / depth
    rise_ratio=st.floats(0.05, 1.0),          # fairlead height above the anchor / depth
    slack=st.floats(0.9, 1.4),                # length / chord
    log_ea=st.floats(3.0, 13.0),
    weight=st.floats(1.0, 5000.0),
    n=st.sampled_from([2, 3, 10, 20, 50, 200, 1000]),
    seabed=st.booleans(),
    friction=st.sampled_from([0.0, 0.3, 1.0]),
))


@SETTINGS
@given(lines)
def test_random_lines_converge_or_fail_clearly(p):
    d = p["depth"]
    xf, zf = p["span_ratio"] * d, p["rise_ratio"] * d
    chord = math.hypot(xf, zf)
    L = p["slack"] * chord
    ea, w, n = 10.0 ** p["log_ea"], p["weight"], p["n"]
    seabed = Seabed(depth=d, friction=p["friction"]) if p["seabed"] else None
    try:
        sol = solve_static(LineType(ea=ea, submerged_weight=w), length=L, anchor=(0.0, 0.0, -d),
                           fairlead=(xf, 0.0, zf - d), n_elements=n, seabed=seabed)
    except (ConvergenceError, MooringInputError) as err:
        assert str(err)
        return
    for a in (sol.nodes, sol.tensions, sol.fairlead_force, sol.anchor_force, sol.stiffness):
        assert np.all(np.isfinite(a))
    t = sol.fairlead_tension
    if seabed is None:
        balance = sol.fairlead_force + sol.anchor_force + np.array([0.0, 0.0, w * L])
        assert np.linalg.norm(balance) <= 1e-8 * max(t, w * L)
    try:
        ref = catenary.solve(xf, zf, L, ea, w, friction=p["friction"] if seabed else 0.0,
                             seabed=seabed is not None)
    except (ConvergenceError, MooringInputError):
        return
    if ref.horizontal_force == 0.0 or ref.fairlead_tension / ea > 0.5:
        return          # slack on the seabed (no plane solution) or beyond 50 % strain
    assert closed_form_error(sol, ref) <= discretisation_bound(n, ref, L, w)
