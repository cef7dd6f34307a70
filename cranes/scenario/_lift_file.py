"""The lift's tables of a scenario file (issue 23): ``[[objects]]``, ``[[hooks]]``, ``[[slings]]``,
``[[surfaces]]``, ``[[contacts]]`` and a barge's ``[barges.slewing]`` (format: ``docs/scenario_format.md``).

Each entry's keys are checked here (unknown, missing, wrong type: every problem at once, with its path);
the values' own checks and the cross-references (a sling's hook, a contact's surface, slings that cannot
reach, objects inside a hull) are the values' (:mod:`cranes.scenario.lifting`), reported at the entry.
"""
from __future__ import annotations

import math
from pathlib import Path

from ._checks import _attempt
from .lifting import Box, Contact, Cylinder, Hinge, Hook, LiftObject, Sling, Slewing, Surface, Winch
from .mesh_shape import Mesh, read_obj

__all__ = ["LIFT_TABLES", "read_lift", "read_slewing"]

LIFT_TABLES = ("objects", "hooks", "slings", "surfaces", "contacts")


def _mesh(c, t, path, base: Path):
    """``{ type = "mesh", vertices = [[x, y, z], ...], faces = [[i, j, k], ...] }`` (0-based indices) or
    ``{ type = "mesh", file = "name.obj" }`` (Wavefront OBJ, relative to the scenario file)."""
    if not c.keys(t, path, ("type", "vertices", "faces", "file")):
        return None
    if "file" in t:
        if "vertices" in t or "faces" in t:
            return c.add(path, "give file, or vertices and faces, not both", sorted(t))
        f = c.string(t, "file", path)
        if f is None:
            return None
        full = base / f
        if not full.is_file():
            return c.add(f"{path}.file", f"file not found (looked for {str(full)!r})", f)
        return _attempt(c, f"{path}.file", lambda: read_obj(full))
    missing = [k for k in ("vertices", "faces") if k not in t]
    if missing:
        return c.add(f"{path}.{missing[0]}", "is required (or give file = an OBJ file)")
    return _attempt(c, path, lambda: Mesh(t["vertices"], t["faces"]))


def _shape(c, t, path, base: Path):
    if not isinstance(t, dict):
        return c.add(path, "must be a table { type = \"box\", ... }, { type = \"cylinder\", ... } or "
                           "{ type = \"mesh\", ... }", t)
    kind = t.get("type")
    if kind == "box":
        if not c.keys(t, path, ("type", "length", "breadth", "height"), ("type", "length", "breadth", "height")):
            return None
        v = [c.number(t, k, path, positive=True) for k in ("length", "breadth", "height")]
        return None if None in v else _attempt(c, path, lambda: Box(*v))
    if kind == "cylinder":
        if not c.keys(t, path, ("type", "radius", "length"), ("type", "radius", "length")):
            return None
        v = [c.number(t, k, path, positive=True) for k in ("radius", "length")]
        return None if None in v else _attempt(c, path, lambda: Cylinder(*v))
    if kind == "mesh":
        return _mesh(c, t, path, base)
    return c.add(f"{path}.type", "must be \"box\", \"cylinder\" or \"mesh\"", kind)


def _rotation(c, t, path):
    keys = [k for k in ("rotation", "rotation_deg") if k in t]
    if not keys:
        return (0.0, 0.0, 0.0)
    if len(keys) > 1:
        return c.add(f"{path}.rotation_deg", "give only one of rotation (rad), rotation_deg (deg)", t["rotation_deg"])
    v = c.vector(t, keys[0], path, 3)
    return None if v is None else tuple(math.radians(x) for x in v) if keys[0].endswith("_deg") else v


