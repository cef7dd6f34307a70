"""Frictionless lines whose last node, below the first, rests on the seabed (issue 26, item 5; the survey's
'below' kind: a fairlead on the seabed under a raised anchor).

Without friction the kernel keeps node 0 at the anchor, so the resting end is node n. Its cold start was the
two-sided resting shape of a line between raised ends, several metres off near the touchdown, and Newton's
contact-aware step limit then let one node land per iteration: iterations grew with N (17, 36, 48, 73 at 20,
40, 80, 100 elements on a 466 m line at 4.3 % strain; none converging from 150, and a 2 m line at 6.1 % from
150 elements). The start is now the closed form grounded from the resting end, built for the reversed line
(mooring/fem.py). Checked on a class of random such lines against the closed-form catenary (Irvine's elastic
catenary, mooring.catenary, solved from the resting end): every one converges within 20 iterations, and the
end forces are within 1 % of the closed form at 100 and 300 elements (2 of the 45 random lines and both of
the survey's cases fail on the old start).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import mooring
from mooring import LineType, Seabed, catenary


def _cases(seed, count):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        depth = 10 ** rng.uniform(0, 3)
        height = rng.uniform(0.1, 0.9) * depth                     # the anchor above the seabed
        span = 10 ** rng.uniform(-1.0, 0.5) * depth
        chord = math.hypot(span, height)
        length = chord * rng.uniform(1.02, 1.8)
        w = 10 ** rng.uniform(0, 3)
        ref_tension = w * length
        ea = ref_tension / 10 ** rng.uniform(-4, math.log10(0.08))   # strains up to about 8 %
        heading = rng.uniform(0, 2 * math.pi)
        out.append(dict(line_type=LineType(ea=ea, submerged_weight=w), length=length,
                        anchor=(0.0, 0.0, -depth + height),
                        fairlead=(span * math.cos(heading), span * math.sin(heading), -depth),
                        n_elements=(20, 100, 300)[i % 3], seabed=Seabed(depth=depth)))
    return out


CASES = _cases(26, 45)


@pytest.mark.parametrize("case", CASES)
def test_converges_in_few_iterations_to_the_closed_form(case):
    sol = mooring.solve_static(**case)
    assert sol.iterations <= 20
    a, f = np.array(case["anchor"]), np.array(case["fairlead"])
    ref = catenary.solve(math.hypot(*(a - f)[:2]), a[2] - f[2], case["length"], case["line_type"].ea,
                         case["line_type"].submerged_weight)
    if case["n_elements"] >= 100:
        top = math.hypot(ref.horizontal_force, ref.vertical_force)
        assert abs(np.linalg.norm(sol.anchor_force) - top) <= 0.01 * top
        assert abs(np.hypot(*sol.anchor_force[:2]) - ref.horizontal_force) <= 0.01 * top


@pytest.mark.parametrize("length, ea, w, anchor, fairlead, depth, n", [
    (465.909, 9.9e4, 10.5, (0.0, 0.0, -124.4726), (-68.138, 181.9733, -492.3827), 492.383, 150),
    (1.99615, 6.46e3, 226.2, (0.0, 0.0, -0.2386), (-0.4257, -0.5452, -1.9034), 1.9034, 300)])
def test_the_survey_cases(length, ea, w, anchor, fairlead, depth, n):
    """The survey's two refused lines below 10 % strain (seed 8: 4.3 % and 6.1 %; 'iteration limit' before)."""
    sol = mooring.solve_static(LineType(ea=ea, submerged_weight=w), length=length, anchor=anchor,
                               fairlead=fairlead, n_elements=n, seabed=Seabed(depth=depth))
    assert sol.iterations <= 20
    a, f = np.array(anchor), np.array(fairlead)
    ref = catenary.solve(math.hypot(*(a - f)[:2]), a[2] - f[2], length, ea, w)
    top = math.hypot(ref.horizontal_force, ref.vertical_force)
    assert abs(np.linalg.norm(sol.anchor_force) - top) <= 0.01 * top
