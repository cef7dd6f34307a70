"""Plain-data description of a lift (issue 23): lifted objects, hooks on hoist wires with winches, slings,
contact with surfaces, and slewing crane houses. Frozen dataclasses, SI units, angles in rad.

Frames: an object's own frame has its origin where the user puts it (e.g. the bottom centre of a module):
``position`` is that origin's initial global position and ``rotation`` its initial roll, pitch, yaw
(R = Rz(yaw) Ry(pitch) Rx(roll)); ``cog``, lift points and contact points are given in that frame.
A box spans x in [-length/2, length/2], y in [-breadth/2, breadth/2], z in [0, height] of it; a
cylinder has its axis along the frame's z, from 0 to ``length``; a mesh
(:class:`cranes.scenario.mesh_shape.Mesh`) has its vertices in that frame.

The paper's flare tower (:class:`cranes.scenario.values.Tower`) is the object hinged to ground of the
first release and keeps its own table and meaning; an object here may also be hinged (``hinge``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import CraneInputError, check_number, check_vector
from .mesh_shape import Mesh
from .profile import Move, schedule_limits_problem
from .schedule import Schedule

__all__ = ["Box", "Cylinder", "Mesh", "Hinge", "LiftObject", "Winch", "Hook", "Sling", "Surface", "Contact", "Slewing",
           "SURFACE_KINDS", "hung_from", "lift_problems", "member_tip", "object_point", "surface_level"]

SURFACE_KINDS = ("deck", "platform", "seabed")


@dataclass(frozen=True)
class Box:
    """A box shape: ``length`` (x), ``breadth`` (y), ``height`` (z), m, bottom face at the frame's z = 0."""

    length: float
    breadth: float
    height: float

    def __post_init__(self):
        for n in ("length", "breadth", "height"):
            object.__setattr__(self, n, check_number(f"box.{n}", getattr(self, n), positive=True))

    def corners(self) -> np.ndarray:
        """(8, 3) corners, bottom four first."""
        a, b, h = 0.5 * self.length, 0.5 * self.breadth, self.height
        bottom = [(-a, -b, 0.0), (a, -b, 0.0), (a, b, 0.0), (-a, b, 0.0)]
        return np.array(bottom + [(x, y, h) for x, y, _ in bottom])

    def bottom_points(self) -> np.ndarray:
        return self.corners()[:4]

    def projected_areas(self) -> tuple:
        """Areas seen along the frame's x, y, z, m^2."""
        return (self.breadth * self.height, self.length * self.height, self.length * self.breadth)


@dataclass(frozen=True)
class Cylinder:
    """A cylinder: ``radius``, ``length`` along the frame's z from 0, m."""

    radius: float
    length: float

    def __post_init__(self):
        for n in ("radius", "length"):
            object.__setattr__(self, n, check_number(f"cylinder.{n}", getattr(self, n), positive=True))

    def corners(self) -> np.ndarray:
        """(16, 3) points on the two rims (8 each), bottom rim first."""
        a = np.arange(8) * math.pi / 4
        rim = np.column_stack([self.radius * np.cos(a), self.radius * np.sin(a), np.zeros(8)])
        top = rim + np.array([0.0, 0.0, self.length])
        return np.vstack([rim, top])

    def bottom_points(self) -> np.ndarray:
        return self.corners()[:8:2]

    def projected_areas(self) -> tuple:
        d = 2.0 * self.radius
        return (d * self.length, d * self.length, math.pi * self.radius ** 2)


@dataclass(frozen=True)
class Hinge:
    """A revolute joint to ground at ``point`` (global, m) about ``axis`` (global, normalised here)."""

    point: tuple
    axis: tuple

    def __post_init__(self):
        object.__setattr__(self, "point", check_vector("hinge.point", self.point))
        axis = np.array(check_vector("hinge.axis", self.axis))
        n = float(np.linalg.norm(axis))
        if not n > 0:
            raise CraneInputError(f"hinge.axis must not be zero, got {self.axis!r}")
        object.__setattr__(self, "axis", tuple(float(x) for x in axis / n))