def _object(c, t, path, base: Path):
    if not c.keys(t, path, ("name", "mass", "position", "rotation", "rotation_deg", "cog", "radii_of_gyration",
                            "inertia", "shape", "hinge"), ("name", "mass", "position")):
        return None
    name = c.string(t, "name", path)
    mass = c.number(t, "mass", path, positive=True)
    position = c.vector(t, "position", path, 3)
    rotation = _rotation(c, t, path)
    cog = c.vector(t, "cog", path, 3, default=(0.0, 0.0, 0.0))
    radii = c.vector(t, "radii_of_gyration", path, 3, default=None, positive=True)
    inertia = t.get("inertia")
    if inertia is not None and not (isinstance(inertia, list) and len(inertia) == 3 and all(
            isinstance(r, list) and len(r) == 3 and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                        for x in r) for r in inertia)):
        inertia = c.add(f"{path}.inertia", "must be a 3x3 list of numbers (kg m^2)", inertia)
        return None
    shape = _shape(c, t["shape"], f"{path}.shape", base) if "shape" in t else None
    hinge = None
    if "hinge" in t:
        h, hp = t["hinge"], f"{path}.hinge"
        if c.keys(h, hp, ("point", "axis"), ("point", "axis")):
            pt, ax = c.vector(h, "point", hp, 3), c.vector(h, "axis", hp, 3)
            hinge = None if None in (pt, ax) else _attempt(c, hp, lambda: Hinge(pt, ax))
        if hinge is None:
            return None
    if None in (name, mass, position, rotation, cog) or ("shape" in t and shape is None):
        return None
    return _attempt(c, path, lambda: LiftObject(name, mass, position, rotation, cog, radii, inertia, shape, hinge))


def _winch(c, t, path):
    if not c.keys(t, path, ("schedule", "target", "start", "max_speed", "max_acceleration")):
        return None
    sched = c.schedule(t, path, "schedule", default=None)
    if "schedule_deg" in t:
        return c.add(f"{path}.schedule_deg", "a hoist length is in m, not degrees", t["schedule_deg"])
    target = c.number(t, "target", path, default=None, positive=True)
    start = c.number(t, "start", path, default=0.0, nonnegative=True)
    vmax = c.number(t, "max_speed", path, default=math.inf, positive=True, allow_inf=True, unit="m/s")
    amax = c.number(t, "max_acceleration", path, default=math.inf, positive=True, allow_inf=True, unit="m/s^2")
    if None in (start, vmax, amax):
        return None
    return _attempt(c, path, lambda: Winch(sched, target, start, vmax, amax))


def _hook(c, t, path):
    if not c.keys(t, path, ("name", "barge", "member", "mass", "length", "wire_ea", "falls", "damping", "winch"),
                  ("name", "barge", "member", "mass", "length", "wire_ea")):
        return None
    name, barge, member = (c.string(t, k, path) for k in ("name", "barge", "member"))
    mass = c.number(t, "mass", path, positive=True)
    length = c.number(t, "length", path, positive=True, unit="m")
    ea = c.number(t, "wire_ea", path, positive=True, unit="N")
    falls = c.integer(t, "falls", path, default=1, positive=True)
    damping = c.number(t, "damping", path, default=0.0, nonnegative=True)
    winch = _winch(c, t["winch"], f"{path}.winch") if "winch" in t else None
    if None in (name, barge, member, mass, length, ea, falls, damping) or ("winch" in t and winch is None):
        return None
    return _attempt(c, path, lambda: Hook(name, barge, member, mass, length, ea, falls, damping, winch))


def _sling(c, t, path):
    if not c.keys(t, path, ("name", "object", "point", "length", "ea", "hook", "top_object", "top_point", "damping",
                            "parts"), ("name", "object", "point", "length", "ea")):
        return None
    name, obj = c.string(t, "name", path), c.string(t, "object", path)
    point = c.vector(t, "point", path, 3)
    length = c.number(t, "length", path, positive=True, unit="m")
    ea = c.number(t, "ea", path, positive=True, unit="N")
    hook = c.string(t, "hook", path, default=None)
    top = c.string(t, "top_object", path, default=None)
    top_point = c.vector(t, "top_point", path, 3, default=None)
    damping = c.number(t, "damping", path, default=0.0, nonnegative=True)
    parts = c.integer(t, "parts", path, default=1, positive=True)
    if None in (name, obj, point, length, ea, damping, parts):
        return None
    return _attempt(c, path, lambda: Sling(name, obj, point, length, ea, hook, top, top_point, damping, parts))


