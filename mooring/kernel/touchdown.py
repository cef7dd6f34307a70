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
def touchdown_transfer(pa, pb, lam, s0e, w, zc, grad, g):
    """Weight moved from node a (resting) to node b of element (pa, pb) with tension ``lam``, N (see the
    module docstring); if ``grad``, its derivatives d/dpa into g[0:3], d/dpb into g[3:6], d/dlam into g[6]."""
    for k in range(7):
        g[k] = 0.0
    band = RESTING_BAND * s0e
    phi, dphi = resting_share(pa[2] - zc, band)
    if phi == 0.0:
        return 0.0
    dx = pb[0] - pa[0]
    dy = pb[1] - pa[1]
    dz = pb[2] - pa[2]
    le2 = dx * dx + dy * dy + dz * dz
    le = math.sqrt(le2)
    if le < 1e-300:
        return 0.0
    psi = (s0e - le) / (SLACK_BLEND * s0e)
    dpsi_on = 0.0 < psi < 1.0
    psi = min(max(psi, 0.0), 1.0)
    if psi == 1.0:
        return 0.0
    h = pb[2] - zc
    if h < 0.0:
        h = 0.0
    rho = math.sqrt(dx * dx + dy * dy)
    ch = rho / le
    lp = lam if lam > 0.0 else 0.0
    r = lp * ch / w
    eps = TOUCHDOWN_SMOOTHING * s0e
    root = math.sqrt(h * h + 2.0 * r * h + eps * eps)
    d = root - eps
    if d >= s0e:
        return 0.0
    gl = s0e - d
    c = -w * gl * gl / (2.0 * s0e)
    fade = phi * (1.0 - psi)
    t = fade * c
    if not grad:
        return t
    # dc = (w / s0) gl dd, dd = ((h + r) dh + h dr) / root
    dc_dd = w * gl / s0e
    dd_dh = (h + r) / root if pb[2] > zc else 0.0
    dd_dr = h / root
    # r = lp ch / w: dr/dlam = ch / w (lam > 0); dr/dch = lp / w
    g[6] = fade * dc_dd * dd_dr * (ch / w if lam > 0.0 else 0.0)
    dr_dch = lp / w
    delta = (dx, dy, dz)
    for k in range(3):
        # d ch / d pb_k
        if k < 2:
            dch = (delta[k] / (rho * le) if rho > 0.0 else 0.0) - rho * delta[k] / (le2 * le)
        else:
            dch = -rho * dz / (le2 * le)
        v = dc_dd * dd_dr * dr_dch * dch
        if k == 2:
            v += dc_dd * dd_dh
        dv = fade * v
        if dpsi_on:
            dv -= phi * c * (-(delta[k] / le) / (SLACK_BLEND * s0e))
        g[3 + k] += dv
        g[k] -= fade * dc_dd * dd_dr * dr_dch * dch
        if dpsi_on:
            g[k] += phi * c * (-(delta[k] / le) / (SLACK_BLEND * s0e))
    g[2] += dphi * (1.0 - psi) * c
    return t
