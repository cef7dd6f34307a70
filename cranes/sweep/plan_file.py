"""Plan files: a weather-restricted operation described in one TOML file (issue 24, items 4-7; format in
``docs/planning.md``). :func:`load_plan_file` reads and checks it into a :class:`PlanSpec`, listing every
problem with its key and value (:class:`PlanFileError`); :mod:`cranes.sweep.plan` runs it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

try:
    import tomllib
except ImportError:          # Python 3.10
    import tomli as tomllib

import numpy as np

from ..errors import CraneInputError
from ..hydro.wind import Wind
from ..scenario.paper import default_data_dir
from .confirm import ConfirmSpec

__all__ = ["PlanFileError", "PlanCriterion", "PlanSpec", "load_plan_file"]

_TOP = ("plan", "operation", "screen", "criteria", "metocean", "confirm", "wind")
_PLAN = ("name", "scenario", "barge", "scale")
_OPERATION = ("t_pop_hours", "contingency_hours", "alpha", "alpha_table", "forecast_level")
_SCREEN = ("headings_deg", "mirror", "tp", "hs", "gamma", "duration_hours", "omega", "points")
_CRITERION = ("name", "response", "max", "max_deg", "daf", "slack_fraction")
_CONFIRM = ("margin", "seeds", "run_seconds", "dt", "max_cases", "workers", "first_seed")
_METOCEAN = ("file", "direction", "wind_limit")
_WIND = ("speed", "heading", "heading_deg", "profile", "height", "averaging", "alpha", "roughness", "spectrum",
         "intensity", "table", "air_density", "hull_drag", "gust_duration", "gust_dt", "omega")
_WIND_NUMBERS = ("speed", "height", "averaging", "alpha", "roughness", "intensity", "air_density", "gust_duration",
                 "gust_dt")


class PlanFileError(CraneInputError):
    """A plan file's problems, each naming the file, the key and the value."""

    def __init__(self, path, problems):
        self.path, self.problems = str(path), list(problems)
        super().__init__(f"{len(self.problems)} problem(s) in plan file {self.path}:\n"
                         + "\n".join(f"  {self.path}: {p}" for p in self.problems))


@dataclass(frozen=True)
class PlanCriterion:
    """MPM of ``response`` (a name or a glob over the screened responses) at most ``allowed``: for ``kind``
    'max', full scale (m for translations, rad for rotations); 'daf': ``allowed`` is the design DAF, the MPM of a
    tension (hook load) above its static value at most (DAF - 1) x static; 'slack': ``allowed`` is the least
    fraction f of the static tension a sling may fall to, the MPM of its drop at most (1 - f) x static."""

    name: str
    response: str
    allowed: float
    kind: str = "max"


@dataclass(frozen=True)
class PlanSpec:
    """A checked plan file (fields as in ``docs/planning.md``; lengths and periods at full scale)."""

    path: str
    name: str
    scenario: Path
    barge: str
    scale: float
    t_pop_hours: float
    contingency_hours: float
    alpha: float | None
    alpha_table: Path | None
    forecast_level: str
    headings_deg: tuple
    mirror: bool
    tp: tuple
    hs: tuple
    gamma: float
    duration_hours: float
    omega: tuple
    points: dict
    criteria: tuple
    metocean: Path | None
    direction: str
    wind_limit: float
    confirm: ConfirmSpec | None = None
    raw: dict = field(default_factory=dict, repr=False)
    wind: Wind | None = None
    wind_heading_deg: float | None = None
    wind_omega: tuple | None = None


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _keys(t, where, allowed, problems) -> dict:
    if not isinstance(t, dict):
        problems.append(f"{where}: must be a table (got {t!r})")
        return {}
    for k in t:
        if k not in allowed:
            problems.append(f"{where}.{k}: unknown key; known: {', '.join(allowed)}")
    return t


def _positive(t, key, where, problems, default=None, zero=False):
    v = t.get(key, default)
    if v is None or not _num(v) or v < 0 or (v == 0 and not zero):
        problems.append(f"{where}.{key}: must be a {'non-negative' if zero else 'positive'} number (got {v!r})")
        return default if _num(default) else 1.0
    return float(v)


