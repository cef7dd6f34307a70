"""The quasi-static mooring coupling: each line solved once per accepted step (paper Fig. 2).

- each catenary mooring line is a ``RigidBodySpringDamper`` from a ground point to the fairlead with
  the 3x3 translational stiffness -K and an offset chosen so that its force is F0 + K (x - x0): after
  each accepted step the line is solved once at the current fairlead x0 (warm started) and the
  stiffness and offset are updated, so the line's tangent acts inside the implicit Newton iterations
  (and in the linearisation). A slack line without a usable tangent applies its (small) force as a load;
- each linear spring line is Exudyn's own ``SpringDamper`` from the anchor to the fairlead (exact
  force and Jacobian inside Newton), switched off while slack; it is solved by ``mooring.SpringLine``
  only for the recorded tensions. This halves the cost of a step of the two-crane uprighting.
"""
from __future__ import annotations

import math
import time as _time

import numpy as np
import exudyn.itemInterface as eii

import mooring

from . import sanity
from .loads import Load

__all__ = ["MooringCoupling"]


def _solve3(S, f):
    """x with S x = f for a 3x3 S (Cramer's rule); None if S is (nearly) singular or x is huge."""
    (a, b, c), (d, e, g), (h, i, j) = S.tolist()
    f0, f1, f2 = f.tolist()
    c0, c1, c2 = e * j - g * i, g * h - d * j, d * i - e * h
    det = a * c0 + b * c1 + c * c2
    scale = max(abs(a), abs(b), abs(c), abs(d), abs(e), abs(g), abs(h), abs(i), abs(j))
    if scale == 0.0 or abs(det) < 1e-12 * scale ** 3:
        return None
    x0 = (f0 * c0 + f1 * (c * i - b * j) + f2 * (b * g - c * e)) / det
    x1 = (f0 * c1 + f1 * (a * j - c * h) + f2 * (c * d - a * g)) / det
    x2 = (f0 * c2 + f1 * (b * h - a * i) + f2 * (a * e - b * d)) / det
    if max(abs(x0), abs(x1), abs(x2)) >= 1e3:
        return None
    return np.array((x0, x1, x2))


