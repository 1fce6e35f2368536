"""mlei.test_functions and mlei.stats: the C++ definitions as Python sees them, against the literature
and against SciPy's Mann-Whitney U."""
import math

import numpy as np
import pytest

import mlei


def test_every_function_reaches_its_minimum_at_its_minimisers():
    assert mlei.test_functions.names()[:2] == ["branin", "six-hump-camel"]
    for name in mlei.test_functions.names():
        f = mlei.test_functions.get(name)
        assert f.dim == len(f.lower) == len(f.upper) == len(f.bounds)
        for x in f.minimizers:
            assert np.all(f.lower <= x) and np.all(x <= f.upper)
            assert f(x) == pytest.approx(f.minimum, abs=1e-9)
    assert mlei.test_functions.get("hartmann6").minimum == pytest.approx(-3.32237, abs=1e-5)
    assert mlei.test_functions.get("branin")([0.0, 0.0]) == pytest.approx(56 - 10 / (8 * math.pi))


def test_bad_input_names_what_is_wrong():
    with pytest.raises(ValueError, match="unknown test function 'nope'"):
        mlei.test_functions.get("nope")
    with pytest.raises(ValueError, match="expected 2 values"):
        mlei.test_functions.get("branin")([1.0, 2.0, 3.0])


def test_the_optimiser_runs_on_a_test_function():
    f = mlei.test_functions.get("branin")
    opt = mlei.Optimizer(f.bounds, [mlei.ZeroPrior()], seed=3, threads=1)
    trace = opt.run(lambda x: -f(x), 25)
    assert -trace["reward"].max() - f.minimum < 0.5  # 22 BO steps get near one of the three minima


def test_mann_whitney_matches_scipy_known_values():
    # scipy.stats.mannwhitneyu(a, b, alternative="two-sided"): U = 32.5, p = 0.12048854088778624
    a = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10.5]
    b = [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
    u, p, exact = mlei.stats.mann_whitney_u(a, b)
    assert (u, exact) == (32.5, False) and p == pytest.approx(0.12048854088778624, rel=1e-12)
    # Small samples without ties: the exact distribution, U = 0 and p = 2 / C(6, 3) = 0.1.
    assert mlei.stats.mann_whitney_u([1, 2, 3], [4, 5, 6]) == (0.0, pytest.approx(0.1), True)
    with pytest.raises(ValueError):
        mlei.stats.mann_whitney_u([], [1.0])