def _surface(c, t, path):
    if not c.keys(t, path, ("name", "kind", "level", "barge", "extent"), ("name", "kind")):
        return None
    name, kind = c.string(t, "name", path), c.string(t, "kind", path, choices=("deck", "platform", "seabed"))
    level = c.number(t, "level", path, default=None)
    barge = c.string(t, "barge", path, default=None)
    extent = c.vector(t, "extent", path, 4, default=None)
    if None in (name, kind) or ("level" in t and level is None) or ("extent" in t and extent is None):
        return None
    return _attempt(c, path, lambda: Surface(name, kind, level, barge, extent))


def _contact(c, t, path):
    if not c.keys(t, path, ("object", "surface", "stiffness", "damping", "friction", "points"),
                  ("object", "surface", "stiffness")):
        return None
    obj, surf = c.string(t, "object", path), c.string(t, "surface", path)
    k = c.number(t, "stiffness", path, positive=True, unit="N/m")
    d = c.number(t, "damping", path, default=0.0, nonnegative=True, unit="N s/m")
    mu = c.number(t, "friction", path, default=0.0, nonnegative=True)
    points = t.get("points")
    if points is not None:
        if not isinstance(points, list) or not points:
            return c.add(f"{path}.points", "must be a non-empty list of [x, y, z] points (object frame, m)", points)
        points = [c.vector({"p": p}, "p", f"{path}.points[{i}]", 3) for i, p in enumerate(points)]
        if None in points:
            return None
    if None in (obj, surf, k, d, mu):
        return None
    return _attempt(c, path, lambda: Contact(obj, surf, k, d, mu, None if points is None else tuple(points)))


_READERS = {"hooks": _hook, "slings": _sling, "surfaces": _surface, "contacts": _contact}


def read_lift(c, doc, base=Path(".")) -> tuple:
    """(the lift's values by table, [(name key, name) for the unique-name check]) of a parsed scenario file
    (``base``: its folder, from which a mesh file's name is read)."""
    out, names = {}, []
    for key in LIFT_TABLES:
        items = []
        for p, t in c.tables(doc, key):
            if key != "contacts":
                names.append((f"{p}.name", t.get("name") if isinstance(t.get("name"), str) else None))
            v = _object(c, t, p, base) if key == "objects" else _READERS[key](c, t, p)
            if v is not None:
                items.append(v)
        out[key] = tuple(items)
    return out, names


def read_slewing(c, t, path):
    """A ``[barges.slewing]`` table -> Slewing (None with problems)."""
    if not c.keys(t, path, ("pedestal", "mass", "angle", "angle_deg", "target", "target_deg", "start_angle",
                            "start_angle_deg", "start", "max_speed", "max_speed_deg", "max_acceleration",
                            "max_acceleration_deg"), ("pedestal", "mass")):
        return None
    ped = c.vector(t, "pedestal", path, 3)
    mass = c.number(t, "mass", path, positive=True)
    angle = c.schedule(t, path, "angle", default=None, angle=True)
    target = c.angle(t, path, "target", required=False) if any(k in t for k in ("target", "target_deg")) else None
    start_angle = c.angle(t, path, "start_angle", required=False)
    start = c.number(t, "start", path, default=0.0, nonnegative=True)
    limits = []
    for name in ("max_speed", "max_acceleration"):
        if name in t or f"{name}_deg" in t:
            v = c.angle(t, path, name, required=False)
            limits.append(v if v is None or v > 0 else c.add(f"{path}.{name}", "must be positive", v))
        else:
            limits.append(math.inf)
    if None in (ped, mass, start_angle, start) or None in limits:
        return None
    return _attempt(c, path, lambda: Slewing(ped, mass, angle, start_angle, target, start, *limits))
