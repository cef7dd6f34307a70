"""The moving touchdown (issue 26 item 1, mooring/kernel/touchdown.py): the FEM's forces themselves have the
continuum's slope at a touchdown, not the saw-tooth of a touchdown that sits on a node.

References: the closed-form grounded catenary's stiffness (``mooring.catenary.grounded_stiffness``, checked
against MoorPy 1.3 and its own finite differences in tests/test_touchdown_tangent.py), its forces, and central
differences of the FEM's own forces.
"""
import numpy as np
import pytest

import mooring
from mooring import LineType, Seabed, catenary

# (span, height, length, EA, w, friction, depth, elements, slope bound): the 2000-ton crane's model line (1:40,
# at its equilibrium span; bend radius H / w 13 elements) and a full-scale chain resting on the seabed (H / w
# about 4 elements at 40), without and with friction (0.1: the grounded tension stays positive; where friction
# drives it to zero, the node where it does so makes steps of its own, not the touchdown's)
LINES = {
    "model": (8.627, 3.125, 9.55, 4040.0, 2.6025, 0.0, 3.2, 20, 5e-3),
    "chain": (600.0, 300.0, 800.0, 5e8, 1000.0, 0.0, 300.0, 40, 1e-2),
    "chain_friction": (600.0, 300.0, 800.0, 5e8, 1000.0, 0.1, 300.0, 40, 1e-2),
}


def _line(name, n=None, tangent="discrete"):
    xf, zf, length, ea, w, mu, depth, n_el, _ = LINES[name]
    line = mooring.CatenaryLine(LineType(ea=ea, submerged_weight=w), length, n or n_el,
                                Seabed(depth=depth, friction=mu), touchdown_tangent=tangent)
    return line, np.array([0.0, 0.0, -depth]), xf, zf - depth


def _closed_form_kxx(name, xf):
    _, zf, length, ea, w, mu, _, _, _ = LINES[name]
    c = catenary.solve(xf, zf, length, ea, w, friction=mu, seabed=True)
    return catenary.grounded_stiffness(c.horizontal_force, c.vertical_force, length, ea, w, friction=mu)


@pytest.mark.parametrize("name", list(LINES))
def test_force_slope_follows_the_continuum_through_lift_offs(name):
    """Central differences of the horizontal fairlead force over 1/400 of the span, along a sweep of
    +-1.2 % of the span (several node lift-offs), against the closed form's dH/dx, everywhere on the sweep:
    within 0.5 % on the model line at 20 elements (measured 0.15 %; the touchdown on a node gave -10 % ..
    +11 %), 1 % on the chain at 40 (measured 0.42 %, with friction too; -8 % .. +12 % before; at 20 elements,
    H / w two elements, -1.1 % .. +2.5 %, against -8 % .. +20 %)."""
    line, anchor, xf0, zb = _line(name)
    step = xf0 / 400.0
    worst = 0.0
    sol = None
    for xf in xf0 * (1.0 + np.linspace(-0.012, 0.012, 25)):
        sol = line.solve(anchor, np.array([xf - step, 0.0, zb]), initial=sol)
        lo = -sol.fairlead_force[0]
        hi = -line.solve(anchor, np.array([xf + step, 0.0, zb]), initial=sol).fairlead_force[0]
        slope = (hi - lo) / (2 * step)
        ref = _closed_form_kxx(name, xf)[0][0]
        worst = max(worst, abs(slope / ref - 1.0))
    assert sol.grounded_length > 0.1 * line.length
    assert worst < LINES[name][-1], worst


@pytest.mark.parametrize("name", list(LINES))
def test_discrete_tangent_is_the_derivative_of_the_forces(name):
    """The FEM's own tangent (with the touchdown's terms, lam's included) against central differences."""
    line, anchor, xf, zb = _line(name)
    b = np.array([xf, 0.3, zb])
    sol = line.solve(anchor, b)
    h = 1e-6 * line.length
    fd = np.column_stack([(line.solve(anchor, b + h * e, initial=sol).fairlead_force
                           - line.solve(anchor, b - h * e, initial=sol).fairlead_force) / (2 * h) for e in np.eye(3)])
    assert np.abs(sol.stiffness - fd).max() < 1e-5 * np.abs(fd).max()


def test_forces_converge_at_second_order():
    """Frictionless model line: the fairlead force's error against the closed form falls by 4 per doubling of
    the elements (measured -8.4e-3, -2.2e-3, -5.5e-4, -1.4e-4 at 10, 20, 40, 80), where the touchdown on a node
    gave an error that jumped with where the touchdown fell (-1e-3, +4e-5, -1.9e-4, +6.9e-5)."""
    xf, zf, length, ea, w = LINES["model"][:5]
    ref = catenary.solve(xf, zf, length, ea, w, seabed=True)
    errors = []
    for n in (10, 20, 40, 80):
        line, anchor, _, zb = _line("model", n)
        sol = line.solve(anchor, np.array([xf, 0.0, zb]))
        errors.append(-sol.fairlead_force[0] / ref.horizontal_force - 1.0)
    ratios = [errors[i] / errors[i + 1] for i in range(3)]
    assert all(3.5 < r < 4.5 for r in ratios), (errors, ratios)
    assert abs(errors[1]) < 3e-3


def test_default_and_discrete_tangent_agree_at_the_paper_discretisation():
    """The reported (closed-form) stiffness and the FEM's own now agree within 1 % at 20 elements anywhere on
    the sweep (they differed by up to 11 %)."""
    closed, anchor, xf0, zb = _line("model", tangent="closed_form")
    discrete, _, _, _ = _line("model")
    for xf in xf0 * (1.0 + np.linspace(-0.01, 0.01, 9)):
        b = np.array([xf, 0.0, zb])
        kc, kd = closed.solve(anchor, b).stiffness, discrete.solve(anchor, b).stiffness
        assert np.abs(kd - kc).max() < 0.01 * np.abs(kc).max()

