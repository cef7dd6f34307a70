"""Wind (issue 24, item 1; first part): mean wind profiles, averaging-period conversion, gust spectra and
gust time series. Pure functions of numbers and arrays, SI units (m/s, m, s, Hz for the spectra's frequency as
the standards write them).

- Mean profiles: the power law U(z) = U_ref (z / z_ref)^alpha and the logarithmic law
  U(z) = U_ref ln(z / z0) / ln(z_ref / z0) (DNV-RP-C205 (2010) section 2.3.2);
- the NPD (Froya) model (DNV-RP-C205 (2010) 2.3.2.12 and 2.3.3.3; ISO 19901-1): the mean speed at height z
  averaged over T, from the 1 h mean U0 at 10 m, U(z, T) = U0 (1 + C ln(z / 10)) (1 - 0.41 I_u ln(T / T0)),
  C = 5.73e-2 sqrt(1 + 0.148 U0), I_u = 0.06 (1 + 0.043 U0) (z / 10)^-0.22, T0 = 1 h; and its gust spectrum
  S(f) = 320 (U0/10)^2 (z/10)^0.45 / (1 + x^n)^(5/(3n)), x = 172 f (z/10)^(2/3) (U0/10)^(-3/4), n = 0.468
  (m^2/s^2 per Hz);
- the API spectrum (API RP 2A-WSD, section 2.3.2): S(f) = sigma_u^2 / f_p / (1 + 1.5 f / f_p)^(5/3),
  f_p = a U(z) / z with 0.01 <= a <= 0.1 (0.025 by default), sigma_u = I U(z);
- a table spectrum (frequency, density) the user gives, interpolated linearly;
- :func:`gust_series`: a gust time series (m/s) from a spectrum by random phases (seeded), on an even grid of
  frequencies; its variance is the integral of the spectrum over that grid.

:class:`Wind` is the scenario's wind (its mean profile and its gusts); its drag on the hulls is
:mod:`cranes.loads.wind`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import CraneInputError, check_number

__all__ = ["Wind", "PROFILES", "SPECTRA", "power_law", "log_law", "npd_mean_speed", "npd_spectrum", "api_spectrum", "table_spectrum",
           "gust_series", "NPD_EXPONENT"]

NPD_EXPONENT = 0.468
"""n of the NPD (Froya) gust spectrum."""


def _heights(z, name="z"):
    a = np.asarray(z, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        raise CraneInputError(f"{name} must be heights above the water, positive, got {z!r}")
    return a


def power_law(z, speed_ref: float, *, z_ref: float = 10.0, alpha: float = 0.12) -> np.ndarray:
    """Mean wind speed (m/s) at heights ``z`` (m) by the power law from ``speed_ref`` at ``z_ref``; alpha 0.12
    by default (open sea, DNV-RP-C205 (2010) Table 2-1: 0.10-0.14)."""
    u = check_number("speed_ref", speed_ref, nonnegative=True)
    zr = check_number("z_ref", z_ref, positive=True)
    a = check_number("alpha", alpha, nonnegative=True)
    return u * (_heights(z) / zr) ** a


def log_law(z, speed_ref: float, *, z_ref: float = 10.0, roughness: float = 1e-4) -> np.ndarray:
    """Mean wind speed (m/s) at heights ``z`` (m) by the logarithmic law with the surface ``roughness`` z0 (m;
    1e-4 by default: open sea without waves, DNV-RP-C205 (2010) Table 2-1 gives 0.0001-0.01 for the sea)."""
    u = check_number("speed_ref", speed_ref, nonnegative=True)
    zr = check_number("z_ref", z_ref, positive=True)
    z0 = check_number("roughness", roughness, positive=True)
    if not zr > z0:
        raise CraneInputError(f"z_ref={z_ref!r} m must lie above the roughness length {roughness!r} m")
    zz = _heights(z)
    return u * np.log(np.maximum(zz, z0) / z0) / math.log(zr / z0)


def npd_mean_speed(z, u0: float, averaging: float = 3600.0) -> np.ndarray:
    """The NPD (Froya) mean wind speed (m/s) at heights ``z`` (m) over the ``averaging`` period (s), from the
    1 h mean ``u0`` at 10 m (DNV-RP-C205 (2010) 2.3.2.12)."""
    u = check_number("u0", u0, nonnegative=True)
    t = check_number("averaging", averaging, positive=True)
    zz = _heights(z)
    c = 5.73e-2 * math.sqrt(1.0 + 0.148 * u)
    iu = 0.06 * (1.0 + 0.043 * u) * (zz / 10.0) ** -0.22
    return u * (1.0 + c * np.log(zz / 10.0)) * (1.0 - 0.41 * iu * math.log(t / 3600.0))


def npd_spectrum(f, u0: float, z: float = 10.0) -> np.ndarray:
    """The NPD (Froya) gust spectrum S(f) (m^2/s^2 per Hz) at frequencies ``f`` (Hz) and height ``z`` (m), for
    the 1 h mean ``u0`` at 10 m (m/s)."""
    u = check_number("u0", u0, positive=True)
    zz = float(_heights(z))
    ff = np.asarray(f, dtype=float)
    if np.any(ff < 0.0) or not np.all(np.isfinite(ff)):
        raise CraneInputError(f"f must be frequencies >= 0 Hz, got {f!r}")
    n = NPD_EXPONENT
    x = 172.0 * ff * (zz / 10.0) ** (2.0 / 3.0) * (u / 10.0) ** -0.75
    return 320.0 * (u / 10.0) ** 2 * (zz / 10.0) ** 0.45 / (1.0 + x ** n) ** (5.0 / (3.0 * n))


def api_spectrum(f, mean_speed: float, z: float, *, intensity: float, a: float = 0.025) -> np.ndarray:
    """The API gust spectrum S(f) (m^2/s^2 per Hz) at frequencies ``f`` (Hz) for the mean speed ``mean_speed``
    (m/s) at height ``z`` (m) with the turbulence ``intensity`` (sigma_u / U) and a in [0.01, 0.1]."""
    u = check_number("mean_speed", mean_speed, positive=True)
    zz = float(_heights(z))
    i = check_number("intensity", intensity, positive=True)
    aa = check_number("a", a, positive=True)
    if not 0.01 <= aa <= 0.1:
        raise CraneInputError(f"a must be in [0.01, 0.1] (API RP 2A), got {a!r}")
    ff = np.asarray(f, dtype=float)
    if np.any(ff < 0.0) or not np.all(np.isfinite(ff)):
        raise CraneInputError(f"f must be frequencies >= 0 Hz, got {f!r}")
    fp = aa * u / zz
    return (i * u) ** 2 / fp / (1.0 + 1.5 * ff / fp) ** (5.0 / 3.0)


def table_spectrum(f, frequencies, densities) -> np.ndarray:
    """A spectrum (m^2/s^2 per Hz) the user tabulates at ``frequencies`` (Hz, increasing), linearly
    interpolated at ``f``; zero outside the table."""
    fr = np.asarray(frequencies, dtype=float)
    s = np.asarray(densities, dtype=float)
    if fr.ndim != 1 or fr.size < 2 or fr.shape != s.shape or np.any(np.diff(fr) <= 0) or np.any(s < 0):
        raise CraneInputError("a table spectrum needs at least 2 increasing frequencies and as many densities >= 0")
    return np.interp(np.asarray(f, dtype=float), fr, s, left=0.0, right=0.0)


def gust_series(spectrum, duration: float, dt: float, *, seed: int = 0, f_max: float | None = None):
    """(t, u) of a gust time series (m/s, zero mean) over ``duration`` s every ``dt`` s whose one-sided spectrum
    is ``spectrum(f)`` (a callable of frequencies in Hz): the components on the run's frequency grid
    f_k = k / duration up to ``f_max`` (default the Nyquist frequency), amplitudes sqrt(2 S(f_k) df), random
    phases from ``seed``. The series repeats after ``duration``."""
    t_end = check_number("duration", duration, positive=True)
    step = check_number("dt", dt, positive=True)
    n = int(round(t_end / step))
    if n < 4 or n > 10 ** 8:
        raise CraneInputError(f"duration / dt = {t_end / step:.6g} samples: give between 4 and 1e8")
    k = np.arange(n // 2 + 1)
    f = k / (n * step)
    df = 1.0 / (n * step)
    s = np.asarray(spectrum(f), dtype=float)
    s[0] = 0.0
    if f_max is not None:
        s[f > check_number("f_max", f_max, positive=True)] = 0.0
    amp = np.sqrt(2.0 * s * df)
    phase = np.random.default_rng(int(seed)).uniform(0.0, 2.0 * math.pi, f.size)
    u = np.fft.irfft(amp * np.exp(1j * phase), n) * n / 2.0
    return np.arange(n) * step, u


PROFILES = ("npd", "power", "log", "uniform")
SPECTRA = ("npd", "api", "table")


@dataclass(frozen=True)
class Wind:
    """A wind field: the mean speed ``speed`` (m/s) at ``height`` (m) averaged over ``averaging`` (s), blowing
    toward ``heading`` (rad, from the global x axis: the direction of travel, as a sea's heading), with a mean
    ``profile`` over height ('npd': the NPD/Froya law, ``speed`` the 1 h mean at 10 m; 'power' with ``alpha``;
    'log' with ``roughness``; 'uniform'), and gusts along the mean direction from ``spectrum`` (None: steady;
    'npd', 'api' with ``intensity``, 'table' with ``table_frequencies`` (Hz) and ``table_densities``
    (m^2/s^2 per Hz)) generated with ``seed`` over ``gust_duration`` s (then repeated) every ``gust_dt`` s.
    ``air_density`` kg/m^3 (1.226: 15 deg C at sea level); ``hull_drag`` the above-water hull's drag
    coefficients (x, y) of its frontal and lateral areas, an assumption (1.0: a blunt box; give the hull's).

    ``scale``: the Froude scale of the scenario the wind blows on (1: full scale; 40: a 1:40 model). The wind's
    own numbers (``speed``, ``height``, the table's frequencies and densities) are full scale, as the standards'
    formulas take them; heights ``z`` asked of it are the scenario's (model) heights, and what it gives is at
    model scale: U_m(z) = U(scale z) / sqrt(scale), S_m(f) = S(f / sqrt(scale); scale z) / scale^1.5 (speeds
    scale with sqrt(scale), frequencies with 1 / sqrt(scale), so the variance with 1 / scale). ``gust_duration``
    and ``gust_dt`` are the run's (model) seconds."""

    speed: float
    heading: float = 0.0
    height: float = 10.0
    averaging: float = 3600.0
    profile: str = "npd"
    alpha: float = 0.12
    roughness: float = 1e-4
    spectrum: str | None = None
    intensity: float = 0.1
    table_frequencies: tuple = ()
    table_densities: tuple = ()
    seed: int = 0
    gust_duration: float = 3600.0
    gust_dt: float = 0.25
    air_density: float = 1.226
    hull_drag: tuple = (1.0, 1.0)
    scale: float = 1.0

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731
        set_("speed", check_number("wind.speed", self.speed, nonnegative=True))
        set_("heading", check_number("wind.heading", self.heading))
        set_("height", check_number("wind.height", self.height, positive=True))
        set_("averaging", check_number("wind.averaging", self.averaging, positive=True))
        if self.profile not in PROFILES:
            raise CraneInputError(f"wind.profile must be one of {PROFILES!r}, got {self.profile!r}")
        if self.profile == "npd" and (self.height != 10.0 or self.averaging != 3600.0):
            raise CraneInputError("wind.profile 'npd' takes the 1 h mean at 10 m (height = 10, averaging = 3600); "
                                  f"got height {self.height!r} m, averaging {self.averaging!r} s")
        if self.spectrum is not None and self.spectrum not in SPECTRA:
            raise CraneInputError(f"wind.spectrum must be one of {SPECTRA!r} or None, got {self.spectrum!r}")
        if self.spectrum == "table":
            table_spectrum(0.0, self.table_frequencies, self.table_densities)       # checks the table
        for k in ("alpha", "roughness", "intensity", "gust_duration", "gust_dt", "air_density"):
            set_(k, check_number(f"wind.{k}", getattr(self, k), nonnegative=(k == "alpha"), positive=(k != "alpha")))
        cd = tuple(float(check_number("wind.hull_drag", c, nonnegative=True)) for c in self.hull_drag)
        if len(cd) != 2:
            raise CraneInputError(f"wind.hull_drag must be two coefficients (x, y), got {self.hull_drag!r}")
        set_("hull_drag", cd)
        set_("scale", check_number("wind.scale", self.scale, positive=True))

    def mean_speed(self, z) -> np.ndarray:
        """The mean speed (m/s) at heights ``z`` (m above the water, the scenario's scale), over the wind's
        averaging period."""
        lam = self.scale
        return self._full_scale_speed(np.asarray(z, dtype=float) * lam) / math.sqrt(lam)

    def _full_scale_speed(self, z) -> np.ndarray:
        if self.profile == "npd":
            return npd_mean_speed(z, self.speed, 3600.0)
        if self.profile == "power":
            return power_law(z, self.speed, z_ref=self.height, alpha=self.alpha)
        if self.profile == "log":
            return log_law(z, self.speed, z_ref=self.height, roughness=self.roughness)
        return np.full(np.shape(z), self.speed) + 0.0 * _heights(z)

    def gust_spectrum(self, z: float):
        """The gust spectrum S(f) at height ``z`` (the scenario's scale) as a callable of the frequency (Hz), or
        None (steady)."""
        full = self._full_scale_spectrum(float(z) * self.scale)
        if full is None or self.scale == 1.0:
            return full
        root = math.sqrt(self.scale)
        return lambda f: full(np.asarray(f, dtype=float) / root) / self.scale ** 1.5

    def _full_scale_spectrum(self, z: float):
        if self.spectrum is None or self.speed == 0.0:
            return None
        if self.spectrum == "npd":
            u0 = self.speed if self.profile == "npd" else float(self._full_scale_speed(10.0))
            return lambda f: npd_spectrum(f, u0, z)
        if self.spectrum == "api":
            u = float(self._full_scale_speed(z))
            return lambda f: api_spectrum(f, u, z, intensity=self.intensity)
        return lambda f: table_spectrum(f, self.table_frequencies, self.table_densities)

    def gusts(self, z: float):
        """(t, u) of the gust series at height ``z`` (zeros for a steady wind)."""
        spec = self.gust_spectrum(z)
        if spec is None:
            return np.array([0.0, self.gust_duration]), np.zeros(2)
        return gust_series(spec, self.gust_duration, self.gust_dt, seed=self.seed)
