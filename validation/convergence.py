"""Convergence of the FEM end forces with the number of elements (issue #2: error falls as N^-2).

Each line is solved with N = 5 ... 400 elements and its end forces compared with the closed-form
elastic catenary (``mooring.catenary``); the errors are plotted log-log against an N^-2 reference
and the slope of log(error) vs log(N) is fitted by least squares.

Lines:

* suspended: 400 m horizontal, 145.6 m vertical span (chord at 20 deg), L = 480 m, EA = 100 MN,
  w = 1000 N/m (the suspended case of tests/test_fem.py);
* grounded: the OC3-Hywind line in its moored position (Jonkman 2010, NREL/TP-500-47535: spans
  848.67 m / 250 m, L = 902.2 m, EA = 384.243 MN, w = 698.094 N/m) on a frictionless seabed with a
  stiff contact (delta_c = 1e-6 depth) so that the penalty bias stays below the discretisation error;
* the same grounded line with the default contact (delta_c = 1e-4 depth). Its end forces converge
  like the others down to the penalty bias (~1.2e-4 of the tension, from 100 elements on), where
  they level off; it is shown, not fitted. (Before the contact plane was raised by the resting
  penetration, the anchor sat 1.25 delta_c above the resting grounded nodes and its force carried a
  spurious downward term that grew with N to ~0.5 %; tests/test_fem.py keeps it fixed.)

Expected slopes: -2 for the suspended line (smooth solution); on the seabed the touchdown falls
between nodes at a position that changes with N, which scatters the errors about the N^-2 trend.

Touchdown stiffness (issue 8): the fairlead stiffness of the paper's 2000-ton line (Bae et al.
2021, Section 5: 9.55 m, EA 4040 N, 0.304 kg/m, steel-chain diameter 7.02 mm in fresh water, 3.2 m
deep, pretension 24.515 N; validation/data/mooring_table3.toml) is swept over fairlead offsets of
+-0.1 m in surge and compared with MoorPy's analytic stiffness (``moorpy.Catenary.catenary``,
``stiffnessB``). While the FEM's touchdown sat on a node, its nodes lifted off the seabed one at a time
and its own consistent tangent (``touchdown_tangent="discrete"``) was a saw-tooth around the continuous
stiffness (horizontal -10 % .. +11 % and vertical -15 % .. +17 % at the paper's 20 elements); with the
moving touchdown of issue 26 (mooring/kernel/touchdown.py) it follows the continuum (the table's discrete
columns). The forces are right to 2.2e-3 at 20 elements. The default tangent of a line resting on the seabed
from its anchor is the elastic catenary's at the FEM's fairlead force
(``mooring.fem.touchdown_stiffness``): smooth, and within 0.2 % of MoorPy's along the sweep at 20
elements. Both are shown.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import mooring
from mooring import catenary

from .common import (Status, StudyConfigError, Table, check_count, check_positive, count, floats, prepare_out_dir,
                     write_json)

NAME = "convergence"
TITLE = "Convergence of the FEM end forces with the number of elements"
EXPECTED_WARNINGS = (
    ("MooringWarning", r"end forces are off by about \d+(\.\d+)?% \(against the closed-form catenary\) at "
                       r"n_elements=[5-9] ",
     "the study solves its lines from 5 elements up on purpose (the coarse end of the fitted slopes); the coarse-mesh "
     "check (mooring.mesh_error) says so where 5 elements are more than 2 % off (the grounded line: 2.1 %)"),
)
"""Warnings this study raises by design (validation.runner)."""

SUSPENDED_SLOPE_RANGE = (-2.1, -1.9)
"""Fitted slope of a smooth suspended line: second order, tight (measured -2.00)."""
GROUNDED_SLOPE_RANGE = (-2.6, -1.4)
"""Fitted slope of the fairlead-force error on the seabed: second order on average, scattered by
the touchdown position between nodes (measured about -2 with factor-2 scatter of single points)."""


@dataclass(frozen=True)
class LineCase:
    """One line of the convergence study (spans from the anchor to the fairlead, m)."""

    name: str
    horizontal_span: float
    vertical_span: float
    length: float
    ea: float
    weight: float
    seabed: bool = False
    penetration_fraction: float | None = None   # delta_c / depth; None: the library default
    fit: bool = True                            # fit a slope (False: shown only)

    def __post_init__(self):
        for name in ("horizontal_span", "vertical_span", "length", "weight"):
            check_positive(f"{self.name}: {name}", getattr(self, name))
        if not self.ea > 0:
            raise StudyConfigError(f"{self.name}: ea must be positive, got {self.ea!r}")


SUSPENDED = LineCase("suspended (20 deg chord, EA 100 MN)", 400.0, 145.6, 480.0, 100e6, 1000.0)
GROUNDED = LineCase("grounded, OC3 line, stiff contact (delta_c = 1e-6 depth)", 853.87 - 5.2, 250.0, 902.2,
                    384.243e6, 698.094, seabed=True, penetration_fraction=1e-6)
GROUNDED_DEFAULT = LineCase("grounded, OC3 line, default contact (delta_c = 1e-4 depth)", 853.87 - 5.2, 250.0,
                            902.2, 384.243e6, 698.094, seabed=True, fit=False)


@dataclass(frozen=True)
class StiffnessLine:
    """The line of the touchdown-stiffness sweep (the paper's 2000-ton crane line, Section 5)."""

    length: float = 9.55
    ea: float = 4040.0
    mass_per_length: float = 0.304
    diameter: float = 0.00702
    water_density: float = 1000.0
    depth: float = 3.2
    fairlead_depth: float = 0.075
    pretension: float = 24.515


PAPER_LINE = StiffnessLine()


@dataclass(frozen=True)
class Config:
    """Parameters: the lines and the numbers of elements; the stiffness sweep's offsets and N."""

    lines: tuple[LineCase, ...] = (SUSPENDED, GROUNDED, GROUNDED_DEFAULT)
    n_values: tuple[int, ...] = (5, 7, 10, 14, 20, 28, 40, 57, 80, 113, 160, 226, 320, 400)
    stiffness_line: StiffnessLine = PAPER_LINE
    stiffness_offsets: tuple[float, ...] = tuple(float(x) for x in np.round(np.linspace(-0.1, 0.1, 81), 6))
    stiffness_n_values: tuple[int, ...] = (20, 40, 80, 160)

    def __post_init__(self):
        if len(self.n_values) < 2:
            raise StudyConfigError(f"n_values needs at least two values to fit a slope, got {self.n_values!r}")
        for n in self.n_values:
            check_count("n_values", n)
        if not self.lines:
            raise StudyConfigError(f"lines must not be empty, got {self.lines!r}")


def quick_config() -> Config:
    """A short form for the tests: the two fitted lines at 10-160 elements; a coarser sweep."""
    return Config(lines=(SUSPENDED, GROUNDED), n_values=(10, 20, 40, 80, 160),
                  stiffness_offsets=tuple(float(x) for x in np.round(np.linspace(-0.1, 0.1, 41), 6)),
                  stiffness_n_values=(20, 80))


@dataclass(frozen=True)
class Series:
    """Errors of one line vs N, relative to the closed-form fairlead tension."""

    name: str
    n_values: tuple[int, ...]
    fairlead_error: tuple[float, ...]
    anchor_error: tuple[float, ...]
    end_error: tuple[float, ...]                 # the larger of the two
    fairlead_slope: float                        # fitted d log(error) / d log(N); nan if not fitted
    end_slope: float
    fitted: bool
    slope_range: tuple[float, float] | None      # accepted range of fairlead_slope (None: not checked)
    within_range: bool


@dataclass(frozen=True)
class StiffnessSweep:
    """FEM fairlead stiffness vs MoorPy's analytic one along a surge sweep of the fairlead.

    ``horizontal_deviation[i][j]`` = K_xx,FEM / K_xx,MoorPy - 1 at ``n_values[i]`` elements and
    ``offsets[j]`` (m, from the pose of the pretension); ``vertical_deviation`` the same for K_zz.
    These are the default (closed-form) touchdown tangent; ``discrete_*`` the FEM's own consistent one.
    """

    anchor_distance: float                       # horizontal, m, for the pretension (MoorPy)
    offsets: tuple[float, ...]
    n_values: tuple[int, ...]
    moorpy_horizontal: tuple[float, ...]         # K_xx, N/m
    moorpy_vertical: tuple[float, ...]           # K_zz, N/m
    horizontal_deviation: tuple[tuple[float, ...], ...]
    vertical_deviation: tuple[tuple[float, ...], ...]
    tension_deviation: tuple[tuple[float, ...], ...]
    max_horizontal_deviation: tuple[float, ...]  # per N
    max_vertical_deviation: tuple[float, ...]
    discrete_horizontal_deviation: tuple[tuple[float, ...], ...]
    discrete_vertical_deviation: tuple[tuple[float, ...], ...]
    discrete_max_horizontal_deviation: tuple[float, ...]
    discrete_max_vertical_deviation: tuple[float, ...]


@dataclass(frozen=True)
class Result:
    config: Config
    series: tuple[Series, ...]
    stiffness: StiffnessSweep | None = None      # None without MoorPy (the validation extra)


def fitted_slope(n_values, errors) -> float:
    """Least-squares slope of log(error) against log(N)."""
    return float(np.polyfit(np.log(np.asarray(n_values, float)), np.log(np.asarray(errors, float)), 1)[0])


def end_force_errors(line: LineCase, n_elements: int) -> tuple[float, float]:
    """(fairlead, anchor) force errors |F_FEM - F_closed| / T_fairlead of ``line`` with ``n_elements``."""
    bed = None
    if line.seabed:
        pen = None if line.penetration_fraction is None else line.penetration_fraction * line.vertical_span
        bed = mooring.Seabed(depth=line.vertical_span, penetration=pen)
    sol = mooring.solve_static(mooring.LineType(ea=line.ea, submerged_weight=line.weight), length=line.length,
                               anchor=(0.0, 0.0, -line.vertical_span), fairlead=(line.horizontal_span, 0.0, 0.0),
                               n_elements=n_elements, seabed=bed)
    ref = catenary.solve(line.horizontal_span, line.vertical_span, line.length, line.ea, line.weight,
                         seabed=line.seabed)
    fair = np.array([-ref.horizontal_force, 0.0, -ref.vertical_force])
    anch = np.array([ref.anchor_horizontal_force, 0.0, ref.anchor_vertical_force])
    t = ref.fairlead_tension
    return float(np.linalg.norm(sol.fairlead_force - fair) / t), float(np.linalg.norm(sol.anchor_force - anch) / t)


def stiffness_sweep(line: StiffnessLine, offsets, n_values) -> StiffnessSweep:
    """Sweep the fairlead in surge around the pretension pose; FEM tangent vs MoorPy (analytic)."""
    import os
    os.environ.setdefault("PYTHONBREAKPOINT", "0")     # MoorPy 1.3 has bare breakpoint() calls
    from moorpy.Catenary import catenary as moorpy_catenary
    from scipy.optimize import brentq

    lt = mooring.LineType(ea=line.ea, mass_per_length=line.mass_per_length, diameter=line.diameter)
    w = lt.weight_in_water(line.water_density)
    zf = line.depth - line.fairlead_depth

    def moorpy(x):
        out = moorpy_catenary(x, zf, line.length, line.ea, w, CB=0.0, Tol=1e-12, MaxIter=500)
        return math.hypot(out[2], out[3]), out[4]["stiffnessB"]

    x0 = brentq(lambda x: moorpy(x)[0] - line.pretension, 0.5 * line.length, line.length + 0.1 * line.length,
                xtol=1e-12)
    refs = [moorpy(x0 + dx) for dx in offsets]
    kx = [float(k[0, 0]) for _, k in refs]
    kz = [float(k[1, 1]) for _, k in refs]
    dev = {tangent: ([], []) for tangent in mooring.fem.TOUCHDOWN_TANGENTS}
    dev_t = []
    for n in n_values:
        for tangent, (dev_x, dev_z) in dev.items():
            fem = mooring.CatenaryLine(lt, line.length, int(n), mooring.Seabed(depth=line.depth),
                                       water_density=line.water_density, touchdown_tangent=tangent)
            rows = [fem.solve((0.0, 0.0, -line.depth), (x0 + dx, 0.0, -line.fairlead_depth)) for dx in offsets]
            dev_x.append(floats([-s.stiffness[0, 0] / k - 1.0 for s, k in zip(rows, kx)]))
            dev_z.append(floats([-s.stiffness[2, 2] / k - 1.0 for s, k in zip(rows, kz)]))
        dev_t.append(floats([s.fairlead_tension / t - 1.0 for s, (t, _) in zip(rows, refs)]))

    def largest(devs):
        return floats([np.max(np.abs(d)) for d in devs])

    (cx, cz), (dx_, dz_) = dev["closed_form"], dev["discrete"]
    return StiffnessSweep(anchor_distance=float(x0), offsets=floats(offsets), n_values=tuple(int(n) for n in n_values),
                          moorpy_horizontal=floats(kx), moorpy_vertical=floats(kz),
                          horizontal_deviation=tuple(cx), vertical_deviation=tuple(cz),
                          tension_deviation=tuple(dev_t),
                          max_horizontal_deviation=largest(cx), max_vertical_deviation=largest(cz),
                          discrete_horizontal_deviation=tuple(dx_), discrete_vertical_deviation=tuple(dz_),
                          discrete_max_horizontal_deviation=largest(dx_), discrete_max_vertical_deviation=largest(dz_))


def run(config: Config = Config()) -> Result:
    series = []
    for line in config.lines:
        errs = np.array([end_force_errors(line, n) for n in config.n_values])
        fair, anch = errs[:, 0], errs[:, 1]
        end = np.maximum(fair, anch)
        if line.fit:
            slope_f, slope_e = fitted_slope(config.n_values, fair), fitted_slope(config.n_values, end)
            rng = SUSPENDED_SLOPE_RANGE if not line.seabed else GROUNDED_SLOPE_RANGE
            ok = rng[0] <= slope_f <= rng[1]
        else:
            slope_f = slope_e = math.nan
            rng, ok = None, True
        series.append(Series(name=line.name, n_values=tuple(int(n) for n in config.n_values),
                             fairlead_error=floats(fair), anchor_error=floats(anch), end_error=floats(end),
                             fairlead_slope=slope_f, end_slope=slope_e, fitted=line.fit, slope_range=rng,
                             within_range=ok))
    try:
        import moorpy  # noqa: F401
    except ImportError:
        sweep = None
    else:
        sweep = stiffness_sweep(config.stiffness_line, config.stiffness_offsets, config.stiffness_n_values)
    return Result(config=config, series=tuple(series), stiffness=sweep)


STIFFNESS_TOLERANCE = 0.01
"""Largest accepted |K_FEM / K_MoorPy - 1| of the default tangent along the touchdown sweep, at every N
(measured 0.16 % at the paper's 20 elements; the discrete tangent's saw-tooth is 10-17 % there)."""


def status(result: Result) -> Status:
    """ok when every fitted slope is within its accepted range and the default touchdown tangent is
    within STIFFNESS_TOLERANCE of MoorPy's along the sweep."""
    checked = [s for s in result.series if s.slope_range is not None]
    flags = [s.within_range for s in checked]
    parts = [f"{count(flags)} fitted slopes within their accepted ranges"]
    sw = result.stiffness
    if sw is not None:
        worst = max(max(sw.max_horizontal_deviation), max(sw.max_vertical_deviation))
        flags.append(worst <= STIFFNESS_TOLERANCE)
        parts.append(f"touchdown stiffness within {worst:.2%} of MoorPy (tolerance {STIFFNESS_TOLERANCE:.0%})")
    return Status(all(flags), "; ".join(parts))


def tables(result: Result) -> list[Table]:
    ns = result.config.n_values
    rows = tuple((s.name, s.fairlead_slope, s.end_slope,
                  "-" if s.slope_range is None else f"[{s.slope_range[0]:g}, {s.slope_range[1]:g}]",
                  s.within_range) for s in result.series)
    err_rows = tuple((n,) + tuple(x for s in result.series for x in (s.fairlead_error[i], s.anchor_error[i]))
                     for i, n in enumerate(ns))
    err_cols = ("N",) + tuple(f"{s.name}: {end}" for s in result.series for end in ("fairlead", "anchor"))
    return [Table("Fitted slopes of log(error) vs log(N)",
                  ("line", "fairlead-force slope", "end-force slope", "accepted fairlead slope", "within range"),
                  rows, f"Least squares over N = {ns[0]}..{ns[-1]}. Ranges: suspended {SUSPENDED_SLOPE_RANGE} "
                        f"(smooth, second order); grounded {GROUNDED_SLOPE_RANGE} (touchdown between nodes "
                        "scatters the errors). The default-contact line's anchor error grows with N (see "
                        "the module doc) and is not fitted."),
            Table("Force errors / T_fairlead", err_cols, err_rows)] + _stiffness_tables(result.stiffness)


def _stiffness_tables(sweep: StiffnessSweep | None) -> list[Table]:
    if sweep is None:
        return []
    rows = tuple((n, sweep.max_horizontal_deviation[i], sweep.max_vertical_deviation[i],
                  sweep.discrete_max_horizontal_deviation[i], sweep.discrete_max_vertical_deviation[i],
                  float(np.max(np.abs(sweep.tension_deviation[i]))))
                 for i, n in enumerate(sweep.n_values))
    return [Table("Touchdown stiffness along a +-0.1 m surge sweep: FEM vs MoorPy (paper's 2000-ton line)",
                  ("N", "max |K_xx / K_xx,MoorPy - 1|", "max |K_zz / K_zz,MoorPy - 1|",
                   "discrete tangent: K_xx", "discrete tangent: K_zz", "max |T / T_MoorPy - 1|"), rows,
                  f"Anchor {sweep.anchor_distance:.4f} m from the fairlead (pretension from MoorPy). The default "
                  "tangent (the elastic catenary's at the FEM's fairlead force) is smooth; so is the FEM's own "
                  "consistent tangent since the moving touchdown (it was a saw-tooth while the touchdown sat on a "
                  "node). The forces are continuous.")]


def report(result: Result, out_dir) -> list:
    from matplotlib.figure import Figure

    out = prepare_out_dir(out_dir)
    fig = Figure(figsize=(11, 4.6), layout="constrained")
    ax_f, ax_e = fig.subplots(1, 2, sharey=True)
    ns = np.asarray(result.config.n_values, float)
    for i, s in enumerate(result.series):
        lab = s.name + (f" (slope {s.fairlead_slope:.2f})" if s.fitted else "")
        ax_f.loglog(ns, s.fairlead_error, "o-", color=f"C{i}", ms=4, label=lab)
        lab = s.name + (f" (slope {s.end_slope:.2f})" if s.fitted else " (not fitted)")
        ax_e.loglog(ns, s.end_error, "o-", color=f"C{i}", ms=4, label=lab)
    first = result.series[0].fairlead_error[0]
    for ax in (ax_f, ax_e):
        ax.loglog(ns, 0.5 * first * (ns / ns[0]) ** -2.0, "k--", lw=1, label="N^-2 reference")
        ax.grid(alpha=0.3, which="both")
        ax.set_xlabel("number of elements N")
        ax.legend(fontsize=7)
    ax_f.set(ylabel="|F_FEM - F_closed form| / T_fairlead", title="fairlead force")
    ax_e.set(title="end force (worse of fairlead and anchor)")
    fig.suptitle("FEM end-force error vs number of elements (closed-form catenary reference)", fontsize=10)
    path = out / f"{NAME}.png"
    fig.savefig(path, dpi=110)
    files = [path]
    if result.stiffness is not None:
        files.append(_stiffness_figure(result.stiffness, out))
    return files + [write_json(result, out / f"{NAME}.json")]


def _stiffness_figure(sweep: StiffnessSweep, out):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 4.2), layout="constrained")
    ax_x, ax_z = fig.subplots(1, 2, sharex=True)
    dx = 100.0 * np.asarray(sweep.offsets)
    for i, n in enumerate(sweep.n_values):
        for ax, smooth, disc in ((ax_x, sweep.horizontal_deviation[i], sweep.discrete_horizontal_deviation[i]),
                                 (ax_z, sweep.vertical_deviation[i], sweep.discrete_vertical_deviation[i])):
            ax.plot(dx, 100.0 * np.asarray(smooth), color=f"C{i}", lw=1.6, label=f"N = {n} (default tangent)")
            ax.plot(dx, 100.0 * np.asarray(disc), color=f"C{i}", lw=0.8, ls="--",
                    label=f"N = {n} (discrete tangent)")
    for ax, name in ((ax_x, "K_xx (surge)"), (ax_z, "K_zz (heave)")):
        ax.axhline(0.0, color="k", lw=0.8)
        ax.grid(alpha=0.3)
        ax.set(xlabel="fairlead surge offset from the pretension pose (cm)",
               ylabel=f"{name}: FEM / MoorPy - 1 (%)", title=f"fairlead stiffness {name}")
        ax.legend(fontsize=7)
    fig.suptitle("Paper's 2000-ton line: FEM fairlead stiffness vs MoorPy's analytic stiffness "
                 "(solid: default closed-form touchdown tangent; dashed: the FEM's discrete tangent)", fontsize=10)
    path = out / f"{NAME}_stiffness.png"
    fig.savefig(path, dpi=110)
    return path
