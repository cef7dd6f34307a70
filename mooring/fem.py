"""Kim's nonlinear FEM for a stretchable catenary line (paper Sec. 3.2, Eqs. 5-20).

Each element carries one Lagrange multiplier, its axial tension; the free nodes carry their
positions. Weight is lumped per unstretched length (w s0 / 2 on each end node), not with the
stretched length of the paper's Eq. 18, so that mass is conserved as the line stretches (the
convention of MoorPy, MoorDyn and OrcaFlex; docs/architecture.md, section 4). The seabed is a one-sided
penalty (Eq. 19, k_c = w_c / delta_c) with quasi-static Coulomb friction, capped at mu times the
normal force whichever way the line pulls. Elements are tension-only (a cable cannot push): an
element shorter than its unstretched length carries nothing, which lets a line lie slack on the
seabed.

Hard cases (issue 8), and what handles them:

* the kernel solves in coordinates relative to its node 0, so a line 1e7 m from the origin
  converges like the same line at it (the tolerances are scaled by the line's weight and length);
* where a slack line leaves the seabed at a kink (hanging straight down onto it), the hanging part of
  the element at the kink is carried by the line, not by the resting node (``_kernel.weight_transfer``):
  a fairlead h above the seabed then carries w h at any element length, instead of w s0 / 2 off;
* a line resting on the seabed between two raised ends starts from its two-sided shape
  (``_resting_between_ends``); a fairlead right above the anchor lays the grounded part out and back;
* a slack line whose ends lie on one vertical starts folded, both parts hanging straight down, the
  element holding the fold slack (``_vertical_fold``; issue 26: the straight chord start was singular);
* the default contact penetration shrinks with the element length (``CatenaryLine._penetration``),
  so that the touchdown smear and the friction it mobilises fall with N;
* EA counts as infinite where w L / EA is below round-off (INEXTENSIBLE_STRAIN); at most
  MAX_ELEMENTS elements; a MooringWarning when an element is longer than the depth or the chord.
* issue 26, item 5: a line resting on the seabed only between two raised ends gets the frictionless
  equilibrium, an admissible one (docs/architecture.md, section 4); a frictionless line whose node n, below
  node 0, rests on the seabed starts from the closed form grounded from that end (its Newton iterations had
  grown with N from a two-sided start: 73 at 100 elements, none converging from 150 on a 466 m line);
* the touchdown moves continuously inside its element (issue 26: mooring/kernel/touchdown.py), where it
  sat on a node and the forces' slope was a saw-tooth of about +-2 / N (-10 % .. +11 % at 20 elements on
  the paper's 2000-ton line; now within 0.15 % of the continuum's; a decay of a few mm of the 2000-ton crane
  has its linearisation's period to 0.07 %, 3.5 % longer before); the reported stiffness of a line resting on
  the seabed from its anchor is still the closed form's at the FEM's force (``touchdown_stiffness``).

Distributed loads (issue 10): a current's Morison drag on each element, by its direction and the current
at its height, and a constant load per length (``current``, ``distributed_load``; mooring/current.py, the
compiled mooring/_kernel_current.py, docs/current.md), with their derivatives in the Newton tangent and the
stiffness; without them the kernel runs its still-water operations unchanged.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import ClassVar
from functools import cached_property

import numpy as np

from .kernel import batch as _batch
from .kernel import newton as _kernel
from .kernel.newton import MAX_ITERATIONS
from . import catenary as _catenary
from .current import Current, check_load, loaded_start, pack_load
from .mesh_error import warn_if_coarse
from .types import (STRAIN_WARNING, ConvergenceError, LineSolution, LineType, MooringInputError, MooringWarning,
                    Seabed, as_point, check_finite)

TOLERANCE = 1e-11
"""Newton tolerance on the scaled residual (forces / total weight, lengths / line length)."""
MAX_ELEMENTS = 100_000
"""Largest accepted number of elements. A warm solve costs about 0.6 us per element, the banded
tangent 0.6 kB per element (a warm state keeps its factorisation: 0.8 kB per element): 1e5 elements
take ~0.1 s and 140 MB, far beyond any convergence need
(0.1 % at 40 elements on a suspended line); larger counts are typing errors (issue 8)."""
INEXTENSIBLE_STRAIN = float(np.finfo(float).eps)
"""EA is treated as infinite when the strain of the line under its own submerged weight,
w L / EA, is below this (machine epsilon): 1 + lam / EA then rounds to 1 for any tension of the
order of the line's weight, and a finite but round-off-sized 1 / EA made the tangent singular on
taut lines (issue 8: EA >= 1e22)."""
PENETRATION_FACTOR = 1e-3
"""Default contact penetration delta_c = PENETRATION_FACTOR s0^2 / depth (at most 1e-4 of the depth)."""
SIDEWAYS_FRACTION = 1e-9
"""Tangent-only sideways stiffness of slack grounded nodes, as a fraction of k_c.

