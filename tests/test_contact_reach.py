"""The contacts' per-step geometry in one compiled call and the reach rule (cranes.loads.contact, issue 23 "Speed").

- the compiled heights above a deck are those of the assembly's own pose functions, the connectors' stretches are
  Exudyn's own outputs, and each point's normal velocity relative to a moving deck is the time derivative of its
  height (central differences of the coordinates moved along their velocities);
- a point far above its surface has its connector off, comes on in reach, lands and carries the weight;
- a time step too long for the reach is reported, not passed over silently.
"""
from __future__ import annotations

import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import cranes
from cranes.loads.contact import REACH, REACH_TIME, Contacts
from cranes.scenario.file import load_scenario_file
from cranes.scenario.lifting import Box, Contact, Hook, LiftObject, Surface

ROOT = Path(__file__).resolve().parents[1]
SEA = ROOT / "validation" / "data" / "scenarios" / "lift_module_waves.toml"
MOORED = ROOT / "validation" / "data" / "scenarios" / "moored_2000.toml"


def _contacts(m) -> Contacts:
    return next(p for p in m._loads if isinstance(p, Contacts))


def test_heights_and_normal_velocities_on_a_moving_deck():
    """Example (a) in its sea after 6 s (the cargo barge heaving and rolling, the module on its deck): the compiled
    heights match Assembly.hull_pose / Assembly.point, and the normal velocity relative to the deck is d(height)/dt."""
    m = cranes.build(load_scenario_file(SEA))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m.equilibrium()
        m.simulate(6.0, 0.005, record_interval=1.0)
    asm, c = m._asm, _contacts(m)
    sd = asm.mbs.systemData
    q, qt = np.array(sd.GetODE2Coordinates()), np.array(sd.GetODE2Coordinates_t())
    assert np.abs(qt).max() > 1e-3                          # the barges move
    _, gap, _, _, vn = (np.array(x) for x in c._gaps(asm, q, qt))
    for i, p in enumerate(c.points):
        x = asm.point(p["body"], tuple(p["local"]), q)
        if p["barge"] is None:
            height = x[2] - p["level"]
        else:
            o, R = asm.hull_pose(p["barge"], q)
            height = float((R.T @ (np.array(x) - o))[2]) - p["level"]
        assert gap[i] == pytest.approx(height, abs=1e-12)
    # the connectors' stretches as Exudyn's own outputs (the module on the moving deck: its points in contact)
    import exudyn as exu
    d, v = (np.array(x) for x in c._stretches(asm))
    touching = 0
    for i, p in enumerate(c.points):
        if not p["active"]:
            continue
        touching += d[i, 2] < 0
        out = asm.mbs.GetObjectOutput
        assert d[i] == pytest.approx(np.array(out(p["obj"], exu.OutputVariableType.Displacement)), abs=1e-12)
        assert v[i] == pytest.approx(np.array(out(p["obj"], exu.OutputVariableType.Velocity)), abs=1e-12)
    assert touching >= 1            # (2 of its 4 corners at this instant: it rocks on the deck)
    h = 1e-6
    plus = np.array(c._gaps(asm, q + h * qt)[1])
    minus = np.array(c._gaps(asm, q - h * qt)[1])
    rate = (plus - minus) / (2 * h)
    assert np.abs(vn).max() > 1e-3
    assert vn == pytest.approx(rate, rel=1e-5, abs=1e-8)


def _falling_box(height):
    """A 1 kg box with its bottom ``height`` m above a platform beside a fixed crane (tests/test_lifting_inputs.py)."""
    s0 = load_scenario_file(MOORED)
    barge = replace(s0.barges[0], fixed=True)
    hook = Hook("hook", "crane_2000", "boom", mass=0.1, length=0.6, wire_ea=2e5, falls=4)
    box = LiftObject("box", 1.0, position=(5.0, 5.0, 0.25 + height), shape=Box(0.2, 0.2, 0.1))
    return replace(s0, barges=(barge,), lines=(), hooks=(hook,), objects=(box,),
                   surfaces=(Surface("deck", "platform", level=0.25),), contacts=(Contact("box", "deck", 1e5, 50.0),))


def test_a_point_out_of_reach_is_off_then_lands_and_carries_the_weight():
    s = _falling_box(0.05)
    m = cranes.build(s)
    m.simulate(t_end=0.02, dt=1e-3)      # fallen 2 mm at 0.2 m/s: 48 mm up, beyond 10 mm + 0.1 s x 0.2 m/s
    c = _contacts(m)
    assert not any(p["active"] for p in c.points)
    assert REACH + REACH_TIME * 0.2 < 0.048
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = m.simulate(t_end=1.0, dt=1e-3, record_interval=0.01)
    assert c.late == 0
    assert not any("connector was off" in str(w.message) for w in caught)
    assert all(p["active"] for p in c.points)
    # at rest on its four points (the contact damped at 50 N s/m per point): the support force is its weight
    assert res.contact_force[:, -1].sum() == pytest.approx(s.gravity * 1.0, rel=1e-3)
    assert res.clearance[0, -1] == pytest.approx(-s.gravity / 4e5, rel=1e-2)      # m g / (4 k) into the platform


def test_a_time_step_too_long_for_the_reach_is_reported():
    """dt = 0.2 s (longer than REACH_TIME): the box falls from 5 cm through the platform within one step with its
    connectors off; the run says so."""
    m = cranes.build(_falling_box(0.05))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        m.simulate(t_end=0.4, dt=0.2, record_interval=0.2)
    assert _contacts(m).late == 4
    assert any("4 contact point(s) reached their surface while their connector was off" in str(w.message)
               for w in caught)
