"""Scenario files: a moored multi-crane scenario described in one TOML file.

:func:`load_scenario_file` reads a file into a :class:`cranes.Scenario`;
:func:`load_scenario_document` also returns the run and output settings (``[simulation]``,
``[outputs]``) that the command line uses; :func:`dump_scenario_file` writes a scenario back.
The full reference, with a complete example, is ``docs/scenario_format.md``.

Format (TOML; SI units: m, kg, s, N; angles in radians unless the key ends in ``_deg``)
--------------------------------------------------------------------------------------

Top level: ``format_version = 1`` (optional) and the tables below. Unknown keys anywhere are
errors (a typo must not silently fall back to a default).

``[scenario]``            ``name`` (required), ``description``.
``[environment]``         ``water_density`` (kg/m^3, default 1000), ``gravity`` (m/s^2, default 9.81).
``[seabed]``              ``depth`` (m, required in the table), ``friction`` (default 0),
                          ``penetration`` (m, optional), ``damping_ratio`` (default 0.1). Applies to
                          every catenary line; without it catenary lines hang free.
``[line_types.NAME]``     ``ea`` (N; ``inf`` for inextensible) with ``mass_per_length`` (kg/m in air)
                          and ``diameter`` (volume-equivalent, m, default 0), or ``submerged_weight``
                          (N/m) instead of the mass; or ``catalogue = {kind, diameter, grade}``
                          (:func:`mooring.catalogue.line_type`, nominal diameter in m); either
                          with ``cd_normal``, ``cd_tangential``, ``drag_diameter`` (the current's drag).
``[[barges]]``            ``name``, ``position = [x, y]`` (m), ``heading`` or ``heading_deg``;
  ``[barges.hull]``       the fields of :class:`cranes.Hull` (``length``, ``breadth``, ``depth``,
                          ``draft``, ``displacement``, ``waterplane_area``, ``kg``,
                          ``radii_of_gyration``; optional ``gm_transverse`` (required with
                          ``hydrostatics = "stated"``), ``damping_ratio``, ``kb``,
                          ``waterplane_inertia_longitudinal``, ``added_mass``, ``hydrostatics``
                          ("geometry" or "stated"), ``shape`` ("box", "paper",
                          ``{type = "raked", bottom_length, rake_height}`` or ``{mesh = "file"}``);
  ``[barges.hydrodynamics]`` ``model`` ("simple" or "bem"), ``database`` (NetCDF of ``cranesim hydro``,
                          relative to this file), ``body``, ``viscous_linear``, ``viscous_quadratic``,
                          ``viscous_damping_ratio`` (see :class:`cranes.Hydrodynamics`);
  ``[[barges.members]]``  ``name``, ``mass``, ``length``, ``foot = [x, y, z]`` (hull frame),
                          ``radius`` (default 0.02), ``angle`` or ``angle_deg`` (elevation from the
                          hull's +x axis): a number, or a schedule ``{times = [...], values = [...]}``.
``[[lines]]``             ``name``, ``barge``, ``fairlead = [x, y, z]`` (hull frame: origin on the keel
                          at midship), ``anchor = [x, y, z]`` (global), ``model = "catenary"`` with
                          ``type`` (a line_types name), ``length`` (unstretched, m), ``elements``
                          (default 20); or ``model = "spring"`` with ``stiffness`` (N/m) and either
                          ``pretension`` (N, at the barge's nominal pose) or ``unstretched_length``
                          (m); ``model = "dynamic"``: a catenary line run by MoorDyn (cranes.loads.dynamic_lines).
                          ``outboard = true`` allows a fairlead outside the hull box.
``[mooring_deck]``        ``file`` (a MoorDyn input file, relative to this file), ``barge`` (the
                          vessel points become fairleads on it; optional with one barge),
                          ``vessel_origin`` (hull-frame position of the deck's vessel reference
                          point, default ``[0, 0, draft]``: midship on the waterline),
                          ``name_prefix`` (default "line"), ``outboard``. ``mooring_deck = "file"``
                          is short for ``{file = "file"}``. Fixed points become anchors. The deck's
                          water density applies unless ``[environment]`` sets one, its depth and
                          friction unless there is a ``[seabed]`` (a differing value in both warns;
                          the scenario's applies).
``[tower]``               ``name``, ``base`` (global), ``azimuth``/``azimuth_deg``,
                          ``elevation``/``elevation_deg``, ``length``, ``mass``, ``radius`` (0.05).
``[[wires]]``             ``name``, ``barge``, ``member``, ``tower_point`` (m from the tower base),
                          ``axial_stiffness`` (N), ``damping`` (N s/m), ``initial_tension`` (N),
                          ``length_change`` (m; number or schedule, default 0).
``[[objects]]`` ...       the lift (issue 23): ``[[objects]]``, ``[[hooks]]``, ``[[slings]]``, ``[[surfaces]]``,
                          ``[[contacts]]`` and ``[barges.slewing]`` (:mod:`cranes.scenario._lift_file`;
                          ``docs/scenario_format.md``); ``fixed = true`` in a barge holds it to ground.
``[solver]``              the fields of :class:`cranes.SolverSettings`.
``[simulation]``          ``t_end``, ``dt`` (s; optional, the command line may give them) and
                          ``[[simulation.displacements]]`` (``barge``, ``surge``, ``sway``, ``heave``
                          in m, ``roll``/``pitch``/``yaw`` in rad or ``*_deg``): a free-decay start.
``[outputs]``             ``csv``, ``npz``, ``plots`` (booleans, default true).

A schedule's ``times`` (s) must increase strictly; a ``*_deg`` key's schedule values are in degrees.

Checking
--------
Loading checks the whole file before building anything and raises one :class:`ScenarioFileError`
listing every problem found, each naming the file, the key path (array indices 0-based, e.g.
``lines[2].length``) and the bad value: unknown and missing keys, wrong types, non-physical values
(negative masses or lengths, a fairlead outside its barge's hull box, an anchor above the water or
below the seabed, an inextensible line shorter than its anchor-fairlead distance), schedules not
monotone in time, references to barges, members, line types or a tower that do not exist, bytes
that are not UTF-8 (a UTF-8 byte-order mark is accepted). Messages about an angle name its unit.

Values that load but are most likely mistakes warn (:class:`ScenarioFileWarning`) and load as
written: an angle under a radian key beyond a full turn (heading, azimuth), half a turn
(elevations) or, for a free-decay start's roll and pitch, the angle at which the barge's deck edge
goes under water or its bilge leaves it (a value in degrees, most likely: the message suggests the
``_deg`` key); a MoorDyn deck's density, depth or friction that differ from the scenario's.
"""
from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path

