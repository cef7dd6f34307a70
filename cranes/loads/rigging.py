"""The lift's rigging (issue 23): hoist wires from member tips to hook blocks, and slings: a load provider.

Each is Exudyn's ``SpringDamper`` between two body points, tension only: in a run by a law evaluated in the
Newton iterations (:mod:`cranes.loads._unilateral`: a lagged switch, as the paper's wires have, chatters when a
stiff sling takes up a load), in the statics by switching it on or off between the outer iterations:

- a hoist: tip sheave to block over n falls; the block sees n EA / L0 with L0(t) the winch's length per
  fall (a schedule or a speed-limited move: its rate is the spring-damper's velocity offset), and the
  hook load is n x the rope tension;
- a sling: hook (or a spreader's point) to an object's lift point, stiffness parts x EA / L0.

Channels: ``hook_load``, ``hoist_length`` (L0, m) and ``hoist_speed`` (m/s) per hook, ``sling_tension`` per
sling. Slack slings are reported when they go slack; at the equilibrium, an object whose centre of
gravity lies outside its lift points' polygon is reported with the tilt it takes.
"""
from __future__ import annotations

import math

import numpy as np
import exudyn.itemInterface as eii

from . import _coupling_jit as _jit
from ._unilateral import tension_only
from ..engine.load import Load
from ..scenario.lifting import hung_from
from ..errors import SimulationError

__all__ = ["Rigging", "TAKE_UP_STRAIN"]

TAKE_UP_STRAIN = 1e-4
"""The strain a member is given where its slack is taken up in the first equilibrium iteration: a small tension,
so that its geometric stiffness is positive (at zero tension a hanging object's rotations have none)."""


