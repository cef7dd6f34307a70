"""The waves study (validation/waves.py): a tiny run in the default suite, the quick and full forms slow."""
import math
from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("capytaine")

from validation import waves as study


def _tiny():
    return replace(study.quick_config(), periods=(1.25,), headings_deg=(90.0,), settle_periods=10.0,
                   irregular_t_end=20.0, uprighting_t_end=5.0)


def test_tiny_study_numbers_and_report(tmp_path):
    r = study.run(_tiny())
    (p,) = r.points
    # the BEM barge's roll at its 1.25 s peak in beam seas: time domain vs the RAO of the same fit
    assert p.checked[3] and p.time_domain[3] == pytest.approx(p.rao_fit[3], rel=0.02)
    # ... and against the independent reference (finer mesh solved at 1.25 s, no interpolation): within 3 %
    errors = study.reference_errors(p, "time_domain")
    assert p.reference_checked[3] and set(errors) == {1, 2, 3, 5}       # sway, heave, roll, yaw at 1 period
    assert errors[3] <= 0.03 and p.rao_reference[3] != p.rao_table[3]
    assert r.hs_elevation == pytest.approx(r.hs_target, rel=0.02)
    assert r.hs_target == pytest.approx(1.25 / 40, rel=0.01)       # 400 components keep 99 % of m0
    assert r.elevation_spectrum_error < 0.05
    up = r.uprighting
    assert set(up) == {"calm", "sea"}
    for kind in ("lines", "wires"):
        for name, (mx, mean, sd) in up["sea"][kind].items():
            assert mx >= mean >= 0 and sd >= 0
            assert sd >= up["calm"][kind][name][2]          # the sea adds to every tension's spread
    st = study.status(r)
    assert "checks passed" in st.summary
    files = study.report(r, tmp_path)
    assert {f.name for f in files} == {"waves_rao.png", "waves_rao_reference.png", "waves_spectra.png", "waves.json"}
    assert study.tables(r)[0].rows and len(study.tables(r)[1].rows) == 4


def test_sea_state_is_the_stated_full_scale_sea_at_1_40():
    sea = study.sea_state(study.Config())
    assert sea.hs == pytest.approx(1.25 / 40) and sea.tp == pytest.approx(7.0 / math.sqrt(40))
    assert sea.depth == pytest.approx(3.2) and sea.n_components == 400


def test_band_energies_of_a_record_from_the_spectrum():
    from cranes.hydro import waves

    sea = study.sea_state(study.Config())
    c = waves.components(sea)
    t = np.arange(0.0, 1200.0, 0.02)
    bands = study.band_energies(waves.elevation(c, 0.0, 0.0, t), 0.02, sea)
    assert sum(f for f, _ in bands) > 0.8
    assert max(abs(e) for f, e in bands if f > 0.05) < 0.05


@pytest.mark.slow
def test_full_study_passes_its_first_order_checks():
    r = study.run(study.Config())
    for name, value, limit, ok in study.checks(r):
        if name.startswith("RAO fit") or name.startswith("RAO reference") or name.startswith("elevation"):
            assert ok, (name, value, limit)
