"""The wind in the frequency-domain screen (issue 24, item 5; cranes.hydro.wind_screen): the Froude-scaled wind
against the full-scale formulas, the linearised drag against its closed form, the screen's mean wind response
against the model's own nonlinear equilibrium in that wind, the gusts' response against a time-domain run in
gusty wind, and the envelope in wind against its defining equation.
"""
import math
from pathlib import Path

import numpy as np
import pytest

from cranes.hydro import screening as scr
from cranes.hydro.wind import Wind, npd_mean_speed, npd_spectrum
from cranes.hydro.wind_screen import gust_density, wind_forcing
from cranes.output.operability_envelope import Criterion, operability_envelope, utilisation
from cranes.sweep.plan_file import PlanFileError, load_plan_file
from validation.planning import GUST_CHECKED, GUST_RESPONSES, gust_band_check, wind_mean_check


def test_a_model_scale_wind_is_the_full_scale_one_by_froude():
    """At scale 40 the mean speed at a model height z is U(40 z) / sqrt(40) and the gust spectrum
    S(f / sqrt(40); 40 z) / 40^1.5 (NPD formulas, DNV-RP-C205 (2010) 2.3.2.12, 2.3.3.3): to 1e-12; the variance
    scales with 1 / 40."""
    w = Wind(speed=12.0, spectrum="npd", scale=40.0)
    z = np.array([0.1, 0.5, 1.5])
    np.testing.assert_allclose(w.mean_speed(z), npd_mean_speed(40 * z, 12.0) / math.sqrt(40), rtol=1e-12)
    f = np.geomspace(1e-3, 10, 50)
    np.testing.assert_allclose(w.gust_spectrum(0.5)(f), npd_spectrum(f / math.sqrt(40), 12.0, 20.0) / 40 ** 1.5,
                               rtol=1e-12)
    full = np.trapezoid(npd_spectrum(np.geomspace(1e-5, 100, 20000), 12.0, 20.0), np.geomspace(1e-5, 100, 20000))
    f_m = np.geomspace(1e-5, 100, 20000) * math.sqrt(40)
    assert np.trapezoid(w.gust_spectrum(0.5)(f_m), f_m) == pytest.approx(full / 40, rel=1e-9)
    assert Wind(speed=12.0).mean_speed(10.0) == pytest.approx(12.0, rel=1e-12)


def test_the_linearised_drag_of_one_item_against_its_closed_form():
    """F = 1/2 rho C A |u| u on a point of a 6-dof block at r: mean G^T F, gust force 2 F / U per m/s, and the
    aerodynamic damping rho C A U along the wind (and none across it), on the dofs."""
    rho, cda = 1.226, 3.0
    force = lambda u: 0.5 * rho * cda * np.abs(u) * u                          # noqa: E731
    r = np.array([0.0, 0.0, 2.0])
    G = np.hstack([np.eye(3), -scr._skew(r)])
    w = Wind(speed=10.0, profile="uniform")
    f = wind_forcing([("item", G, 5.0, force)], w, 0.0, 6)
    f0 = 0.5 * rho * cda * 100.0
    np.testing.assert_allclose(f.mean, [f0, 0, 0, 0, 2.0 * f0, 0], atol=1e-9 * f0)
    np.testing.assert_allclose(f.gust[0], 2.0 * f.mean / 10.0, rtol=1e-12, atol=1e-12)
    assert f.damping[0, 0] == pytest.approx(rho * cda * 10.0, rel=1e-8)
    assert f.damping[4, 4] == pytest.approx(rho * cda * 10.0 * 4.0, rel=1e-8)        # at r_z = 2: the lever squared
    assert abs(f.damping[1, 1]) < 1e-5 * f.damping[0, 0]            # |u|u's kink at 0: the difference step's size
    assert np.all(gust_density(f, [0.1, 1.0]) == 0.0)                     # a steady wind: no gusts


def test_the_mean_wind_response_against_the_model_s_equilibrium_in_that_wind():
    """The lift held over the platform in a 15 m/s (1 h at 10 m, full scale) NPD wind beam on (towards +x): the
    screen's linear mean response (Z(0)^-1 of the mean drag on hull, boom, backstay and module) against the
    difference of the model's nonlinear equilibria with and without the wind (validation/planning.py): the
    barge's sway, roll and yaw within 3 % (found: -0.8, -1.8, +0.2 %), the line tensions within 0.3 % of their
    static value, the hook load within 1e-4 of it."""
    got = wind_mean_check(15.0, 0.0)
    for n in ("crane_2000.sway", "crane_2000.roll", "crane_2000.yaw"):
        assert got[n][0] == pytest.approx(got[n][1], rel=0.03), n
    static = got["static"]
    for n, t0 in static.items():
        tol = 1e-4 if n == "hook.load" else 3e-3
        assert abs(got[n][0] - got[n][1]) < tol * t0, n


