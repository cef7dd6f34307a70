"""``cranesim plan PLAN.toml --out DIR``: plan a weather-restricted operation (``docs/planning.md``).

Runs :func:`cranes.sweep.plan.run_plan` (the frequency-domain screen of the scatter, the operability envelope,
OP_WF = alpha x OP_LIM and the weather windows of a metocean series) and writes into DIR:
``envelope.csv`` (OP_LIM and the governing criterion per heading and Tp, full scale), ``screen.csv`` (each
response's MPM per unit Hs, T_z), ``windows_by_month.csv`` (probability of a window and expected waiting time
per month), ``windows.csv`` (each window's start and length), ``plan.json`` (the summary), the plots
``envelope.png`` and ``windows.png``, with ``[confirm]`` ``fd_vs_td.csv`` and ``fd_vs_td.png`` (each confirmed
sea state's FD MPM against its TD design value), and ``report.html`` (all of it on one page). The envelope table goes to
stdout. A synthetic metocean series is named synthetic in every output. Exit status: 0 when it ran, 2 for bad
input.
"""
from __future__ import annotations

import base64
import csv
import html
import io
import json
import math
import sys
from pathlib import Path

import numpy as np

__all__ = ["add_parser", "plan_command", "write_outputs"]

_PROG = "cranesim"
MONTHS = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")


def add_parser(sub) -> None:
    p = sub.add_parser("plan", help="plan a weather-restricted operation: screen, envelope, OP_WF, weather windows",
                       description="Read a plan file (docs/planning.md), screen its scatter in the frequency "
                                   "domain, write the operability envelope (limiting Hs per Tp and heading, with "
                                   "the governing criterion), OP_WF = alpha x OP_LIM and the weather windows of "
                                   "its metocean series into DIR.")
    p.add_argument("plan_file", metavar="PLAN.toml", help="the plan file")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")


def _fig_png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    return buf.getvalue()


def _plots(res) -> dict:
    from matplotlib.figure import Figure

    env = res.envelope
    out = {}
    fig = Figure(figsize=(7.5, 4.2))
    ax = fig.subplots()
    markers = "osd^v<>ph*"
    for i, h in enumerate(env.headings):
        ax.plot(env.tp, env.hs_limit[i], "-", marker=markers[i % len(markers)], ms=4,
                label=f"heading {math.degrees(h):g} deg")
    ax.set_xlabel("Tp (s)")
    ax.set_ylabel("OP_LIM: limiting Hs (m)")
    ax.set_title(f"{res.spec.name}: operability envelope (MPM over {res.spec.duration_hours:g} h)")
    ax.axhline(env.hs_max, color="0.6", lw=0.8, ls=":")
    ax.legend(fontsize=7)
    out["envelope.png"] = _fig_png(fig)
    if res.windows is not None:
        w = res.windows
        fig = Figure(figsize=(7.5, 4.2))
        a1 = fig.subplots()
        x = np.arange(12)
        a1.bar(x - 0.2, w.probability, 0.4, label="probability of a window")
        a1.set_ylabel("probability of a window (-)")
        a1.set_xticks(x, MONTHS)
        a2 = a1.twinx()
        a2.bar(x + 0.2, w.waiting_hours, 0.4, color="tab:orange", label="expected waiting time")
        a2.set_ylabel("expected waiting time (h)")
        tag = f" [{res.metocean_label.upper()} SERIES]" if res.metocean_label else ""
        a1.set_title(f"weather windows of T_R = {w.reference_hours:g} h{tag}")
        fig.legend(fontsize=7, loc="upper right", bbox_to_anchor=(0.88, 0.88))
        out["windows.png"] = _fig_png(fig)
    if res.confirmations:
        out["fd_vs_td.png"] = _fd_td_plot(res)
    return out


