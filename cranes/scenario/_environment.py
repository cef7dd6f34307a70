"""The sea in a scenario file: ``[waves]`` and ``[current]`` (read and written; docs/scenario_format.md).

``[waves]``  ``kind = "none" | "regular" | "irregular"`` (required in the table), ``heading`` or
``heading_deg`` (direction the waves travel towards, from global +x; default 0), ``ramp`` (s,
default 0), ``water_depth`` (m; default the ``[seabed]`` depth, else deep water), ``drift`` ("auto",
"newman", "mean", "none": the wave drift force, :mod:`cranes.loads.drift`);
regular: ``height`` (m, crest to trough), ``period`` (s), ``phase``/``phase_deg`` (default 0);
irregular: ``spectrum = "jonswap" | "pierson_moskowitz" | "table"``, ``hs`` (m), ``tp`` (s),
``gamma`` (JONSWAP, default 3.3), ``table = {omegas = [...], values = [...]}`` (rad/s, m^2 s/rad),
``seed`` (default 0), ``components`` (default 200), ``discretisation = "random" | "fft"``,
``duration`` (s, the FFT grid), ``omega_min``, ``omega_max`` (rad/s), ``spreading`` (cos-2s s).

``[current]``  ``speed`` (m/s, required), ``heading``/``heading_deg`` (towards), ``profile =
{depths = [...], factors = [...]}`` (m below the surface from 0; fractions of ``speed``),
``hull_drag_coefficients = [C_x, C_y]`` (default [1, 1]).
"""
from __future__ import annotations

try:
    import tomllib
except ImportError:          # Python 3.10
    import tomli as tomllib

import math

from ._checks import _attempt
from ..hydro.waves import Current, IrregularWave, RegularWave
from ..hydro.wind import PROFILES, SPECTRA, Wind

__all__ = ["read_environment", "environment_toml"]

_WAVE_COMMON = ("kind", "heading", "heading_deg", "ramp", "water_depth", "drift")
_WAVE_KEYS = {"none": (), "regular": ("height", "period", "phase", "phase_deg"),
              "irregular": ("spectrum", "hs", "tp", "gamma", "table", "seed", "components", "discretisation",
                            "duration", "omega_min", "omega_max", "spreading")}
_CURRENT_KEYS = ("speed", "heading", "heading_deg", "profile", "hull_drag_coefficients")
_WIND_KEYS = ("speed", "heading", "heading_deg", "height", "averaging", "profile", "alpha", "roughness", "spectrum",
              "intensity", "table", "seed", "gust_duration", "gust_dt", "air_density", "hull_drag", "scale")


def _waves(c, doc, seabed_depth):
    if "waves" not in doc:
        return None
    t, p = doc["waves"], "waves"
    if not isinstance(t, dict):
        return c.add(p, "must be a table", t)
    kind = c.string(t, "kind", p, choices=tuple(_WAVE_KEYS)) if "kind" in t else c.add(
        "waves.kind", "missing (required: 'none', 'regular' or 'irregular')")
    if kind is None:
        return None
    if not c.keys(t, p, _WAVE_COMMON + _WAVE_KEYS[kind]) or kind == "none":
        return None
    heading = c.angle(t, p, "heading", required=False)
    ramp = c.number(t, "ramp", p, default=0.0, nonnegative=True, unit="s")
    depth = c.number(t, "water_depth", p, default=seabed_depth or math.inf, positive=True, allow_inf=True,
                     unit="m")
    drift = c.string(t, "drift", p, default="auto", choices=("auto", "newman", "mean", "none"))
    if drift is None:
        return None
    if kind == "regular":
        for k in ("height", "period"):
            if k not in t:
                c.add(f"waves.{k}", "missing (required for kind = 'regular')")
        h = c.number(t, "height", p, nonnegative=True, unit="m")
        per = c.number(t, "period", p, positive=True, unit="s")
        phase = c.angle(t, p, "phase", required=False)
        if None in (h, per, heading, ramp, depth, phase):
            return None
        return _attempt(c, p, lambda: RegularWave(h, per, heading, phase, ramp, depth, drift))
    spec = c.string(t, "spectrum", p, default="jonswap", choices=("jonswap", "pierson_moskowitz", "table"))
    kw = {}
    if spec == "table":
        for k in ("hs", "tp", "gamma"):
            if k in t:
                c.add(f"waves.{k}", "not used with spectrum = 'table' (the table gives the spectrum)", t[k])
        tab = t.get("table")
        if tab is None:
            c.add("waves.table", "missing (required for spectrum = 'table')")
        elif c.keys(tab, "waves.table", ("omegas", "values"), ("omegas", "values")):
            om = c.vector(tab, "omegas", "waves.table", len(tab.get("omegas", []) or [0]), nonnegative=True)
            va = c.vector(tab, "values", "waves.table", len(tab.get("values", []) or [0]), nonnegative=True)
            if om is not None and va is not None:
                kw.update(table_omegas=om, table_values=va)
    elif spec is not None:
        if "table" in t:
            c.add("waves.table", f"only used with spectrum = 'table' (spectrum is {spec!r})", t["table"])
        for k in ("hs", "tp"):
            if k not in t:
                c.add(f"waves.{k}", f"missing (required for spectrum = {spec!r})")
        kw.update(hs=c.number(t, "hs", p, positive=True, unit="m"), tp=c.number(t, "tp", p, positive=True, unit="s"))
        if spec == "jonswap":
            kw["gamma"] = c.number(t, "gamma", p, default=3.3)
        elif "gamma" in t:
            c.add("waves.gamma", "only used with spectrum = 'jonswap'", t["gamma"])
    kw.update(seed=c.integer(t, "seed", p, default=0), n_components=c.integer(t, "components", p, default=200,
                                                                                positive=True),
              discretisation=c.string(t, "discretisation", p, default="random", choices=("random", "fft")),
              duration=c.number(t, "duration", p, default=None, positive=True, unit="s"),
              omega_min=c.number(t, "omega_min", p, default=None, positive=True, unit="rad/s"),
              omega_max=c.number(t, "omega_max", p, default=None, positive=True, unit="rad/s"),
              spreading=c.number(t, "spreading", p, default=None, positive=True))
    if kw["seed"] is not None and kw["seed"] < 0:
        c.add("waves.seed", "must be a non-negative integer", kw["seed"])
        return None
    required = [kw.get(k) for k in ("seed", "n_components", "discretisation")] + [spec, heading, ramp, depth]
    optional = [(k, kw.get(k)) for k in ("duration", "omega_min", "omega_max", "spreading", "gamma", "hs", "tp")]
    if None in required or any(v is None and k in t for k, v in optional) or \
            (spec == "table" and "table_omegas" not in kw) or (spec != "table" and None in (kw["hs"], kw["tp"])):
        return None
    return _attempt(c, p, lambda: IrregularWave(spectrum=spec, heading=heading, ramp=ramp, depth=depth, drift=drift,
                                                **kw))


