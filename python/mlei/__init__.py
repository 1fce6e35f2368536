"""mlei: Bayesian optimisation with automatic prior selection (MLEI), MAP-Elites and the paper's tasks.

    import numpy as np, mlei
    opt = mlei.Optimizer(bounds=[(-np.pi, np.pi)] * 5, priors=[mlei.ZeroPrior(), my_prior], seed=1)
    trace = opt.run(reward, 20)          # a pandas DataFrame, one row per trial

Points are rows: candidate sets, GP inputs and MAP-Elites batches are (n, d) arrays. Bad input
raises ValueError (mlei.InputError) with the library's message; numerical failures raise
mlei.NumericalError. Long computations release the GIL.
"""
from __future__ import annotations

from . import _mlei
from ._mlei import (Archive, ConstantPrior, Density, Error, FunctionDensity, FunctionPrior, GaussianDensity,
                    GaussianProcess, InputError, Interrupted, Kernel, MapPrior, NumericalError, Prior, Suggestion, ZeroPrior, default_options, derive_seed,
                    filled_cells, option_help, option_keys, read_centroids, read_map, shrink_to_cell_mean, within_cell_spread, write_centroids,
                    write_map)
from . import arm, qd_benchmarks, stats, test_functions
from .map_elites import MapElites
from .optimizer import Optimizer

has_hexapod = _mlei.has_hexapod
if has_hexapod:
    from . import hexapod

__version__ = "0.9.0"

__all__ = [
    "Archive", "ConstantPrior", "Density", "Error", "FunctionDensity", "FunctionPrior", "GaussianDensity",
    "GaussianProcess", "InputError", "Interrupted", "Kernel",
    "MapElites", "MapPrior", "NumericalError", "Optimizer", "Prior", "Suggestion", "ZeroPrior", "arm", "qd_benchmarks", "stats", "test_functions",
    "as_pandas", "default_options", "derive_seed", "filled_cells", "has_hexapod", "option_help", "option_keys", "read_centroids",
    "read_map", "shrink_to_cell_mean", "within_cell_spread", "write_centroids", "write_map",
]


def as_pandas(archive: Archive):
    """The archive's elites as a pandas DataFrame with pyribs' columns: index, objective, measures_0..,
    solution_0.., in increasing cell order."""
    import pandas as pd
    a = archive.as_arrays()
    columns = {"index": a["index"], "objective": a["objective"]}
    for k in range(a["measures"].shape[1]):
        columns[f"measures_{k}"] = a["measures"][:, k]
    for k in range(a["solution"].shape[1]):
        columns[f"solution_{k}"] = a["solution"][:, k]
    return pd.DataFrame(columns)


Archive.as_pandas = as_pandas
Archive.prior = lambda self, name="map", empty="nearest", variance_scale=1.0, value=0.0: MapPrior(
    self, name=name, empty=empty, variance_scale=variance_scale, value=value)
Archive.prior.__doc__ = "This map as a prior (mlei.MapPrior)."
