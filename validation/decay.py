"""Natural period and damping ratio from a free-decay time series: pure functions over arrays.

Three estimates, as used on model-basin decay tests:

- :func:`zero_crossing_period`: mean time between up-crossings of the signal about its (possibly
  drifting) mean, crossings located by linear interpolation. This is the damped period T_d.
- :func:`spectral_peak_period`: the period of the largest peak of the periodogram (zero padded,
  Hann window, the peak refined by a parabola through the three highest bins in log amplitude).
- :func:`log_decrement_damping`: the damping ratio from the logarithmic decrement of successive
  peak amplitudes, delta = ln(x_k / x_{k+1}), zeta = delta / sqrt(4 pi^2 + delta^2) (exact for a
  linear viscous oscillator); fitted over all peaks by least squares on ln|x_k|.

A drifting mean (a slow offset, e.g. a mooring that settles) is removed by a centred moving average
over one period (:func:`moving_mean`), iterated once with the refined period. The undamped period
follows as T_n = T_d sqrt(1 - zeta^2) (:func:`undamped_period`).

All times in s; the signal in any unit. Nothing here knows about cranes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["DecayEstimate", "DecayError", "Pole", "dominant_pole", "moving_mean", "upcrossings", "crossings", "zero_crossing_period",
           "spectral_peak_period", "peak_amplitudes", "log_decrement_damping", "undamped_period", "analyse"]


class DecayError(ValueError):
    """The time series does not allow the estimate (too short, no oscillation, bad sampling)."""


@dataclass(frozen=True)
class DecayEstimate:
    """What :func:`analyse` found in one decay record.

    Attributes
    ----------
    zero_crossing_period : float
        Mean damped period from up-crossings about the moving mean, s.
    spectral_period : float
        Period of the periodogram's peak, s.
    damping_ratio : float
        Fraction of critical damping from the logarithmic decrement (nan with fewer than two peaks).
    undamped_period : float
        zero_crossing_period * sqrt(1 - zeta^2), s (the zero-crossing period where zeta is nan).
    n_cycles : int
        Number of full cycles between the first and the last up-crossing.
    n_peaks : int
        Number of half-cycle extrema (peaks and troughs) used for the damping fit.
    """

    zero_crossing_period: float
    spectral_period: float
    damping_ratio: float
    undamped_period: float
    n_cycles: int
    n_peaks: int


def _check(t, x):
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or x.shape != t.shape:
        raise DecayError(f"time and signal must be 1-D of the same length, got shapes {t.shape} and {x.shape}")
    if t.size < 8:
        raise DecayError(f"need at least 8 samples, got {t.size}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise DecayError("time and signal must be finite")
    if not np.all(np.diff(t) > 0):
        raise DecayError("time must increase strictly")
    return t, x


def moving_mean(t, x, window: float) -> np.ndarray:
    """Moving average of ``x`` over ``window`` seconds (trapezoidal), linearly extended at the ends.

    Over one period a sinusoid averages to zero, so this leaves the slow drift. Where a centred
    window does not fit (the first and last half window), the mean is extended by the straight line
    through the centred means half a window further in. A record shorter than two windows gets its
    plain mean. For a damped sinusoid the centred average leaks a quadrature term of relative size
    zeta, which shifts every crossing by about the same phase and leaves the period and the
    decrement nearly unchanged (tested up to zeta = 0.1).
    """
    t, x = _check(t, x)
    if not window > 0:
        raise DecayError(f"window must be positive, got {window!r}")
    span = t[-1] - t[0]
    if 2.0 * window >= span:
        return np.full_like(x, float(np.sum(0.5 * (x[1:] + x[:-1]) * np.diff(t)) / span))
    c = np.concatenate([[0.0], np.cumsum(0.5 * (x[1:] + x[:-1]) * np.diff(t))])
    h = 0.5 * window

    def centred(tc):
        return (np.interp(tc + h, t, c) - np.interp(tc - h, t, c)) / window

    out = centred(np.clip(t, t[0] + h, t[-1] - h))
    for edge, inner in ((t[0] + h, t[0] + 2 * h), (t[-1] - h, t[-1] - 2 * h)):
        m0, m1 = centred(np.array([edge, inner]))
        sel = (t < t[0] + h) if edge < inner else (t > t[-1] - h)
        out[sel] = m0 + (m1 - m0) * (t[sel] - edge) / (inner - edge)
    return out


def upcrossings(t, x) -> np.ndarray:
    """Times where ``x`` crosses zero upwards (linear interpolation between samples), s."""
    t, x = _check(t, x)
    i = np.nonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))[0]
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


def crossings(t, y, hysteresis: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Zero crossings of ``y`` with a Schmitt trigger: (times s, directions +1 up / -1 down).

    A crossing counts only once the signal has left the band [-hysteresis, +hysteresis] on the
    other side since the previous counted crossing, so noise around zero adds no crossings. Its
    time is the linear interpolation of the last zero crossing before the band is left.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    h = abs(float(hysteresis))
    state = 0 if abs(y[0]) <= h else (1 if y[0] > 0 else -1)
    times, dirs = [], []
    last_zero = None
    for i in range(1, y.size):
        if (y[i - 1] < 0.0) != (y[i] < 0.0):
            last_zero = t[i - 1] - y[i - 1] * (t[i] - t[i - 1]) / (y[i] - y[i - 1])
        if y[i] > h and state <= 0:
            if state == -1 and last_zero is not None:
                times.append(last_zero)
                dirs.append(1)
            state = 1
        elif y[i] < -h and state >= 0:
            if state == 1 and last_zero is not None:
                times.append(last_zero)
                dirs.append(-1)
            state = -1
    return np.array(times), np.array(dirs, dtype=int)


@dataclass(frozen=True)
class _Prepared:
    t: np.ndarray
    y: np.ndarray          # drift removed and smoothed
    noise: float           # standard deviation of the noise left in y
    active: np.ndarray     # samples before the oscillation sinks into the noise


def _prepare(t, x, period, detrend, mean=None):
    """Remove the drift (moving mean over one period), smooth over a tenth of a period, find the noise.

    The noise level is the median absolute deviation of the raw residual from the smoothed signal
    (divided by 0.6745, and by sqrt of the samples per smoothing window for what is left after
    smoothing). Smoothing a sinusoid scales it by sinc(1/10) = 0.98 uniformly: periods and decrements
    do not change.
    """
    if mean is not None:
        y = x - float(mean)
    else:
        y = x - moving_mean(t, x, period) if detrend else x - x.mean()
    dt = (t[-1] - t[0]) / (t.size - 1)
    n_win = max(1, int(round(0.1 * period / dt)))
    if n_win > 1:
        kernel = np.ones(n_win) / n_win
        pad = n_win // 2
        ys = np.convolve(np.pad(y, (pad, n_win - 1 - pad), mode="edge"), kernel, mode="valid")
    else:
        ys = y
    resid = y - ys
    sigma = float(np.median(np.abs(resid - np.median(resid))) / 0.6745) / math.sqrt(n_win)
    a = np.abs(ys)
    first = t <= t[0] + period
    ref = float(np.max(a[first]))
    if not ref > 1e-9 * max(float(np.max(np.abs(x))), 1e-300):
        raise DecayError("no oscillation: the signal is its own mean to round-off")
    floor = max(0.02 * ref, 6.0 * sigma)
    above = np.nonzero(a >= floor)[0]
    last = t[above[-1]] if above.size else t[-1]
    return _Prepared(t, ys, sigma, t <= last + 0.25 * period)


def zero_crossing_period(t, x, *, period_guess: float | None = None, detrend: bool = True,
                         mean: float | None = None) -> tuple[float, int]:
    """Mean damped period from up-crossings about the moving mean; returns (period s, n cycles).

    ``period_guess`` sets the moving-average and smoothing windows (default: the spectral peak);
    they are refined once with the zero-crossing period itself. Crossings are found with a
    hysteresis of three noise standard deviations, and only while the oscillation stands clear of the
    noise (its envelope above 2 % of the first peak and six noise standard deviations). A known
    ``mean`` (e.g. the static equilibrium) replaces the moving mean.
    """
    t, x = _check(t, x)
    guess = spectral_peak_period(t, x) if period_guess is None else float(period_guess)
    if not guess > 0:
        raise DecayError(f"period_guess must be positive, got {period_guess!r}")
    period, n = guess, 0
    for _ in range(2):
        p = _prepare(t, x, period, detrend, mean)
        times, dirs = crossings(p.t[p.active], p.y[p.active], 3.0 * p.noise)
        up = times[dirs == 1]
        if up.size < 2:
            raise DecayError(f"fewer than two up-crossings in {t[-1] - t[0]:.4g} s of record")
        n = up.size - 1
        period = float((up[-1] - up[0]) / n)
    return period, n


def spectral_peak_period(t, x, *, min_period: float | None = None, max_period: float | None = None) -> float:
    """Period of the largest periodogram peak of the detrended signal, s.

    The record is resampled on a uniform grid (its mean step), linearly detrended, Hann windowed
    and zero padded eight times; the peak is refined by a parabola through the log amplitudes of
    the three highest bins. Periods outside [min_period, max_period] are ignored (default: longer
    than two samples, shorter than the record).
    """
    t, x = _check(t, x)
    n = t.size
    dt = (t[-1] - t[0]) / (n - 1)
    tu = t[0] + dt * np.arange(n)
    xu = np.interp(tu, t, x)
    xu = xu - np.polyval(np.polyfit(tu - tu[0], xu, 1), tu - tu[0])
    xu = xu * np.hanning(n)
    nfft = 1 << int(math.ceil(math.log2(8 * n)))
    amp = np.abs(np.fft.rfft(xu, nfft))
    f = np.fft.rfftfreq(nfft, dt)
    lo_p = 2.0 * dt if min_period is None else float(min_period)
    hi_p = (t[-1] - t[0]) if max_period is None else float(max_period)
    ok = (f > 0) & (f <= 1.0 / lo_p) & (f >= 1.0 / hi_p)
    if not np.any(ok) or np.max(amp[ok]) == 0.0:
        raise DecayError("no spectral peak in the allowed period range")
    idx = np.nonzero(ok)[0]
    k = int(idx[np.argmax(amp[idx])])
    if 0 < k < amp.size - 1 and amp[k - 1] > 0 and amp[k + 1] > 0:
        a, b, c = np.log(amp[k - 1:k + 2])
        denom = a - 2.0 * b + c
        shift = 0.5 * (a - c) / denom if denom != 0 else 0.0
        fk = f[k] + shift * (f[1] - f[0])
    else:
        fk = f[k]
    return float(1.0 / fk)


def peak_amplitudes(t, x, period: float, *, detrend: bool = True, mean: float | None = None,
                    released_from_rest: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """(times, |amplitudes|) of the extremum in each half cycle (between successive crossings).

    Each extremum is refined by a parabola through the extreme sample and its neighbours. The part
    before the first crossing counts only if its extremum is interior, or if the record starts at
    rest at its extreme (``released_from_rest``: a decay test released from an offset).
    """
    t, x = _check(t, x)
    p = _prepare(t, x, period, detrend, mean)
    ta, ya = p.t[p.active], p.y[p.active]
    times_c, _ = crossings(ta, ya, 3.0 * p.noise)
    edges = np.concatenate([[ta[0]], times_c])
    out_t, out_a = [], []
    for k, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
        sel = np.nonzero((ta >= a) & (ta <= b))[0]
        if sel.size < 3:
            continue
        j = sel[np.argmax(np.abs(ya[sel]))]
        if j == 0:
            if k == 0 and released_from_rest:
                out_t.append(ta[0])
                out_a.append(abs(ya[0]))
            continue
        if j == ta.size - 1:
            continue
        t3, y3 = ta[j - 1:j + 2], np.abs(ya[j - 1:j + 2])
        c2, c1, c0 = np.polyfit(t3 - t3[1], y3, 2)
        tj, aj = ta[j], abs(ya[j])
        if c2 < 0:
            s = -c1 / (2 * c2)
            if abs(s) <= (t3[2] - t3[0]):
                tj, aj = t3[1] + s, c0 - c1 * c1 / (4 * c2)
        out_t.append(tj)
        out_a.append(aj)
    return np.array(out_t), np.array(out_a)


def log_decrement_damping(amplitudes, *, peaks_per_cycle: float = 1.0) -> float:
    """Damping ratio from successive peak amplitudes (least-squares slope of ln x_k per cycle).

    ``peaks_per_cycle`` is 2 when the amplitudes are the |extrema| of every half cycle.

    zeta = delta / sqrt(4 pi^2 + delta^2) with delta the mean logarithmic decrement per cycle.
    Returns nan for fewer than two positive amplitudes.
    """
    a = np.asarray(amplitudes, dtype=float)
    a = a[a > 0]
    if a.size < 2:
        return math.nan
    k = np.arange(a.size) / float(peaks_per_cycle)
    slope = np.polyfit(k, np.log(a), 1)[0]
    delta = -float(slope)
    return delta / math.sqrt(4.0 * math.pi ** 2 + delta ** 2)


def undamped_period(damped_period: float, damping_ratio: float) -> float:
    """T_n = T_d sqrt(1 - zeta^2); T_d itself where zeta is nan."""
    if math.isnan(damping_ratio):
        return float(damped_period)
    if not 0.0 <= damping_ratio < 1.0:
        raise DecayError(f"damping_ratio must be in [0, 1), got {damping_ratio!r}")
    return float(damped_period) * math.sqrt(1.0 - damping_ratio ** 2)


def analyse(t, x, *, period_guess: float | None = None, max_period: float | None = None,
            released_from_rest: bool = True, mean: float | None = None) -> DecayEstimate:
    """Period (zero crossings and spectral peak) and damping (log decrement) of one decay record.

    ``period_guess`` (s) only sets the first moving-average window and, with ``max_period``,
    keeps the spectral search away from a slow drift. The damping uses every half-cycle extremum
    (peaks and troughs, ``peaks_per_cycle=2``). A known ``mean`` (the equilibrium of a simulated
    decay) replaces the moving mean.
    """
    t, x = _check(t, x)
    hi = max_period if max_period is not None else (3.0 * period_guess if period_guess else None)
    spec = spectral_peak_period(t, x, max_period=hi)
    guess = period_guess if period_guess is not None else spec
    period, n = zero_crossing_period(t, x, period_guess=guess, mean=mean)
    _, amps = peak_amplitudes(t, x, period, released_from_rest=released_from_rest, mean=mean)
    zeta = log_decrement_damping(amps, peaks_per_cycle=2.0)
    return DecayEstimate(zero_crossing_period=period, spectral_period=spec, damping_ratio=zeta,
                         undamped_period=undamped_period(period, zeta) if not (zeta >= 1.0) else period,
                         n_cycles=int(n), n_peaks=int(amps.size))


@dataclass(frozen=True)
class Pole:
    """A pole s = -zeta omega_n + i omega of a decay record: ``omega`` (damped, rad/s), ``period``
    (2 pi / omega, s), ``damping_ratio`` (-Re s / |s|), ``amplitude`` (of its term in the record)."""

    omega: float
    period: float
    damping_ratio: float
    amplitude: float


def dominant_pole(t, x, *, order: int = 12, step: int = 1, near: float | None = None) -> Pole:
    """The oscillating pole with the largest term in ``x(t)``, by the matrix-pencil method.

    The record (uniform sampling; every ``step``-th sample used) is modelled as a sum of ``order``
    damped complex exponentials x_n = sum_k r_k z_k^n (Hua & Sarkar, IEEE Trans. ASSP 38, 1990): the
    poles z_k are the eigenvalues of the pencil of the shifted, rank-``order`` truncated Hankel
    matrices, s_k = ln(z_k) / dt, and the residues r_k follow by least squares. Unlike a zero-crossing
    period or a logarithmic decrement, it separates a record's poles: a heavily damped decay holding
    two modes still gives the dominant one. ``near`` (s): consider only poles with periods within a
    factor 2 of it (the mode one is after, where the record also rings another).
    """
    t, x = _check(t, x)
    t, x = t[::step], x[::step]
    dt = float(t[1] - t[0])
    n = x.size
    if not 2 * order + 2 <= n:
        raise DecayError(f"order={order} needs at least {2 * order + 2} samples, got {n}")
    L = n // 3
    Y = np.lib.stride_tricks.sliding_window_view(x, L + 1)            # (n - L, L + 1) Hankel
    _, _, vh = np.linalg.svd(Y, full_matrices=False)
    V = vh[:order].T
    z = np.linalg.eigvals(np.linalg.pinv(V[:-1]) @ V[1:])
    lam = np.log(z.astype(complex)) / dt
    basis = np.exp(np.outer(t - t[0], lam))
    r = np.linalg.lstsq(basis, x.astype(complex), rcond=None)[0]
    osc = np.flatnonzero(lam.imag > 1e-6)
    if near is not None:
        period = 2 * math.pi / np.where(lam.imag > 1e-6, lam.imag, np.inf)
        osc = osc[(period[osc] > 0.5 * near) & (period[osc] < 2.0 * near)]
    if osc.size == 0:
        raise DecayError("no oscillating pole in the record" + (f" within a factor 2 of {near!r} s" if near else ""))
    k = osc[int(np.argmax(np.abs(r[osc])))]
    s = lam[k]
    return Pole(omega=float(s.imag), period=2 * math.pi / float(s.imag), damping_ratio=float(-s.real / abs(s)),
                amplitude=float(2 * abs(r[k])))