try:
    import tomllib
except ImportError:          # Python 3.10: the tomli backport (same API)
    import tomli as tomllib

import numpy as np

import mooring

from ._lift_file import LIFT_TABLES, read_lift, read_slewing
from ._checks import (HALF_TURN_LIMIT, Problem, ScenarioFileError, ScenarioFileWarning, _attempt, _Checker,
                      _unknown_barge)
from ._deck import (deck_lines as _deck_lines, dynamic_fields as _dynamic_fields, passthrough_deck as _passthrough,
                    read_deck as _read_deck)
from ._environment import read_environment as _read_environment     # [waves], [current]
from ._hydro import hull_table as _hull, hydrodynamics as _hydrodynamics
from ._lines import line_type as _line_type
from .writer import scenario_to_toml
from ._format import FORMAT_VERSION, HULL_BOX_TOLERANCE, fairlead_inside_hull, nominal_fairlead
from ..errors import CraneInputError, step_count
from .schedule import Schedule
from .values import Barge, Hull, Hydrodynamics, Member, MooringLine, Scenario, SolverSettings, Tower, Wire

__all__ = ["ScenarioFileError", "ScenarioFileWarning", "Problem", "Displacement", "RunSettings", "OutputSettings", "ScenarioDocument",
           "load_scenario_file", "load_scenario_document", "dump_scenario_file", "FORMAT_VERSION",
           "fairlead_inside_hull"]

@dataclass(frozen=True)
class Displacement:
    """A rigid displacement of a barge from its equilibrium (free-decay start); m and rad."""

    barge: str
    surge: float = 0.0
    sway: float = 0.0
    heave: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0


@dataclass(frozen=True)
class RunSettings:
    """``[simulation]``: end time and step (s, None when the file gives none), initial displacements."""

    t_end: float | None = None
    dt: float | None = None
    displacements: tuple = ()