def _current(c, doc):
    if "current" not in doc:
        return None
    t, p = doc["current"], "current"
    if not c.keys(t, p, _CURRENT_KEYS, ("speed",)):
        return None
    speed = c.number(t, "speed", p, nonnegative=True, unit="m/s")
    heading = c.angle(t, p, "heading", required=False)
    cd = c.vector(t, "hull_drag_coefficients", p, 2, default=(1.0, 1.0), nonnegative=True)
    depths, factors = (), ()
    if "profile" in t:
        prof, pp = t["profile"], "current.profile"
        if not c.keys(prof, pp, ("depths", "factors"), ("depths", "factors")):
            return None
        n = len(prof.get("depths", [])) if isinstance(prof.get("depths"), list) else 1
        depths = c.vector(prof, "depths", pp, max(n, 1), nonnegative=True)
        factors = c.vector(prof, "factors", pp, max(n, 1), nonnegative=True)
        if depths is None or factors is None:
            return None
    if None in (speed, heading, cd):
        return None
    return _attempt(c, p, lambda: Current(speed, heading, depths, factors, cd))


def _wind(c, doc):
    if "wind" not in doc:
        return None
    t, p = doc["wind"], "wind"
    if not c.keys(t, p, _WIND_KEYS, ("speed",)):
        return None
    kw = dict(speed=c.number(t, "speed", p, nonnegative=True, unit="m/s"),
              heading=c.angle(t, p, "heading", required=False),
              height=c.number(t, "height", p, default=10.0, positive=True, unit="m"),
              averaging=c.number(t, "averaging", p, default=3600.0, positive=True, unit="s"),
              profile=c.string(t, "profile", p, default="npd", choices=PROFILES),
              alpha=c.number(t, "alpha", p, default=0.12, nonnegative=True),
              roughness=c.number(t, "roughness", p, default=1e-4, positive=True, unit="m"),
              intensity=c.number(t, "intensity", p, default=0.1, positive=True),
              seed=c.integer(t, "seed", p, default=0),
              gust_duration=c.number(t, "gust_duration", p, default=3600.0, positive=True, unit="s"),
              gust_dt=c.number(t, "gust_dt", p, default=0.25, positive=True, unit="s"),
              air_density=c.number(t, "air_density", p, default=1.226, positive=True, unit="kg/m^3"),
              hull_drag=c.vector(t, "hull_drag", p, 2, default=(1.0, 1.0), nonnegative=True),
              scale=c.number(t, "scale", p, default=1.0, positive=True))
    spectrum = c.string(t, "spectrum", p, default="none", choices=SPECTRA + ("none",))
    if spectrum == "table":
        tab, tp = t.get("table"), "wind.table"
        if not isinstance(tab, dict) or not c.keys(tab, tp, ("frequencies", "densities"), ("frequencies", "densities")):
            return c.add(tp, "required for spectrum = 'table': { frequencies = [...] (Hz), densities = [...] "
                             "(m^2/s^2 per Hz) }") if not isinstance(tab, dict) else None
        n = len(tab["frequencies"]) if isinstance(tab["frequencies"], list) else 1
        kw["table_frequencies"] = c.vector(tab, "frequencies", tp, max(n, 1), nonnegative=True)
        kw["table_densities"] = c.vector(tab, "densities", tp, max(n, 1), nonnegative=True)
    if None in kw.values() or spectrum is None:
        return None
    return _attempt(c, p, lambda: Wind(spectrum=None if spectrum == "none" else spectrum, **kw))