It only removes the exact singularity of zero-tension grounded nodes; a prototype used 1e-3,
which leaves the forces unchanged but biases the lateral fairlead stiffness by ~10 % on lines
whose friction drives part of the grounded tension to zero (tests/test_fem.py checks 1e-4)."""
CLOSED_FORM_LOAD_RATIO = 0.02
"""Largest (drag per length at the current's top speed + constant load) / weight for which a line resting on
the seabed reports the closed-form touchdown tangent (at its loaded fairlead force) rather than the FEM's own:
on the 2000-ton crane's model line that tangent is then within 0.8 % of a 640-element line's (0.08-0.7 % at
0.05-0.1 m/s), against the discrete tangent's 6 % saw-tooth at 20 elements; at a ratio of 0.065 (0.2 m/s) it is
off by 2.5 % (docs/current.md)."""
LOAD_RAMP_SOLVES = 40
"""Most kernel solves of the load continuation that backs up a loaded line's failed cold solve."""
TOUCHDOWN_TANGENTS = ("closed_form", "discrete")
"""The choices of ``CatenaryLine.touchdown_tangent``."""
_STATUS = {_kernel.MAX_ITER: "iteration limit reached", _kernel.SINGULAR: "singular tangent",
           _kernel.LINE_SEARCH: "line search failed"}


_ORIGIN = np.zeros(3)
_ORIGIN.setflags(write=False)
_NO_STATE = np.zeros(0)
_NO_STATE.setflags(write=False)
_POINT = (3,)
_F8 = np.dtype(np.float64)
_NDARRAY = np.ndarray


def _direction(d: np.ndarray):
    """Unit horizontal direction of ``d`` (x if vertical) and its horizontal length."""
    dx, dy = float(d[0]), float(d[1])
    xf = math.hypot(dx, dy)
    return (np.array((dx / xf, dy / xf, 0.0)) if xf > 0.0 else np.array((1.0, 0.0, 0.0))), xf


def _frame(anchor: np.ndarray, fairlead: np.ndarray):
    """Unit horizontal direction from anchor to fairlead (x if vertical) and the spans."""
    dx, dy, dz = (fairlead - anchor).tolist()
    xf = math.hypot(dx, dy)
    ex = np.array([dx / xf, dy / xf, 0.0]) if xf > 0.0 else np.array([1.0, 0.0, 0.0])
    return ex, xf, dz


@dataclass(frozen=True)
class CatenaryLine:
    """A mooring line solved by the Kim FEM; interchangeable with :class:`mooring.SpringLine`.

    Parameters
    ----------
    line_type : LineType
    length : float
        Unstretched length, m.
    n_elements : int
        Number of finite elements (>= 1).
    seabed : Seabed, optional
        Flat seabed with contact and friction; None for a fully suspended line.
    water_density : float
        For the submerged weight, kg/m^3.
    touchdown_tangent : {"closed_form", "discrete"}
        The stiffness reported for a line resting on the seabed from its anchor (see
        :func:`touchdown_stiffness`): "closed_form" (default), the elastic catenary's tangent at the
        FEM's fairlead force, smooth in the fairlead position; "discrete", the FEM's own consistent
        tangent, whose touchdown term jumps each time a node lifts off (a saw-tooth of about
        +-2 / N). Elsewhere (suspended lines, other contact) both are the FEM's consistent tangent.
        A line loaded by a current or a distributed load keeps "closed_form" (at its loaded force)
        while that load is below CLOSED_FORM_LOAD_RATIO of its weight, else reports the FEM's own.
    current : mooring.current.Current, optional
        A steady current: Morison drag on each element with the line type's ``cd_normal``,
        ``cd_tangential`` and drag diameter, by the element's direction and the current at its
        midpoint's height (docs/current.md). Its derivative is in the Newton tangent and the
        fairlead stiffness.
    distributed_load : array_like, shape (3,), optional
        A constant load per unstretched length, N/m, global frame (added to the weight).
    """

    batch_kernel: ClassVar[bool] = True
    """This class's warm solves may go through :mod:`mooring.kernel.batch` (a subclass does not inherit it)."""

    line_type: LineType
    length: float
    n_elements: int = 20
    seabed: Seabed | None = None
    water_density: float = 1025.0
    touchdown_tangent: str = "closed_form"
    current: Current | None = None
    distributed_load: tuple | None = None

    def __post_init__(self):
        if not isinstance(self.line_type, LineType):
            raise MooringInputError(f"line_type must be a mooring.LineType, got {self.line_type!r}")
        check_finite("length", self.length, positive=True)
        if isinstance(self.n_elements, bool) or not isinstance(self.n_elements, (int, np.integer)) \
                or self.n_elements < 1:
            raise MooringInputError(f"n_elements must be a positive integer, got {self.n_elements!r}")
        if self.n_elements > MAX_ELEMENTS:
            raise MooringInputError(f"n_elements={self.n_elements!r} is more than the {MAX_ELEMENTS} elements "
                                    "a line may have (about 0.6 us and 1.4 kB per element and solve)")
        if self.seabed is not None and not isinstance(self.seabed, Seabed):
            raise MooringInputError(f"seabed must be a mooring.Seabed or None, got {self.seabed!r}")
        check_finite("water_density", self.water_density, nonnegative=True)
        if self.touchdown_tangent not in TOUCHDOWN_TANGENTS:
            raise MooringInputError(f"touchdown_tangent must be one of {', '.join(map(repr, TOUCHDOWN_TANGENTS))}, "
                                    f"got {self.touchdown_tangent!r}")
        self.line_type.weight_in_water(self.water_density)   # raises for a buoyant line
        if self.current is not None and not isinstance(self.current, Current):
            raise MooringInputError(f"current must be a mooring.Current or None, got {self.current!r}")
        object.__setattr__(self, "distributed_load", check_load("distributed_load", self.distributed_load))
        element = float(self.length) / int(self.n_elements)
        if self.seabed is not None and element > self.seabed.depth:
            warnings.warn(f"element length {element:.4g} m (length={self.length!r} m / n_elements="
                          f"{self.n_elements!r}) exceeds the water depth {self.seabed.depth:.4g} m: the line "
                          "is too coarse to follow the seabed (a length in mm?)", MooringWarning, stacklevel=3)

    @property
    def weight(self) -> float:
        """Submerged weight per unstretched length, N/m."""
        return self._weight

    def solve(self, anchor, fairlead, initial: LineSolution | None = None) -> LineSolution:
        """Static equilibrium between a fixed ``anchor`` and ``fairlead`` (m, global frame).

        ``initial`` is a previous solution of this line (warm start). Raises
        MooringInputError for bad geometry, ConvergenceError if Newton fails.
        """
        if type(initial) is LineSolution and type(anchor) is _NDARRAY and type(fairlead) is _NDARRAY \
                and anchor.shape == _POINT and fairlead.shape == _POINT and anchor.dtype is _F8 \
                and fairlead.dtype is _F8:
            fast = self._fast
            if fast is not None:     # the warm solve in one compiled call (mooring.kernel.batch); it declines (None)
                sol = fast.solve_one(initial.state, anchor, fairlead)   # whatever the checks below refuse or
                if sol is not None:                                      # warn about (non-finite ends too)
                    return sol
        a = as_point("anchor", anchor)
        b = as_point("fairlead", fairlead)
        if initial is not None and not isinstance(initial, LineSolution):
            raise MooringInputError(f"initial must be a LineSolution or None, got {type(initial).__name__}")
        dx, dy, dz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
        chord = math.sqrt(dx * dx + dy * dy + dz * dz)
        if chord == 0.0:
            raise MooringInputError(f"fairlead={b.tolist()!r} coincides with anchor={a.tolist()!r}")
        if initial is None and self._element_length > chord:       # cold solves only: not every time step
            warnings.warn(f"element length {self._element_length:.4g} m (length={self.length!r} m / n_elements="
                          f"{self.n_elements!r}) exceeds the anchor-fairlead distance {chord:.4g} m: the line "
                          "is too coarse for its span (a length in mm?)", MooringWarning, stacklevel=3)
        if self._ea_inv == 0.0 and chord >= self.length:
            raise MooringInputError(
                f"an inextensible line (ea={self.line_type.ea!r} N; EA counts as infinite where w L / EA is "
                f"below round-off) of length={self.length!r} m cannot span the chord {chord:.6g} m "
                f"from anchor={a.tolist()!r} to fairlead={b.tolist()!r}")
        seabed = self.seabed
        if seabed is not None:
            floor = self._seabed_limits[0]
            for name, p in (("anchor", a), ("fairlead", b)):
                if p[2] < floor:
                    raise MooringInputError(f"{name}={p.tolist()!r} lies below the seabed at z={seabed.z!r}")
        # Friction is mobilised toward the lower end, which the kernel takes as node 0.
        flip = seabed is not None and seabed.friction > 0.0 and b[2] < a[2]
        lo, hi = (b, a) if flip else (a, b)
        warm = None
        prev = _NO_STATE
        if initial is not None:
            st = initial.state
            if st.shape[0] == _kernel.state_size(self._n_unknowns) and (st[0] != 0.0) == flip:
                warm = _kernel.predict(st, lo, hi, flip)
                prev = st
        sol = self._solve(lo, hi, warm, flip, prev)
        if initial is None:
            warn_if_coarse(self, lo, hi, flip, sol)
        return sol

    @cached_property
    def _fast(self):
        """A one-line mooring.kernel.batch.LineBatch for the warm solves (None where it does not apply)."""
        return _batch.LineBatch([self]) if _batch.batchable(self) else None

    def _solve(self, lo, hi, warm, flip, prev) -> LineSolution:
        # The kernel works in coordinates relative to its node 0 (lo), so that round-off scales
        # with the line, not with its distance from the global origin (issue 8: translation invariance).
        s0 = self._s0
        L = float(self.length)
        w = self._weight
        zc, kc, onset, mu, ks, tol = self._contact_parameters
        rel_hi = hi - lo
        origin = _ORIGIN
        ex, xf = _direction(rel_hi)
        if self.seabed is None:
            lower_grounded = upper_grounded = False
        else:
            rest = self._seabed_limits[1]
            lower_grounded, upper_grounded = bool(lo[2] <= rest), bool(hi[2] <= rest)
        if xf == 0.0 or not (lower_grounded or upper_grounded):
            mu = 0.0     # vertical: no direction to slide along; between raised ends: the module docstring
        args = (origin, rel_hi, s0, w, self._ea_inv, zc - lo[2], kc, onset, mu, ex, max(xf, 1e-300), ks, w * L, L,
                tol, MAX_ITERATIONS)
        load = self._load
        if load.shape[0] > 0:
            load = load.copy()
            load[8] = lo[2]                  # the kernel's heights are relative to lo
        total = 0
        for u0 in ((warm, None) if warm is not None else (None,)):
            if u0 is None:
                u0 = self._cold_start(origin, rel_hi, lo[2], s0)      # built only if needed
            for max_step in (math.inf, L / s0.shape[0]):
                u = u0.copy()
                # the warm state's factorised tangent for chord steps: first attempt from it only
                chord = prev if u0 is warm and max_step == math.inf else _NO_STATE
                if load.shape[0] == 0:
                    status, it, norm, nodes, f_hi, f_lo, stiffness, state, grounded = _kernel.solve(
                        u, *args, max_step, flip, lower_grounded, upper_grounded, lo, hi, chord, np.empty(0))
                else:
                    status, it, norm, nodes, f_hi, f_lo, stiffness, state, grounded = _kernel.solve_loaded(
                        u, *args, max_step, flip, lower_grounded, upper_grounded, lo, hi, load, chord, np.empty(0))
                total += it
                if status == _kernel.CONVERGED:
                    if (self._closed_form_applies and grounded > 0.0 and lower_grounded and not upper_grounded
                            and not flip and xf > 0.0 and self.touchdown_tangent == "closed_form"):
                        stiffness = touchdown_stiffness(f_hi, ex, xf, L, self._ea_inv, w, mu, stiffness)
                    return self._solution(u, nodes, f_hi, f_lo, stiffness, state, grounded, total, flip)
        if load.shape[0] > 0:
            out, spent = self._load_ramp(self._plain_cold_start(origin, rel_hi, lo[2], s0), load, args,
                                         (flip, lower_grounded, upper_grounded, lo, hi))
            total += spent
            status, it, norm = out[0], out[1], out[2]
            if status == _kernel.CONVERGED:
                return self._solution(*out[9:], *out[3:9], total, flip)
        raise ConvergenceError(
            f"line solve failed: {_STATUS.get(status, status)} (length={self.length!r} m, "
            f"n_elements={self.n_elements!r}, anchor={lo.tolist()!r}, fairlead={hi.tolist()!r})",
            residual=float(norm), iterations=total)

    def _load_ramp(self, u0, load, args, tail):
        """A loaded solve that failed from its start, by continuation: the drag and the constant load
        ramped up from zero, each step started from the last (steps halved on failure, grown by 1.5 on
        success; at most LOAD_RAMP_SOLVES solves). Returns the kernel's output (the converged u
        appended) and the iterations spent."""
        u, frac, step, spent = u0.copy(), 0.0, 0.25, 0
        out = None
        for _ in range(LOAD_RAMP_SOLVES):
            target = min(1.0, frac + step)
            scaled = load.copy()
            scaled[0:3] *= target
            scaled[6:8] *= target
            trial = u.copy()
            out = _kernel.solve_loaded(trial, *args, float(self.length) / int(self.n_elements), *tail, scaled,
                                       _NO_STATE, np.empty(0))
            spent += out[1]
            if out[0] == _kernel.CONVERGED:
                u, frac, step = trial, target, step * 1.5
                if frac == 1.0:
                    return (*out, trial), spent
            else:
                step *= 0.5
                if step < 1e-3:
                    break
        return out, spent

    def _solution(self, u, nodes, f_hi, f_lo, stiffness, state, grounded, iterations, flip) -> LineSolution:
        lam = u[0::4].copy()
        t_max = float(lam.max())
        if t_max * self._ea_inv > STRAIN_WARNING:
            warnings.warn(f"line strained {t_max * self._ea_inv:.1%} (largest tension {t_max:.4g} N, EA "
                          f"{self.line_type.ea:.4g} N), beyond {STRAIN_WARNING:.0%}", MooringWarning,
                          stacklevel=4)
        if flip:
            nodes, lam, f_hi, f_lo = nodes[::-1].copy(), lam[::-1].copy(), f_lo, f_hi
        return LineSolution._own(nodes=nodes, tensions=lam, fairlead_force=f_hi, anchor_force=f_lo,
                                 stiffness=stiffness, grounded_length=grounded, iterations=iterations,
                                 state=state)

    @cached_property
    def _closed_form_applies(self) -> bool:
        """Whether the still-water closed-form touchdown tangent may stand for this line's: no load, or
        a current's drag per length (at its largest speed) plus the constant load below
        CLOSED_FORM_LOAD_RATIO of the weight (docs/current.md)."""
        load = self._load
        if load.shape[0] == 0:
            return True
        m = int(load[9])
        factor = max(abs(f) for f in load[10 + m:10 + 2 * m]) if m else 1.0
        speed2 = float(load[3:6] @ load[3:6]) * factor * factor
        ratio = ((load[6] + load[7]) * speed2 + float(np.linalg.norm(load[0:3]))) / self._weight
        return ratio <= CLOSED_FORM_LOAD_RATIO

    @cached_property
    def _load(self) -> np.ndarray:
        """The kernel's distributed-load array (mooring/_kernel_current.py); empty without loads."""
        return pack_load(self.current, self.distributed_load, self.line_type, float(self.water_density))

    @cached_property
    def _s0(self) -> np.ndarray:
        """Unstretched element lengths, m."""
        return np.full(int(self.n_elements), float(self.length) / int(self.n_elements))

    @cached_property
    def _element_length(self) -> float:
        return float(self.length) / int(self.n_elements)

    @cached_property
    def _weight(self) -> float:
        return self.line_type.weight_in_water(self.water_density)

    @cached_property
    def _ea_inv(self) -> float:
        ea = float(self.line_type.ea)
        return 0.0 if self._weight * float(self.length) / ea < INEXTENSIBLE_STRAIN else 1.0 / ea

    @cached_property
    def _n_unknowns(self) -> int:
        return 4 * int(self.n_elements) - 3

    @cached_property
    def _penetration(self) -> float:
        """delta_c of Eq. 19, m: the seabed's own if it sets one, else the finer of 1e-4 of the depth and
        PENETRATION_FACTOR s0^2 / depth (not below 1e-8 of the depth).

        A fixed 1e-4 of the depth smears the touchdown over sqrt(2 R delta_c) (R = H / w, the
        bend radius), a bias that does not shrink with N (1.2e-3 of the tension on the paper's
        690 m line at 300 and 1000 elements, and friction mobilised over that smeared length lowered
        the anchor tension by up to 10 %). Tied to the element length it falls as N^-1 with the
        touchdown's own discretisation error and stays below it (issue 8; tests/test_fem_hard_cases.py).
        """
        if self.seabed.penetration is not None:
            return float(self.seabed.penetration)
        depth = float(self.seabed.depth)
        s0 = float(self.length) / int(self.n_elements)
        return max(min(1e-4 * depth, PENETRATION_FACTOR * s0 * s0 / depth), 1e-8 * depth)

    @property
    def _contact_plane(self) -> float:
        """Height of the penalty contact plane, m: 1.25 delta_c above the seabed (see _contact)."""
        return self.seabed.z + 1.25 * self._penetration

    @cached_property
    def _contact_parameters(self):
        """(z_c, k_c per node, contact onset, mu, sideways stiffness, tolerance); z_c = -inf without seabed.

        k_c = w_c / delta_c (Eq. 19); the penalty ramps up quadratically over the first
        delta_c / 2 of penetration (C1 contact), so a node resting under its own weight sinks
        1.25 delta_c into the contact layer. The contact plane is placed that much above the
        seabed, so that resting nodes lie on the seabed plane itself, level with an anchor
        there: otherwise the first element dips and pulls the anchor down by about
        1.25 sqrt(H w delta_c), an error that grows with N.
        """
        s0 = self._s0
        if self.seabed is None:
            return -math.inf, np.zeros(s0.shape[0] + 1), 1.0, 0.0, 0.0, TOLERANCE
        w = self.weight
        node_weight = w * np.concatenate([[s0[0] / 2.0], (s0[:-1] + s0[1:]) / 2.0, [s0[-1] / 2.0]])
        delta = self._penetration
        kc = node_weight / delta
        # a very stiff contact raises the residual's round-off floor (eps k_c L / (w L)) above TOLERANCE
        tol = max(TOLERANCE, 10.0 * np.finfo(float).eps * float(np.max(kc)) / w)
        return (self._contact_plane, kc, delta / 2.0, float(self.seabed.friction),
                SIDEWAYS_FRACTION * float(np.max(kc)), tol)

    @cached_property
    def _seabed_limits(self):
        """Ends lower than the first lie below the seabed; ends lower than the second rest on it, m."""
        d = 10 * self.seabed.reference_penetration
        return self.seabed.z - d, self.seabed.z + d

    def _lower_end_grounded(self, lo) -> bool:
        """Whether the end at ``lo`` rests on the seabed (either end may be passed)."""
        return self.seabed is not None and lo[2] <= self._seabed_limits[1]

    def _cold_start(self, lo, hi, z_origin, s0):
        """Initial unknowns: the still-water start (_plain_cold_start), or for a suspended line under a
        current or load its catenary in the rotated frame of weight plus the mean load
        (mooring.current.loaded_start)."""
        if self._load.shape[0] > 0 and self.seabed is None:
            u = loaded_start(self, lo, hi, z_origin, s0)
            if u is not None:
                return u
        return self._plain_cold_start(lo, hi, z_origin, s0)

    def _plain_cold_start(self, lo, hi, z_origin, s0):
        """Initial shape and tensions from the closed-form catenary (grounded nodes on the seabed),
        in coordinates relative to a point at height ``z_origin`` (m, global)."""
        n_el = s0.shape[0]
        L = float(self.length)
        w = self.weight
        ex, xf, zf = _frame(lo, hi)
        grounded = self._lower_end_grounded(lo + [0.0, 0.0, z_origin]) and zf >= 0.0
        if zf < 0.0 and n_el > 1 and self._lower_end_grounded(hi + [0.0, 0.0, z_origin]):
            back = self._plain_cold_start(hi, lo, z_origin, s0[::-1].copy())   # node n_el rests: start reversed
            u, inner = np.empty_like(back), 4 * np.arange(n_el - 1, 0, -1) - 3
            u[0::4] = back[0::4][::-1]
            for k in range(3):
                u[4 * np.arange(1, n_el) - 3 + k] = back[inner + k]
            return u
        if xf == 0.0 and not grounded and abs(zf) < L:
            # right above each other, no seabed under the lower end: the closed form has no vertical
            # catenary (it raised, and the straight chord start, every element slack, had a singular
            # tangent: issue 26); the line hangs folded, both parts vertical
            x, z, t_mid, on_bed = _vertical_fold(zf, L, w, s0)
            if self.seabed is not None and np.min(z) < self.seabed.z - z_origin:
                x, z, t_mid, on_bed = _resting_between_ends(xf, zf, -(self.seabed.z - z_origin), L, w, s0,
                                                                 self._ea_inv)
        else:
            try:
                ea = math.inf if self._ea_inv == 0.0 else float(self.line_type.ea)
                cat = _catenary.solve(xf, zf, L, ea, w,
                                      friction=self.seabed.friction if grounded else 0.0, seabed=grounded)
                s_nodes = np.concatenate([[0.0], np.cumsum(s0)])
                x, z, _ = cat.profile(s_nodes)
                on_bed = s_nodes < cat.grounded_length
                _, _, t_mid = cat.profile(s_nodes[:-1] + s0 / 2.0)
                if xf > 0.0 and x[-1] > 0.0:
                    x = x * (xf / x[-1])            # a slack grounded line: squeeze it into the span
                elif x[-1] > 0.0:
                    # fairlead right above the anchor: lay the grounded part out and back (a hairpin of
                    # slack elements), not all in one point
                    lg = cat.grounded_length
                    x = np.where(s_nodes < lg, np.minimum(s_nodes, lg - s_nodes) / 2.0, 0.0)
                    # the element from the hairpin up to the hanging part is shorter than its length:
                    # it starts slack (at the profile's tension it counted as taut, and Newton
                    # stretched the vertical part to close it: a failed line search at 2 elements)
                    chord = np.hypot(np.diff(x), np.diff(z))
                    t_mid = np.where(chord < s0 * (1.0 - 1e-9), 0.0, t_mid)
                if self.seabed is not None and not grounded and np.min(z) < self.seabed.z - z_origin:
                    # the free-hanging catenary dips below the seabed: the line rests on it between
                    # two raised ends (issue 8), start from that shape instead
                    x, z, t_mid, on_bed = _resting_between_ends(xf, zf, -(self.seabed.z - z_origin), L, w, s0,
                                                                 self._ea_inv)
            except (ConvergenceError, MooringInputError):
                # fall back to the straight chord, at the tension of a bar stretched to it
                t = np.linspace(0.0, 1.0, n_el + 1)
                x, z = t * xf, t * zf
                ea = math.inf if self._ea_inv == 0.0 else float(self.line_type.ea)
                stretch = math.hypot(xf, zf) / L - 1.0
                t_mid = np.full(n_el, max(w * L, ea * stretch if math.isfinite(ea) else w * L))
                on_bed = np.zeros(n_el + 1, dtype=bool)
        nodes = lo + np.outer(x, ex) + np.outer(z, [0.0, 0.0, 1.0])
        if self.seabed is not None:
            # grounded nodes start at their resting depth in the contact layer, which is the
            # seabed plane (never exactly on the contact plane: docs/architecture.md, section 4)
            floor = self.seabed.z - z_origin
            inner = nodes[1:-1, 2]
            nodes[1:-1, 2] = np.where((inner <= floor) | on_bed[1:-1], floor, inner)
        u = np.empty(4 * n_el - 3)
        u[0::4] = np.maximum(t_mid, 0.0)
        for i in range(1, n_el):
            u[4 * i - 3:4 * i] = nodes[i]
        return u


def _vertical_fold(zf, L, w, s0):
    """Inextensible start shape of a slack line whose ends lie on one vertical (|zf| < L).

    Both parts hang straight down from their ends and meet at the fold, (L - zf) / 2 below node 0
    (``zf``: node N's height above node 0, m); the tension is w times the length hanging below.
    Returns node x, z (relative to node 0), element mid tensions and the grounded flags (none).
    The element the fold falls in is shorter than its length: it starts slack, at zero tension (at
    w times its mid-point's depth it would count as taut, and Newton stretched the whole vertical
    line to close it: Delta lambda ~ EA gap / L, a failed line search for a stiff line).
    """
    fold = (L - zf) / 2.0
    s_nodes = np.concatenate([[0.0], np.cumsum(s0)])
    s_mid = s_nodes[:-1] + s0 / 2.0
    z = np.where(s_nodes <= fold, -s_nodes, s_nodes - 2.0 * fold)
    t_mid = np.where((s_nodes[:-1] < fold) & (s_nodes[1:] > fold), 0.0, w * np.abs(s_mid - fold))
    return np.zeros_like(s_nodes), z, t_mid, np.zeros(s_nodes.shape[0], dtype=bool)


def _resting_between_ends(xf, zf, depth, L, w, s0, ea_inv=0.0):
    """Start shape of a line lying on the seabed between two raised ends (inextensible, but for
    the stretch of parts hanging vertically, H = 0, by ``ea_inv`` = 1 / EA).

    The lower end (origin) is ``depth`` above the seabed, the upper end ``depth + zf`` above it
    at horizontal distance ``xf``. Each end hangs as a catenary touching down tangentially with a
    common horizontal force H; H solves the span equation by bisection (H = 0: both ends hang
    vertically and the rest lies slack). Returns node x, z (relative to the origin), element
    mid tensions and the grounded flags.
    """
    heights = (depth, depth + zf)

    def pieces(h):
        if h <= 0.0:
            # (suspended length, horizontal extent): a vertical part stretched by its own weight,
            # hh = s + w s^2 / (2 EA) (an inextensible start left a soft line's grounded part short)
            return [(2.0 * hh / (1.0 + math.sqrt(1.0 + 2.0 * w * hh * ea_inv)), 0.0) for hh in heights]
        out = []
        for hh in heights:
            sus = math.sqrt(hh * hh + 2.0 * hh * h / w)
            out.append((sus, h / w * math.asinh(sus * w / h)))
        return out

    def span(h):
        (sa, xa), (sb, xb) = pieces(h)
        return xa + xb + max(L - sa - sb, 0.0), L - sa - sb

    h = 0.0
    if span(0.0)[0] < xf:                  # else slack: both ends hang vertically (H = 0)
        lo_h, hi_h = 0.0, w * L
        while span(hi_h)[1] > 0.0 and span(hi_h)[0] < xf and hi_h < 1e12 * w * L:
            hi_h *= 10.0
        for _ in range(200):
            mid = 0.5 * (lo_h + hi_h)
            if span(mid)[0] < xf and span(mid)[1] > 0.0:
                lo_h = mid
            else:
                hi_h = mid
        h = lo_h
    (sa, xa), (sb, xb) = pieces(h)
    lg = max(L - sa - sb, 0.0)
    xg = max(xf - xa - xb, 0.0)             # horizontal room for the grounded part
    s_nodes = np.concatenate([[0.0], np.cumsum(s0)])
    s_mid = s_nodes[:-1] + s0 / 2.0

    def shape(s):
        x = np.empty_like(s)
        z = np.empty_like(s)
        t = np.empty_like(s)
        for k, sk in enumerate(s):
            if sk < sa:                      # anchor-side catenary, from its touchdown point
                d = sa - sk
                xx, zz = _hanging(d, h, w, ea_inv)
                x[k], z[k], t[k] = xa - xx, zz - depth, math.hypot(h, w * d)
            elif sk <= sa + lg:              # grounded, squeezed into the room left
                if xg > 0.0:
                    x[k] = xa + xg * (sk - sa) / lg
                else:
                    # ends right above each other (xf = 0): lay it out and back, a hairpin of slack
                    # elements, not all in one point (zero-length elements: issue 26)
                    x[k] = xa + min(sk - sa, sa + lg - sk) / 2.0
                z[k], t[k] = -depth, h
            else:
                d = sk - sa - lg
                xx, zz = _hanging(d, h, w, ea_inv)
                x[k], z[k], t[k] = xa + xg + xx, zz - depth, math.hypot(h, w * d)
        return x, z, t

    x, z, _ = shape(s_nodes)
    _, _, t_mid = shape(s_mid)
    on_bed = (s_nodes >= sa) & (s_nodes <= sa + lg)
    return x, z, t_mid, on_bed


def _hanging(d, h, w, ea_inv=0.0):
    """Horizontal and vertical distance from the touchdown point at arc length d along a catenary
    (stretched by ``ea_inv`` = 1 / EA where it hangs vertically, h = 0)."""
    if h <= 0.0:
        return 0.0, d + w * d * d / 2.0 * ea_inv
    return h / w * math.asinh(w * d / h), h / w * (math.sqrt(1.0 + (w * d / h) ** 2) - 1.0)


def solve_static(line_type: LineType, *, length: float, anchor, fairlead, n_elements: int = 20,
                 seabed: Seabed | None = None, water_density: float = 1025.0,
                 initial: LineSolution | None = None) -> LineSolution:
    """Static equilibrium of one mooring line by the Kim FEM.

    Parameters
    ----------
    line_type : LineType
    length : float
        Unstretched length, m.
    anchor, fairlead : array_like, shape (3,)
        End positions in the global frame, m (z up, still water z = 0).
    n_elements : int
        Number of finite elements.
    seabed : Seabed, optional
        Flat seabed with penalty contact and Coulomb friction.
    water_density : float
        kg/m^3 (sea water 1025; the model basin is fresh water, 1000).
    initial : LineSolution, optional
        A previous solution of the same line for a warm start.

    Returns
    -------
    LineSolution
    """
    return _line_for(line_type, length, n_elements, seabed, water_density).solve(anchor, fairlead, initial)


_LINES: dict = {}
"""solve_static's recent CatenaryLine objects by their inputs (issue 13: building one and its cached
element data cost more than a warm solve). Only lines whose construction does not warn are kept."""


def _line_for(line_type, length, n_elements, seabed, water_density) -> CatenaryLine:
    key = (line_type, length, type(length), n_elements, type(n_elements), seabed, water_density, type(water_density))
    try:
        line = _LINES.get(key)
    except TypeError:                    # an unhashable input: let the constructor name it
        return CatenaryLine(line_type, length, n_elements, seabed, water_density)
    if line is None:
        line = CatenaryLine(line_type, length, n_elements, seabed, water_density)
        if seabed is None or line._element_length <= seabed.depth:      # no construction warning to repeat
            if len(_LINES) >= 64:
                _LINES.clear()
            _LINES[key] = line
    return line


def touchdown_stiffness(force, ex, xf, length, ea_inv, weight, friction, fallback):
    """Fairlead stiffness (3x3, N/m) of a line resting on the seabed from its anchor: the elastic
    catenary's tangent at the FEM's fairlead ``force`` (N, on the fairlead).

    The FEM's own tangent is the exact derivative of its discrete equilibrium; with the moving touchdown
    (mooring/kernel/touchdown.py) it is within 0.15 % of this one on the paper's 20-element 2000-ton line
    (it was a saw-tooth of -10 % .. +11 % while the touchdown sat on a node). The continuum tangent d(H, V) / d(xf, zf)
    (:func:`mooring.catenary.grounded_stiffness`) evaluated at the FEM's H and V is smooth and
    converges with the forces; the out-of-plane term is -H / xf (the line turns about its anchor).
    Returns ``fallback`` (the FEM's tangent) where the closed form does not apply (a slack line
    hanging straight down, H = 0, or V outside (0, w L)).

    ``ex`` is the unit horizontal direction from anchor to fairlead and ``xf`` the horizontal span (m).
    """
    h = math.hypot(float(force[0]), float(force[1]))
    v = -float(force[2])
    w = weight
    if not (h > 1e-12 * w * length and 0.0 < v < w * length):
        return fallback
    (a, b), (c, d) = _catenary.grounded_span_jacobian(h, v, length, ea_inv, w, friction)
    det = a * d - b * c
    if not (det > 0.0 and math.isfinite(det)):
        return fallback
    k_hx, k_hz, k_vx, k_vz = d / det, -b / det, -c / det, a / det
    e0, e1 = float(ex[0]), float(ex[1])
    kp = h / xf
    return -np.array([[k_hx * e0 * e0 + kp * e1 * e1, (k_hx - kp) * e0 * e1, k_hz * e0],
                      [(k_hx - kp) * e0 * e1, k_hx * e1 * e1 + kp * e0 * e0, k_hz * e1],
                      [k_vx * e0, k_vx * e1, k_vz]])

