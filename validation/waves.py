"""The cranes at sea (issue 10): regular-wave RAOs time domain vs frequency domain, irregular-sea statistics.

1. **RAO.** The 1200-ton crane moored alone with the BEM hydrodynamics and the hull's geometric hydrostatics
   (:func:`validation.free_decay_bem.variant` ``"bem_geometry"``: the Cummins equation from the shipped
   Capytaine database, viscous damping ratios as that study assumes them) in regular waves of 1 cm height,
   head (0 deg) and beam (90 deg) seas, at periods spanning its heave (1.08 s), pitch (1.19 s) and roll
   (1.25 s) peaks. The steady amplitude of each motion (least-squares sinusoid at the wave frequency over
   the last 10 periods, after a 5-period ramp) against :func:`cranes.hydro.rao.model_rao`: with the radiation
   fit the time domain integrates (``"fit"``: the check of the implementation, 2 %) and with the
   database's tables (``"table"``: includes the fit's own error, reported and checked at 2 % too).
   Motions below 5 % of the largest of their kind (translations, rotations) at that heading are not
   checked (the waves hardly excite them).

   **Against an independent solution** (issue 25 item 3). The band runs from the cut-off the irregular seas
   meet in the model (12.8 rad/s, 0.491 s: the databases' last frequency, above which the wave load gives
   no excitation) to 2 s (:data:`validation.rao_reference.PERIODS`, 16 periods). The reference is the
   frequency-domain RAO with the model's own mass, hydrostatic restoring, mooring tangent and viscous
   damping (:func:`cranes.hydro.rao.rao_matrices`, what the time domain integrates) and A, B, X from a
   Capytaine solution on a finer mesh the project does not ship as its database (4576 hull panels and a
   lid, :mod:`validation.rao_reference`), solved at these periods and headings themselves: no
   interpolation (:func:`cranes.hydro.rao_exact.solved_rao`). Both the time domain's steady amplitudes
   and the frequency-domain RAO of the shipped database (``"table"``) are checked against it, within 3 %.
   Rule, fixed before the numbers were seen: per heading, P is the reference's largest amplitude of the
   motion's kind (translations of the centre of mass in m/m, rotations in rad/m) over the band; a motion
   is checked at that heading if its reference amplitude exceeds 5 % of P at some period of the band (head
   seas: surge, heave, pitch; beam seas: sway, heave, roll and the yaw the crane's mass couples in), and
   then at every period, with the error |x - x_ref| / max(|x_ref|, 0.05 P): relative to the point itself
   where the response is at least 5 % of the heading's peak of its kind, and 3 % of that floor (0.15 % of
   the peak, absolute) where the waves hardly move the barge (the short periods' tails). Motions under 5 %
   of P everywhere (head-sea sway, roll, yaw: zero by symmetry) are listed in the JSON, not checked.
2. **Irregular sea.** JONSWAP Hs = 1.25 m, Tp = 7 s, gamma = 3.3 at full scale (sea state 4, "moderate",
   the lower end: floating heavy-lift operations are commonly limited to Hs 1-1.5 m), at the paper's
   model scale 1:40 by Froude scaling (:mod:`cranes.scenario.scaling`): Hs = 31.25 mm, Tp = 1.107 s, head seas
   (towards +x), 400 random components. The elevation's Hs over a long record within 2 % of the target;
   its spectrum: the record's energy in each 0.2 omega_p band from 0.6 to 2 omega_p that holds over 5 % of
   m0 within 5 % of the target's (a few components per band make the discretised spectrum itself accurate to
   a few percent there; a Welch estimate at a resolution that resolves the JONSWAP peak has one component
   per bin and scatters by 20-30 %: it is plotted, not checked); the moored 1200-ton crane's surge,
   heave and pitch spectra against |RAO|^2 S over the first-order band (0.7-1.6 omega_p; the energy over
   that band within 10 %).
3. **Uprighting in that sea** (the shipped simple hydrodynamics; the scenario's own start): per line and
   wire max / mean / std of tension and the largest motions, against the same run in calm water.
"""
from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field, replace

import numpy as np

from . import rao_reference
from .common import Status, Table, count, prepare_out_dir, write_json