def test_the_gusts_response_against_a_time_domain_run_in_gusty_wind():
    """Gusts in a band (a table spectrum, 40 m^2/s^2 per Hz from 0.040 to 0.055 Hz full scale, about 10 of the
    run's components; between the barge's yaw and the module's pendulum) on the lift with a 15 m/s mean, no
    waves, one seed, 100 s at dt 0.005 (validation/planning.py): each response's standard deviation in the band
    against the screen's gust spectrum integrated over the same band. The barge's sway, roll and yaw and the
    module's swing within 10 % (found 2-5 %); the tensions' responses, 1e-5 of their static values for the hook,
    only bounded within a factor 1.5 (found 0.71 hook, 0.81 sling, 0.89 line)."""
    got = gust_band_check()
    for name in GUST_RESPONSES[:GUST_CHECKED]:
        assert got[name][1] == pytest.approx(got[name][0], rel=0.1), name
    for name in GUST_RESPONSES[GUST_CHECKED:]:
        fd, td = got[name]
        assert fd / 1.5 < td < 1.5 * fd, name


def _synthetic_screen(mean, gust):
    """A screen of one response from a flat transfer, a mean wind response and a flat gust spectrum ``gust``
    over 0.5..1.5 rad/s."""
    w = np.linspace(0.2, 6.0, 400)
    H = np.full((1, 1, w.size), 0.5 + 0.0j)
    wind = scr.WindResponse(omega=np.array([0.5, 1.0, 1.5]), spectrum=np.full((1, 1, 3), gust),
                            mean=np.array([[mean]]), speed=10.0, headings=np.array([0.0]))
    return scr.screen_scatter(w, H, [0.0], [0.5, 1.0, 2.0], [6.0, 9.0], names=["r"], duration=10800.0, wind=wind)


def test_the_envelope_in_wind_solves_its_defining_equation():
    """With a mean wind response m and gusts (m0_g, m2_g) the limiting Hs satisfies adverse(m) + MPM(Hs) =
    allowed, MPM from m0 = Hs^2 m0_w + m0_g, m2 likewise (to 1e-9); a calm screen's MPM at Hs is :meth:`mpm_at`'s
    (1e-12); the wind alone over the allowance gives Hs 0; a slack criterion counts a negative mean against."""
    calm = _synthetic_screen(0.0, 0.0)
    for k, hs in enumerate(calm.hs):
        np.testing.assert_allclose(calm.mpm_at(0, hs), calm.mpm[0, ..., k], rtol=1e-12)
    s = _synthetic_screen(0.1, 0.01)
    assert s.wind_m0[0, 0] == pytest.approx(0.01, rel=1e-12)
    c = Criterion("r", 1.0, sense="abs")
    env = operability_envelope(s, [c])
    lim = env.per_criterion["r"]
    np.testing.assert_allclose(0.1 + s.mpm_at(0, lim), 1.0, rtol=1e-9)
    down = Criterion("r", 1.0, name="d", sense="down")
    np.testing.assert_allclose(-0.1 + s.mpm_at(0, operability_envelope(s, [down]).per_criterion["d"]), 1.0, rtol=1e-9)
    assert np.all(operability_envelope(s, [down]).per_criterion["d"] > lim)
    assert np.all(operability_envelope(_synthetic_screen(0.95, 0.01), [c]).per_criterion["r"] == 0.0)
    u = utilisation(s, c)
    np.testing.assert_allclose(u[..., 1], 0.1 + s.mpm_at(0, 1.0), rtol=1e-12)
    np.testing.assert_allclose(s.mpm[0, ..., 1], s.mpm_at(0, 1.0), rtol=1e-12)


PLAN = Path(__file__).resolve().parents[1] / "validation" / "data" / "plans" / "lift_module_plan.toml"


def test_the_example_plan_screens_its_wind():
    spec = load_plan_file(PLAN)
    assert spec.wind is not None and spec.wind.speed == 8.0 and spec.wind.spectrum == "npd"
    assert spec.wind.scale == 40.0 and spec.wind_heading_deg is None and spec.wind_limit == 8.0


@pytest.mark.parametrize("edit, message", [
    (('speed = 8.0 ', 'sped = 8.0 '), r"wind\.sped: unknown key"),
    (('speed = 8.0 ', 'height = 10.0 '), r"wind\.speed: required"),
    (('spectrum = "npd"', 'spectrum = "kaimal"'), r"wind: wind\.spectrum must be one of"),
    (('heading = "waves"', 'heading = "north"'), r"wind\.heading: must be \"waves\""),
    (('heading = "waves"', 'heading = "waves"\nheading_deg = 30.0'), r"give heading = \"waves\""),
    (('speed = 8.0 ', 'speed = -8.0 '), r"wind: wind\.speed must be"),
])
def test_bad_wind_in_a_plan_names_the_key_and_value(tmp_path, edit, message):
    text = PLAN.read_text(encoding="utf-8")
    assert edit[0] in text
    p = tmp_path / "plan.toml"
    p.write_text(text.replace(edit[0], edit[1], 1).replace('scenario = "lift_module_hanging.toml"',
                                                          f'scenario = "{PLAN.parent / "lift_module_hanging.toml"}"'),
                 encoding="utf-8")
    with pytest.raises(PlanFileError, match=message):
        load_plan_file(p)