def _inertia_tensor(name, mass, radii, inertia):
    if (radii is None) == (inertia is None):
        raise CraneInputError(f"object {name!r}: give radii_of_gyration or inertia (a 3x3 tensor), exactly one, "
                              f"got radii_of_gyration={radii!r}, inertia={inertia!r}")
    if radii is not None:
        r = check_vector(f"{name}.radii_of_gyration", radii)
        if any(x <= 0 for x in r):
            raise CraneInputError(f"{name}.radii_of_gyration must be positive, got {radii!r}")
        return tuple(tuple(row) for row in np.diag(mass * np.array(r) ** 2))
    try:
        J = np.array(inertia, dtype=float)
    except (TypeError, ValueError):
        raise CraneInputError(f"{name}.inertia must be a 3x3 tensor of numbers, got {inertia!r}") from None
    if J.shape != (3, 3) or not np.all(np.isfinite(J)):
        raise CraneInputError(f"{name}.inertia must be a finite 3x3 tensor, got {inertia!r}")
    if not np.allclose(J, J.T, rtol=1e-9, atol=1e-9 * float(np.max(np.abs(J)))):
        raise CraneInputError(f"{name}.inertia must be symmetric, got {inertia!r}")
    ev = np.linalg.eigvalsh(J)
    tol = 1e-9 * float(ev.max())
    if ev.min() <= 0 or any(ev[i] > ev[(i + 1) % 3] + ev[(i + 2) % 3] + tol for i in range(3)):
        raise CraneInputError(f"{name}.inertia is not a physical inertia tensor (principal moments {ev.tolist()!r} "
                              f"must be positive and satisfy the triangle inequality)")
    return tuple(tuple(float(x) for x in row) for row in J)


@dataclass(frozen=True)
class LiftObject:
    """A rigid lifted object (a module, a beam, a spreader bar).

    Parameters
    ----------
    name : str
    mass : float
        kg.
    position : (3,) float
        Initial global position of the object's frame origin, m.
    rotation : (3,) float
        Initial roll, pitch, yaw of its frame, rad.
    cog : (3,) float
        Centre of gravity in the object's frame, m.
    radii_of_gyration : (3,) float, or inertia : 3x3
        About the centre of gravity, the object's axes: radii (m) or the tensor (kg m^2); exactly one.
    shape : Box, Cylinder or Mesh, optional
        For drawing, the wind area, the default contact points (its bottom corners), clearances and the default
        inertia (a uniform solid of the shape about its centroid).
    hinge : Hinge, optional
        Hinged to ground (as the paper's tower); default free.
    """

    name: str
    mass: float
    position: tuple
    rotation: tuple = (0.0, 0.0, 0.0)
    cog: tuple = (0.0, 0.0, 0.0)
    radii_of_gyration: tuple | None = None
    inertia: tuple | None = None
    shape: object = None
    hinge: Hinge | None = None
    _tensor: tuple = field(init=False, repr=False, compare=False, default=())

    def __post_init__(self):
        object.__setattr__(self, "mass", check_number(f"{self.name}.mass", self.mass, positive=True))
        for n in ("position", "rotation", "cog"):
            object.__setattr__(self, n, check_vector(f"{self.name}.{n}", getattr(self, n)))
        if self.shape is not None and not isinstance(self.shape, (Box, Cylinder, Mesh)):
            raise CraneInputError(f"{self.name}.shape must be a Box, a Cylinder or a Mesh, got {self.shape!r}")
        if self.hinge is not None and not isinstance(self.hinge, Hinge):
            raise CraneInputError(f"{self.name}.hinge must be a Hinge, got {self.hinge!r}")
        radii, inertia = self.radii_of_gyration, self.inertia
        if radii is None and inertia is None and isinstance(self.shape, Mesh):
            inertia = self.mass * self.shape.unit_inertia()     # the default: a uniform solid (its full tensor)
        elif radii is None and inertia is None and self.shape is not None:
            radii = _shape_radii(self.shape)            # the default: a uniform solid of the shape
        # the tensor is derived (a copy with another mass or shape derives its own), the inputs are kept as given
        object.__setattr__(self, "_tensor", _inertia_tensor(self.name, self.mass, radii, inertia))
        if self.radii_of_gyration is not None:
            object.__setattr__(self, "radii_of_gyration", check_vector(f"{self.name}.radii", self.radii_of_gyration))
        if self.inertia is not None:
            object.__setattr__(self, "inertia", self._tensor)

    @property
    def inertia_tensor(self) -> np.ndarray:
        """3x3 about the centre of gravity, object axes, kg m^2 (from the radii, the tensor given, or the shape)."""
        return np.array(self._tensor, dtype=float)

    def rotation_matrix(self) -> np.ndarray:
        r, p, y = self.rotation
        cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
        Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1.0]])
        Ry = np.array([[cp, 0, sp], [0, 1.0, 0], [-sp, 0, cp]])
        Rx = np.array([[1.0, 0, 0], [0, cr, -sr], [0, sr, cr]])
        return Rz @ Ry @ Rx

    def points(self) -> np.ndarray:
        """Its shape's outline points in its frame (for clearances and drawing); the centre of gravity if none."""
        return self.shape.corners() if self.shape is not None else np.array([self.cog])