class Rigging(Load):
    """Every hoist and sling of the scenario (``members``: one dict each: ``name``, ``kind`` ('hoist' or
    'sling'), ``obj``, ``scale`` (n EA or parts EA, N), ``damping``, ``length`` (schedule of L0),
    ``ends`` ((body, local), (body, local)), ``active``, ``set``)."""

    prepare_after_step = True

    def __init__(self):
        self.members: list[dict] = []
        self._warned = set()

    def add(self, asm):
        s, mbs = asm.scenario, asm.mbs
        for h in s.hooks:
            member = s.barge(h.barge).member(h.member)
            tip = (asm.body_index(f"{h.barge}.{h.member}"), (0.5 * member.length, 0.0, 0.0))
            schedule = h.length_schedule()
            if getattr(schedule, "is_constant", False):     # a still hoist: its length once, not every step
                schedule = None
            self._add(asm, h.name, "hoist", tip, (asm.body_index(h.name), (0.0, 0.0, 0.0)), h.stiffness_scale,
                      h.damping, schedule, h.length)
        objects = {o.name: o for o in s.objects}
        for sl in s.slings:
            lower = objects[sl.object]
            if sl.hook is not None:
                top = (asm.body_index(sl.hook), (0.0, 0.0, 0.0))
            else:
                upper = objects[sl.top_object]
                top = (asm.body_index(upper.name), tuple(np.subtract(sl.top_point, upper.cog)))
            bottom = (asm.body_index(lower.name), tuple(np.subtract(sl.point, lower.cog)))
            self._add(asm, sl.name, "sling", top, bottom, sl.stiffness_scale, sl.damping, None, sl.length)
        if self.members:
            asm.numerical_connectors = True       # the slings' geometric stiffness in the statics (engine.statics)
            self._law_fn = tension_only(mbs)      # a run's tension-only law, in the Newton iterations

    def _add(self, asm, name, kind, a, b, scale, damping, schedule, length=None):
        mbs = asm.mbs
        l0 = float(schedule(0.0)) if schedule is not None else float(length)
        ma = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=asm.bodies[a[0]].obj, localPosition=list(a[1])))
        mb = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=asm.bodies[b[0]].obj, localPosition=list(b[1])))
        conn = mbs.AddObject(eii.ObjectConnectorSpringDamper(markerNumbers=[ma, mb], referenceLength=l0,
                                                             stiffness=scale / l0, damping=damping))
        self.members.append(dict(name=name, kind=kind, obj=conn, scale=scale, damping=damping, schedule=schedule,
                                 l0=l0, ends=(a, b), active=True, set=(l0, 0.0)))

    def idle(self, asm):
        return not self.members

    def setup(self, asm, loads):
        self._supports = [p for p in loads if hasattr(p, "resting_bodies")]
        ends = [e for m in self.members for e in m["ends"]]
        self._q_start = np.array([asm.q_start[b] for b, _ in ends], dtype=np.int64)
        self._q_ref = np.array([asm.q_ref[b] for b, _ in ends], dtype=float).reshape(-1, 7)
        self._local = np.array([r for _, r in ends], dtype=float).reshape(-1, 3)
        self._pos = np.zeros((len(ends), 3))
        self._vel = np.zeros((len(ends), 3))
        self._length = np.zeros(len(self.members))
        self._law = np.zeros((len(self.members), 5))
        self._hoists = [i for i, m in enumerate(self.members) if m["kind"] == "hoist"]
        self._timed = [m for m in self.members if m["schedule"] is not None]     # the winches
        self._slings = [i for i, m in enumerate(self.members) if m["kind"] == "sling"]

    def start(self, asm):
        """A run: every member on, with the tension-only law evaluated in the Newton iterations (no lagged switch)."""
        self._warned = set()
        for m in self.members:
            m["was_taut"] = False
        self._set_lengths(asm.mbs, 0.0, True, self.members)      # every member at its own length (the statics'
        self._set_law(asm, True)                                 # take-up undone); the winches' at t in prepare

    def _set_law(self, asm, run: bool):
        mbs = asm.mbs
        for m in self.members:
            mbs.SetObjectParameter(m["obj"], "springForceUserFunction", self._law_fn if run else 0)
            if run and not m["active"]:
                mbs.SetObjectParameter(m["obj"], "activeConnector", True)
                m["active"] = True

    def statics_begin(self, asm):
        """The statics: the plain (bilateral) law, switched from the geometry between the iterations."""
        self._set_law(asm, False)
        self._taken_up = True

    def statics_iteration(self, asm):
        """The first equilibrium iteration takes up every slack member's slack at the initial pose (its unstretched
        length the distance its ends start apart, less :data:`TAKE_UP_STRAIN`): a slack sling would leave an object
        unsupported in the static solve, and a sling compressed to its length would buckle it (negative geometric
        stiffness). Not so the slings of an object that starts on a support (a contact point within 1 cm of its
        surface, cranes.loads.contact): the support holds it. The second iteration keeps the taken-up members on at
        their true lengths (a hanging object settles on them); the next ones switch every member from the geometry
        found (a member in compression goes off, a slack one stretched goes on)."""
        if getattr(self, "_hold", False):     # the iteration after the take-up: true lengths, held members on
            self._hold = False
            self.prepare(asm, 0.0, switch=[m.get("hold", True) is False for m in self.members])
            return
        self.prepare(asm, 0.0)
        if getattr(self, "_taken_up", False):
            self._taken_up, self._hold = False, True
            mbs = asm.mbs
            resting = set().union(*(p.resting_bodies(asm) for p in self._supports))
            for m, length in zip(self.members, self._length.tolist()):
                if m["ends"][1][0] in resting:      # an object on its support: its slings as they are
                    m["hold"] = False
                    continue
                m["hold"] = True
                ref, taken = m["set"][0], length / (1.0 + TAKE_UP_STRAIN)
                if length < ref * (1.0 - 1e-9) and taken < ref:
                    mbs.SetObjectParameter(m["obj"], "referenceLength", taken)
                    mbs.SetObjectParameter(m["obj"], "stiffness", m["scale"] / taken)
                    m["set"] = (taken, m["set"][1])          # the next prepare() puts the true length back
                if not m["active"]:
                    mbs.SetObjectParameter(m["obj"], "activeConnector", True)
                    m["active"] = True

    def save_state(self, asm) -> dict:
        return {"warned": np.array(sorted(self._warned), dtype=str)}

    def restore_state(self, asm, state):
        self._warned = {str(x) for x in state["warned"]}

    def prepare(self, asm, t, switch=True):
        """Each hoist's L0(t), stiffness and rate; every member switched off while slack (lagged a step).
        ``switch``: False (or False per member) keeps the members on as they are (the statics' second iteration)."""
        if not self.members:
            return
        mbs = asm.mbs
        static = asm.static
        if not static:      # a run: the law itself is tension-only; only the winches' lengths change (the outputs'
            self._set_lengths(mbs, t, False, self._timed)   # taut or slack: taut(), from the state when asked)
            return
        _jit.wire_lengths(asm.coordinates(), self._q_start, self._q_ref, self._local, self._pos, self._length)
        switches = [switch] * len(self.members) if isinstance(switch, bool) else switch
        self._set_lengths(mbs, t, True, self.members)
        for m, length, switch in zip(self.members, self._length.tolist(), switches):
            active = length > m["set"][0] * (1.0 - 1e-12)      # taut at its unstretched length: on
            if switch and active != m["active"] and m["kind"] == "sling":
                # statics: a sling goes off where the geometry found leaves it slack; a hoist stays on (its block
                # hangs on it: off, the block would have no support; a hook at its unstretched length was reported
                # slack and its statics failed)
                mbs.SetObjectParameter(m["obj"], "activeConnector", active)
                m["active"] = active

    def _set_lengths(self, mbs, t, static, members):
        """Each of ``members``: a hoist's L0(t) (at t = 0 in the statics), its stiffness and rate; a member whose length
        the statics' take-up changed gets its own back."""
        for m in members:
            sched = m["schedule"]
            if sched is not None or m["set"][0] != m["l0"]:
                ref = float(sched(0.0 if static else t)) if sched is not None else m["l0"]
                if not ref > 0:
                    raise SimulationError(f"hook {m['name']!r}: hoist length {ref:.4g} m at t={t:.4g} s")
                rate = 0.0 if static or sched is None else float(sched.rate(t))
                if (ref, rate) != m["set"]:
                    mbs.SetObjectParameter(m["obj"], "referenceLength", ref)
                    mbs.SetObjectParameter(m["obj"], "stiffness", m["scale"] / ref)
                    mbs.SetObjectParameter(m["obj"], "velocityOffset", rate)
                    m["set"] = (ref, rate)

    def taut(self, asm) -> list:
        """Per member, whether it is stretched beyond its unstretched length now (in a run: carries load)."""
        _jit.wire_lengths(asm.coordinates(), self._q_start, self._q_ref, self._local, self._pos, self._length)
        return [length > m["set"][0] * (1.0 - 1e-12) for m, length in zip(self.members, self._length.tolist())]

    def forces(self, asm) -> np.ndarray:
        """Tension of each member (hoists: n x the rope's, the hook load), N: the spring-damper law at the current
        coordinates and velocities."""
        out = np.zeros(len(self.members))
        if not self.members:
            return out
        sd = asm.mbs.systemData
        q = sd.GetODE2Coordinates()
        _jit.wire_lengths(q, self._q_start, self._q_ref, self._local, self._pos, self._length)
        for i, (m, length) in enumerate(zip(self.members, self._length.tolist())):
            ref, offset = m["set"]
            # taut: the run's law (dL > 0) or the statics' switch
            on = m["active"] and (asm.static or length > ref)
            self._law[i] = (m["scale"], m["damping"], ref, offset, 1.0 if on else 0.0)
        _jit.wire_tensions(q, sd.GetODE2Coordinates_t(), self._q_start, self._q_ref,
                           self._local, self._pos, self._vel, self._law, out)
        return out

    def names(self):
        return {"hook_names": tuple(self.members[i]["name"] for i in self._hoists),
                "sling_names": tuple(self.members[i]["name"] for i in self._slings)}

    def channel_shapes(self):
        nh, ns = len(self._hoists), len(self._slings)
        return {"hook_load": (nh,), "hoist_length": (nh,), "hoist_speed": (nh,), "sling_tension": (ns,)}

    def record(self, asm):
        f = self.forces(asm)
        return {"hook_load": f[self._hoists], "sling_tension": f[self._slings],
                "hoist_length": np.array([self.members[i]["set"][0] for i in self._hoists]),
                "hoist_speed": np.array([self.members[i]["set"][1] for i in self._hoists])}

    def problems(self, asm, t):
        out = []
        now = self.taut(asm) if self._slings and not asm.static else None
        for i in self._slings:
            m = self.members[i]
            taut = now[i] if now is not None else m["active"]
            m["was_taut"] = m.get("was_taut", False) or taut
            if not taut and m["was_taut"] and m["name"] not in self._warned:   # slack after it carried load
                self._warned.add(m["name"])
                out.append(f"sling {m['name']!r} went slack at t={t:.4g} s")
        return out

    def periods(self, asm) -> dict:
        """The axial ('bounce') periods of the lift, for the time-step check: each hook block with what hangs from it on
        its hoist (n EA / L0), each object on its slings (their stiffness added: nearly vertical slings), s."""
        s = asm.scenario
        masses = {o.name: o.mass for o in s.objects}
        out = {}
        for h in s.hooks:
            m = h.mass + sum(masses[o] for o in hung_from(s, h))
            out[f"hook {h.name!r} on its hoist"] = 2 * math.pi * math.sqrt(m / (h.stiffness_scale / h.length))
        k: dict = {}
        for sl in s.slings:
            k[sl.object] = k.get(sl.object, 0.0) + sl.stiffness_scale / sl.length
        for name, kk in k.items():
            out[f"object {name!r} on its slings"] = 2 * math.pi * math.sqrt(masses[name] / kk)
        return out

    def static_problems(self, asm, *, failed):
        """At the equilibrium: each object hanging from its slings with its centre of gravity outside the polygon of
        its lift points (seen from above), with the tilt it takes."""
        if failed:
            return [f"hook {self.members[i]['name']!r} is slack" for i in self._hoists if not self.members[i]["active"]]
        out = []
        _jit.wire_lengths(asm.coordinates(), self._q_start, self._q_ref, self._local, self._pos, self._length)
        for i in self._hoists:
            m = self.members[i]
            if self._length[i] < m["set"][0]:
                out.append(f"hook {m['name']!r}: its hoist is compressed at the equilibrium ({self._length[i]:.6g} m "
                           f"against its length {m['set'][0]:.6g} m): the statics found no hanging equilibrium")
        objects = {o.name: o for o in asm.scenario.objects}
        points = {}
        for sl in asm.scenario.slings:
            points.setdefault(sl.object, []).append(sl.point)
        for name, pts in points.items():
            o = objects[name]
            if len(pts) < 3 or _inside(np.array(pts)[:, :2], np.array(o.cog[:2])):
                continue
            _, R = asm.pose(asm.body_index(name))
            tilt = math.degrees(math.acos(max(-1.0, min(1.0, float(R[2, 2])))))
            out.append(f"object {name!r}: its centre of gravity {tuple(round(x, 3) for x in o.cog[:2])} lies outside "
                       f"the polygon of its lift points; it hangs tilted by {tilt:.2f} deg")
        return out


def _inside(poly, p) -> bool:
    """Whether p lies inside the convex hull of the points ``poly`` (n, 2) (on the edge counts as inside)."""
    c = poly.mean(axis=0)
    order = np.argsort(np.arctan2(poly[:, 1] - c[1], poly[:, 0] - c[0]))
    ring = poly[order]
    sign = 0.0
    for a, b in zip(ring, np.roll(ring, -1, axis=0)):
        cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        if abs(cross) < 1e-12:
            continue
        if sign == 0.0:
            sign = math.copysign(1.0, cross)
        elif cross * sign < 0:
            return False
    return True
