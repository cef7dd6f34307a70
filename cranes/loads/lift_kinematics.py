"""What a lift engineer watches that no force carries (issue 23): the boom tips and the landing speed. A load
provider with outputs only (no items, nothing per step).

Channels:

- ``tip_position`` (n_hooks, 3): the global position of the tip each hook hangs from, m;
- ``tip_velocity`` (n_hooks, 3): its velocity, m/s;
- ``relative_velocity`` (n_contacts,): per contact (object and surface, as ``clearance``), the vertical velocity
  of the object's lowest outline point relative to the surface point beneath it (the surface's own motion
  taken off: a barge's deck heaving and rolling), m/s; negative while the object approaches the surface. At
  set-down this is the landing speed; at lift-off the speed it leaves with.
"""
from __future__ import annotations

import numpy as np

from . import _contact_jit as _cjit
from . import _coupling_jit as _jit
from ..engine.load import Load
from ..scenario.lifting import surface_level

__all__ = ["LiftKinematics"]


class LiftKinematics(Load):
    """Records the tips' motions and the objects' speeds relative to their surfaces (see the module docstring)."""

    def __init__(self):
        self.tips, self.pairs = [], []

    def add(self, asm):
        s = asm.scenario
        for h in s.hooks:
            member = s.barge(h.barge).member(h.member)
            self.tips.append((asm.body_index(f"{h.barge}.{h.member}"), (0.5 * member.length, 0.0, 0.0)))
        objects = {o.name: o for o in s.objects}
        surfaces = {x.name: x for x in s.surfaces}
        barges = {b.name: b for b in s.barges}
        for c in s.contacts:
            o, surf = objects[c.object], surfaces[c.surface]
            level = surf.level if surf.level is not None else barges[surf.barge].hull.depth
            self.pairs.append(dict(body=asm.body_index(o.name), outline=o.points() - np.array(o.cog),
                                   barge=None if surf.kind != "deck" else asm.barge_index(surf.barge),
                                   level=level if surf.kind == "deck" else surface_level(surf, barges)))

    def setup(self, asm, loads):
        """The tips and the outlines as arrays for the compiled helpers (cranes.loads._coupling_jit.point_velocities,
        cranes.loads._contact_jit.gaps)."""
        n = len(self.tips)
        self._tips = (np.array([asm.q_start[b] for b, _ in self.tips], dtype=np.int64),
                      np.array([asm.q_ref[b] for b, _ in self.tips], dtype=float).reshape(n, 7),
                      np.array([r for _, r in self.tips], dtype=float).reshape(n, 3))
        pts = [(pair, o) for pair in self.pairs for o in pair["outline"]]
        m = len(pts)
        deck = [asm.barges[pair["barge"]] if pair["barge"] is not None else None for pair, _ in pts]
        self._outline = (
            np.array([asm.q_start[pair["body"]] for pair, _ in pts], dtype=np.int64),
            np.array([asm.q_ref[pair["body"]] for pair, _ in pts], dtype=float).reshape(m, 7),
            np.array([o for _, o in pts], dtype=float).reshape(m, 3),
            np.array([asm.q_start[d.body] if d is not None else -1 for d in deck], dtype=np.int64),
            np.array([asm.q_ref[d.body] if d is not None else np.zeros(7) for d in deck], dtype=float).reshape(m, 7),
            np.array([d.com if d is not None else np.zeros(3) for d in deck], dtype=float).reshape(m, 3),
            np.array([pair["level"] for pair, _ in pts], dtype=float),
            np.tile([-np.inf, np.inf, -np.inf, np.inf], (m, 1)))
        self._first = np.cumsum([0] + [len(pair["outline"]) for pair in self.pairs]).astype(np.int64)
        self._work = (np.zeros((m, 3)), np.zeros((m, 3)), np.zeros(m), np.zeros(m, dtype=np.bool_), np.zeros(m),
                      np.zeros((3, 3)), np.zeros((3, 3)))

    def idle(self, asm):
        return True             # outputs only

    def names(self):
        return {}

    def channel_shapes(self):
        return {"tip_position": (len(self.tips), 3), "tip_velocity": (len(self.tips), 3),
                "relative_velocity": (len(self.pairs),)}

    def record(self, asm):
        sd = asm.mbs.systemData
        q, qt = asm.coordinates(), sd.GetODE2Coordinates_t()
        n = len(self.tips)
        tip_p, tip_v = np.zeros((n, 3)), np.zeros((n, 3))
        if n:
            _jit.point_velocities(q, qt, *self._tips, tip_p, tip_v)
        rel = np.zeros(len(self.pairs))
        if self.pairs:
            # each outline point's height above its surface and its velocity along the surface's normal relative to
            # the surface's material point there (a deck: the barge's motion taken off); per contact the lowest's
            pos, under, gap, inside, vn, R, Rs = self._work
            _cjit.gaps(q, qt, *self._outline, pos, under, gap, inside, vn, R, Rs)
            for k in range(len(self.pairs)):
                a, b = self._first[k], self._first[k + 1]
                rel[k] = vn[a + int(np.argmin(gap[a:b]))]
        return {"tip_position": tip_p, "tip_velocity": tip_v, "relative_velocity": rel}
