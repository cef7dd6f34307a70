"""Current drag on a suspended line: the Kim FEM's statics against MoorDyn-C 2.7's dynamics run to rest.

MoorDyn-C evaluates Morison drag node by node with the local direction of the line (as the FEM does per
element), normal rho Cd d |v_n| v_n / 2 and tangential rho CdAx pi d |v_t| v_t / 2; its static
initial-condition solver runs without the current ("Water kinematics for IC gen: No Waves or
Currents"), so the child process steps the dynamics (RK2, dtM 2 ms) until the fairlead force stops
changing (relative change below 1e-8 over 25 s; 120 s to 400 s of simulated time). Currents=1 reads
current_profile.txt next to the deck (z, ux, uy, uz; linear between planes, constant beyond: the
Current profile's rule). Deep water (no seabed contact), fairlead 20 m below the surface.

Measured, fairlead force relative to MoorDyn's (same number of segments and elements), the difference
falling with N as the two discretisations converge (MoorDyn lumps drag at nodes, with the current at the
node; the FEM per element, at its midpoint):

    uniform (1, 1, 0) m/s:       1.06e-4 at 20, 3.7e-5 at 40   ((1, 0, 0): 4.0e-5, (0, 1.5, 0): 7.9e-5 at 20)
    sheared (0.2 .. 1) x (0.5, 1.5, 0) m/s: 1.25e-3 at 10, 3.4e-4 at 20, 6.8e-5 at 40

Tolerance 5e-4 (uniform at 20, sheared at 40). The current changes the fairlead force by 2-12 % here.
MoorPy's averaged model differs by 0.3-1.3 % (tests/test_line_current.py).
"""
import json
import subprocess
import sys

import numpy as np
import pytest

import mooring
from mooring.current import Current

pytest.importorskip("moordyn")

LT = mooring.LineType(ea=5.0e8, mass_per_length=80.0, diameter=0.09, cd_normal=1.2, cd_tangential=0.008)
ANCHOR = (0.0, 0.0, -220.0)
FAIRLEAD = (380.0, 40.0, -20.0)
LENGTH = 500.0
SEGMENTS = 20
TOL = 5e-4

_DECK = """--------------------- MoorDyn Input File ------------------------------------
one suspended line in a current, written by tests/test_line_current_moordyn.py
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam     Mass/m    EA        BA/-zeta   EI    Cd    Ca    CdAx   CaAx
(name)     (m)      (kg/m)    (N)       (N-s/-)    (N-m^2) (-) (-)   (-)    (-)
wire       {d!r}     {m!r}    {ea!r}     -1.0       0     {cd!r}   1.0   {cdax!r}  0.0
---------------------- POINTS --------------------------------
ID   Attachment  X          Y          Z        Mass  Volume  CdA   CA
(#)  (-)         (m)        (m)        (m)      (kg)  (m^3)   (m^2) (-)
1    Fixed       {a[0]!r}     {a[1]!r}     {a[2]!r}   0     0       0     0
2    Vessel      {b[0]!r}     {b[1]!r}     {b[2]!r}   0     0       0     0
---------------------- LINES --------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  Outputs
(#)  (name)     (#)      (#)      (m)       (-)      (-)
1    wire       1        2        {L!r}     {n}      -
---------------------- OPTIONS -----------------------------------------
2000         WtrDpth
1025         rho
9.81         g
0.002        dtM
1            Currents
----------------------- OUTPUTS --------------------------------------------
END
------------------------- need this line -------------------------------------
"""

_PEER = """
import json, sys
import moordyn
system = moordyn.Create(sys.argv[1])
fair = [float(x) for x in sys.argv[3:6]]
moordyn.Init(system, fair, [0.0] * 3)
t, dt, last, out = 0.0, 0.5, None, None
while t < 400.0:
    moordyn.Step(system, fair, [0.0] * 3, t, dt)
    t += dt
    if t % 25.0 == 0.0:
        f = list(moordyn.GetPointForce(moordyn.GetPoint(system, 2)))
        if last is not None and t >= 120.0 and max(abs(x - y) for x, y in zip(f, last)) < 1e-8 * max(map(abs, f)):
            out = f
            break
        last = f
moordyn.Close(system)
with open(sys.argv[2], "w") as fh:
    json.dump({"force": out if out is not None else last, "t": t, "settled": out is not None}, fh)
"""


def _moordyn_fairlead_force(tmp_path, profile_rows, segments=SEGMENTS):
    """MoorDyn-C's fairlead force at rest in the current given by (z, ux, uy, uz) rows, N."""
    deck = tmp_path / "line.txt"
    deck.write_text(_DECK.format(d=LT.diameter, m=LT.mass_per_length, ea=LT.ea, cd=LT.cd_normal,
                                 cdax=LT.cd_tangential, a=ANCHOR, b=FAIRLEAD, L=LENGTH, n=segments))
    (tmp_path / "current_profile.txt").write_text(
        "--- current profile, written by tests/test_line_current_moordyn.py\n---\nz ux uy uz\n"
        + "".join(" ".join(repr(float(x)) for x in row) + "\n" for row in profile_rows))
    result = tmp_path / "force.json"
    out = subprocess.run([sys.executable, "-c", _PEER, str(deck), str(result), *map(repr, FAIRLEAD)],
                         capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert out.returncode == 0, out.stderr[-2000:]
    data = json.loads(result.read_text())
    assert data["settled"], data
    return np.array(data["force"])


def _check(tmp_path, current, rows, segments=SEGMENTS):
    peer = _moordyn_fairlead_force(tmp_path, rows, segments)
    ours = mooring.CatenaryLine(LT, LENGTH, segments, current=current).solve(ANCHOR, FAIRLEAD).fairlead_force
    calm = mooring.CatenaryLine(LT, LENGTH, segments).solve(ANCHOR, FAIRLEAD).fairlead_force
    assert np.linalg.norm(peer - calm) > 0.02 * np.linalg.norm(calm)       # the current matters in MoorDyn too
    assert np.linalg.norm(ours - peer) < TOL * np.linalg.norm(peer), (ours, peer)


def test_uniform_current_against_moordyn(tmp_path):
    v = (1.0, 1.0, 0.0)
    _check(tmp_path, Current(v), [(-2000.0, *v), (0.0, *v)])


@pytest.mark.slow
@pytest.mark.parametrize("v", [(1.0, 0.0, 0.0), (0.0, 1.5, 0.0)])
def test_more_uniform_currents_against_moordyn(tmp_path, v):
    _check(tmp_path, Current(v), [(-2000.0, *v), (0.0, *v)])


def test_sheared_current_against_moordyn(tmp_path):
    v = np.array((0.5, 1.5, 0.0))
    profile = ((-220.0, 0.2), (-100.0, 0.6), (-20.0, 1.0))
    rows = [(-2000.0, *(0.2 * v))] + [(z, *(f * v)) for z, f in profile] + [(0.0, *v)]
    _check(tmp_path, Current(tuple(v), profile=profile), rows, segments=40)