def _shape_radii(shape):
    """Radii of gyration of a uniform solid of the box or cylinder about its centroid (the default when none are
    given; a mesh gives its full tensor, :meth:`Mesh.unit_inertia`)."""
    if isinstance(shape, Box):
        a, b, h = shape.length, shape.breadth, shape.height
        return (math.sqrt((b * b + h * h) / 12), math.sqrt((a * a + h * h) / 12), math.sqrt((a * a + b * b) / 12))
    r, h = shape.radius, shape.length
    t = math.sqrt((3 * r * r + h * h) / 12)
    return (t, t, r / math.sqrt(2))


@dataclass(frozen=True)
class Winch:
    """How a hoist's length (tip to block, per fall, unstretched) changes: a ``schedule`` of the length (m over s),
    or a ``target`` length reached from the initial one starting at ``start`` (s) within the limits. With a
    schedule the limits are checked (an impossible schedule is an error)."""

    schedule: Schedule | None = None
    target: float | None = None
    start: float = 0.0
    max_speed: float = math.inf
    max_acceleration: float = math.inf

    def __post_init__(self):
        if (self.schedule is None) == (self.target is None):
            raise CraneInputError(f"a winch needs a schedule or a target, exactly one, got schedule={self.schedule!r}, "
                                  f"target={self.target!r}")
        check_number("winch.start", self.start, nonnegative=True)
        for n in ("max_speed", "max_acceleration"):
            v = getattr(self, n)
            if not (isinstance(v, (int, float)) and v > 0):
                raise CraneInputError(f"winch.{n} must be positive, got {v!r}")
        if self.target is not None:
            check_number("winch.target", self.target, positive=True)
            if math.isinf(self.max_speed) or math.isinf(self.max_acceleration):
                raise CraneInputError(f"a winch target needs max_speed and max_acceleration, got "
                                      f"max_speed={self.max_speed!r}, max_acceleration={self.max_acceleration!r}")

    def length(self, initial: float, what: str):
        """The length over time (a Schedule or a :class:`Move`) for a hoist of ``initial`` length."""
        if self.schedule is not None:
            problem = schedule_limits_problem(what, self.schedule, self.max_speed, self.max_acceleration, "m")
            if problem:
                raise CraneInputError(problem)
            return self.schedule
        return Move(initial, self.target, self.start, self.max_speed, self.max_acceleration)


