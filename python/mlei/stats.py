"""mlei.stats: the library's statistics, as the experiments' reports use them (and as SciPy's).

    u, p, exact = mlei.stats.mann_whitney_u(regrets_a, regrets_b)   # two-sided
"""
from __future__ import annotations

from ._mlei.stats import mann_whitney_u, quantile, spearman_rho

__all__ = ["mann_whitney_u", "quantile", "spearman_rho"]