@dataclass(frozen=True)
class OutputSettings:
    """``[outputs]``: which result files a run writes."""

    csv: bool = True
    npz: bool = True
    plots: bool = True


@dataclass(frozen=True)
class ScenarioDocument:
    """Everything a scenario file holds: the scenario plus the run and output settings."""

    path: str
    scenario: Scenario
    run: RunSettings = field(default_factory=RunSettings)
    outputs: OutputSettings = field(default_factory=OutputSettings)


# ----------------------------------------------------------------------------- the schema

_TOP = ("format_version", "scenario", "environment", "seabed", "line_types", "barges", "lines", "mooring_deck",
        "tower", "wires", "solver", "simulation", "outputs", "waves", "current", "wind") + LIFT_TABLES
_LINE_COMMON = ("name", "barge", "fairlead", "anchor", "model", "outboard")
_LINE_MODEL_KEYS = {"catenary": ("type", "length", "elements"),
                    "spring": ("stiffness", "pretension", "unstretched_length"),
                    "dynamic": ("type", "length", "elements", "hydro")}
_DOFS = ("surge", "sway", "heave")
_ROTS = ("roll", "pitch", "yaw")


DEFAULT_WATER_DENSITY = 1000.0
"""kg/m^3: fresh water (the paper's model basin), when neither the file nor its MoorDyn deck sets one."""


def _environment(c, doc, deck=None):
    """(water density, gravity): ``[environment]``'s, else the MoorDyn deck's density, else the defaults.

    A density in both the scenario and its deck that differ: the scenario's applies, with a warning.
    """
    t = doc.get("environment", {})
    deck_rho = _attempt(c, "mooring_deck.file", lambda: deck.water_density) if deck is not None else None
    if not c.keys(t, "environment", ("water_density", "gravity")):
        return deck_rho or DEFAULT_WATER_DENSITY, 9.81
    rho = c.number(t, "water_density", "environment", default=None, positive=True)
    g = c.number(t, "gravity", "environment", default=9.81, positive=True)
    if "water_density" not in t:
        rho = deck_rho
    elif rho is not None and deck_rho is not None and rho != deck_rho:
        c.warnings.append(f"{c.file}: environment.water_density = {rho!r} kg/m^3 differs from the water density "
                          f"of the MoorDyn deck {deck.path} ({deck_rho!r} kg/m^3): the scenario's value applies to "
                          f"the hulls and the lines")
    return rho or DEFAULT_WATER_DENSITY, g or 9.81


def _seabed(c, doc):
    if "seabed" not in doc:
        return None
    t = doc["seabed"]
    if not c.keys(t, "seabed", ("depth", "friction", "penetration", "damping_ratio"), ("depth",)):
        return None
    depth = c.number(t, "depth", "seabed", positive=True)
    friction = c.number(t, "friction", "seabed", default=0.0, nonnegative=True)
    pen = c.number(t, "penetration", "seabed", default=None, positive=True)
    zeta = c.number(t, "damping_ratio", "seabed", default=0.1, nonnegative=True)
    if None in (depth, friction, zeta) or ("penetration" in t and pen is None):
        return None
    return _attempt(c, "seabed", lambda: mooring.Seabed(depth=depth, friction=friction, penetration=pen,
                                                        damping_ratio=zeta))


def _raw_depth(doc):
    """The seabed depth if the file gives a usable one (even when other seabed keys are bad), else None."""
    d = doc.get("seabed", {}).get("depth") if isinstance(doc.get("seabed"), dict) else None
    ok = isinstance(d, (int, float)) and not isinstance(d, bool) and math.isfinite(d) and d > 0
    return float(d) if ok else None


def _member(c, t, path):
    if not c.keys(t, path, ("name", "mass", "length", "foot", "radius", "angle", "angle_deg"),
                  ("name", "mass", "length", "foot")):
        return None
    name = c.string(t, "name", path)
    mass = c.number(t, "mass", path, positive=True)
    length = c.number(t, "length", path, positive=True)
    foot = c.vector(t, "foot", path, 3)
    radius = c.number(t, "radius", path, default=0.02, positive=True)
    angle = c.schedule(t, path, "angle", angle=True, limit=HALF_TURN_LIMIT)
    if None in (name, mass, length, foot, radius, angle):
        return None
    return _attempt(c, path, lambda: Member(name, mass, length, foot, angle, radius))


