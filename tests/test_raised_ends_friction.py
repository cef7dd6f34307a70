"""Lines resting on the seabed only between two raised ends, with friction (issue 26, item 5).

The grounded run is held by neither end: Coulomb statics admits any tension difference across it up to
mu w L_g. The kernel's friction law (mobilised toward node 0, MoorPy's for a line grounded from its anchor)
had picked the equilibrium with the anchor side slack, heaped at zero tension without stiffness, and Newton
failed on 9 of 400 random such lines with friction 0.3-1 (none without friction; mostly at 100-300 elements).
Such a line now gets the frictionless equilibrium (mooring/fem.py), an admissible one: no friction force is
needed at any node. Checked on a class of random lines (not only the quoted cases): every one converges, and
the seabed takes no horizontal force (the horizontal forces at both ends balance), as the frictionless
catenary between two touchdowns has it; the warm (compiled batch) path gives the cold path's answer.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import mooring
from mooring import LineType, Seabed


def _touches_down(case):
    """Whether the line's frictionless equilibrium rests on the seabed (the class this file is about)."""
    bare = mooring.solve_static(**{**case, "seabed": Seabed(depth=case["seabed"].depth)})
    return bool(np.any(np.asarray(bare.nodes)[:, 2] <= case["seabed"].z + 1e-6 * case["seabed"].depth))


def _cases(seed, count):
    """``count`` random lines between two raised ends whose catenary rests on the seabed mid-span."""
    rng = np.random.default_rng(seed)
    out = []
    i = 0
    while len(out) < count:
        i += 1
        depth = 10 ** rng.uniform(0, 3)
        h1, h2 = rng.uniform(0.05, 0.6, 2) * depth
        span = 10 ** rng.uniform(-0.5, 0.7) * depth
        length = math.hypot(span, h2 - h1) * rng.uniform(1.05, 2.5)
        w = 10 ** rng.uniform(0, 3)
        ea = w * length * 10 ** rng.uniform(2, 6)
        case = dict(line_type=LineType(ea=ea, submerged_weight=w), length=length,
                    anchor=(0.0, 0.0, -depth + h1), fairlead=(span, 0.0, -depth + h2),
                    n_elements=(20, 100, 300)[len(out) % 3],
                    seabed=Seabed(depth=depth, friction=(0.3, 1.0)[len(out) % 2]))
        if _touches_down(case):
            out.append(case)
    return out


CASES = _cases(11, 36)


@pytest.mark.parametrize("case", CASES)
def test_raised_ends_with_friction_converge_without_a_horizontal_seabed_force(case):
    sol = mooring.solve_static(**case)
    assert case["anchor"][2] > case["seabed"].z and case["fairlead"][2] > case["seabed"].z      # both raised
    h_f, h_a = sol.fairlead_force[:2], sol.anchor_force[:2]
    scale = max(np.linalg.norm(sol.fairlead_force), np.linalg.norm(sol.anchor_force))
    assert np.linalg.norm(h_f + h_a) <= 1e-7 * scale                                   # no friction carried
    # the same line without friction: the same equilibrium (the admissible frictionless one)
    bare = mooring.solve_static(**{**case, "seabed": Seabed(depth=case["seabed"].depth)})
    np.testing.assert_allclose(sol.fairlead_force, bare.fairlead_force, rtol=0, atol=1e-9 * scale)


def test_warm_path_agrees_with_the_cold_one():
    """The compiled warm solve (mooring.kernel.batch) applies the same rule: a small move of the fairlead
    warm-started from the last solution equals the cold solve there."""
    case = CASES[4]
    line = mooring.CatenaryLine(case["line_type"], case["length"], case["n_elements"], case["seabed"])
    a, f = np.array(case["anchor"]), np.array(case["fairlead"])
    sol = line.solve(a, f)
    move = f + np.array([1e-3, 0.0, 0.0]) * case["length"]
    warm = line.solve(a, move, initial=sol)
    cold = line.solve(a, move)
    scale = np.linalg.norm(cold.fairlead_force)
    np.testing.assert_allclose(warm.fairlead_force, cold.fairlead_force, rtol=0, atol=1e-8 * scale)