def _grid(t, key, where, problems, default, log=False):
    """An array of values, or {start, stop, num} (linspace; geomspace with ``log``)."""
    v = t.get(key, default)
    if isinstance(v, dict):
        ok = set(v) == {"start", "stop", "num"} and _num(v.get("start")) and _num(v.get("stop")) and \
            isinstance(v.get("num"), int) and not isinstance(v.get("num"), bool) and 1 <= v["num"] <= 2000 and \
            v["start"] > 0 and v["stop"] >= v["start"]
        if not ok:
            problems.append(f"{where}.{key}: must be {{ start = a, stop = b, num = n }} with 0 < a <= b, 1 <= n <= "
                            f"2000 (got {v!r})")
            return tuple(default) if isinstance(default, (list, tuple)) else (1.0,)
        space = np.geomspace if log else np.linspace
        return tuple(float(x) for x in space(v["start"], v["stop"], v["num"]))
    if not (isinstance(v, list) and v and all(_num(x) and x > 0 for x in v) and all(b > a for a, b in zip(v, v[1:]))):
        problems.append(f"{where}.{key}: must be increasing positive values or {{ start, stop, num }} (got {v!r})")
        return (1.0,)
    return tuple(float(x) for x in v)


def _scenario(text, folder: Path, problems) -> Path:
    if not isinstance(text, str) or not text:
        problems.append(f"plan.scenario: required: a scenario file or a shipped scenario's name (got {text!r})")
        return Path()
    p = (folder / text) if not Path(text).is_absolute() else Path(text)
    if p.is_file():
        return p
    shipped = default_data_dir() / "scenarios" / f"{text}.toml"
    if shipped.is_file():
        return shipped
    problems.append(f"plan.scenario: no scenario file {text!r} (relative to {folder}) and no shipped scenario of "
                    "that name")
    return Path()


def _wind(t, scale, problems):
    """(Wind at the plan's scale, heading in deg or None: with the waves, omega grid or None) of ``[wind]``."""
    t = _keys(t, "wind", _WIND, problems)
    kw = {}
    for k in _WIND_NUMBERS:
        if k in t:
            if not _num(t[k]):
                problems.append(f"wind.{k}: must be a number (got {t[k]!r})")
                return None, None, None
            kw[k] = float(t[k])
    if "speed" not in kw:
        problems.append("wind.speed: required: the mean wind speed (m/s, full scale; the 1 h mean at 10 m for the "
                        "'npd' profile)")
        return None, None, None
    for k in ("profile", "spectrum"):
        if k in t:
            kw[k] = None if t[k] == "none" else t[k]
    kw.setdefault("spectrum", "npd")
    if "table" in t:
        tab = t["table"]
        if not isinstance(tab, dict) or set(tab) != {"frequencies", "densities"}:
            problems.append(f"wind.table: must be {{ frequencies = [...] (Hz), densities = [...] (m^2/s^2 per Hz) }}, "
                            f"full scale (got {tab!r})")
            return None, None, None
        for key in ("frequencies", "densities"):
            if not (isinstance(tab[key], list) and all(_num(v) for v in tab[key])):
                problems.append(f"wind.table.{key}: must be an array of numbers (got {tab[key]!r})")
                return None, None, None
        kw["table_frequencies"], kw["table_densities"] = tuple(tab["frequencies"]), tuple(tab["densities"])
    if "hull_drag" in t:
        kw["hull_drag"] = tuple(t["hull_drag"]) if isinstance(t["hull_drag"], list) else t["hull_drag"]
    heading = None
    if "heading" in t and "heading_deg" in t:
        problems.append("wind: give heading = \"waves\" (collinear with each screened heading) or heading_deg, "
                        "not both")
    elif "heading_deg" in t:
        if not _num(t["heading_deg"]):
            problems.append(f"wind.heading_deg: must be a direction in deg, towards (got {t['heading_deg']!r})")
        else:
            heading = float(t["heading_deg"])
    elif t.get("heading", "waves") != "waves":
        problems.append(f"wind.heading: must be \"waves\" (or give heading_deg) (got {t['heading']!r})")
    omega = None
    if "omega" in t:
        omega = _grid(t, "omega", "wind", problems, None, log=True)
    try:
        wind = Wind(scale=scale, **kw)
    except CraneInputError as exc:
        problems.append(f"wind: {exc}")
        return None, None, None
    return wind, heading, omega


