"""Period and damping extraction (validation/decay.py) on synthetic decays with known answers.

The signal is the exact free decay of a linear oscillator released from rest at x0:
x = x0 exp(-zeta wn t) (cos wd t + zeta wn / wd sin wd t), damped period T_d = 2 pi / wd.

Tolerances and why:
- known mean, no noise: the crossings and extrema are located by linear / parabolic interpolation
  at 100 samples per period: measured < 1e-4 relative; asserted 5e-4 (period) and 1 % (zeta).
- noise (1-2 % of x0) and a drifting mean removed by the moving mean: the moving mean of a damped
  sinusoid leaks a quadrature term of relative size zeta, whose linear extension at the record's
  ends shifts the first and last crossing (measured up to 0.3 % of the period at zeta = 0.05 with
  1 % noise); asserted 0.6 % for the zero-crossing period, 0.2 % for the spectral peak (8x zero
  padding, parabolic refinement: measured < 0.1 %), 5 % relative on zeta. With 2 % noise on
  zeta = 0.1 the last extrema used lie within a few noise deviations of zero, where |peak + noise|
  is biased upward and the decay looks slower: measured 5.5 % low, asserted 8 %.
- the spectral peak of a heavily damped transient (zeta = 0.3) is broad and the Hann window
  shifts it: measured 0.3 %, asserted 1 %.
- zeta = 0.3 (the heave damping assumed for the cranes) leaves only two cycles above the noise:
  with the known mean 1 % on zeta; with the moving mean the leak is 30 % of the signal, so zeta is
  only good to 10 % (measured 8.5 % low) and the period to 1 %.
"""
import math

import numpy as np
import pytest

from validation import decay


def free_decay(t, period, zeta, x0=1.0):
    wn = 2 * math.pi / period
    a, wd = zeta * wn, wn * math.sqrt(1 - zeta ** 2)
    return x0 * np.exp(-a * t) * (np.cos(wd * t) + a / wd * np.sin(wd * t)), 2 * math.pi / wd


@pytest.mark.parametrize("period, zeta", [(1.3, 0.0), (1.3, 0.02), (1.3, 0.05), (15.0, 0.1), (1.0, 0.3)])
def test_exact_with_known_mean(period, zeta):
    t = np.arange(0.0, 8 * period, period / 100)
    x, td = free_decay(t, period, zeta)
    e = decay.analyse(t, x + 0.25, period_guess=period, mean=0.25)
    assert e.zero_crossing_period == pytest.approx(td, rel=5e-4)
    assert e.spectral_period == pytest.approx(td, rel=2e-3 if zeta <= 0.1 else 1e-2)
    if zeta == 0.0:
        assert abs(e.damping_ratio) < 1e-3
        assert e.undamped_period == pytest.approx(period, rel=5e-4)
    else:
        assert e.damping_ratio == pytest.approx(zeta, rel=1e-2)
        assert e.undamped_period == pytest.approx(period, rel=1e-3)     # T_n = T_d sqrt(1 - zeta^2)
    assert e.n_peaks >= 3


@pytest.mark.parametrize("period, zeta, noise, drift, zeta_tol", [
    (1.3, 0.05, 0.01, 0.0, 0.05), (15.0, 0.05, 0.02, 0.5, 0.05), (12.0, 0.02, 0.01, 0.3, 0.05),
    (5.0, 0.1, 0.01, 0.3, 0.05), (5.0, 0.1, 0.02, 0.3, 0.08)])
def test_noise_and_drifting_mean(period, zeta, noise, drift, zeta_tol):
    rng = np.random.default_rng(12345)
    t = np.arange(0.0, 6 * period, period / 100)
    x, td = free_decay(t, period, zeta)
    # a slow quadratic drift of the mean (the offset reaches `drift` x0 at the end) and white noise
    x = x + drift * (t / t[-1]) ** 2 + noise * rng.standard_normal(t.size)
    e = decay.analyse(t, x, period_guess=period)
    assert e.zero_crossing_period == pytest.approx(td, rel=6e-3)
    assert e.spectral_period == pytest.approx(td, rel=2e-3)
    assert e.damping_ratio == pytest.approx(zeta, rel=zeta_tol)
    # noise adds no crossings: the count stays that of the decay itself
    assert 3 <= e.n_cycles <= 5