@dataclass(frozen=True)
class _BargeParts:
    """What could be read of a barge (None where its entry had problems), for the checks of lines and wires."""

    name: str
    hull: Hull | None
    position: tuple | None
    heading: float | None
    members: tuple

    @property
    def placed(self) -> bool:
        return None not in (self.hull, self.position, self.heading)


def _barge(c, t, path, rho, base=Path(".")):
    """(Barge or None, _BargeParts or None) of one ``[[barges]]`` entry."""
    if not c.keys(t, path, ("name", "position", "heading", "heading_deg", "hull", "members", "hydrodynamics",
                            "slewing", "fixed"), ("name", "position", "hull")):
        return None, None
    name = c.string(t, "name", path)
    position = c.vector(t, "position", path, 2)
    heading = c.angle(t, path, "heading", required=False)
    hull = _hull(c, t["hull"], f"{path}.hull", base) if "hull" in t else None
    hydro = _hydrodynamics(c, t["hydrodynamics"], f"{path}.hydrodynamics", base) if "hydrodynamics" in t \
        else Hydrodynamics()
    member_tables = c.tables(t, "members", path)
    members = [_member(c, mt, mp) for mp, mt in member_tables]
    member_names = tuple(mt["name"] for _, mt in member_tables if isinstance(mt.get("name"), str))
    parts = _BargeParts(name, hull, position, heading, member_names) if name is not None else None
    for i, n in enumerate(member_names):
        if n in member_names[:i]:
            c.add(f"{path}.members[{i}].name", "duplicate member name", n)
            return None, parts
    if hull is not None and None not in members:
        m_total = hull.mass if hull.mass is not None else rho * hull.displacement
        m_members = sum(m.mass for m in members)
        if not m_members < m_total:
            c.add(f"{path}.members", f"the members weigh {m_members!r} kg, not less than the vessel mass "
                  f"water_density x displacement = {m_total!r} kg", [m.mass for m in members])
            return None, parts
    slewing = read_slewing(c, t["slewing"], f"{path}.slewing") if "slewing" in t else None
    fixed = c.boolean(t, "fixed", path, default=False)
    if None in (name, position, heading, hull, hydro, fixed) or None in members or ("slewing" in t and slewing is None):
        return None, parts
    return _attempt(c, path, lambda: Barge(name, hull, position, heading, tuple(members), hydro, slewing, fixed)), parts


