"""Compiled moving touchdown of the Kim FEM line (issue 26 item 1): the weight split of the element the
line touches down in follows the touchdown point continuously between the nodes.

A line lying on the seabed from its node 0 leaves it tangentially at a point s_td of its arc. With the
weight lumped w s0 / 2 on each node of every element, the touchdown can only sit on a node: the last
resting node is pinned while the suspended part keeps its elements, and the fairlead's force-displacement
slope is a saw-tooth of about +-2 / N around the continuum's (docs/architecture.md, section 4).

Here the element e whose lower node a rests on the seabed and whose upper node b is raised by h above the
contact plane is read as a catenary arc leaving the seabed inside it: the arc from the touchdown point to b
has the length d = sqrt(h^2 + 2 R h) of a catenary of bend radius R = H / w rising h (H = lam cos theta, the
element's horizontal tension), the rest g = s0 - d of the element lies on the seabed. The seabed should
carry w g at a (the grounded part) and the line w d (the arc): with the straight element's own vertical pull
lam sin theta ~ w d^2 / (2 s0), that is node b carrying w d (1 - d / (2 s0)) of the element, a transfer of

    T = -w g^2 / (2 s0)       (from a to b; zero, with its slope, where the arc spans the element, g = 0)

continuous from the flat element (both nodes resting, T = -w s0 / 2: the element's weight on its lower
node, which changes no interior node's total) to the fully suspended one (T = 0, the usual lumping). The
fairlead's vertical force then grows with the suspended length w (L - s_td) as the touchdown moves, and the
last resting node lifts just as the arc reaches it. The rule applies where the line rests on the seabed
from node 0 (the kernel's lower end); it is blended out over SLACK_BLEND of geometric slack (a slack
element hanging onto the seabed at a kink keeps the hanging rule of mooring.kernel.seabed) and faded in
by node a's resting share (C1). The square root is smoothed by TOUCHDOWN_SMOOTHING s0 at h = 0.

Written for numba; runs as plain Python with NUMBA_DISABLE_JIT=1.
"""
from __future__ import annotations

import math

from numba import njit

from .seabed import RESTING_BAND, SLACK_BLEND, resting_share

TOUCHDOWN_SMOOTHING = 0.01
"""eps / s0 in the arc length d = sqrt(h^2 + 2 R h + eps^2) - eps (finite slope where a node touches down)."""


@njit(cache=True)
def touchdown_transfer(x, e, lam, s0e, w, zc, grad, g):
    """Weight moved from node a = e (resting) to node b = e + 1 of element e (nodes ``x``, (N + 1, 3): rows, not
    array views, are passed, which would cost a reference count each) with tension ``lam``, N (see the module
    docstring); if ``grad``, its derivatives d/dpa into g[0:3], d/dpb into g[3:6], d/dlam into g[6].

    T = phi_a ((1 - psi) c - psi phi_b w s0 / 2): c = -w g^2 / (2 s0) for a taut element, the flat value
    -w s0 / 2 for a slack one lying on the seabed (phi_b = 1), nothing for a slack one rising from it (the
    kink's hanging rule of mooring.kernel.seabed applies there); psi the slack blend, phi the resting shares.
    """
    if grad:
        for k in range(7):
            g[k] = 0.0
    band = RESTING_BAND * s0e
    phi, dphi = resting_share(x[e, 2] - zc, band)
    if phi == 0.0:
        return 0.0
    half = w * s0e / 2.0
    h = x[e + 1, 2] - zc
    if h <= 0.0:
        # node b in contact too: the element lies flat, its weight on its lower node
        if grad:
            g[2] = -half * dphi
        return -half * phi
    dx = x[e + 1, 0] - x[e, 0]
    dy = x[e + 1, 1] - x[e, 1]
    dz = x[e + 1, 2] - x[e, 2]
    le2 = dx * dx + dy * dy + dz * dz
    le = math.sqrt(le2)
    psi = (s0e - le) / (SLACK_BLEND * s0e)
    dpsi_on = 0.0 < psi < 1.0
    psi = min(max(psi, 0.0), 1.0)
    phi_b, dphi_b = resting_share(h, band)
    c = 0.0
    dc_dd = dd_dh = dd_dr = 0.0
    rho = math.sqrt(dx * dx + dy * dy)
    ch = rho / le
    lp = lam if lam > 0.0 else 0.0
    r = lp * ch / w
    if psi < 1.0:
        eps = TOUCHDOWN_SMOOTHING * s0e
        root = math.sqrt(h * h + 2.0 * r * h + eps * eps)
        d = root - eps
        if d < s0e:
            gl = s0e - d
            c = -w * gl * gl / (2.0 * s0e)
            dc_dd = w * gl / s0e
            dd_dh = (h + r) / root
            dd_dr = h / root
    t = phi * ((1.0 - psi) * c - psi * phi_b * half)
    if not grad or t == 0.0:
        return t
    fade = phi * (1.0 - psi)
    # c through r = lp ch / w: dr/dlam = ch / w (lam > 0), dr/dch = lp / w
    g[6] = fade * dc_dd * dd_dr * (ch / w if lam > 0.0 else 0.0)
    via_ch = fade * dc_dd * dd_dr * lp / w
    dt_dpsi = -phi * (c + phi_b * half)
    for k in range(3):
        dk = dx if k == 0 else (dy if k == 1 else dz)
        if k < 2:
            dch = (dk / (rho * le) if rho > 0.0 else 0.0) - rho * dk / (le2 * le)
        else:
            dch = -rho * dz / (le2 * le)
        v = via_ch * dch
        if dpsi_on:
            v += dt_dpsi * (-(dk / le) / (SLACK_BLEND * s0e))
        g[3 + k] += v
        g[k] -= v
    g[5] += fade * dc_dd * dd_dh - phi * psi * half * dphi_b
    g[2] += dphi * ((1.0 - psi) * c - psi * phi_b * half)
    return t