@dataclass(frozen=True)
class Hook:
    """A hook block hanging from a crane member's tip on a hoist wire reeved over ``falls`` parts of line.

    The block sees the stiffness falls x EA / length (length per fall; the fixed parts of the reeving
    are left out) and the hook load is falls x the rope tension. ``length``: initial unstretched length
    from the tip sheave to the block, m; ``winch``: how it changes (default constant).
    """

    name: str
    barge: str
    member: str
    mass: float
    length: float
    wire_ea: float
    falls: int = 1
    damping: float = 0.0
    winch: Winch | None = None

    def __post_init__(self):
        object.__setattr__(self, "mass", check_number(f"{self.name}.mass", self.mass, positive=True))
        object.__setattr__(self, "length", check_number(f"{self.name}.length", self.length, positive=True))
        object.__setattr__(self, "wire_ea", check_number(f"{self.name}.wire_ea", self.wire_ea, positive=True))
        object.__setattr__(self, "damping", check_number(f"{self.name}.damping", self.damping, nonnegative=True))
        if isinstance(self.falls, bool) or not isinstance(self.falls, int) or self.falls < 1:
            raise CraneInputError(f"{self.name}.falls must be a whole number >= 1, got {self.falls!r}")
        if self.winch is not None and not isinstance(self.winch, Winch):
            raise CraneInputError(f"{self.name}.winch must be a Winch, got {self.winch!r}")

    @property
    def stiffness_scale(self) -> float:
        """falls x EA: the block's spring is this over the length per fall, N."""
        return self.falls * self.wire_ea

    def length_schedule(self):
        """Unstretched length per fall over time (Schedule or Move)."""
        if self.winch is None:
            return Schedule.constant(self.length)
        return self.winch.length(self.length, f"hook {self.name!r} winch")


@dataclass(frozen=True)
class Sling:
    """A tension-only sling (or a grommet of ``parts`` = 2) from a hook, or from a point of an object (a
    spreader bar), to a lift point of an object.

    ``hook``: the hook's name, or None with ``top_object`` and ``top_point`` (object frame, m);
    ``object``, ``point``: the lower end; ``length``: unstretched, m; ``ea``: N (per part);
    ``damping``: N s/m.
    """

    name: str
    object: str
    point: tuple
    length: float
    ea: float
    hook: str | None = None
    top_object: str | None = None
    top_point: tuple | None = None
    damping: float = 0.0
    parts: int = 1

    def __post_init__(self):
        object.__setattr__(self, "point", check_vector(f"{self.name}.point", self.point))
        object.__setattr__(self, "length", check_number(f"{self.name}.length", self.length, positive=True))
        object.__setattr__(self, "ea", check_number(f"{self.name}.ea", self.ea, positive=True))
        object.__setattr__(self, "damping", check_number(f"{self.name}.damping", self.damping, nonnegative=True))
        if (self.hook is None) == (self.top_object is None):
            raise CraneInputError(f"sling {self.name!r} hangs from a hook or from an object's point, exactly one; "
                                  f"got hook={self.hook!r}, top_object={self.top_object!r}")
        if self.top_object is not None:
            if self.top_point is None:
                raise CraneInputError(f"sling {self.name!r}: top_object={self.top_object!r} needs top_point")
            object.__setattr__(self, "top_point", check_vector(f"{self.name}.top_point", self.top_point))
            if self.top_object == self.object:
                raise CraneInputError(f"sling {self.name!r} joins object {self.object!r} to itself")
        if isinstance(self.parts, bool) or self.parts not in (1, 2):
            raise CraneInputError(f"{self.name}.parts must be 1 (a sling) or 2 (a grommet), got {self.parts!r}")

    @property
    def stiffness_scale(self) -> float:
        return self.parts * self.ea