class MooringCoupling(Load):
    """Every mooring line of the scenario (module docstring).

    ``lines``: one dict per line: ``spec`` (the scenario's MooringLine), ``body`` (body index),
    ``local`` (fairlead relative to the body's centre of mass, body axes), ``p_nominal``, ``anchor``,
    ``native`` (a spring line), ``solution`` (last LineSolution), ``x0`` (its fairlead), Exudyn items.
    ``line_seconds``: wall time spent in line solves since the last :meth:`start`, s.
    """

    def __init__(self):
        self.lines: list[dict] = []
        self.line_seconds = 0.0

    # ------------------------------------------------------------------ build
    def add(self, asm):
        mbs = asm.mbs
        for ln in (x for x in asm.scenario.lines if getattr(x, "model", "quasi_static") != "dynamic"):
            info = asm.barges[asm.barge_index(ln.barge)]
            body = asm.bodies[info.body]
            local = np.array(ln.fairlead) - info.com
            p_nominal = info.origin + info.Rh @ np.array(ln.fairlead)
            entry = dict(spec=ln, body=info.body, local=local, p_nominal=p_nominal, anchor=np.array(ln.anchor),
                         solution=None, native=isinstance(ln.line, mooring.SpringLine))
            if entry["native"]:
                # tension-only: switched off while shorter than its unstretched length
                ma = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=asm.ground, localPosition=list(ln.anchor)))
                mf = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body.obj, localPosition=local.tolist()))
                entry.update(obj=mbs.AddObject(eii.ObjectConnectorSpringDamper(
                    markerNumbers=[ma, mf], referenceLength=ln.line.unstretched_length,
                    stiffness=ln.line.stiffness, damping=0.0)), active=True)
            else:
                m0 = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=asm.ground, localPosition=p_nominal.tolist()))
                m1 = mbs.AddMarker(eii.MarkerBodyRigid(bodyNumber=body.obj, localPosition=local.tolist()))
                conn = mbs.AddObject(eii.ObjectConnectorRigidBodySpringDamper(markerNumbers=[m0, m1],
                                                                              stiffness=np.zeros((6, 6)),
                                                                              damping=np.zeros((6, 6))))
                mp = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body.obj, localPosition=local.tolist()))
                load = mbs.AddLoad(eii.LoadForceVector(markerNumber=mp, loadVector=[0.0, 0.0, 0.0]))
                entry.update(obj=conn, load=load, residual_load=False, stiffness=np.zeros((6, 6)), offset=np.zeros(6))
            self.lines.append(entry)
        self._springs = any(ln["native"] for ln in self.lines)

    def _barge_lines(self, asm, barge):
        return [ln for ln in self.lines if asm.bodies[ln["body"]].barge == barge]

    def nominal_stiffness(self, asm, barge):
        """Surge, sway (N/m) and yaw (N m/rad) stiffness of the barge's lines at the nominal pose, about
        its waterplane centre in its heading frame: the lateral stiffness at the lever arm plus the
        geometric term of the pretension (sanity.horizontal_stiffness)."""
        info = asm.barges[barge]
        Rh = info.Rh
        sols = [(ln, ln["spec"].line.solve(ln["anchor"], ln["p_nominal"])) for ln in self._barge_lines(asm, barge)]
        K, _ = sanity.horizontal_stiffness((-Rh.T @ s.stiffness @ Rh, Rh.T @ s.fairlead_force,
                                            Rh.T @ (ln["p_nominal"] - info.o_nominal)) for ln, s in sols)
        return np.array([K[0, 0], K[1, 1], 0.0, 0.0, 0.0, K[2, 2]])

    def body_stiffness(self, asm, barge):
        """6x6 stiffness K = -d(load)/d(offset) of barge number ``barge``'s lines at the current pose,
        about its current waterplane centre, global axes (mooring.System.body_stiffness's convention,
        moment-arm term included); zero for a barge without lines."""
        lines = self._barge_lines(asm, barge)
        if not lines:
            return np.zeros((6, 6))
        info = asm.barges[barge]
        p, R = asm.pose(info.body)
        o = p + R @ info.o_local
        points, system_lines = {}, {}
        for k, ln in enumerate(lines):
            points[("anchor", k)] = mooring.FixedPoint(ln["anchor"])
            points[("fairlead", k)] = mooring.BodyPoint(p + R @ ln["local"] - o)
            system_lines[ln["spec"].name] = mooring.SystemLine(ln["spec"].line, ("anchor", k), ("fairlead", k))
        system = mooring.System(points=points, lines=system_lines, water_density=asm.scenario.water_density,
                                reference=o)
        return np.array(system.body_stiffness().matrix)

    # ------------------------------------------------------------------ per step
    def _fairleads(self, asm, lines):
        """(line entry, current global fairlead position) for each of ``lines``; one pose per body."""
        q = asm.mbs.systemData.GetODE2Coordinates()
        poses = {}
        for ln in lines:
            if ln["body"] not in poses:
                poses[ln["body"]] = asm.pose(ln["body"], q)
            p, R = poses[ln["body"]]
            yield ln, p + R @ ln["local"]

    def start(self, asm):
        for ln in self.lines:
            ln["solution"] = None
        self.line_seconds = 0.0

    def update(self, asm, t=0.0):
        """Solve every catenary line at its current fairlead; set the linearised force F0 + K (x - x0).

        Spring lines are Exudyn connectors: here they are only switched off while slack.
        """
        mbs = asm.mbs
        for ln, x0 in self._fairleads(asm, self.lines):
            if ln["native"]:
                d = x0 - ln["anchor"]
                active = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) > ln["spec"].line.unstretched_length
                if active != ln["active"]:
                    mbs.SetObjectParameter(ln["obj"], "activeConnector", active)
                    ln["active"] = active
                continue
            t0 = _time.perf_counter()
            sol = ln["spec"].line.solve(ln["anchor"], x0, initial=ln["solution"])
            self.line_seconds += _time.perf_counter() - t0
            ln["solution"], ln["x0"] = sol, x0
            stiffness, offset = ln["stiffness"], ln["offset"]
            np.negative(sol.stiffness, out=stiffness[:3, :3])  # the connector's stiffness S = -K
            shift = _solve3(stiffness[:3, :3], sol.fairlead_force)
            np.subtract(x0, ln["p_nominal"], out=offset[:3])
            residual = None
            if shift is not None:
                offset[:3] += shift                            # -S (x - x0 - S^-1 F0) = F0 + K (x - x0)
            else:                       # slack line: no usable tangent; apply its (small) force as a load
                residual = sol.fairlead_force
            mbs.SetObjectParameter(ln["obj"], "stiffness", stiffness)
            mbs.SetObjectParameter(ln["obj"], "offset", offset)
            if residual is not None or ln["residual_load"]:
                mbs.SetLoadParameter(ln["load"], "loadVector",
                                     (residual if residual is not None else np.zeros(3)).tolist())
                ln["residual_load"] = residual is not None

    def refresh(self, asm):
        """Solutions of the spring lines at the current fairleads (for records; their force is Exudyn's)."""
        if not self._springs:
            return
        t0 = _time.perf_counter()
        for ln, x0 in self._fairleads(asm, [ln for ln in self.lines if ln["native"]]):
            ln["solution"], ln["x0"] = ln["spec"].line.solve(ln["anchor"], x0), x0
        self.line_seconds += _time.perf_counter() - t0

    # ------------------------------------------------------------------ outputs
    def names(self):
        return {"line_names": tuple(ln["spec"].name for ln in self.lines)}

    def channel_shapes(self):
        n = len(self.lines)
        return {"fairlead_tension": (n,), "anchor_tension": (n,), "fairlead_position": (n, 3)}

    def record(self, asm):
        sols = [ln["solution"] for ln in self.lines]
        return {"fairlead_tension": [s.fairlead_tension for s in sols],
                "anchor_tension": [s.anchor_tension for s in sols],
                "fairlead_position": [ln["x0"] for ln in self.lines]}

    def shapes(self, asm):
        return {"line_shapes": [np.array(ln["solution"].nodes) for ln in self.lines]}

    def summary(self):
        return {"line_solve_seconds": self.line_seconds}

    def static_problems(self, asm, *, failed):
        out = self._restoring_problems(asm, failed=failed)
        return out if failed else out + self._anchor_problems()

    def _restoring_problems(self, asm, *, failed=False):
        """Horizontal restoring of each barge's lines at their last solutions (see sanity.restoring_problems)."""
        out = []
        for bi, (barge, info) in enumerate(zip(asm.scenario.barges, asm.barges)):
            Rh = info.Rh
            p, R = asm.pose(info.body)
            o = p + R @ info.o_local
            lines = self._barge_lines(asm, bi)
            sols = [(ln, ln["solution"]) for ln in lines if ln["solution"] is not None]
            K, F = sanity.horizontal_stiffness((-Rh.T @ s.stiffness @ Rh, Rh.T @ s.fairlead_force, Rh.T @ (ln["x0"] - o))
                                               for ln, s in sols)
            out += sanity.restoring_problems(barge.name, K, F, len(lines),
                                             sum(1 for _, s in sols if s.fairlead_tension > 0.0),
                                             span=barge.hull.length, failed=failed)
        return out

    def _anchor_problems(self):
        out = []
        for ln in self.lines:
            seabed = getattr(ln["spec"].line, "seabed", False)
            if seabed is False:                                # a spring line: no seabed to lie on
                continue
            nodes = getattr(ln["solution"], "nodes", None)
            out += sanity.anchor_problems(ln["spec"].name, float(ln["anchor"][2]), None if seabed is None else
                                          seabed.depth, None if nodes is None else float(np.min(nodes[:, 2])))
        return out