def _line(c, t, path, ctx):
    """One ``[[lines]]`` entry (or an imported deck line) -> MooringLine, or None with problems."""
    model = t.get("model") if isinstance(t, dict) else None
    # an unknown model: accept either model's keys, so that only the model itself is reported
    extra = _LINE_MODEL_KEYS.get(model if isinstance(model, str) else None) or \
        tuple(k for keys in _LINE_MODEL_KEYS.values() for k in keys)
    if not c.keys(t, path, _LINE_COMMON + extra, ("name", "barge", "fairlead", "anchor", "model")):
        return None
    name = c.string(t, "name", path)
    model = c.string(t, "model", path, choices=tuple(_LINE_MODEL_KEYS))
    barge_name = c.string(t, "barge", path)
    fl = c.vector(t, "fairlead", path, 3)
    anchor = c.vector(t, "anchor", path, 3)
    outboard = c.boolean(t, "outboard", path, default=False)
    barge = ctx["barges"].get(barge_name)
    parts = ctx["parts"].get(barge_name)
    if barge_name is not None and parts is None:
        _unknown_barge(c, f"{path}.barge", barge_name, ctx)
    ok = None not in (name, model, fl, anchor, outboard) and barge is not None
    seabed = ctx["seabed"]
    depth = seabed.depth if seabed is not None else ctx["depth"]
    if anchor is not None:
        if anchor[2] > 0.0:
            c.add(f"{path}.anchor", "lies above the water (z > 0; the still-water level is z = 0)", list(anchor))
            ok = False
        elif depth is not None and anchor[2] < -depth - HULL_BOX_TOLERANCE:
            c.add(f"{path}.anchor", f"lies below the seabed (z = {-depth!r} m)", list(anchor))
            ok = False
    glob = nominal_fairlead(parts, fl) if parts is not None and parts.placed and fl is not None else None
    if parts is not None and parts.hull is not None and fl is not None:
        if not outboard and not fairlead_inside_hull(parts.hull, fl):
            h = parts.hull
            c.add(f"{path}.fairlead", f"lies outside the hull box of barge {parts.name!r} (|x| <= {h.length / 2!r},"
                  f" |y| <= {h.breadth / 2!r}, 0 <= z <= {h.depth!r} m; set outboard = true if intended)", list(fl))
            ok = False
        if glob is not None and depth is not None and glob[2] < -depth:
            c.add(f"{path}.fairlead", f"lies below the seabed at the barge's nominal pose (z = {glob[2]!r} m)",
                  list(fl))
            ok = False
    if model == "spring":
        k = c.number(t, "stiffness", path, positive=True)
        if "stiffness" not in t:
            c.add(f"{path}.stiffness", "missing (required for model = 'spring')")
        which = c.either(t, path, ("pretension", "unstretched_length"))
        size = c.number(t, which, path, nonnegative=(which == "pretension"),
                        positive=(which == "unstretched_length")) if which else None
        if not ok or k is None or size is None:
            return None
        if which == "pretension":
            line = _attempt(c, f"{path}.pretension",
                            lambda: mooring.SpringLine.from_pretension(k, size, anchor, nominal_fairlead(barge, fl)))
        else:
            line = _attempt(c, f"{path}.unstretched_length", lambda: mooring.SpringLine(k, size))
    elif model in ("catenary", "dynamic"):
        type_name = c.string(t, "type", path)
        if "type" not in t:
            c.add(f"{path}.type", "missing (required for model = 'catenary')")
        if "length" not in t:
            c.add(f"{path}.length", "missing (required for model = 'catenary')")
        length = c.number(t, "length", path, positive=True)
        n_el = c.integer(t, "elements", path, default=20, positive=True)
        lt = ctx["types"].get(type_name)
        if type_name is not None and lt is None and type_name not in ctx["bad_types"]:
            c.add(f"{path}.type", f"no line type of that name (line_types: {', '.join(ctx['types']) or 'none'})",
                  type_name)
        if glob is not None and None not in (anchor, lt, length) and math.isinf(lt.ea):
            chord = float(np.linalg.norm(glob - np.array(anchor)))
            if not length > chord:
                return c.add(f"{path}.length", f"an inextensible line (ea = inf) must be longer than its "
                             f"anchor-fairlead distance at the nominal pose ({chord:.6g} m)", length)
        if not ok or None in (length, n_el, lt):
            return None
        line = _attempt(c, path, lambda: mooring.CatenaryLine(lt, length, n_el, seabed=seabed,
                                                              water_density=ctx["rho"]))
    else:
        return None
    if line is None:
        return None
    dyn = _dynamic_fields(c, t, path, model)
    return _attempt(c, path, lambda: MooringLine(name, barge.name, fl, anchor, line, **dyn))


def _tower(c, doc):
    if "tower" not in doc:
        return None, False
    t, path = doc["tower"], "tower"
    if not c.keys(t, path, ("name", "base", "azimuth", "azimuth_deg", "elevation", "elevation_deg", "length",
                            "mass", "radius"), ("name", "base", "length", "mass")):
        return None, True
    name = c.string(t, "name", path)
    base = c.vector(t, "base", path, 3)
    az = c.angle(t, path, "azimuth")
    el = c.angle(t, path, "elevation", limit=HALF_TURN_LIMIT)
    vals = [c.number(t, k, path, positive=True) for k in ("length", "mass")]
    radius = c.number(t, "radius", path, default=0.05, positive=True)
    if None in (name, base, az, el, radius) or None in vals:
        return None, True
    return _attempt(c, path, lambda: Tower(name, base, az, el, vals[0], vals[1], radius)), True