NAME = "waves"
TITLE = "Waves: moored-barge RAOs (time vs frequency domain), irregular-sea statistics, the uprighting in a moderate sea"
DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
EXPECTED_WARNINGS = (
    ("CraneWarning", r"stated transverse GM .* differs by", "Table 2's GM disagrees with its hull geometry (issue 9)"),
    ("CraneWarning", r"hull shape's (displacement|waterplane area)", "the raked hull reproduces Table 2 within 1 %"),
    ("CraneWarning", r"time step", "the step check of the simple model's periods"),
    ("CraneWarning", r"wave excitation .* variance", "JONSWAP tail above the database's 12.8 rad/s"),
    ("CraneWarning", r"wire .* went slack", "the 1200-ton crane's wire carries < 1 N early in the operation; "
                                            "the waves slacken it briefly"),
)
FULL_SCALE_SEA = {"hs": 1.25, "tp": 7.0, "gamma": 3.3, "scale": 40.0}
MIN_SPECTRUM_RECORD = 300.0
"""s: the motion spectra are checked only from records this long (270 peak periods); the quick form's 40 s
estimate scatters by 20-30 % and is shown but not checked."""


@dataclass(frozen=True)
class Config:
    crane: str = "crane_1200"
    headings_deg: tuple = (0.0, 90.0)
    periods: tuple = rao_reference.PERIODS
    height: float = 0.01
    dt: float = 0.01
    settle_periods: float = 40.0
    tolerance: float = 0.02
    reference: str | None = None
    """The independent reference database (default ``validation/data/bem/<crane>_rao_reference.nc``)."""
    shipped_mesh: str | None = None
    """The shipped mesh solved at the periods (default ``validation/data/bem/<crane>_rao_shipped_mesh.nc``)."""
    reference_tolerance: float = 0.03
    reference_floor: float = 0.05
    """Fraction of the heading's largest reference amplitude of a kind: the floor of the error's denominator and
    the threshold of a checked motion (module docstring)."""
    seed: int = 1
    components: int = 400
    elevation_record: float = 1200.0
    irregular_t_end: float = 600.0
    uprighting_t_end: float = 600.0
    uprighting_advance: float = 0.0
    uprighting_dt: float = 0.01


def quick_config() -> Config:
    return Config(periods=(1.19, 1.25), headings_deg=(0.0, 90.0), settle_periods=10.0, irregular_t_end=40.0,
                  uprighting_t_end=10.0, uprighting_advance=175.0, uprighting_dt=0.02)


def sea_state(config: Config):
    """The irregular sea of section 2 at model scale (cranes.hydro.waves.IrregularWave)."""
    from cranes.scenario import scaling
    from cranes.hydro import waves

    full = waves.IrregularWave("jonswap", FULL_SCALE_SEA["hs"], FULL_SCALE_SEA["tp"], FULL_SCALE_SEA["gamma"],
                               heading=0.0, seed=config.seed, n_components=config.components, depth=3.2 * 40.0)
    return replace(scaling.scale_waves(full, 1.0 / FULL_SCALE_SEA["scale"]), ramp=5.0)


@dataclass(frozen=True)
class RaoPoint:
    heading_deg: float
    period: float
    time_domain: tuple
    rao_fit: tuple
    rao_table: tuple
    checked: tuple
    rao_reference: tuple = ()
    """The independent reference's amplitudes (6,) (module docstring)."""
    reference_checked: tuple = ()
    reference_scale: tuple = ()
    """The error's denominator per motion (6,): max(|x_ref|, floor P)."""
    rao_shipped_mesh: tuple = ()
    """The frequency domain on the shipped database's mesh solved at this period (6,): against ``rao_table`` the
    interpolation's share of its error, against ``rao_reference`` the mesh's (:mod:`validation.rao_reference`)."""


@dataclass(frozen=True)
class Result:
    config: Config
    points: tuple
    hs_target: float
    hs_elevation: float
    elevation_spectrum_error: float
    motion_energy_ratio: dict
    spectra: dict = field(default_factory=dict)
    uprighting: dict = field(default_factory=dict)
    wall_seconds: float = 0.0


def _bem_scenario(crane):
    import cranes
    from .free_decay_bem import variant

    return variant(cranes.load_scenario(f"moored_{crane.split('_')[1]}"), "bem_geometry")


def steady_amplitude(t, y, omega) -> float:
    """Amplitude of the least-squares fit a cos(omega t) + b sin(omega t) + c."""
    G = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    c = np.linalg.lstsq(G, y, rcond=None)[0]
    return float(math.hypot(c[0], c[1]))


