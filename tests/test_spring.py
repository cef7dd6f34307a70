import numpy as np
import pytest

from mooring import MooringInputError, SpringLine


def test_pretension_and_stiffness():
    a, b = np.array([4.525, -6.625, -3.2]), np.array([1.632, -0.6, 0.08])
    line = SpringLine.from_pretension(15.625, 8.24, a, b)
    sol = line.solve(a, b)
    assert sol.fairlead_tension == pytest.approx(8.24)
    e = (a - b) / np.linalg.norm(a - b)
    np.testing.assert_allclose(sol.fairlead_force, 8.24 * e)
    np.testing.assert_allclose(sol.anchor_force, -sol.fairlead_force)
    fd = np.empty((3, 3))
    for j in range(3):
        d = np.zeros(3)
        d[j] = 1e-6
        fd[:, j] = (line.solve(a, b + d).fairlead_force - line.solve(a, b - d).fairlead_force) / 2e-6
    np.testing.assert_allclose(sol.stiffness, fd, atol=1e-6)


def test_slack_spring_carries_nothing():
    line = SpringLine(stiffness=10.0, unstretched_length=5.0)
    sol = line.solve((0, 0, 0), (3.0, 0, 0))
    assert sol.fairlead_tension == 0.0
    assert not sol.stiffness.any()


def test_bad_pretension():
    with pytest.raises(MooringInputError, match="pretension"):
        SpringLine.from_pretension(1.0, 100.0, (0, 0, 0), (1.0, 0, 0))
    with pytest.raises(MooringInputError, match="stiffness"):
        SpringLine(stiffness=-1.0, unstretched_length=1.0)