def _wire(c, t, path, ctx, tower, tower_given):
    if not c.keys(t, path, ("name", "barge", "member", "tower_point", "axial_stiffness", "damping",
                            "initial_tension", "length_change"),
                  ("name", "barge", "member", "tower_point", "axial_stiffness", "damping", "initial_tension")):
        return None
    name = c.string(t, "name", path)
    barge_name = c.string(t, "barge", path)
    member = c.string(t, "member", path)
    point = c.number(t, "tower_point", path, nonnegative=True)
    ea = c.number(t, "axial_stiffness", path, positive=True)
    damping = c.number(t, "damping", path, nonnegative=True)
    t0 = c.number(t, "initial_tension", path, nonnegative=True)
    sched = c.schedule(t, path, "length_change", default=Schedule.constant(0.0))
    if "length_change_deg" in t:
        c.add(f"{path}.length_change_deg", "a length change is in m, not degrees", t["length_change_deg"])
        sched = None
    ok = None not in (name, point, ea, damping, t0, sched)
    barge = ctx["barges"].get(barge_name)
    parts = ctx["parts"].get(barge_name)
    if barge_name is not None and parts is None:
        ok = _unknown_barge(c, f"{path}.barge", barge_name, ctx)
    elif parts is not None and member is not None and member not in parts.members:
        ok = c.add(f"{path}.member", f"barge {parts.name!r} has no member of that name (members: "
                   f"{', '.join(parts.members) or 'none'})", member)
    if not tower_given:
        ok = c.add(path, "a wire needs a [tower] table", name)
    elif tower is not None and point is not None and point > tower.length:
        ok = c.add(f"{path}.tower_point", f"exceeds the tower length ({tower.length!r} m)", point)
    if not ok or barge is None or member is None or tower is None:
        return None
    return _attempt(c, path, lambda: Wire(name, barge.name, member, point, ea, damping, t0, sched))


def _solver(c, doc):
    t = doc.get("solver", {})
    path = "solver"
    if not c.keys(t, path, ("spectral_radius", "newton_tolerance", "record_interval", "shape_interval")):
        return SolverSettings()
    d = SolverSettings()
    r = c.number(t, "spectral_radius", path, default=d.spectral_radius)
    if r is not None and not 0.0 <= r <= 1.0:
        r = c.add(f"{path}.spectral_radius", "must be in [0, 1]", r)
    tol = c.number(t, "newton_tolerance", path, default=d.newton_tolerance, positive=True)
    rec, rec_ok = None, True               # absent or "auto": chosen for the output (SolverSettings)
    if t.get("record_interval", "auto") != "auto":
        rec = c.number(t, "record_interval", path, nonnegative=True, unit='s, or "auto"')
        rec_ok = rec is not None
    shape = c.number(t, "shape_interval", path, default=d.shape_interval, positive=True)
    if None in (r, tol, shape) or not rec_ok:
        return SolverSettings()
    return _attempt(c, path, lambda: SolverSettings(r, tol, rec, shape)) or SolverSettings()


def _run(c, doc, barges):
    t = doc.get("simulation", {})
    path = "simulation"
    if not c.keys(t, path, ("t_end", "dt", "displacements")):
        return RunSettings()
    t_end = c.number(t, "t_end", path, default=None, positive=True)
    dt = c.number(t, "dt", path, default=None, positive=True)
    if t_end is not None and dt is not None and dt > t_end:
        c.add(f"{path}.dt", f"exceeds t_end ({t_end!r} s)", dt)
    elif t_end is not None and dt is not None:
        try:
            step_count(t_end, dt, (f"{path}.t_end", f"{path}.dt"))
        except CraneInputError as exc:            # more than MAX_STEPS steps
            c.add(f"{path}.t_end", str(exc), t_end)
    disp = []
    keys = ("barge",) + _DOFS + _ROTS + tuple(f"{r}_deg" for r in _ROTS)
    for dp, d in c.tables(t, "displacements", path):
        if not c.keys(d, dp, keys, ("barge",)):
            continue
        b = c.string(d, "barge", dp)
        if b is not None and b not in barges:
            c.add(f"{dp}.barge", f"no barge of that name (barges: {', '.join(barges) or 'none'})", b)
        vals = {k: c.number(d, k, dp, default=0.0) for k in _DOFS}
        hull = barges[b].hull if b in barges else None
        vals.update({r: c.angle(d, dp, r, required=False, limit=_tilt_limit(hull, r, b)) for r in _ROTS})
        if b is not None and None not in vals.values():
            disp.append(Displacement(b, **vals))
    return RunSettings(t_end=t_end, dt=dt, displacements=tuple(disp))