@dataclass(frozen=True)
class Surface:
    """A surface objects rest on: a barge's ``deck`` (at ``level`` above its keel, hull frame; default its depth),
    a fixed ``platform`` (at global z = ``level``) or the ``seabed`` (at z = -``level``, the water depth).
    ``extent`` (x_min, x_max, y_min, y_max): the rectangle it covers (hull frame for a deck, global
    otherwise), m; None: unbounded."""

    name: str
    kind: str
    level: float | None = None
    barge: str | None = None
    extent: tuple | None = None

    def __post_init__(self):
        if self.kind not in SURFACE_KINDS:
            raise CraneInputError(f"surface {self.name!r}: kind must be one of {SURFACE_KINDS!r}, got {self.kind!r}")
        if (self.kind == "deck") != (self.barge is not None):
            raise CraneInputError(f"surface {self.name!r}: a deck names its barge (and only a deck), got "
                                  f"kind={self.kind!r}, barge={self.barge!r}")
        if self.level is not None:
            object.__setattr__(self, "level", check_number(f"{self.name}.level", self.level,
                                                           positive=self.kind == "seabed"))
        elif self.kind != "deck":
            raise CraneInputError(f"surface {self.name!r}: a {self.kind} needs its level, m")
        if self.extent is not None:
            e = check_vector(f"{self.name}.extent", self.extent, 4)
            if not (e[0] < e[1] and e[2] < e[3]):
                raise CraneInputError(f"{self.name}.extent must be (x_min, x_max, y_min, y_max) with min < max, got "
                                      f"{self.extent!r}")
            object.__setattr__(self, "extent", e)


@dataclass(frozen=True)
class Contact:
    """Unilateral contact of an object's points (object frame; default its shape's bottom corners) with a
    surface: penalty ``stiffness`` (N/m per point), ``damping`` (N s/m per point, compression only) and
    Coulomb ``friction`` (coefficient; an elastic stick spring of the normal stiffness until mu N, then
    sliding)."""

    object: str
    surface: str
    stiffness: float
    damping: float = 0.0
    friction: float = 0.0
    points: tuple | None = None

    def __post_init__(self):
        where = f"contact {self.object!r} on {self.surface!r}"
        object.__setattr__(self, "stiffness", check_number(f"{where}: stiffness", self.stiffness, positive=True))
        object.__setattr__(self, "damping", check_number(f"{where}: damping", self.damping, nonnegative=True))
        object.__setattr__(self, "friction", check_number(f"{where}: friction", self.friction, nonnegative=True))
        if self.points is not None:
            pts = tuple(check_vector(f"{where}: points[{i}]", p) for i, p in enumerate(self.points))
            if not pts:
                raise CraneInputError(f"{where}: points must not be empty")
            object.__setattr__(self, "points", pts)

    @property
    def name(self) -> str:
        return f"{self.object}@{self.surface}"


@dataclass(frozen=True)
class Slewing:
    """A crane house turning about the vertical axis through ``pedestal`` (hull frame x, y, z: the house's
    reference point, m), carrying every member of its barge. ``angle``: the slew angle from the hull's +x
    (rad) as a Schedule, or a ``target`` reached from ``start_angle`` at ``start`` within ``max_speed``
    (rad/s) and ``max_acceleration`` (rad/s^2); ``mass``: the house's own mass (part of the vessel's), kg."""

    pedestal: tuple
    mass: float
    angle: Schedule | None = None
    start_angle: float = 0.0
    target: float | None = None
    start: float = 0.0
    max_speed: float = math.inf
    max_acceleration: float = math.inf

    def __post_init__(self):
        object.__setattr__(self, "pedestal", check_vector("slewing.pedestal", self.pedestal))
        object.__setattr__(self, "mass", check_number("slewing.mass", self.mass, positive=True))
        if (self.angle is None) == (self.target is None):
            raise CraneInputError(f"slewing needs an angle schedule or a target, exactly one, got angle={self.angle!r}, "
                                  f"target={self.target!r}")
        if self.target is not None and (math.isinf(self.max_speed) or math.isinf(self.max_acceleration)):
            raise CraneInputError("a slew target needs max_speed and max_acceleration (rad/s, rad/s^2), got "
                                  f"max_speed={self.max_speed!r}, max_acceleration={self.max_acceleration!r}")
        if self.angle is not None:
            problem = schedule_limits_problem("slewing", self.angle, self.max_speed, self.max_acceleration, "rad")
            if problem:
                raise CraneInputError(problem)

    def schedule(self):
        """The slew angle over time (a Schedule or a :class:`Move`)."""
        if self.angle is not None:
            return self.angle
        return Move(self.start_angle, self.target, self.start, self.max_speed, self.max_acceleration)


