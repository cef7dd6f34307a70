"""Short forms of the mooring validation studies (validation/): their numbers, files and the CLI.

Tolerances are those each study states (and why) in its module: end forces vs the closed form
within 0.1 % (suspended, >= 40 elements) and 0.5 % (grounded, >= 100 elements); restoring force vs
MoorPy within 1e-3 of the largest restoring force of the sweep; fitted convergence slopes near -2.
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from validation import common
from validation import convergence
from validation import pulling_test
from validation import registry
from validation import static_examples
from validation.common import StudyConfigError

pytest.importorskip("matplotlib")


@pytest.fixture(scope="module")
def static_result():
    return static_examples.run(static_examples.quick_config())


@pytest.fixture(scope="module")
def pulling_result():
    pytest.importorskip("moorpy")
    return pulling_test.run(pulling_test.quick_config())


@pytest.fixture(scope="module")
def convergence_result():
    return convergence.run(convergence.quick_config())


def _check_files(files, out_dir: Path, name: str):
    files = [Path(f) for f in files]
    assert out_dir / f"{name}.json" in files
    assert any(f.suffix == ".png" for f in files)
    for f in files:
        assert f.is_file() and f.stat().st_size > 0, f
        assert f.parent == out_dir
    json.loads((out_dir / f"{name}.json").read_text())      # strict JSON (inf written as "inf")


# --- static examples ---------------------------------------------------------------------------

def test_static_examples_match_closed_form(static_result):
    r = static_result
    assert {c.part for c in r.cases} == {"inextensible", "suspended", "seabed"}
    for c in r.cases:
        bound = static_examples.GROUNDED_FORCE_TOLERANCE if c.ref_grounded_length > 0 \
            else static_examples.SUSPENDED_FORCE_TOLERANCE
        assert c.end_force_error < bound, c.label
        assert c.tension_error < bound, c.label
        assert c.shape_error < static_examples.SHAPE_TOLERANCE, c.label
        assert c.within_tolerance
    # the seabed part really rests on the seabed, the suspended part does not
    assert all(c.ref_grounded_length > 0.05 * c.length for c in r.part("seabed"))
    assert all(c.ref_grounded_length == 0.0 and c.fem_grounded_length == 0.0 for c in r.part("suspended"))
    assert r.all_within_tolerance


def test_static_examples_inextensible_part(static_result):
    cases = static_result.part("inextensible")
    assert len(cases) == 2 and all(math.isinf(c.ea) for c in cases)
    suspended, grounded = cases
    assert suspended.end_force_error < 1e-4        # measured 2.5e-5 at 100 elements
    assert grounded.fairlead_force_error < 1e-3    # measured 1.7e-4; its anchor force carries the
    assert grounded.anchor_force_error < 5e-3      # penalty term ~ -H delta_c / s0 (2.2e-3 here)


@pytest.mark.parametrize("part", ["suspended", "seabed"])
def test_static_examples_softer_line_sags_more_and_pulls_less(static_result, part):
    r = static_result
    angles = r.config.slope_angles_deg if part == "suspended" else r.config.seabed_slope_angles_deg
    for q in angles:
        cases = [c for c in r.part(part) if c.slope_deg == q]     # stiffest EA first
        assert [c.ea for c in cases] == list(r.config.ea_values)
        sags = [c.max_sag for c in cases]
        tensions = [c.fem_fairlead_tension for c in cases]
        assert sags == sorted(sags) and sags[-1] > sags[0] * 1.02
        assert tensions == sorted(tensions, reverse=True)


def test_static_examples_report(static_result, tmp_path):
    files = static_examples.report(static_result, tmp_path)
    _check_files(files, tmp_path, "static_examples")
    data = json.loads((tmp_path / "static_examples.json").read_text())
    assert data["cases"][0]["ea"] == "inf"
    assert len(data["cases"]) == len(static_result.cases)


def test_static_examples_status_counts_the_lines(static_result):
    """ok only when every line is within its tolerance; a line out of tolerance makes it "checks failed"."""
    import dataclasses

    n = len(static_result.cases)
    st = static_examples.status(static_result)
    assert st.passed and st.label == "ok" and st.summary.startswith(f"{n}/{n} lines within tolerance")
    worse = dataclasses.replace(static_result, all_within_tolerance=False,
                                cases=(dataclasses.replace(static_result.cases[0], within_tolerance=False),)
                                + static_result.cases[1:])
    st = static_examples.status(worse)
    assert not st.passed and st.label == "checks failed" and st.summary.startswith(f"{n - 1}/{n} lines")


def test_static_examples_bad_config_names_the_parameter():
    with pytest.raises(StudyConfigError, match="chord_ratio"):
        static_examples.Config(chord_ratio=1.2)
    with pytest.raises(StudyConfigError, match="n_elements"):
        static_examples.Config(n_elements=0)
    with pytest.raises(StudyConfigError, match="seabed_slope_angles_deg"):
        static_examples.Config(seabed_slope_angles_deg=(0.0,))


# --- pulling test ------------------------------------------------------------------------------

def test_pulling_test_matches_moorpy(pulling_result):
    r = pulling_result
    assert {c.case for c in r.curves} == {"Case 1", "Case 2"}
    for c in r.curves + r.sensitivity:
        assert c.max_relative_difference < pulling_test.FORCE_TOLERANCE, (c.case, c.weight)
        assert c.within_tolerance
        assert c.mean_iterations < 8           # the sweep is warm-started
    assert r.all_within_tolerance


def test_pulling_test_curve_is_antisymmetric_and_restoring(pulling_result):
    for c in pulling_result.curves:
        f = c.fem_force
        scale = max(abs(v) for v in f)
        n = len(f)
        for i in range(n):          # the two lines mirror each other: F(-x) = -F(x)
            assert f[i] == pytest.approx(-f[n - 1 - i], abs=1e-6 * scale)
        assert abs(f[n // 2]) < 1e-6 * scale
        assert all(fx < 0 for x, fx in zip(c.offsets, f) if x > 0)
        # the taut side stretches: at 55 m the chord of Case 1 exceeds the line length by 4 %
        assert max(c.fem_max_tension) > 5e6


def test_pulling_test_stiffness_at_zero_offset(pulling_result):
    for c in pulling_result.curves:
        k, k_ref = c.fem_stiffness_at_zero, c.moorpy_stiffness_at_zero
        # Case 2 hangs free at zero offset: the FEM tangent matches to its O(N^-2) error. In Case 1
        # the touchdown lies 4.4 m from the anchor, within the ~4 m over which the penalty contact
        # smears it (sqrt(H delta_c / w)), and the touchdown node changes with N: measured -0.4 %.
        tol = 1e-3 if c.case == "Case 2" else 1e-2
        assert k == pytest.approx(k_ref, rel=tol), c.case


def test_pulling_test_weight_sensitivity(pulling_result):
    r = pulling_result
    for case in ("Case 1", "Case 2"):
        curves = [r.curve(case, r.config.sensitivity_ea, w) for w in r.config.sensitivity_weights]
        k = [c.fem_stiffness_at_zero for c in curves]
        assert k == sorted(k)                  # a heavier line is a stiffer catenary near zero offset
        assert k[-1] > 2.0 * k[0]


def test_pulling_test_status_counts_the_curves(pulling_result):
    every = pulling_result.curves + pulling_result.sensitivity
    st = pulling_test.status(pulling_result)
    assert st.passed == all(c.max_relative_difference <= pulling_test.FORCE_TOLERANCE for c in every)
    assert st.summary.startswith(f"{len(every)}/{len(every)} restoring-force curves within 0.001 of MoorPy")


def test_pulling_test_report(pulling_result, tmp_path):
    files = pulling_test.report(pulling_result, tmp_path)
    _check_files(files, tmp_path, "pulling_test")
    assert tmp_path / "pulling_test_weight_sensitivity.png" in files


def test_pulling_test_rejects_a_slack_geometry():
    case = pulling_test.PullCase("long", depth=300.0, anchor_distance=600.0, length=900.0)
    with pytest.raises(StudyConfigError, match="length=900"):
        pulling_test.Config(cases=(case,))
    with pytest.raises(StudyConfigError, match="n_offsets"):
        pulling_test.Config(n_offsets=10)


# --- convergence -------------------------------------------------------------------------------

def test_convergence_slopes(convergence_result):
    by_name = {s.name: s for s in convergence_result.series}
    sus = by_name[convergence.SUSPENDED.name]
    gr = by_name[convergence.GROUNDED.name]
    lo, hi = convergence.SUSPENDED_SLOPE_RANGE
    assert lo < sus.fairlead_slope < hi
    assert lo < sus.end_slope < hi
    lo, hi = convergence.GROUNDED_SLOPE_RANGE
    assert lo < gr.fairlead_slope < hi
    assert all(s.within_range for s in convergence_result.series)
    # errors fall monotonically on the smooth suspended line
    assert list(sus.end_error) == sorted(sus.end_error, reverse=True)


def test_convergence_touchdown_stiffness_sweep(convergence_result):
    """Issue 8: the paper's 2000-ton line, fairlead swept +-0.1 m in surge, FEM stiffness vs MoorPy.

    The FEM's discrete tangent is a saw-tooth (one node lifting off at a time): horizontal -10 % ..
    +11 %, vertical -15 % .. +17 % at 20 elements, falling as 1/N (N x deviation ~ 2.2 and 3.3). The
    default closed-form touchdown tangent is within 0.2 % of MoorPy's at 20 elements (measured
    0.16 % / 0.08 %; bound 1 %) and 0.05 % at 80; the tension stays within 2.1e-3 of MoorPy's."""
    pytest.importorskip("moorpy")
    sw = convergence_result.stiffness
    assert sw is not None and sw.n_values == (20, 80)
    assert sw.anchor_distance == pytest.approx(8.627, abs=2e-3)      # the data file's "about 8.63 m"
    (x20, x80), (z20, z80) = sw.max_horizontal_deviation, sw.max_vertical_deviation
    assert x20 < 0.01 and z20 < 0.01
    assert x80 < 0.002 and z80 < 0.002
    (x20, x80), (z20, z80) = sw.discrete_max_horizontal_deviation, sw.discrete_max_vertical_deviation
    assert x20 < 0.12 and z20 < 0.18
    assert x80 < x20 / 3.5 and z80 < z20 / 3.5                        # ~1/N
    assert max(abs(d) for d in sw.tension_deviation[0]) < 3e-3
    assert max(abs(d) for d in sw.tension_deviation[1]) < 3e-4
    # the saw-tooth straddles MoorPy's value: the deviation changes sign along the sweep
    assert min(sw.discrete_horizontal_deviation[0]) < 0 < max(sw.discrete_horizontal_deviation[0])