def read_environment(c, doc, seabed_depth=None) -> tuple:
    """(waves, current, wind) of a parsed scenario file (None where absent); problems go to the checker ``c``."""
    return _waves(c, doc, seabed_depth), _current(c, doc), _wind(c, doc)


def _num(x):
    return "inf" if math.isinf(x) else repr(float(x))


def environment_toml(scenario) -> list:
    """TOML lines of ``[waves]``, ``[current]`` and ``[wind]`` that :func:`read_environment` reads back equal (none if absent)."""
    out = []
    w = scenario.waves
    if isinstance(w, RegularWave):
        out += ["[waves]", 'kind = "regular"', f"height = {_num(w.height)}  # m", f"period = {_num(w.period)}  # s",
                f"heading = {_num(w.heading)}  # rad, direction of travel", f"phase = {_num(w.phase)}  # rad",
                f"ramp = {_num(w.ramp)}  # s", f"water_depth = {_num(w.depth)}  # m", f'drift = "{w.drift}"', ""]
    elif isinstance(w, IrregularWave):
        out += ["[waves]", 'kind = "irregular"', f'spectrum = "{w.spectrum}"']
        if w.spectrum == "table":
            out.append("table = { omegas = [%s], values = [%s] }" % (", ".join(_num(x) for x in w.table_omegas),
                                                                     ", ".join(_num(x) for x in w.table_values)))
        else:
            out += [f"hs = {_num(w.hs)}  # m", f"tp = {_num(w.tp)}  # s"]
            if w.spectrum == "jonswap":
                out.append(f"gamma = {_num(w.gamma)}")
        out += [f"heading = {_num(w.heading)}  # rad, direction of travel", f"seed = {int(w.seed)}",
                f"components = {int(w.n_components)}", f'discretisation = "{w.discretisation}"']
        out += [f"{k} = {_num(getattr(w, k))}" for k in ("duration", "omega_min", "omega_max", "spreading")
                if getattr(w, k) is not None]
        out += [f"ramp = {_num(w.ramp)}  # s", f"water_depth = {_num(w.depth)}  # m", f'drift = "{w.drift}"', ""]
    cur = scenario.current
    if cur is not None:
        out += ["[current]", f"speed = {_num(cur.speed)}  # m/s", f"heading = {_num(cur.heading)}  # rad, towards",
                "hull_drag_coefficients = [%s]" % ", ".join(_num(x) for x in cur.hull_drag_coefficients)]
        if cur.profile_depths:
            out.append("profile = { depths = [%s], factors = [%s] }" % (
                ", ".join(_num(x) for x in cur.profile_depths), ", ".join(_num(x) for x in cur.profile_factors)))
        out.append("")
    wind = getattr(scenario, "wind", None)
    if wind is not None:
        out += ["[wind]", f"speed = {_num(wind.speed)}  # m/s, mean at height over averaging",
                f"heading = {_num(wind.heading)}  # rad, towards", f"height = {_num(wind.height)}  # m",
                f"averaging = {_num(wind.averaging)}  # s", f'profile = "{wind.profile}"', f"alpha = {_num(wind.alpha)}",
                f"roughness = {_num(wind.roughness)}  # m", f'spectrum = "{wind.spectrum or "none"}"',
                f"intensity = {_num(wind.intensity)}", f"seed = {int(wind.seed)}",
                f"gust_duration = {_num(wind.gust_duration)}  # s", f"gust_dt = {_num(wind.gust_dt)}  # s",
                f"air_density = {_num(wind.air_density)}  # kg/m^3",
                "hull_drag = [%s]" % ", ".join(_num(x) for x in wind.hull_drag),
                f"scale = {_num(wind.scale)}  # the scenario's Froude scale (the wind's numbers are full scale)"]
        if wind.spectrum == "table":
            out.append("table = { frequencies = [%s], densities = [%s] }" % (
                ", ".join(_num(x) for x in wind.table_frequencies), ", ".join(_num(x) for x in wind.table_densities)))
        out.append("")
    return out


def wind_table(wind) -> dict:
    """The ``[wind]`` table (a dict, as a scenario file's) of a :class:`cranes.hydro.wind.Wind`: what
    :func:`environment_toml` writes, read back."""
    lines = environment_toml(_WindOnly(wind))
    return tomllib.loads("\n".join(lines))["wind"]


class _WindOnly:
    waves = None
    current = None

    def __init__(self, wind):
        self.wind = wind