def _tilt_limit(hull, rotation, barge):
    """(rad, description) beyond which a start ``rotation`` of ``hull`` reads like degrees, or None (a full turn).

    Roll and pitch: the angle at which the deck edge goes under water or the bilge leaves it (a
    free-decay start beyond it is outside the linear hydrostatics the model uses).
    """
    if hull is None or rotation == "yaw":
        return None
    half = hull.breadth / 2 if rotation == "roll" else hull.length / 2
    return (math.atan(min(hull.depth - hull.draft, hull.draft) / half),
            f"the {rotation} at which the deck edge of barge {barge!r} goes under water or its bilge leaves it")


def _outputs(c, doc):
    t = doc.get("outputs", {})
    if not c.keys(t, "outputs", ("csv", "npz", "plots")):
        return OutputSettings()
    vals = {k: c.boolean(t, k, "outputs", default=True) for k in ("csv", "npz", "plots")}
    return OutputSettings(**{k: (True if v is None else v) for k, v in vals.items()})


def _unique_names(c, entries):
    seen = {}
    for path, name in entries:
        if not isinstance(name, str):
            continue
        if name in seen:
            c.add(path, f"duplicate name (also {seen[name]}); names of barges, lines, wires, the tower and the "
                  "lift's objects, hooks, slings and surfaces must be unique", name)
        else:
            seen[name] = path


# ----------------------------------------------------------------------------- entry points

_UTF8_BOM = b"\xef\xbb\xbf"
_OTHER_BOMS = {b"\xff\xfe": "UTF-16 (little-endian)", b"\xfe\xff": "UTF-16 (big-endian)"}


def _decode_text(data: bytes) -> str:
    """The text of a scenario file's bytes: UTF-8, with an optional byte-order mark (Windows editors write one).

    Raises ValueError naming the line, column and byte where the bytes stop being UTF-8 (or the
    encoding that a UTF-16 byte-order mark announces).
    """
    if data.startswith(_UTF8_BOM):
        data = data[len(_UTF8_BOM):]
    for bom, name in _OTHER_BOMS.items():
        if data.startswith(bom):
            raise ValueError(f"the file is {name}, not UTF-8: save it as UTF-8")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        head = data[:exc.start]
        line = head.count(b"\n") + 1
        column = exc.start - (head.rfind(b"\n") + 1) + 1
        raise ValueError(f"not valid UTF-8 at line {line}, column {column} (byte "
                         f"{data[exc.start]:#04x}): save the file as UTF-8") from None


def _parse(path: Path) -> dict:
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise ScenarioFileError(path, [Problem(str(path), "", "file not found")]) from None
    except OSError as exc:
        raise ScenarioFileError(path, [Problem(str(path), "", f"cannot read: {exc.strerror or exc}")]) from None
    try:
        return tomllib.loads(_decode_text(data))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioFileError(path, [Problem(str(path), "", f"not valid TOML: {exc}")]) from None
    except ValueError as exc:
        raise ScenarioFileError(path, [Problem(str(path), "", str(exc))]) from None


def _warn(c: _Checker) -> None:
    for text in c.warnings:
        warnings.warn(text, ScenarioFileWarning, stacklevel=4)