def _rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def hung_from(scenario, hook: Hook) -> set:
    """The names of the objects hanging from ``hook``: slung from it, or from a spreader that is (at any depth)."""
    below: dict = {}
    for sl in scenario.slings:
        below.setdefault(sl.hook or sl.top_object, set()).add(sl.object)
    seen, todo = set(), list(below.get(hook.name, ()))
    while todo:
        o = todo.pop()
        if o not in seen:
            seen.add(o)
            todo += list(below.get(o, ()))
    return seen


def member_tip(barge, member, t: float = 0.0) -> np.ndarray:
    """Global position of a member's tip with its barge at the nominal pose, its elevation and slew at ``t``."""
    th = member.angle(t)
    local = np.array(member.foot, dtype=float) + member.length * np.array([math.cos(th), 0.0, math.sin(th)])
    if barge.slewing is not None:
        ped = np.array(barge.slewing.pedestal, dtype=float)
        local = ped + _rot_z(barge.slewing.schedule()(t)) @ (local - ped)
    origin = np.array([barge.position[0], barge.position[1], -barge.hull.draft])
    return origin + _rot_z(barge.heading) @ local


def object_point(obj: LiftObject, local) -> np.ndarray:
    """Initial global position of a point given in the object's frame."""
    return np.array(obj.position) + obj.rotation_matrix() @ np.asarray(local, dtype=float)


SLING_REACH = 0.05
"""A sling whose ends start farther apart than (1 + this) x its length cannot reach them (5 % strain is far
beyond a sling's breaking strain): an error."""


def _inside_object(obj: LiftObject, p) -> bool:
    """Whether the global point p lies strictly inside the object's shape at its initial pose (1 mm margin)."""
    local = obj.rotation_matrix().T @ (np.asarray(p, dtype=float) - np.array(obj.position))
    m = 1e-3
    if isinstance(obj.shape, Mesh):
        return obj.shape.contains(local, m)
    if isinstance(obj.shape, Box):
        return (abs(local[0]) < 0.5 * obj.shape.length - m and abs(local[1]) < 0.5 * obj.shape.breadth - m
                and m < local[2] < obj.shape.height - m)
    return math.hypot(local[0], local[1]) < obj.shape.radius - m and m < local[2] < obj.shape.length - m


def _inside_hull(barge, p) -> bool:
    """Whether the global point p is inside the barge's hull box at its nominal pose (below the deck)."""
    hull = barge.hull
    local = _rot_z(barge.heading).T @ (np.asarray(p) - np.array([barge.position[0], barge.position[1], -hull.draft]))
    return (abs(local[0]) < 0.5 * hull.length and abs(local[1]) < 0.5 * hull.breadth
            and 0.0 < local[2] < hull.depth - 1e-6)