def reference_rule(amplitudes, floor: float) -> tuple:
    """(checked (n, 6) bool, scale (n, 6)) for one heading's reference amplitudes (n periods, 6 motions): the
    module docstring's rule (P per kind over the band; checked where a motion exceeds ``floor`` P at some
    period; denominators max(|x_ref|, ``floor`` P))."""
    a = np.abs(np.asarray(amplitudes, dtype=float))
    peak = np.empty(6)
    peak[:3], peak[3:] = a[:, :3].max(), a[:, 3:].max()
    excited = (a > floor * peak).any(axis=0)
    return np.broadcast_to(excited, a.shape).copy(), np.maximum(a, floor * peak)


def _rao_points(config):
    import cranes
    from cranes.hydro import rao
    from cranes.hydro import rao_exact
    from cranes.hydro import waves

    base = _bem_scenario(config.crane)
    ref_db = rao_reference.load_reference(config.crane, config.reference)
    mesh_db = rao_reference.load_reference(config.crane, config.shipped_mesh
                                           or rao_reference.shipped_mesh_path(config.crane))
    out = []
    for hd in config.headings_deg:
        rows = []
        for T in config.periods:
            w = 2 * math.pi / T
            sc = replace(base, waves=waves.RegularWave(config.height, T, math.radians(hd), ramp=5 * T, depth=3.2,
                                                       drift="none"))
            m = cranes.build(sc)
            m.equilibrium()
            t_end = round((5 + config.settle_periods + 10) * T / config.dt) * config.dt
            r = m.simulate(t_end, config.dt)
            sel = r.time >= t_end - 10 * T
            td = [steady_amplitude(r.time[sel], r.motion[0][sel, j], w) / (config.height / 2) for j in range(6)]
            fit = rao.model_rao(m, config.crane, math.radians(hd), [w], radiation="fit").amplitude()[0]
            tab = rao.model_rao(m, config.crane, math.radians(hd), [w], radiation="table").amplitude()[0]
            ref = rao_exact.solved_rao(m, config.crane, math.radians(hd), ref_db, periods=[T]).amplitude()[0]
            mesh = rao_exact.solved_rao(m, config.crane, math.radians(hd), mesh_db, periods=[T]).amplitude()[0]
            rows.append((hd, T, td, fit, tab, ref, mesh))
        # which motions are excited at this heading: 5 % of the largest of their kind over the sweep
        peak_t = max(max(r[3][:3]) for r in rows)
        peak_r = max(max(r[3][3:]) for r in rows)
        ref_checked, ref_scale = reference_rule([r[5] for r in rows], config.reference_floor)
        for i, (hd_, T, td, fit, tab, ref, mesh) in enumerate(rows):
            checked = tuple(bool(fit[j] > 0.05 * (peak_t if j < 3 else peak_r)) for j in range(6))
            out.append(RaoPoint(hd_, T, tuple(td), tuple(float(x) for x in fit), tuple(float(x) for x in tab), checked,
                                rao_reference=tuple(float(x) for x in ref),
                                reference_checked=tuple(bool(c) for c in ref_checked[i]),
                                reference_scale=tuple(float(x) for x in ref_scale[i]),
                                rao_shipped_mesh=tuple(float(x) for x in mesh)))
    return tuple(out)


def _welch(y, dt, nseg):
    from scipy.signal import welch

    f, p = welch(y, fs=1.0 / dt, nperseg=nseg)
    return 2 * math.pi * f, p / (2 * math.pi)