def _fd_td_plot(res) -> bytes:
    """Per confirmed sea state and criterion, the TD design value (with its standard error) against the FD MPM,
    both as utilisations (value / allowed), with the 1:1 line: where the linear screen holds."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 5.2))
    ax = fig.subplots()
    names = list(res.confirmations[0].fd)
    markers = "osd^v<>ph*"
    top = 1.0
    for n_i, name in enumerate(names):
        fd = np.array([c.fd[name] / c.allowed[name] for c in res.confirmations])
        td = np.array([c.td[name] / c.allowed[name] for c in res.confirmations])
        err = np.array([c.td_error[name] / c.allowed[name] for c in res.confirmations])
        ax.errorbar(fd, td, yerr=err, fmt=markers[n_i % len(markers)], ms=5, capsize=2, label=name)
        top = max(top, np.nanmax(fd), np.nanmax(td))
    ax.plot([0, 1.05 * top], [0, 1.05 * top], "k-", lw=0.8, label="TD = FD")
    ax.axhline(1.0, color="0.6", lw=0.8, ls=":")
    ax.axvline(1.0, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("FD screen: MPM / allowed")
    ax.set_ylabel("TD design value (Gumbel MPM of the seeds) / allowed")
    ax.set_title(f"{len(res.confirmations)} confirmed sea states: FD against TD", fontsize=10)
    ax.legend(fontsize=6, ncol=2)
    return _fig_png(fig)


def _summary(res) -> dict:
    w = res.windows
    env = res.envelope
    out = {"plan": res.spec.name, "plan_file": res.spec.path, "scenario": str(res.spec.scenario),
           "barge": res.spec.barge, "scale": res.spec.scale, "t_pop_hours": res.spec.t_pop_hours,
           "contingency_hours": res.spec.contingency_hours, "reference_hours": res.reference_hours,
           "alpha": res.alpha, "alpha_source": res.alpha_source, "forecast_level": res.spec.forecast_level,
           "envelope": {"tp_s": env.tp.tolist(), "headings_deg": np.degrees(env.headings).tolist(),
                        "hs_limit_m": env.hs_limit.tolist(), "governing": env.governing.tolist()},
           "criteria": [{"name": c.name, "response": c.response, "allowed": c.allowed} for c in res.spec.criteria],
           "seconds": res.seconds}
    wind = _wind_summary(res)
    if wind is not None:
        out["wind"] = wind
    if res.source is not None:
        out["envelope"]["source"] = res.source.tolist()
        out["envelope"]["hs_limit_fd_m"] = res.envelope_fd.hs_limit.tolist()
    if res.confirmations:
        cs = res.confirmations
        seed_hours = [w / 3600.0 for c in cs for w in c.wall_seconds]
        sim_hours = cs[0].run_seconds / 3600.0
        out["confirmations"] = {
            "cases": len(cs), "seeds": sum(c.seeds for c in cs), "run_seconds_model": cs[0].run_seconds,
            "median_wall_seconds_per_seed": float(np.median([w for c in cs for w in c.wall_seconds])) if seed_hours
            else None,
            "median_cpu_seconds_per_simulated_hour": float(np.median([u / sim_hours for c in cs for u in c.cpu_seconds]))
            if seed_hours else None,
            "sea_states": [{"hs_model_m": c.hs, "tp_model_s": c.tp, "heading_deg": math.degrees(c.heading),
                            "fd_mpm": c.fd, "td_mpm": c.td, "td_mpm_error": c.td_error, "allowed": c.allowed,
                            "no_waves_utilisation": c.no_waves, "failed": list(c.failed)} for c in cs]}
    if w is not None:
        out["metocean"] = {"file": str(res.spec.metocean), "label": res.metocean_label, "source": res.metocean_source,
                           "step_hours": w.step_hours, "samples": int(w.operable.size),
                           "operable_fraction": float(w.operable.mean()),
                           "probability_of_a_window": float(w.overall_probability),
                           "probability_by_month": [None if math.isnan(v) else float(v) for v in w.probability],
                           "waiting_hours_by_month": [None if math.isnan(v) else float(v) for v in w.waiting_hours],
                           "windows": len(w.windows), "censored_samples": w.censored,
                           "op_wf_median_m": res.op_wf_median, "tp_out_of_range_samples": res.out_of_range,
                           "wind_limit": res.spec.wind_limit}
    return out


def _wind_summary(res):
    """The screened wind and, per criterion response and heading, its mean response and the gusts' sigma (the
    scenario's scale), or None without wind."""
    sc = res.screen
    if sc.wind is None:
        return None
    spec = res.spec
    w = spec.wind
    source = "plan" if w is not None else "scenario"
    responses = sorted({c.response for c, _ in res.criteria})
    return {"source": source, "speed_m_s": sc.wind.speed,
            "heading": "with the waves" if (w is not None and spec.wind_heading_deg is None) else
            f"{math.degrees(float(sc.wind.headings[0])):g} deg",
            "headings_deg": np.degrees(sc.wind.headings).tolist(),
            "mean_model_scale": {r: sc.mean[sc.names.index(r)].tolist() for r in responses},
            "gust_sigma_model_scale": {r: np.sqrt(sc.wind_m0[sc.names.index(r)]).tolist() for r in responses}}