def test_the_td_limit_beyond_one_confirmed_sea_state_in_wind():
    """With one confirmed sea state the TD limit lies on the line from (0, u0), the wind's utilisation without
    waves, through it: u0 0.4, u 0.8 at Hs 1 m gives 1.5 m; u0 0 is the calm Hs / u; u0 >= 1: 0."""
    from cranes.sweep.confirm import _limit_hs

    assert _limit_hs([1.0], [0.8], 0.4) == pytest.approx(1.5, rel=1e-12)
    assert _limit_hs([1.0], [0.8]) == pytest.approx(1.25, rel=1e-12)
    assert _limit_hs([1.0], [1.2], 1.0) == 0.0


def test_the_plan_screens_its_own_wind_or_the_scenario_s_not_both():
    """The plan's [wind] wins; without one the scenario's own; both at once is an error naming the scenario; a
    metocean wind limit above the screened wind is a warning naming both speeds."""
    import dataclasses
    import types

    from cranes.errors import CraneInputError, CraneWarning
    from cranes.sweep.plan import _plan_wind

    spec = load_plan_file(PLAN)
    own = Wind(speed=5.0)
    calm, windy = types.SimpleNamespace(wind=None), types.SimpleNamespace(wind=own)
    assert _plan_wind(spec, calm) is spec.wind
    assert _plan_wind(dataclasses.replace(spec, wind=None), windy) is own
    assert _plan_wind(dataclasses.replace(spec, wind=None), calm) is None
    with pytest.raises(CraneInputError, match="has one too"):
        _plan_wind(spec, windy)
    with pytest.warns(CraneWarning, match=r"wind_limit 12 m/s lies above the screened wind 8 m/s"):
        _plan_wind(dataclasses.replace(spec, wind_limit=12.0), calm)


def test_a_plan_s_wind_table_of_words_is_named(tmp_path):
    text = PLAN.read_text(encoding="utf-8").replace('spectrum = "npd"', 'spectrum = "table"\ntable = { frequencies = '
                                                    '["a", "b"], densities = [1.0, 2.0] }', 1)
    p = tmp_path / "plan.toml"
    p.write_text(text.replace('scenario = "lift_module_hanging.toml"',
                              f'scenario = "{PLAN.parent / "lift_module_hanging.toml"}"'), encoding="utf-8")
    words = r"wind\.table\.frequencies: must be an array of numbers \(got \['a', 'b'\]\)"
    with pytest.raises(PlanFileError, match=words):
        load_plan_file(p)


def test_the_gust_grid_s_coverage_against_a_flat_band():
    """A table spectrum flat from 0.01 to 0.11 Hz: a grid from 2 pi 0.06 rad/s holds half its variance (the
    fraction above the grid's lowest frequency), warns below 99 %, and one from 0.001 rad/s all of it."""
    from cranes.errors import CraneWarning
    from cranes.hydro.wind_screen import gust_coverage

    w = Wind(speed=10.0, spectrum="table", table_frequencies=(0.01, 0.11), table_densities=(2.0, 2.0),
             profile="uniform")
    f = wind_forcing([("item", np.eye(3), 5.0, lambda u: 0.5 * np.abs(u) * u)], w, 0.0, 3)
    with pytest.warns(CraneWarning, match=r"50\.00 % of the gust variance at item lies below it"):
        held = gust_coverage(f, np.linspace(2 * math.pi * 0.06, 2.0, 50))
    assert held == pytest.approx(0.5, rel=1e-6)
    assert gust_coverage(f, np.geomspace(1e-3, 2.0, 50)) == pytest.approx(1.0, rel=1e-9)


def test_a_wind_written_into_a_case_file_reads_back_equal(tmp_path):
    """The confirmations write the plan's wind into each case's scenario file (cranes.scenario._environment
    .wind_table): read back, it is the same Wind (scale, heading and seed included)."""
    import dataclasses

    try:
        import tomllib
    except ImportError:      # Python 3.10
        import tomli as tomllib
    from cranes.scenario._environment import wind_table
    from cranes.scenario._paths import absolute_paths
    from cranes.scenario.file import load_scenario_document
    from cranes.sweep.file import to_toml

    scenario = PLAN.parent / "lift_module_hanging.toml"
    raw = absolute_paths(tomllib.loads(scenario.read_text(encoding="utf-8")), scenario.parent)
    wind = dataclasses.replace(load_plan_file(PLAN).wind, heading=0.7, seed=5)
    raw["wind"] = wind_table(wind)
    p = tmp_path / "case.toml"
    p.write_text(to_toml(raw), encoding="utf-8")
    assert load_scenario_document(p).scenario.wind == wind
