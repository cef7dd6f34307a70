"""Mean wave drift: Capytaine's far-field (Maruo) drift through cranes.bem against Havelock's closed form
for a fixed vertical cylinder (validation/data/drift_cylinder_havelock.toml); Newman's slow drift."""
import math

import numpy as np
import pytest

pytest.importorskip("capytaine")

from cranes import bem  # noqa: E402
from cranes.data import _read  # noqa: E402

DATA = _read(__import__("pathlib").Path(__file__).resolve().parent.parent / "validation" / "data"
             / "drift_cylinder_havelock.toml")


def _havelock(ka, nmax=80):
    from scipy.special import h1vp, jvp

    th = np.linspace(0, 2 * np.pi, 8001)
    n = np.arange(nmax)
    eps = np.where(n == 0, 1.0, 2.0)
    b = -jvp(n, ka) / h1vp(n, ka)
    f = ((eps * b)[None, :] * np.cos(np.outer(th, n))).sum(axis=1)
    return np.trapezoid(np.abs(f) ** 2 * (1 - np.cos(th)), th) / (2 * np.pi * ka)


def test_reference_values_are_the_closed_form():
    for ka, d in zip(DATA["ka"], DATA["drift"]):
        assert _havelock(ka) == pytest.approx(d, abs=1e-5)
    assert _havelock(50.0) == pytest.approx(2 / 3, rel=0.005)      # geometric optics


def test_fixed_cylinder_drift_against_havelock():
    g, rho, a = 9.81, 1000.0, 1.0
    ka = np.array(DATA["ka"])
    ds = bem.cylinder_kochin(a, 4 * a, np.sqrt(g * ka / a), water_density=rho, gravity=g, resolution=(3, 24, 16))
    d = bem.far_field_drift(ds)[:, 0]
    tol = DATA["tolerance"]["value"]
    assert np.allclose(d[:, 0] / (rho * g * a), DATA["drift"], rtol=tol)
    # symmetry: no sway force, no yaw moment (up to the far-field formula's discretisation)
    assert np.all(np.abs(d[:, 1]) < 0.01 * np.abs(d[:, 0]))
    assert np.all(np.abs(d[:, 2]) < 0.02 * np.abs(d[:, 0]) * a)