def write_outputs(res, out) -> list:
    """Write the plan's files into ``out`` (module docstring); returns their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    env, sc = res.envelope, res.screen
    paths = []
    with (out / "envelope.csv").open("w", newline="", encoding="utf-8") as f:
        wr = csv.writer(f)
        wr.writerow(["heading_deg", "tp_s", "op_lim_hs_m", "governing", "source"]
                    + [f"hs_{n}_m" for n in env.per_criterion])
        for i, h in enumerate(env.headings):
            for j, t in enumerate(env.tp):
                src = "FD" if res.source is None else str(res.source[i, j])
                wr.writerow([f"{math.degrees(h):g}", f"{t:.4g}", f"{env.hs_limit[i, j]:.4g}", env.governing[i, j], src]
                            + [f"{v[i, j]:.4g}" for v in env.per_criterion.values()])
    paths.append(out / "envelope.csv")
    with (out / "screen.csv").open("w", newline="", encoding="utf-8") as f:
        wr = csv.writer(f)
        wr.writerow(["response", "heading_deg", "tp_model_s", "mpm_per_unit_hs_model", "tz_model_s"])
        for r, n in enumerate(sc.names):
            for i, h in enumerate(sc.headings):
                for j, t in enumerate(sc.tp):
                    wr.writerow([n, f"{math.degrees(h):g}", f"{t:.5g}", f"{sc.mpm_per_unit_hs[r, i, j]:.6g}",
                                 f"{sc.tz[r, i, j, 0]:.5g}"])
    paths.append(out / "screen.csv")
    if res.windows is not None:
        w = res.windows
        tag = res.metocean_label or "measured"
        with (out / "windows_by_month.csv").open("w", newline="", encoding="utf-8") as f:
            f.write(f"# metocean series: {tag}; source: {res.metocean_source}\n")
            wr = csv.writer(f)
            wr.writerow(["month", "probability_of_a_window", "expected_waiting_hours"])
            for m in range(12):
                wr.writerow([MONTHS[m], f"{w.probability[m]:.4f}", f"{w.waiting_hours[m]:.2f}"])
        with (out / "windows.csv").open("w", newline="", encoding="utf-8") as f:
            f.write(f"# metocean series: {tag}; source: {res.metocean_source}\n")
            wr = csv.writer(f)
            wr.writerow(["start", "hours"])
            for t, hrs in w.windows:
                wr.writerow([np.datetime_as_string(t, unit="s"), f"{hrs:g}"])
        paths += [out / "windows_by_month.csv", out / "windows.csv"]
    if res.confirmations:
        with (out / "fd_vs_td.csv").open("w", newline="", encoding="utf-8") as f:
            f.write(f"# scenario scale 1:{res.spec.scale:g} for hs_model_m, tp_model_s and the responses' values "
                    "(N, m, rad); hs_m, tp_s full scale\n")
            wr = csv.writer(f)
            wr.writerow(["heading_deg", "tp_s", "hs_m", "tp_model_s", "hs_model_m", "criterion", "allowed",
                         "fd_mpm", "td_mpm", "td_mpm_error", "td_over_fd", "seeds", "seed_maxima"])
            lam = res.spec.scale
            for c in res.confirmations:
                for name in c.fd:
                    wr.writerow([f"{math.degrees(c.heading):g}", f"{c.tp * math.sqrt(lam):.4g}", f"{c.hs * lam:.4g}",
                                 f"{c.tp:.5g}", f"{c.hs:.5g}", name, f"{c.allowed[name]:.5g}", f"{c.fd[name]:.5g}",
                                 f"{c.td[name]:.5g}", f"{c.td_error[name]:.3g}", f"{c.td[name] / c.fd[name]:.4g}"
                                 if c.fd[name] > 0 else "inf", c.seeds, " ".join(f"{v:.5g}" for v in c.maxima[name])])
        paths.append(out / "fd_vs_td.csv")
    summary = _summary(res)
    (out / "plan.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    paths.append(out / "plan.json")
    pngs = _plots(res)
    for name, data in pngs.items():
        (out / name).write_bytes(data)
        paths.append(out / name)
    (out / "report.html").write_text(_html(res, summary, pngs), encoding="utf-8")
    paths.append(out / "report.html")
    return paths


def _html(res, summary, pngs) -> str:
    e = html.escape
    env = res.envelope
    rows = "".join("<tr><td>{:.3g}</td>{}</tr>".format(
        t, "".join(f"<td>{env.hs_limit[i, j]:.2f} ({e(env.governing[i, j])}){_mark(res, i, j)}</td>"
                   for i in range(env.headings.size)))
        for j, t in enumerate(env.tp))
    head = "".join(f"<th>{math.degrees(h):g} deg</th>" for h in env.headings)
    alpha = f"{res.alpha:g}" if res.alpha is not None else "from the table"
    parts = [f"<h1>{e(res.spec.name)}</h1>",
             f"<p>Scenario {e(str(res.spec.scenario))}, barge {e(res.spec.barge)}, model scale 1:{res.spec.scale:g} "
             f"(every number below is full scale). T_POP {res.spec.t_pop_hours:g} h + contingency "
             f"{res.spec.contingency_hours:g} h = reference period T_R {res.reference_hours:g} h. alpha {alpha} "
             f"({e(res.alpha_source)}).</p>",
             "<h2>Operability envelope: OP_LIM (limiting Hs, m) and the governing criterion</h2>",
             f"<p>Linear frequency-domain screen; MPM over {res.spec.duration_hours:g} h; 'none': no criterion "
             f"limits Hs up to the scatter's largest, {env.hs_max:g} m.</p>",
             f"<table border=1 cellpadding=3><tr><th>Tp (s)</th>{head}</tr>{rows}</table>",
             f"<img src='data:image/png;base64,{base64.b64encode(pngs['envelope.png']).decode()}'>"]
    wind = summary.get("wind")
    if wind is not None:
        cells = "".join(f"<tr><td>{e(r)}</td>" + "".join(
            f"<td>{wind['mean_model_scale'][r][i]:.4g} / {wind['gust_sigma_model_scale'][r][i]:.4g}</td>"
            for i in range(env.headings.size)) + "</tr>" for r in wind["mean_model_scale"])
        parts += [f"<h2>Wind</h2><p>{wind['speed_m_s']:g} m/s (the {e(wind['source'])}'s wind), blowing "
                  f"{e(wind['heading'])}, in every sea state of the screen: the MPMs and the envelope above hold its "
                  f"mean response (about the calm equilibrium) and its gusts (independent of the waves). Per "
                  f"criterion response: mean / gust sigma at the scenario's scale (N, m, rad).</p>",
                  f"<table border=1 cellpadding=3><tr><th>response</th>{head}</tr>{cells}</table>"]
    if res.confirmations:
        parts += _confirm_html(res, pngs)
    m = summary.get("metocean")
    if m is not None:
        w = res.windows
        label = (m["label"] or "measured").upper()
        parts += [f"<h2>Weather windows ({e(label)} metocean series)</h2>",
                  f"<p>Series {e(m['file'])}: {e(m['source'])}. {m['samples']} samples every {m['step_hours']:g} h; "
                  f"operable {100 * m['operable_fraction']:.1f} % of the time (Hs <= OP_WF, wind <= "
                  f"{m['wind_limit']:g} m/s); a window of T_R can start at {100 * m['probability_of_a_window']:.1f} % "
                  f"of the samples; {m['windows']} windows; {m['tp_out_of_range_samples']} samples outside the "
                  f"screened Tp.</p>",
                  "<table border=1 cellpadding=3><tr><th>month</th><th>probability of a window</th>"
                  "<th>expected waiting time (h)</th></tr>"
                  + "".join(f"<tr><td>{MONTHS[k]}</td><td>{w.probability[k]:.3f}</td><td>{w.waiting_hours[k]:.1f}</td>"
                            "</tr>" for k in range(12)) + "</table>",
                  f"<img src='data:image/png;base64,{base64.b64encode(pngs['windows.png']).decode()}'>"]
    return "<!doctype html><html><head><meta charset='utf-8'><title>" + e(res.spec.name) + "</title></head><body>" \
        + "\n".join(parts) + "</body></html>\n"


def _mark(res, i, j) -> str:
    if res.source is None or res.source[i, j] != "TD":
        return ""
    return f" <b>TD</b> (FD {res.envelope_fd.hs_limit[i, j]:.2f})"


def _confirm_html(res, pngs) -> list:
    e = html.escape
    lam = res.spec.scale
    cs = res.confirmations
    names = list(cs[0].fd)
    head = "".join(f"<th>{e(n)}<br>FD / TD (u = TD / allowed)</th>" for n in names)
    rows = ""
    for c in cs:
        cells = "".join(f"<td>{c.fd[n]:.4g} / {c.td[n]:.4g} &plusmn; {c.td_error[n]:.2g} ({c.td[n] / c.allowed[n]:.2f})"
                        f"</td>" for n in names)
        fail = f" ({len(c.failed)} failed)" if c.failed else ""
        rows += (f"<tr><td>{math.degrees(c.heading):g}</td><td>{c.tp * math.sqrt(lam):.3g}</td><td>{c.hs * lam:.3g}"
                 f"</td><td>{c.seeds}{fail}</td>{cells}</tr>")
    cpu = [u for c in cs for u in c.cpu_seconds]
    per_hour = (f" Cost: {np.median(cpu) / (cs[0].run_seconds / 3600.0):.0f} CPU s per simulated hour (scenario "
                f"scale), median over {len(cpu)} runs of {cs[0].run_seconds:.0f} s.") if cpu else ""
    return ["<h2>Time-domain confirmations: where the linear screen holds</h2>",
            f"<p>The sea states whose governing FD utilisation is within 1 &plusmn; {res.spec.confirm.margin:g} "
            f"(at most {res.spec.confirm.max_cases}, nearest to a limit first), each run over {res.spec.confirm.seeds} "
            f"seeds for {cs[0].run_seconds:.0f} s after the wave ramp (scenario scale). TD design value: the Gumbel "
            f"MPM of the seeds' largest excursions from the static value over {res.spec.duration_hours:g} h, with its "
            f"bootstrap standard error (upwards; downwards for a slack criterion). Values at the scenario's scale "
            f"(N, m, rad); Hs, Tp full scale. The envelope above takes the TD limit where marked TD.{per_hour}</p>",
            f"<table border=1 cellpadding=3><tr><th>heading deg</th><th>Tp s</th><th>Hs m</th><th>seeds</th>{head}"
            f"</tr>{rows}</table>",
            f"<img src='data:image/png;base64,{base64.b64encode(pngs['fd_vs_td.png']).decode()}'>"]


def plan_command(args) -> int:
    from ..sweep.plan import run_plan
    from ..sweep.plan_file import PlanFileError, load_plan_file

    try:
        spec = load_plan_file(args.plan_file)
    except PlanFileError as exc:
        print(f"{_PROG}: error: {len(exc.problems)} problem{'s' if len(exc.problems) != 1 else ''} in plan file "
              f"{exc.path}", file=sys.stderr)
        for p in exc.problems:
            print(f"  {exc.path}: {p}", file=sys.stderr)
        return 2
    def progress(done, total, text):
        print(f"confirmation {done}/{total}: {text}", file=sys.stderr, flush=True)

    res = run_plan(spec, out=args.out, progress=progress)
    paths = write_outputs(res, args.out)
    wind = res.screen.wind
    tag = f", in a {wind.speed:g} m/s wind" if wind is not None else ""
    print(f"{spec.name}: operability envelope{tag}, OP_LIM (m) per Tp (s) and heading, full scale:")
    print(res.envelope.table())
    if res.confirmations:
        lam = spec.scale
        print(f"time-domain confirmations ({len(res.confirmations)} sea states; FD MPM / TD design value, scenario "
              "scale; TD cells of the envelope above replace the screen's):")
        for c in res.confirmations:
            cells = "  ".join(f"{n} {c.fd[n]:.3g}/{c.td[n]:.3g}" for n in c.fd)
            print(f"  heading {math.degrees(c.heading):g} deg, Tp {c.tp * math.sqrt(lam):.3g} s, Hs {c.hs * lam:.3g} m: "
                  f"{cells}")
    if res.windows is not None:
        w = res.windows
        tag = f" ({res.metocean_label} series)" if res.metocean_label else ""
        print(f"weather windows of T_R = {w.reference_hours:g} h{tag}: a window can start at "
              f"{100 * w.overall_probability:.1f} % of the samples; by month (probability, expected wait h):")
        print("  " + "  ".join(f"{MONTHS[k]} {w.probability[k]:.2f} {w.waiting_hours[k]:.0f}" for k in range(12)))
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0
