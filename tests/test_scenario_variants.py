"""Scenario variants used by the studies: refined lines, advanced schedules, no damping."""
import pytest

import cranes
import mooring


def test_advanced_schedules_start_where_the_original_was_at_the_offset():
    base = cranes.load_scenario_file(cranes.example_path("uprighting"))
    short = cranes.advance_schedules(base, 150.0)
    for b0, b1 in zip(base.barges, short.barges):
        for m0, m1 in zip(b0.members, b1.members):
            assert m1.angle(0.0) == pytest.approx(m0.angle(150.0), abs=1e-12)
            assert m1.angle(1000.0) == m0.angle(1000.0)
    for w0, w1 in zip(base.wires, short.wires):
        assert w1.length_change(0.0) == pytest.approx(w0.length_change(150.0), abs=1e-12)
        knots = [t for t in w0.length_change.times if t > 150.0]
        for t in knots:
            assert w1.length_change(t - 150.0) == pytest.approx(w0.length_change(t), abs=1e-12)


def test_with_elements_changes_only_the_catenary_discretisation():
    base = cranes.load_scenario_file(cranes.example_path("uprighting"))
    fine = cranes.with_elements(base, 50)
    for l0, l1 in zip(base.lines, fine.lines):
        assert l1.name == l0.name and l1.anchor == l0.anchor and l1.fairlead == l0.fairlead
        if isinstance(l0.line, mooring.CatenaryLine):
            assert l1.line.n_elements == 50 and l1.line.length == l0.line.length
        else:
            assert l1.line == l0.line


def test_without_damping_zeroes_every_hull_damping_ratio():
    s = cranes.without_damping(cranes.load_scenario("uprighting"))
    assert all(b.hull.damping_ratio == (0.0,) * 6 for b in s.barges)
    assert cranes.load_scenario("uprighting", damping=False) == s
