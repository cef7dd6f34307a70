"""A small lift for the output tests (issue 23): the moored 2000-ton model crane hoists a 6.25 kg box module off
a fixed platform.

The module (0.4 x 0.3 x 0.2 m, centre of gravity 0.1 m above its bottom) hangs from a 0.1 kg hook block on
four 0.5 m slings (EA 1e5 N) to its top corners; the hoist (4 falls, EA 2e5 N, 0.6 m per fall) starts
at the boom tip. The platform (z = 0.30 m, four contact points at the module's bottom corners, k = 1e4 N/m,
c = 100 N s/m, friction 0.3) is above where the module would hang (its bottom at 0.26 m), so at the
equilibrium the module rests partly on it; from t = 0.2 s the winch hoists 8 cm at 0.1 m/s (0.5 m/s^2):
the hook load rises, the module lifts off at about 0.78 s and is 5 cm clear at 1.5 s.

The winch's acceleration: at 1 m/s^2 the hoist's start makes the module bounce on its penalty contacts, and
the bounce is on the edge of leaving the platform (the contact force down to 1.4 % of the weight at 0.26 s):
the moving touchdown of the mooring lines (issue 26), a hair's change in the barge's motion, turned it into a
lift-off at 0.33 s with 3 times the weight on the hook and two re-strikes. At 0.5 m/s^2 the lift-off is one
event, at 0.78 s with either line model.
"""
from __future__ import annotations

import functools
import warnings
from dataclasses import replace

import cranes
from cranes.scenario.lifting import Box, Contact, Hook, LiftObject, Sling, Surface, Winch

PLATFORM = 0.30
"""m: the platform's level."""
CORNERS = ((-0.2, -0.15), (0.2, -0.15), (0.2, 0.15), (-0.2, 0.15))
SLING_EA, SLING_LENGTH, HOIST_EA, FALLS = 1e5, 0.5, 2e5, 4


def lift_scenario():
    s0 = cranes.load_scenario_file(cranes.example_path("moored_2000"))
    hook = Hook("hook", "crane_2000", "boom", mass=0.1, length=0.6, wire_ea=HOIST_EA, falls=FALLS,
                winch=Winch(target=0.52, start=0.2, max_speed=0.1, max_acceleration=0.5))
    module = LiftObject("module", 6.25, position=(1.0, -1.616, 0.347), shape=Box(0.4, 0.3, 0.2), cog=(0, 0, 0.1))
    slings = tuple(Sling(f"s{i}", "module", (x, y, 0.2), SLING_LENGTH, SLING_EA, hook="hook")
                   for i, (x, y) in enumerate(CORNERS))
    return replace(s0, name="lift_off", description="a box module hoisted off a platform (tests/_lift_case.py)",
                   hooks=(hook,), objects=(module,), slings=slings,
                   surfaces=(Surface("platform", "platform", level=PLATFORM),),
                   contacts=(Contact("module", "platform", stiffness=1e4, damping=100.0, friction=0.3),),
                   solver=replace(s0.solver, record_interval=0.01))


@functools.lru_cache(maxsize=1)
def lift_run():
    """(scenario, results) of 1.5 s of the lift at dt = 0.01 s, records every 0.01 s (one run per session)."""
    sc = lift_scenario()
    m = cranes.build(sc)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cranes.CraneWarning)
        m.equilibrium()
        res = m.simulate(1.5, 0.01)
    return sc, res