def _irregular(config):
    import cranes
    from cranes.hydro import rao
    from cranes.hydro import waves

    sea = sea_state(config)
    comp = waves.components(sea)
    dt = 0.02
    t = np.arange(0.0, config.elevation_record, dt)
    eta = waves.elevation(comp, 0.0, 0.0, t)
    steady = t >= 2 * sea.ramp
    hs = waves.significant_height(eta[steady])
    wp = 2 * math.pi / sea.tp
    bands = band_energies(eta[steady], dt, sea)
    spec_err = max(abs(e) for frac, e in bands if frac > 0.05)
    w, p = _welch(eta[steady], dt, 512)
    # the moored 1200-ton crane in that sea: motion spectra against |RAO|^2 S
    sc = replace(_bem_scenario(config.crane), waves=replace(sea, drift="none"))
    m = cranes.build(sc)
    m.equilibrium()
    r = m.simulate(config.irregular_t_end, config.dt, record_interval=dt)
    keep = r.time >= min(20.0, 0.3 * config.irregular_t_end)      # past the ramp and the start's transient
    nseg = max(16, min(512, int(keep.sum()) // 2))
    ratios, spectra = {}, {"omega": None}
    R = rao.model_rao(m, config.crane, 0.0, np.maximum(w, 1e-3), radiation="fit").amplitude()
    for j in (0, 2, 4):
        wm, pm = _welch(r.motion[0, keep, j] - r.motion[0, keep, j].mean(), dt, nseg)
        pred = np.interp(wm, w, R[:, j] ** 2 * sea.density(w))
        sel = (wm > 0.7 * wp) & (wm < 1.6 * wp)
        ratios[DOF_NAMES[j]] = float(np.trapezoid(pm[sel], wm[sel]) / np.trapezoid(pred[sel], wm[sel]))
        spectra[DOF_NAMES[j]] = (wm.tolist(), pm.tolist(), pred.tolist())
    spectra["elevation"] = (w.tolist(), p.tolist(), sea.density(w).tolist())
    return sea, hs, spec_err, ratios, spectra


def band_energies(eta, dt, sea, edges=np.arange(0.6, 2.01, 0.2)) -> list:
    """[(fraction of m0 the target puts in the band, relative error of the record's energy there)] for bands
    ``edges`` (multiples of omega_p): the record's periodogram summed over each band (its resolution 2 pi /
    duration is far below the band width) against the integral of S."""
    e = np.asarray(eta, dtype=float) - np.mean(eta)
    n = e.size
    power = 2.0 * np.abs(np.fft.rfft(e)) ** 2 / n ** 2
    w = 2 * math.pi * np.fft.rfftfreq(n, dt)
    wp = 2 * math.pi / sea.tp
    lo, hi = sea.band()
    wq = np.linspace(lo, hi, 200001)
    m0 = np.trapezoid(sea.density(wq), wq)
    out = []
    for a, b in zip(edges[:-1] * wp, edges[1:] * wp):
        q = (wq >= a) & (wq < b)
        target = np.trapezoid(sea.density(wq[q]), wq[q])
        out.append((float(target / m0), float(power[(w >= a) & (w < b)].sum() / target - 1)))
    return out


def uprighting_statistics(results, t_min: float = 0.0) -> dict:
    """Per line and wire (max, mean, std) tension and per barge the largest |motion| of each dof."""
    keep = results.time >= t_min
    out = {"lines": {}, "wires": {}, "motions": {}}
    for i, n in enumerate(results.line_names):
        x = results.fairlead_tension[i, keep]
        out["lines"][n] = (float(x.max()), float(x.mean()), float(x.std()))
    for i, n in enumerate(results.wire_names):
        x = results.wire_tension[i, keep]
        out["wires"][n] = (float(x.max()), float(x.mean()), float(x.std()))
    for i, n in enumerate(results.body_names):
        mo = results.motion[i, keep]
        out["motions"][n] = tuple(float(v) for v in np.abs(mo - mo[0]).max(axis=0))
    return out


def _uprighting(config, sea):
    import cranes

    sc = cranes.load_scenario_file(cranes.example_path("uprighting"))
    if config.uprighting_advance:
        sc = cranes.advance_schedules(sc, config.uprighting_advance)
    out = {}
    for label, s in (("calm", sc), ("sea", replace(sc, waves=sea))):
        m = cranes.build(s)
        m.equilibrium()
        t0 = time.perf_counter()
        r = m.simulate(config.uprighting_t_end, config.uprighting_dt, record_interval=0.1)
        stats = uprighting_statistics(r)
        stats["wall_seconds"] = time.perf_counter() - t0
        out[label] = stats
    return out


def run(config: Config = Config()) -> Result:
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("default")
        points = _rao_points(config)
        sea, hs, spec_err, ratios, spectra = _irregular(config)
        upr = _uprighting(config, sea)
    return Result(config=config, points=points, hs_target=sea.hs, hs_elevation=hs, elevation_spectrum_error=spec_err,
                  motion_energy_ratio=ratios, spectra=spectra, uprighting=upr, wall_seconds=time.perf_counter() - t0)


def _errors(p: RaoPoint, which: str):
    ref = p.rao_fit if which == "fit" else p.rao_table
    return [abs(a - b) / b for a, b, c in zip(p.time_domain, ref, p.checked) if c]


def reference_errors(p: RaoPoint, which: str) -> dict:
    """{motion index: error} against the independent reference at the motions the rule checks (module docstring);
    ``which``: "time_domain" or "rao_table" (the frequency domain on the shipped database)."""
    x = getattr(p, which)
    return {j: abs(x[j] - p.rao_reference[j]) / p.reference_scale[j] for j in range(6) if p.reference_checked[j]}


def checks(result: Result) -> list:
    tol = result.config.tolerance
    out = []
    for p in result.points:
        for which in ("fit", "table"):
            e = _errors(p, which)
            out.append((f"RAO {which} {p.heading_deg:g} deg {p.period:g} s", max(e) if e else 0.0, tol,
                        (max(e) if e else 0.0) <= tol))
    rtol = result.config.reference_tolerance
    for p in result.points:
        for which, label in (("time_domain", "time domain"), ("rao_table", "FD shipped")):
            for j, e in reference_errors(p, which).items():
                out.append((f"RAO reference: {label} {DOF_NAMES[j]} {p.heading_deg:g} deg {p.period:.4g} s", e, rtol,
                            e <= rtol))
    out.append(("elevation Hs", abs(result.hs_elevation / result.hs_target - 1), 0.02,
                abs(result.hs_elevation / result.hs_target - 1) <= 0.02))
    out.append(("elevation spectrum: energy per 0.2 wp band (bands > 5 % of m0)", result.elevation_spectrum_error,
                0.05, result.elevation_spectrum_error <= 0.05))
    if result.config.irregular_t_end >= MIN_SPECTRUM_RECORD:      # shorter records: shown, not checked
        for k, v in result.motion_energy_ratio.items():
            out.append((f"{k} spectrum energy vs |RAO|^2 S", abs(v - 1), 0.10, abs(v - 1) <= 0.10))
    return out


def status(result: Result) -> Status:
    ch = checks(result)
    failed = [f"{n} {100 * v:.2f} % > {100 * lim:g} %" for n, v, lim, ok in ch if not ok]
    summary = f"{count(c[3] for c in ch)} checks passed"
    if failed:
        summary += "; failed: " + "; ".join(failed)
    return Status(passed=not failed, summary=summary)


def tables(result: Result) -> list:
    rows = []
    for p in result.points:
        for j in range(6):
            if p.checked[j]:
                rows.append((p.heading_deg, p.period, DOF_NAMES[j], p.time_domain[j], p.rao_fit[j], p.rao_table[j],
                             p.time_domain[j] / p.rao_fit[j] - 1, p.time_domain[j] / p.rao_table[j] - 1))
    ref_rows = []
    for p in result.points:
        td, tab = reference_errors(p, "time_domain"), reference_errors(p, "rao_table")
        for j in td:
            ref_rows.append((p.heading_deg, round(p.period, 4), DOF_NAMES[j], p.time_domain[j], p.rao_table[j],
                             p.rao_shipped_mesh[j], p.rao_reference[j], p.time_domain[j] / p.rao_reference[j] - 1,
                             p.rao_table[j] / p.rao_reference[j] - 1, td[j], tab[j]))
    out_ref = Table(f"Regular waves against the independent frequency-domain solution ({result.config.crane}, "
                    "finer mesh solved at each period)",
                    ("heading (deg)", "period (s)", "motion", "time domain", "FD shipped", "FD shipped mesh at T",
                     "FD reference",
                     "TD / ref - 1", "FD shipped / ref - 1", "error TD", "error FD shipped"), tuple(ref_rows),
                    "Per metre of wave amplitude (m/m, rad/m). FD reference: the model's M, C, K_m, viscous damping "
                    "with A, B, X of validation/data/bem/crane_1200_rao_reference.nc (4576 panels and a lid) at the "
                    "period itself; FD shipped: the same equation with the shipped database's tables, interpolated; "
                    "FD shipped mesh at T: the shipped database's mesh solved at the period (no interpolation). "
                    "error = |x - ref| / max(|ref|, 5 % of the heading's largest reference amplitude of the kind); "
                    f"limit {100 * result.config.reference_tolerance:g} % (issue 25).")
    out = [Table(f"Regular waves: steady amplitudes of the moored {result.config.crane} (BEM) vs the RAO",
                 ("heading (deg)", "period (s)", "motion", "time domain", "RAO (fit)", "RAO (table)", "error (fit)",
                  "error (table)"), tuple(rows),
                 "Per metre of wave amplitude (m/m, rad/m; translations of the barge body's centre of mass). "
                 "RAO (fit): A_inf + the state-space radiation the time domain integrates; RAO (table): the "
                 f"database's A, B. Limit {100 * result.config.tolerance:g} % (issue 10)."), out_ref]
    rows = [("elevation Hs (m)", result.hs_target, result.hs_elevation, result.hs_elevation / result.hs_target - 1)]
    rows += [(f"{k} spectral energy (0.7-1.6 wp) / |RAO|^2 S", 1.0, v, v - 1) for k, v in
             result.motion_energy_ratio.items()]
    out.append(Table("Irregular sea (JONSWAP Hs 1.25 m, Tp 7 s full scale; 1:40)", ("quantity", "target", "simulated",
                                                                                    "error"), tuple(rows),
                     f"Elevation over {result.config.elevation_record:g} s; motions over "
                     f"{result.config.irregular_t_end:g} s (Welch, 512-sample segments)."))
    rows = []
    for label, st in result.uprighting.items():
        for kind in ("lines", "wires"):
            for n, (mx, mean, sd) in st[kind].items():
                rows.append((label, n, mx, mean, sd))
    out.append(Table("Uprighting: tension max / mean / std (N), calm vs sea", ("run", "line or wire", "max", "mean",
                                                                                "std"), tuple(rows), ""))
    return out


def report(result: Result, out_dir) -> list:
    from matplotlib.figure import Figure

    out = prepare_out_dir(out_dir)
    paths = []
    fig = Figure(figsize=(10, 6))
    axes = fig.subplots(2, 3).ravel()
    for j, ax in enumerate(axes):
        for hd, mk in zip(result.config.headings_deg, ("o", "s")):
            pts = [p for p in result.points if p.heading_deg == hd]
            T = [p.period for p in pts]
            ax.plot(T, [p.rao_table[j] for p in pts], "-", label=f"RAO table {hd:g} deg")
            ax.plot(T, [p.rao_fit[j] for p in pts], "--", label=f"RAO fit {hd:g} deg")
            ax.plot(T, [p.time_domain[j] for p in pts], mk, mfc="none", label=f"time domain {hd:g} deg")
        ax.set_title(DOF_NAMES[j])
        ax.set_xlabel("period (s)")
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    paths.append(out / "waves_rao.png")
    fig.savefig(paths[-1], dpi=110)
    if all(p.rao_reference for p in result.points):
        paths.append(_reference_figure(result, out / "waves_rao_reference.png"))
    fig = Figure(figsize=(10, 3.5))
    axes = fig.subplots(1, 4)
    for ax, key in zip(axes, ("elevation", "surge", "heave", "pitch")):
        if key in result.spectra:
            w, p, s = result.spectra[key]
            ax.plot(w, p, label="simulated (Welch)")
            ax.plot(w, s, "--", label="target" if key == "elevation" else "|RAO|^2 S")
            ax.set_xlim(0, 15)
            ax.set_title(key)
            ax.set_xlabel("omega (rad/s)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    paths.append(out / "waves_spectra.png")
    fig.savefig(paths[-1], dpi=110)
    paths.append(write_json(result, out / f"{NAME}.json"))
    return paths


def _reference_figure(result: Result, path):
    """Per heading (rows): the checked motions' amplitudes (time domain, FD shipped, FD reference) against the
    period, and their errors against the reference with the limit."""
    from matplotlib.figure import Figure

    heads = result.config.headings_deg
    fig = Figure(figsize=(12, 3.2 * len(heads)))
    axes = fig.subplots(len(heads), 2, squeeze=False)
    lim = result.config.reference_tolerance
    for row, hd in zip(axes, heads):
        pts = sorted((p for p in result.points if p.heading_deg == hd), key=lambda p: p.period)
        T = [p.period for p in pts]
        for j in (j for j in range(6) if pts and pts[0].reference_checked[j]):
            line, = row[0].plot(T, [p.rao_reference[j] for p in pts], "x-", label=f"{DOF_NAMES[j]} FD reference")
            row[0].plot(T, [p.rao_table[j] for p in pts], "--", color=line.get_color(), label="FD shipped")
            row[0].plot(T, [p.time_domain[j] for p in pts], "o", mfc="none", color=line.get_color(), label="TD")
            row[1].plot(T, [100 * reference_errors(p, "time_domain")[j] for p in pts], "o-", color=line.get_color(),
                        label=f"{DOF_NAMES[j]} TD")
            row[1].plot(T, [100 * reference_errors(p, "rao_table")[j] for p in pts], "x--", color=line.get_color(),
                        label=f"{DOF_NAMES[j]} FD shipped")
        row[0].set_yscale("log")
        row[0].set_title(f"{hd:g} deg: amplitude per metre of wave (m/m, rad/m)")
        row[1].axhline(100 * lim, color="k", lw=0.8)
        row[1].set_title(f"{hd:g} deg: error against the reference (%), limit {100 * lim:g} %")
        for ax in row:
            ax.set_xlabel("period (s)")
            ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path