def test_convergence_report(convergence_result, tmp_path):
    _check_files(convergence.report(convergence_result, tmp_path), tmp_path, "convergence")


def test_fitted_slope_of_an_exact_power_law():
    assert convergence.fitted_slope([10, 20, 40], [1.0, 0.25, 0.0625]) == pytest.approx(-2.0)


# --- registry, JSON, CLI ------------------------------------------------------------------------

def test_registry_studies_load():
    assert {"static_examples", "pulling_test", "convergence"} <= set(registry.names())
    for study in registry.STUDIES:
        mod = study.load()
        assert isinstance(mod.quick_config(), mod.Config)
    with pytest.raises(KeyError, match="unknown study"):
        registry.get("nope")


def test_a_failing_study_is_reported_not_raised(tmp_path):
    from validation.index import write_index
    from validation.runner import run_study
    run = run_study(registry.Study("ghost", "validation.no_such_study_module"), tmp_path)
    assert not run.ok and run.error.startswith("ModuleNotFoundError") and "\n" not in run.error
    page = write_index([run], tmp_path, quick=True, total_seconds=0.0).read_text()
    assert "FAILED" in page and "ghost" in page


def test_jsonable_is_strict():
    out = common.jsonable({"a": (math.inf, -math.inf, math.nan, 1.5), "b": [1, True]})
    assert out == {"a": ["inf", "-inf", "nan", 1.5], "b": [1, True]}
    json.dumps(out, allow_nan=False)


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "validation", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_cli_report_quick_writes_the_index(quick_report):
    out, proc = quick_report                    # the same command as test_validation_cranes' (conftest.py)
    assert proc.returncode == 0, proc.stderr
    for name in registry.names():
        assert name in proc.stderr and (out / f"{name}.json").is_file()
    page = (out / "index.html").read_text()
    pngs = sorted(p.name for p in out.glob("*.png"))
    assert pngs
    for png in pngs:
        assert f"src='{png}'" in page             # relative links
    assert "numpy" in page and "moorpy" in page and "Parameters" in page


def test_cli_single_study_and_errors(tmp_path):
    proc = _cli("convergence", "--quick", "--out", str(tmp_path / "c"), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "c" / "convergence.json").is_file()
    bad = _cli("no_such_study", "--out", str(tmp_path), cwd=tmp_path)
    assert bad.returncode != 0
    assert len(bad.stderr.strip().splitlines()) == 1 and "no_such_study" in bad.stderr
    help_ = _cli("--help", cwd=tmp_path)
    assert help_.returncode == 0 and "pulling_test" in help_.stdout
    blocked = tmp_path / "file"
    blocked.write_text("x")
    proc = _cli("convergence", "--quick", "--out", str(blocked), cwd=tmp_path)
    assert proc.returncode != 0 and len(proc.stderr.strip().splitlines()) == 1