def load_plan_file(path) -> PlanSpec:
    """Read and check a plan file; raises :class:`PlanFileError` listing every problem."""
    path = Path(path)
    try:
        doc = tomllib.loads(path.read_bytes().decode("utf-8-sig"))
    except FileNotFoundError:
        raise PlanFileError(path, ["no such file"]) from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise PlanFileError(path, [f"not valid TOML: {exc}"]) from None
    folder = path.resolve().parent
    problems = []
    _keys(doc, "(top level)", _TOP, problems)
    plan = _keys(doc.get("plan", {}), "plan", _PLAN, problems)
    op = _keys(doc.get("operation", {}), "operation", _OPERATION, problems)
    sc = _keys(doc.get("screen", {}), "screen", _SCREEN, problems)
    met = _keys(doc.get("metocean", {}), "metocean", _METOCEAN, problems)
    scenario = _scenario(plan.get("scenario"), folder, problems)
    barge = plan.get("barge")
    if not isinstance(barge, str) or not barge:
        problems.append(f"plan.barge: required: the barge to screen (got {barge!r})")
    scale = _positive(plan, "scale", "plan", problems, default=1.0)
    t_pop = _positive(op, "t_pop_hours", "operation", problems)
    if t_pop >= 72.0:
        problems.append(f"operation.t_pop_hours: {t_pop:g} h is not below 72 h: not a weather-restricted operation")
    contingency = _positive(op, "contingency_hours", "operation", problems, default=0.0, zero=True)
    alpha, table = None, None
    if ("alpha" in op) == ("alpha_table" in op):
        problems.append("operation: give alpha (a number in (0, 1]) or alpha_table (a file, docs/planning.md), "
                        "one of them")
    elif "alpha" in op:
        alpha = op["alpha"]
        if not _num(alpha) or not 0 < alpha <= 1:
            problems.append(f"operation.alpha: must be in (0, 1] (got {alpha!r})")
            alpha = 1.0
        alpha = float(alpha)
    else:
        table = folder / str(op["alpha_table"])
        if not table.is_file():
            problems.append(f"operation.alpha_table: no such file {op['alpha_table']!r} (relative to {folder})")
    level = op.get("forecast_level", "base")
    headings = sc.get("headings_deg", [0.0])
    if not (isinstance(headings, list) and headings and all(_num(h) for h in headings)):
        problems.append(f"screen.headings_deg: must be an array of directions in deg (got {headings!r})")
        headings = [0.0]
    points = sc.get("points", {})
    if not isinstance(points, dict) or not all(isinstance(v, list) and len(v) == 3 and all(_num(x) for x in v)
                                               for v in points.values()):
        problems.append(f"screen.points: must be {{ name = [x, y, z] }} in model-scale m (got {points!r})")
        points = {}
    crit = []
    entries = doc.get("criteria", [])
    if not isinstance(entries, list) or not entries:
        problems.append("criteria: required: at least one [[criteria]] (response, max or max_deg)")
        entries = []
    for i, c in enumerate(entries):
        where = f"criteria[{i}]"
        c = _keys(c, where, _CRITERION, problems)
        resp = c.get("response")
        if not isinstance(resp, str) or not resp:
            problems.append(f"{where}.response: required: a screened response, e.g. '<barge>.roll' or '<point>.z'")
            continue
        given = [k for k in ("max", "max_deg", "daf", "slack_fraction") if k in c]
        if len(given) != 1 or not _num(c[given[0]]) or c[given[0]] < 0 or \
                (given[0] in ("max", "max_deg") and c[given[0]] <= 0) or \
                (given[0] == "daf" and c[given[0]] <= 1) or (given[0] == "slack_fraction" and c[given[0]] >= 1):
            problems.append(f"{where}: give one of max (m, full scale, > 0), max_deg (> 0), daf (a design DAF > 1, "
                            f"for a tension) or slack_fraction (in [0, 1), for a sling's tension) (got "
                            f"{ {k: c[k] for k in given} or 'none'})")
            continue
        v = float(c[given[0]])
        kind = {"max": "max", "max_deg": "max", "daf": "daf", "slack_fraction": "slack"}[given[0]]
        crit.append(PlanCriterion(name=str(c.get("name", resp)), response=resp,
                                  allowed=math.radians(v) if given[0] == "max_deg" else v, kind=kind))
    names = [c.name for c in crit]
    if len(set(names)) != len(names):
        problems.append(f"criteria: names must differ (got {names})")
    mfile = met.get("file")
    metocean = None
    if mfile is not None:
        metocean = folder / str(mfile)
        if not metocean.is_file():
            shipped = default_data_dir() / "metocean" / str(mfile)
            if shipped.is_file():
                metocean = shipped
            else:
                problems.append(f"metocean.file: no such file {mfile!r} (relative to {folder})")
    direction = met.get("direction", "towards")
    if direction not in ("towards", "from_nautical"):
        problems.append(f"metocean.direction: must be 'towards' or 'from_nautical' (got {direction!r})")
    wind_limit = _positive(met, "wind_limit", "metocean", problems, default=math.inf) if "wind_limit" in met \
        else math.inf
    wind, wind_heading, wind_omega = _wind(doc["wind"], scale, problems) if "wind" in doc else (None, None, None)
    confirm = None
    if "confirm" in doc:
        cf = _keys(doc["confirm"], "confirm", _CONFIRM, problems)
        margin = _positive(cf, "margin", "confirm", problems, default=0.2)
        if not margin < 1:
            problems.append(f"confirm.margin: must be in (0, 1) (got {margin!r})")
        ints = {}
        for key, default, least in (("seeds", 4, 2), ("max_cases", 6, 1), ("workers", 2, 1), ("first_seed", 1, 0)):
            v = cf.get(key, default)
            if isinstance(v, bool) or not isinstance(v, int) or v < least:
                problems.append(f"confirm.{key}: must be a whole number >= {least} (got {v!r})")
                v = default
            ints[key] = v
        run = _positive(cf, "run_seconds", "confirm", problems, default=1200.0)
        dt = _positive(cf, "dt", "confirm", problems) if "dt" in cf else None
        confirm = ConfirmSpec(margin=margin, seeds=ints["seeds"], run_seconds=run / math.sqrt(scale), dt=dt,
                              max_cases=ints["max_cases"], workers=ints["workers"], first_seed=ints["first_seed"])
    spec = PlanSpec(path=str(path), name=str(plan.get("name", path.stem)), scenario=scenario, barge=str(barge),
                    scale=scale, t_pop_hours=t_pop, contingency_hours=contingency, alpha=alpha, alpha_table=table,
                    forecast_level=str(level), headings_deg=tuple(float(h) for h in headings),
                    mirror=bool(sc.get("mirror", False)), tp=_grid(sc, "tp", "screen", problems, None),
                    hs=_grid(sc, "hs", "screen", problems, None),
                    gamma=_positive(sc, "gamma", "screen", problems, default=3.3),
                    duration_hours=_positive(sc, "duration_hours", "screen", problems, default=3.0),
                    omega=_grid(sc, "omega", "screen", problems, {"start": 0.05, "stop": 40.0, "num": 800}),
                    points={k: tuple(float(x) for x in v) for k, v in points.items()}, criteria=tuple(crit),
                    metocean=metocean, direction=str(direction), wind_limit=wind_limit, confirm=confirm, raw=doc,
                    wind=wind, wind_heading_deg=wind_heading, wind_omega=wind_omega)
    if spec.gamma < 1.0:
        problems.append(f"screen.gamma: must be >= 1 (got {spec.gamma!r})")
    if problems:
        raise PlanFileError(path, problems)
    return spec