def test_drift_would_bias_the_plain_mean():
    # the same record without drift removal: the crossings about the record mean are shifted
    period, zeta = 12.0, 0.02
    t = np.arange(0.0, 6 * period, period / 100)
    x, td = free_decay(t, period, zeta)
    x = x + 0.8 * (t / t[-1]) ** 2
    good, _ = decay.zero_crossing_period(t, x, period_guess=period)
    plain, _ = decay.zero_crossing_period(t, x, period_guess=period, detrend=False)
    assert good == pytest.approx(td, rel=6e-3)
    assert abs(plain / td - 1) > 0.03                 # measured -4.3 %
    _, amps_good = decay.peak_amplitudes(t, x, td)
    _, amps_plain = decay.peak_amplitudes(t, x, td, detrend=False)
    assert decay.log_decrement_damping(amps_good, peaks_per_cycle=2) == pytest.approx(zeta, rel=0.05)
    assert decay.log_decrement_damping(amps_plain, peaks_per_cycle=2) > 1.5 * zeta   # measured 0.036


def test_heavy_damping_moving_mean():
    t = np.arange(0.0, 4.0, 0.01)
    x, td = free_decay(t, 1.0, 0.3)
    e = decay.analyse(t, x, period_guess=1.0)
    assert e.zero_crossing_period == pytest.approx(td, rel=1e-2)
    assert e.damping_ratio == pytest.approx(0.3, rel=0.1)


def test_spectral_peak_without_a_guess_and_its_range():
    t = np.arange(0.0, 60.0, 0.05)
    x = np.sin(2 * math.pi * t / 4.0) + 0.3 * np.sin(2 * math.pi * t / 1.1)
    assert decay.spectral_peak_period(t, x) == pytest.approx(4.0, rel=2e-3)
    assert decay.spectral_peak_period(t, x, max_period=2.0) == pytest.approx(1.1, rel=2e-3)


def test_crossings_hysteresis_ignores_noise_at_zero():
    t = np.linspace(0.0, 1.0, 101)
    y = np.where(t < 0.5, -1.0, 1.0) + 0.05 * np.sin(2 * math.pi * 40 * t)
    y[40:60] = 0.01 * np.sin(2 * math.pi * 30 * t[40:60])     # chatter around zero
    times, dirs = decay.crossings(t, y, hysteresis=0.1)
    assert list(dirs) == [1] and 0.39 <= times[0] <= 0.61
    assert len(decay.upcrossings(t, y)) > 1                     # without hysteresis: many


def test_log_decrement_and_undamped_period_closed_forms():
    delta = 0.3
    amps = np.exp(-delta * np.arange(6))
    assert decay.log_decrement_damping(amps) == pytest.approx(delta / math.sqrt(4 * math.pi ** 2 + delta ** 2))
    assert math.isnan(decay.log_decrement_damping([1.0]))
    assert decay.undamped_period(2.0, 0.6) == pytest.approx(1.6)
    assert decay.undamped_period(2.0, math.nan) == 2.0


def test_moving_mean_removes_a_linear_drift_exactly():
    t = np.arange(0.0, 20.0, 0.01)
    x = 0.5 + 0.1 * t + np.sin(2 * math.pi * t / 2.0)
    m = decay.moving_mean(t, x, 2.0)
    assert np.max(np.abs(m - (0.5 + 0.1 * t))) < 5e-3     # one-sample trapezoid error at the ends


def test_bad_input():
    with pytest.raises(decay.DecayError, match="8 samples"):
        decay.analyse([0, 1, 2], [0, 1, 0])
    with pytest.raises(decay.DecayError, match="increase"):
        decay.analyse(np.r_[0:10][::-1].astype(float), np.sin(np.arange(10.0)))
    with pytest.raises(decay.DecayError, match="no oscillation"):
        decay.zero_crossing_period(np.linspace(0, 1, 50), np.linspace(0, 1, 50), period_guess=0.2)
    with pytest.raises(decay.DecayError, match="up-crossings"):      # half a cycle only
        t = np.linspace(0, 1, 50)
        decay.zero_crossing_period(t, np.cos(math.pi * t), period_guess=2.0, mean=0.0)


def test_dominant_pole_separates_two_damped_modes():
    """Two damped oscillations of similar weight (closed form): the matrix pencil returns the larger
    one's frequency and damping to 1e-6, where the zero-crossing period is biased by the other."""
    from validation.decay import dominant_pole

    t = np.arange(0.0, 12.0, 0.01)
    poles = [(-0.22 * 5.4, 5.4 * math.sqrt(1 - 0.22 ** 2)), (-0.1 * 6.6, 6.6 * math.sqrt(1 - 0.01))]
    x = 1.0 * np.exp(poles[0][0] * t) * np.cos(poles[0][1] * t + 0.3) + 0.6 * np.exp(poles[1][0] * t) * np.cos(
        poles[1][1] * t)
    got = dominant_pole(t, x, order=4)
    assert got.omega == pytest.approx(poles[0][1], rel=1e-6)
    assert got.damping_ratio == pytest.approx(0.22, rel=1e-6)
    assert got.amplitude == pytest.approx(1.0, rel=1e-6)
    with pytest.raises(ValueError, match="order"):
        dominant_pole(t[:10], x[:10], order=12)