def lift_problems(s) -> list:
    """What does not fit together in a scenario's lift (names that do not exist, slings that cannot reach,
    objects inside a hull or below their support): messages naming the item and the numbers."""
    out = []
    barges = {b.name: b for b in s.barges}
    objects = {o.name: o for o in s.objects}
    hooks = {h.name: h for h in s.hooks}
    surfaces = {x.name: x for x in s.surfaces}
    hook_at = {}
    for h in s.hooks:
        b = barges.get(h.barge)
        if b is None:
            out.append(f"hook {h.name!r} refers to unknown barge={h.barge!r}")
            continue
        m = next((m for m in b.members if m.name == h.member), None)
        if m is None:
            out.append(f"hook {h.name!r}: barge {h.barge!r} has no member {h.member!r}")
            continue
        hook_at[h.name] = member_tip(b, m) - np.array([0.0, 0.0, h.length])
    for o in s.objects:
        for b in s.barges:
            inside = [p for p in o.points() if _inside_hull(b, object_point(o, p))]
            if inside:
                out.append(f"object {o.name!r} starts inside the hull of barge {b.name!r} (its point "
                           f"{np.round(inside[0], 3).tolist()} is below the deck)")
                break
    shaped = [o for o in s.objects if o.shape is not None]
    for i, a in enumerate(shaped):
        for b in shaped[i + 1:]:
            hit = next((p for p in a.points() if _inside_object(b, object_point(a, p))), None)
            if hit is None:
                hit = next((p for p in b.points() if _inside_object(a, object_point(b, p))), None)
            if hit is not None:
                out.append(f"objects {a.name!r} and {b.name!r} start inside each other (a corner of one lies inside the "
                           f"other's {type(b.shape).__name__.lower()})")
    for sl in s.slings:
        if sl.object not in objects:
            out.append(f"sling {sl.name!r} refers to unknown object={sl.object!r}")
            continue
        if sl.hook is not None and sl.hook not in hooks:
            out.append(f"sling {sl.name!r} refers to unknown hook={sl.hook!r}")
            continue
        if sl.top_object is not None and sl.top_object not in objects:
            out.append(f"sling {sl.name!r} refers to unknown top_object={sl.top_object!r}")
            continue
        if sl.hook is not None and sl.hook not in hook_at:
            continue
        top = hook_at[sl.hook] if sl.hook is not None else object_point(objects[sl.top_object], sl.top_point)
        bottom = object_point(objects[sl.object], sl.point)
        d = float(np.linalg.norm(bottom - top))
        if d > (1.0 + SLING_REACH) * sl.length:
            out.append(f"sling {sl.name!r} cannot reach its points: they start {d:.4g} m apart, its length is "
                       f"{sl.length:.4g} m (strain {d / sl.length - 1:.1%} > {SLING_REACH:.0%})")
    for x in s.surfaces:
        if x.kind == "deck" and x.barge not in barges:
            out.append(f"surface {x.name!r} refers to unknown barge={x.barge!r}")
    for c in s.contacts:
        o, x = objects.get(c.object), surfaces.get(c.surface)
        if o is None or x is None:
            out.append(f"contact {c.name!r} refers to unknown " + (f"object={c.object!r}" if o is None else
                                                                   f"surface={c.surface!r}"))
            continue
        if c.points is None and o.shape is None:
            out.append(f"contact {c.name!r}: object {o.name!r} has no shape, so give the contact points")
            continue
        if x.kind == "deck" and x.barge not in barges:
            continue
        pts = np.array(c.points) if c.points is not None else o.shape.bottom_points()
        n = len(pts)
        over = [object_point(o, p) for p in pts if _over(x, barges, object_point(o, p))]
        if not over:
            continue
        z = np.array([p[2] for p in over])
        level = surface_level(x, barges)
        scale = max(10.0 * o.mass * s.gravity / (n * c.stiffness), 0.01)
        if float(level - z.min()) > scale:
            out.append(f"object {o.name!r} starts {level - z.min():.4g} m below surface {x.name!r} (z = {level:.4g} m; "
                       f"more than {scale:.3g} m, ten times its static penetration)")
    return out


def _over(surface: Surface, barges: dict, p) -> bool:
    """Whether the global point p lies over the surface's extent (its barge at the nominal pose for a deck)."""
    e = surface.extent
    if surface.kind == "deck":
        b = barges[surface.barge]
        local = _rot_z(b.heading).T @ (np.asarray(p) - np.array([b.position[0], b.position[1], 0.0]))
        if e is None:
            return abs(local[0]) <= 0.5 * b.hull.length and abs(local[1]) <= 0.5 * b.hull.breadth
        return e[0] <= local[0] <= e[1] and e[2] <= local[1] <= e[3]
    return e is None or (e[0] <= p[0] <= e[1] and e[2] <= p[1] <= e[3])


def surface_level(surface: Surface, barges: dict) -> float:
    """The surface's global z at the nominal pose (a deck: its barge at its draft), m."""
    if surface.kind == "platform":
        return surface.level
    if surface.kind == "seabed":
        return -surface.level
    hull = barges[surface.barge].hull
    return -hull.draft + (surface.level if surface.level is not None else hull.depth)