def load_scenario_document(path) -> ScenarioDocument:
    """Read a scenario file with its run and output settings.

    Parameters
    ----------
    path : str or os.PathLike
        The TOML scenario file (format in the module docstring and ``docs/scenario_format.md``).

    Returns
    -------
    ScenarioDocument

    Raises
    ------
    ScenarioFileError
        Listing every problem of the file (a :class:`cranes.CraneInputError`).
    """
    if isinstance(path, bool) or not isinstance(path, (str, os.PathLike)):
        raise CraneInputError(f"path must be a file name (str or os.PathLike), got {path!r}")
    path = Path(path)
    file = str(path)
    doc = _parse(path)
    c = _Checker(file)
    c.keys(doc, "", _TOP, ("scenario", "barges"))
    if "format_version" in doc and doc["format_version"] != FORMAT_VERSION:
        c.add("format_version", f"this reader knows format_version = {FORMAT_VERSION}", doc["format_version"])
    meta = doc.get("scenario", {})
    name, description = None, ""
    if c.keys(meta, "scenario", ("name", "description"), ("name",) if "scenario" in doc else ()):
        name = c.string(meta, "name", "scenario")
        description = c.string(meta, "description", "scenario", default="", allow_empty=True)
    deck_spec = _read_deck(c, doc, path.parent) if "mooring_deck" in doc else None
    rho, g = _environment(c, doc, deck_spec["deck"] if deck_spec else None)
    seabed = _seabed(c, doc)
    types, bad_types = {}, set()
    lt_table = doc.get("line_types", {})
    if c.keys(lt_table, "line_types", set(lt_table) if isinstance(lt_table, dict) else ()):
        for tname, t in lt_table.items():
            lt = _line_type(c, t, f"line_types.{tname}", rho)
            if lt is None:
                bad_types.add(tname)
            else:
                types[tname] = lt
    barges, parts, barge_list = {}, {}, []
    name_entries = []
    for bp, bt in c.tables(doc, "barges"):
        b, bparts = _barge(c, bt, bp, rho, path.parent)
        name_entries.append((f"{bp}.name", bt.get("name") if isinstance(bt.get("name"), str) else None))
        if bparts is not None:
            parts.setdefault(bparts.name, bparts)
        if b is not None and b.name not in barges:
            barges[b.name] = b
            barge_list.append(b)
    if "barges" in doc and not barge_list and not c.problems:
        c.add("barges", "a scenario needs at least one barge", doc["barges"])
    ctx = {"barges": barges, "parts": parts, "types": types, "bad_types": bad_types,
           "seabed": seabed, "rho": rho, "depth": _raw_depth(doc)}
    entries, decks = list(c.tables(doc, "lines")), []
    if deck_spec is not None and "passthrough" in deck_spec:
        decks = [d for d in (_passthrough(c, ctx, deck_spec),) if d is not None]
    elif deck_spec is not None:
        entries += _deck_lines(c, doc, ctx, deck_spec)
    lines = []
    for lp, lt in entries:
        name_entries.append((f"{lp}.name", lt.get("name") if isinstance(lt.get("name"), str) else None))
        lines.append(_line(c, lt, lp, ctx))
    tower, tower_given = _tower(c, doc)
    if tower_given:
        name_entries.append(("tower.name", doc["tower"].get("name") if isinstance(doc["tower"], dict) else None))
    wires = []
    for wp, wt in c.tables(doc, "wires"):
        name_entries.append((f"{wp}.name", wt.get("name") if isinstance(wt.get("name"), str) else None))
        wires.append(_wire(c, wt, wp, ctx, tower, tower_given))
    lift, lift_names = read_lift(c, doc, path.parent)
    _unique_names(c, name_entries + lift_names)
    solver = _solver(c, doc)
    run = _run(c, doc, parts)
    outputs, (waves, current, wind) = _outputs(c, doc), _read_environment(c, doc, _raw_depth(doc))
    _warn(c)
    if c.problems:
        raise ScenarioFileError(file, c.problems)
    scenario = _attempt(c, "", lambda: Scenario(name=name, barges=tuple(barge_list), lines=tuple(lines), tower=tower,
                                                 wires=tuple(wires), water_density=rho, gravity=g, solver=solver,
                                                 description=description or "", waves=waves, current=current, wind=wind,
                                                 decks=tuple(decks), **lift))
    if c.problems:
        raise ScenarioFileError(file, c.problems)
    return ScenarioDocument(path=file, scenario=scenario, run=run, outputs=outputs)


def load_scenario_file(path) -> Scenario:
    """Read a scenario file into a :class:`cranes.Scenario`.

    Raises :class:`ScenarioFileError` listing every problem of the file at once (see the module
    docstring for the format and the checks). ``[simulation]`` and ``[outputs]`` are checked but
    not part of a Scenario: :func:`load_scenario_document` returns them too.
    """
    return load_scenario_document(path).scenario


def dump_scenario_file(scenario: Scenario, path, *, run: RunSettings | None = None,
                       outputs: OutputSettings | None = None, header: str = "") -> Path:
    """Write ``scenario`` as a scenario file that :func:`load_scenario_file` reads back equal.

    Lines must be :class:`mooring.SpringLine` (written with their unstretched length) or
    :class:`mooring.CatenaryLine` sharing one seabed (or none) and the scenario's water density.
    Angles are written in degrees (``*_deg``) where the degrees read back to the very same radians,
    else in radians. ``header`` becomes comment lines at the top. Returns the path.
    """

    path = Path(path)
    path.write_text(scenario_to_toml(scenario, run=run, outputs=outputs, header=header), encoding="utf-8")
    return path
