"""Planning a weather-restricted operation (issue 24): where the linear frequency-domain screen holds, and the
example plan's envelope and weather windows.

1. **FD against TD**: the shipped moored 1200-ton barge (model scale 1:40, its simple hydrodynamics) in JONSWAP
   seas, simulated over several seeds; each response's standard deviation against the screen's sigma
   (:mod:`cranes.hydro.screening`, from the same model's RAO). Checked within max(3 standard errors of the
   seeds' mean, 5 %): the RAO itself matches regular-wave runs within 2 % (the waves study), and a linear
   response's sample variance scatters with the record's length.
2. **The MPM**: a lightly damped linear oscillator in a JONSWAP sea integrated in the time domain over many
   seeds: the Gumbel mode of the seeds' maxima (:func:`cranes.output.statistics.gumbel_from_maxima`) against
   sigma sqrt(2 ln N) (within 3 standard errors of the Gumbel estimate).
3. **The example plan** (``validation/data/plans/moored_1200_lift.toml``): the operability envelope with its
   governing criteria and the weather windows of its SYNTHETIC metocean series (no measured series ships).
4. **The wind in the screen** (:mod:`cranes.hydro.wind_screen`) on the lift held over the platform
   (``validation/data/plans/lift_module_hanging.toml``): the screen's mean response to a steady wind against
   the model's own nonlinear equilibrium in it (the barge's sway, roll and yaw within 3 %), and (full study)
   the gusts' response in a band against a time-domain run in gusty wind (the barge's motions and the module's
   swing within 10 %; the tensions' tiny gust responses are reported, not checked).
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from scipy import signal

from .common import Status, Table, prepare_out_dir, write_json

NAME = "planning"
TITLE = "Planning: the frequency-domain screen against time-domain runs, the example plan's envelope and windows"
EXPECTED_WARNINGS = (
    ("CraneWarning", r"stated transverse GM .* differs by", "Table 2's GM disagrees with its hull geometry (issue 9)"),
    ("CraneWarning", r"seeds are few for a design value", "the oscillator's Gumbel fit: 24 seeds in the full study, "
                                                          "8 in the quick form"),
    ("CraneWarning", r"wave excitation .* variance", "JONSWAP tail above the database's 12.8 rad/s (the screen's RAO "
                                                     "uses the same excitation table)"),
    ("CraneWarning", r"metocean samples have a Tp outside the screened", "the synthetic series' Tp tail beyond the "
                                                                          "example's 4-16 s"),
)
DATA = Path(__file__).resolve().parent / "data"
EXAMPLE_PLAN = DATA / "plans" / "moored_1200_lift.toml"
LIFT_HANGING = DATA / "plans" / "lift_module_hanging.toml"
WIND_MOTIONS = ("crane_2000.sway", "crane_2000.roll", "crane_2000.yaw")
GUST_RESPONSES = ("crane_2000.sway", "crane_2000.roll", "crane_2000.yaw", "module.surge", "hook.load",
                  "sling_1.tension", "DF01.tension")
GUST_CHECKED = 4                    # the first four: motions (the tensions' gust responses are reported only)
RESPONSES = {0.0: ("surge", "heave", "pitch"), 90.0: ("sway", "heave", "roll")}


@dataclass(frozen=True)
class Config:
    crane: str = "crane_1200"
    hs: float = 0.03                    # m, model scale (1.2 m at 1:40)
    tp: float = 1.4                     # s (8.9 s at 1:40)
    seeds: int = 4
    t_end: float = 600.0                # s per seed
    skip: float = 30.0                  # s left out at the start (ramp and transient)
    dt: float = 0.01
    oscillator_seeds: int = 24
    floor: float = 0.05                 # the FD-TD check's least tolerance
    plan: bool = True                   # run the example plan
    gusts: bool = True                  # the gusts' FD-TD check (about 10 s)
    wind_speed: float = 8.0             # m/s, 1 h at 10 m, full scale: the example plan's
    wind_tolerance: float = 0.03        # the mean response's (relative)
    gust_tolerance: float = 0.10


def quick_config() -> Config:
    return Config(seeds=2, t_end=150.0, oscillator_seeds=8, plan=False, gusts=False)


@dataclass(frozen=True)
class Comparison:
    heading_deg: float
    response: str
    fd_sigma: float
    td_sigma: float
    td_error: float                    # standard error of the seeds' mean sigma
    tolerance: float                   # relative

    @property
    def ratio(self) -> float:
        return self.td_sigma / self.fd_sigma

    @property
    def ok(self) -> bool:
        return abs(self.ratio - 1.0) <= self.tolerance


@dataclass(frozen=True)
class Result:
    config: Config
    comparisons: tuple
    oscillator: dict                   # fd_mpm, gumbel_mpm, gumbel_error, fd_sigma, td_sigma, seeds
    plan: dict                         # the example plan's summary (empty when not run)
    wind_mean: dict = None             # response -> (screen, model) mean wind response
    gusts: dict = None                 # response -> (screen, time domain) gust sigma in the band (None: not run)


def _lift(wind=None, waves=True):
    import cranes
    from cranes.scenario.file import load_scenario_document

    sc = load_scenario_document(LIFT_HANGING).scenario
    sc = sc if waves else replace(sc, waves=None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = cranes.build(sc if wind is None else replace(sc, wind=wind))
        eq = model.equilibrium()
    return model, eq


def wind_mean_check(speed: float = 8.0, heading_deg: float = 0.0) -> dict:
    """{response: (screen, model)} the lift's mean response to a steady NPD wind of ``speed`` (m/s, 1 h at 10 m,
    full scale) towards ``heading_deg``: the screen's Z(0)^-1 of the mean drag against the difference of the
    model's nonlinear equilibria with and without it (the barge's sway, roll, yaw; the lines' and the hook's
    tensions)."""
    from cranes.hydro.screening import model_responses
    from cranes.hydro.wind import Wind

    wind = Wind(speed=speed, spectrum=None, scale=40.0, heading=math.radians(heading_deg))
    m0, eq0 = _lift()
    m1, eq1 = _lift(wind)
    r = model_responses(m0, "crane_2000", [wind.heading], np.linspace(0.3, 40, 40), eq0, hanging=["module"],
                        wind=wind, wind_omega=np.geomspace(0.01, 40, 40))
    H = m0._asm.barges[0].Rh
    (p0, R0), (p1, R1) = (m._asm.pose(m._asm.barges[0].body) for m in (m0, m1))
    dR = H.T @ R1 @ R0.T @ H
    theirs = {"crane_2000.sway": (H.T @ (p1 - p0))[1], "crane_2000.roll": dR[2, 1], "crane_2000.yaw": dR[1, 0],
              "hook.load": eq1.hook_load[0] - eq0.hook_load[0]}
    lines = {f"{n}.tension": i for i, n in enumerate(eq0.line_names) if f"{n}.tension" in r.names}
    theirs.update({n: eq1.fairlead_tension[i] - eq0.fairlead_tension[i] for n, i in lines.items()})
    mean = dict(zip(r.names, r.wind.mean[0]))
    out = {n: (float(mean[n]), float(v)) for n, v in theirs.items()}
    out["static"] = {"hook.load": float(eq0.hook_load[0]),
                     **{n: float(eq0.fairlead_tension[i]) for n, i in lines.items()}}
    return out


def gust_band_check(band=(0.04, 0.055), density: float = 40.0, seconds: float = 100.0, seed: int = 3) -> dict:
    """{response: (screen, time domain)} gust sigma of the lift (no waves, a 15 m/s mean) in gusts of a flat
    ``band`` (Hz, full scale; a table spectrum of ``density`` m^2/s^2 per Hz, about 10 of the run's components):
    the screen's gust spectrum integrated over the band against the standard deviation of the run's Fourier
    components there (one ``seed``, ``seconds`` at dt 0.005)."""
    from cranes.hydro.screening import model_responses
    from cranes.hydro.wind import Wind
    from cranes.sweep.confirm import response_series

    fr = np.linspace(band[0], band[1], 12)
    wind = Wind(speed=15.0, spectrum="table", table_frequencies=(band[0] - 1e-4, *fr, band[1] + 1e-4),
                table_densities=(0.0,) + (density,) * 12 + (0.0,), scale=40.0, heading=0.0, gust_duration=seconds,
                gust_dt=0.05, seed=seed)
    m0, eq0 = _lift(waves=False)
    ww = np.geomspace(0.01, 40, 3000)
    r = model_responses(m0, "crane_2000", [0.0], np.linspace(0.3, 40, 40), eq0, hanging=["module"], wind=wind,
                        wind_omega=ww)
    m1, _ = _lift(wind, waves=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = m1.simulate(seconds, 0.005)
    lo, hi = 2 * math.pi * band[0] * math.sqrt(40) * 0.9, 2 * math.pi * band[1] * math.sqrt(40) * 1.1
    sel = (ww >= lo) & (ww <= hi)
    out = {}
    for name in GUST_RESPONSES:
        x = response_series(res, name, m1, "crane_2000")
        X = np.fft.rfft(x - x.mean())
        om = 2 * math.pi * np.fft.rfftfreq(x.size, res.time[1] - res.time[0])
        X[(om < lo) | (om > hi)] = 0.0
        out[name] = (float(math.sqrt(np.trapezoid(r.wind.spectrum[0, r.names.index(name)][sel], ww[sel]))),
                     float(np.fft.irfft(X, x.size).std()))
    return out


def _barge_runs(config: Config):
    import cranes
    from cranes.hydro import waves
    from cranes.hydro.screening import model_transfer, screen_scatter

    base = cranes.load_scenario_file(cranes.example_path("moored_1200"))
    comps = []
    for hd, names in RESPONSES.items():
        sig = {n: [] for n in names}
        model = None
        for seed in range(config.seeds):
            sea = waves.IrregularWave(hs=config.hs, tp=config.tp, heading=math.radians(hd), gamma=3.3, seed=seed,
                                      n_components=300, ramp=10.0, depth=3.2, drift="none")
            model = cranes.build(replace(base, waves=sea))
            model.equilibrium()
            r = model.simulate(config.t_end, config.dt)
            sel = r.time >= config.skip
            for n in names:
                sig[n].append(float(r.motion[0][sel, ("surge", "sway", "heave", "roll", "pitch", "yaw").index(n)].std()))
        w = np.linspace(0.05, 30.0, 1500)
        rn, H = model_transfer(model, config.crane, [math.radians(hd)], w)
        sc = screen_scatter(w, H, [math.radians(hd)], [config.hs], [config.tp], names=rn,
                            duration=config.t_end - config.skip)
        for n in names:
            fd = float(sc.sigma[rn.index(f"{config.crane}.{n}"), 0, 0, 0])
            s = np.array(sig[n])
            err = float(s.std(ddof=1) / math.sqrt(s.size)) if s.size > 1 else math.nan
            tol = max(config.floor, 3 * err / fd) if math.isfinite(err) else config.floor
            comps.append(Comparison(hd, n, fd, float(s.mean()), err, tol))
    return tuple(comps)


def _oscillator(config: Config) -> dict:
    from cranes.hydro import waves
    from cranes.hydro.screening import spectral_statistics
    from cranes.output.statistics import gumbel_from_maxima

    hs, tp, wn, zeta, dt, span, lead = 2.0, 8.0, 1.0, 0.05, 0.05, 1000.0, 200.0
    A = np.array([[0.0, 1.0], [-wn * wn, -2 * zeta * wn]])
    B = np.array([[0.0], [wn * wn]])
    Ad, Bd, Cd, Dd, _ = signal.cont2discrete((A, B, np.array([[1.0, 0.0]]), np.zeros((1, 1))), dt, method="foh")
    b, a = signal.ss2tf(Ad, Bd, Cd, Dd)
    runs = []
    for seed in range(config.oscillator_seeds):
        sea = waves.IrregularWave(hs=hs, tp=tp, gamma=3.3, seed=seed, discretisation="fft", duration=lead + span,
                                  omega_min=0.2, omega_max=4.0, drift="none")
        eta = waves.elevation_fft(waves.components(sea), 0.0, 0.0, dt, int(round((lead + span) / dt)))
        x = signal.lfilter(b[0], a, eta)[int(lead / dt):]
        runs.append(x - x.mean())
    w = np.linspace(0.2, 4.0, 4001)
    H = wn * wn / (wn * wn - w * w - 2j * zeta * wn * w)
    st = spectral_statistics(w, H[None, :], waves.jonswap(w, hs, tp, 3.3)[None, :], duration=span)
    g = gumbel_from_maxima(runs, span, span)
    return {"fd_mpm": float(st.mpm[0, 0]), "gumbel_mpm": g.mpm, "gumbel_error": g.mpm_error,
            "fd_sigma": float(st.sigma[0, 0]), "td_sigma": float(np.sqrt(np.mean([np.var(r) for r in runs]))),
            "fd_tz": float(st.tz[0, 0]), "seeds": config.oscillator_seeds, "duration": span}


def _plan() -> dict:
    from cranes.cli.plan import write_outputs
    from cranes.sweep.plan import run_plan
    from cranes.sweep.plan_file import load_plan_file

    res = run_plan(load_plan_file(EXAMPLE_PLAN))
    return {"result": res, "write": write_outputs}


def run(config: Config = Config()) -> Result:
    plan = {}
    if config.plan:
        plan = _plan()
    return Result(config=config, comparisons=_barge_runs(config), oscillator=_oscillator(config), plan=plan,
                  wind_mean=wind_mean_check(config.wind_speed), gusts=gust_band_check() if config.gusts else None)


def checks(result: Result) -> list:
    out = [(f"sigma {c.response} at {c.heading_deg:g} deg, TD / FD - 1", abs(c.ratio - 1), c.tolerance, c.ok)
           for c in result.comparisons]
    o = result.oscillator
    dev = abs(o["gumbel_mpm"] - o["fd_mpm"])
    lim = max(3 * o["gumbel_error"], 0.02 * o["fd_mpm"])
    out.append(("oscillator: Gumbel mode of seed maxima vs sigma sqrt(2 ln N)", dev / o["fd_mpm"], lim / o["fd_mpm"],
                dev <= lim))
    out.append(("oscillator: TD sigma vs FD", abs(o["td_sigma"] / o["fd_sigma"] - 1), 0.03,
                abs(o["td_sigma"] / o["fd_sigma"] - 1) <= 0.03))
    c = result.config
    for n in WIND_MOTIONS:
        fd, model = result.wind_mean[n]
        dev = abs(fd / model - 1)
        out.append((f"mean wind {n}: screen / model - 1", dev, c.wind_tolerance, dev <= c.wind_tolerance))
    if result.gusts is not None:
        for n in GUST_RESPONSES[:GUST_CHECKED]:
            fd, td = result.gusts[n]
            dev = abs(td / fd - 1)
            out.append((f"gusts {n}: TD / FD - 1", dev, c.gust_tolerance, dev <= c.gust_tolerance))
    return out


def status(result: Result) -> Status:
    ch = checks(result)
    failed = [f"{n} {100 * v:.2f} % > {100 * lim:.2f} %" for n, v, lim, ok in ch if not ok]
    summary = f"{sum(c[3] for c in ch)}/{len(ch)} checks passed"
    if failed:
        summary += "; failed: " + "; ".join(failed)
    return Status(passed=not failed, summary=summary)


def tables(result: Result) -> list:
    c = result.config
    rows = tuple((x.heading_deg, x.response, x.fd_sigma, x.td_sigma, x.td_error, x.ratio - 1, x.tolerance)
                 for x in result.comparisons)
    out = [Table(f"Screen (FD) against time-domain runs: moored {c.crane}, JONSWAP Hs {c.hs:g} m, Tp {c.tp:g} s "
                 f"(model scale)", ("heading (deg)", "response", "FD sigma", "TD sigma (mean of seeds)",
                                    "TD standard error", "TD / FD - 1", "tolerance"), rows,
                 f"{c.seeds} seeds of {c.t_end:g} s (the first {c.skip:g} s left out), dt {c.dt:g} s; m and rad.")]
    o = result.oscillator
    out.append(Table("MPM of a linear oscillator (T_n 6.28 s, zeta 0.05) in JONSWAP Hs 2 m, Tp 8 s",
                     ("quantity", "FD", "TD", "TD / FD - 1"),
                     (("sigma (m)", o["fd_sigma"], o["td_sigma"], o["td_sigma"] / o["fd_sigma"] - 1),
                      (f"MPM over {o['duration']:g} s (m; TD: Gumbel mode of {o['seeds']} seed maxima)", o["fd_mpm"],
                       o["gumbel_mpm"], o["gumbel_mpm"] / o["fd_mpm"] - 1)),
                     f"Gumbel standard error {o['gumbel_error']:.3g} m (bootstrap over the seeds)."))
    wm = result.wind_mean
    out.append(Table(f"The wind's mean response: the screen (linear) against the model's equilibrium, the lift in a "
                     f"{c.wind_speed:g} m/s wind (1 h at 10 m, full scale) beam on",
                     ("response", "screen", "model", "screen / model - 1"),
                     tuple((n, v[0], v[1], v[0] / v[1] - 1 if v[1] else math.nan) for n, v in wm.items()
                           if n != "static"),
                     "Model scale (m, rad, N); the model's static hook load "
                     f"{wm['static']['hook.load']:.4g} N."))
    if result.gusts is not None:
        out.append(Table("Gusts in a band (0.040-0.055 Hz full scale, 15 m/s mean, no waves): gust sigma, the screen "
                         "against a 100 s time-domain run", ("response", "screen", "time domain", "TD / FD - 1"),
                         tuple((n, fd, td, td / fd - 1) for n, (fd, td) in result.gusts.items()),
                         f"The first {GUST_CHECKED} are checked within {100 * c.gust_tolerance:g} %; the tensions' "
                         "gust responses (1e-5 of their static values for the hook) are reported."))
    if result.plan:
        res = result.plan["result"]
        env = res.envelope
        rows = tuple((float(t),) + tuple(f"{env.hs_limit[i, j]:.2f} ({env.governing[i, j]})"
                                         for i in range(env.headings.size)) for j, t in enumerate(env.tp))
        out.append(Table(f"Example plan: OP_LIM (m) per Tp and heading, full scale ({res.spec.name})",
                         ("Tp (s)",) + tuple(f"{math.degrees(h):g} deg" for h in env.headings), rows,
                         "Governing criterion in brackets; 'none': no criterion limits Hs up to "
                         f"{env.hs_max:g} m."))
        w = res.windows
        months = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")
        out.append(Table(f"Example plan: weather windows of T_R = {w.reference_hours:g} h in the "
                         f"{res.metocean_label.upper()} metocean series", ("month", "probability of a window",
                                                                           "expected waiting time (h)"),
                         tuple((months[k], float(w.probability[k]), float(w.waiting_hours[k])) for k in range(12)),
                         f"{res.metocean_source}; alpha: {res.alpha_source}."))
    return out


def report(result: Result, out_dir) -> list:
    from matplotlib.figure import Figure

    out = prepare_out_dir(out_dir)
    paths = []
    fig = Figure(figsize=(7, 4))
    ax = fig.subplots()
    labels = [f"{c.response}\n{c.heading_deg:g} deg" for c in result.comparisons]
    x = np.arange(len(labels))
    ax.errorbar(x, [c.ratio for c in result.comparisons], yerr=[c.td_error / c.fd_sigma for c in result.comparisons],
                fmt="o", capsize=3, label="TD sigma / FD sigma (+- 1 standard error)")
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xticks(x, labels, fontsize=8)
    ax.set_ylabel("TD / FD")
    ax.set_title("Frequency-domain screen against time-domain runs")
    ax.legend(fontsize=7)
    p = out / "planning_fd_td.png"
    fig.savefig(p, dpi=110, bbox_inches="tight")
    paths.append(p)
    if result.plan:
        paths += [q for q in result.plan["write"](result.plan["result"], out / "planning_example_plan")
                  if q.suffix == ".png"]
    data = {"comparisons": [c.__dict__ for c in result.comparisons], "oscillator": result.oscillator,
            "wind_mean": result.wind_mean, "gusts": result.gusts,
            "checks": [(n, v, lim, ok) for n, v, lim, ok in checks(result)]}
    paths.append(write_json(data, out / f"{NAME}.json"))
    return paths
