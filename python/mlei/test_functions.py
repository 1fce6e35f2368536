"""mlei.test_functions: the standard test functions of Bayesian optimisation, to minimise.

    f = mlei.test_functions.get("hartmann6")
    opt = mlei.Optimizer(f.bounds, [mlei.ZeroPrior()], seed=1)
    trace = opt.run(lambda x: -f(x), 50)       # mlei maximises
    regret = -trace["reward"].max() - f.minimum

Branin, Six-Hump Camel, Goldstein-Price, Hartmann-3/-6, Ackley (on its usual box and off-centre on
[-5, 10]^d), Levy and Rosenbrock, as defined in the literature (docs/bo-benchmarks.md).
"""
from __future__ import annotations

from ._mlei.test_functions import TestFunction, get, names

__all__ = ["TestFunction", "get", "names"]
