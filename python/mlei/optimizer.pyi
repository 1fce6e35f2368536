# Type stub of mlei.optimizer: the BO options as keyword arguments, with the library's defaults
# (tests/python/package/test_stubs.py checks them against mlei.default_options()).
from typing import Any, Callable, Sequence

import numpy as np
import numpy.typing as npt

from . import _mlei

class Optimizer(_mlei.Optimizer):
    def __init__(
        self,
        bounds: npt.ArrayLike,
        priors: Sequence[Any],
        candidates: npt.ArrayLike | None = None,
        densities: Sequence[Any] | None = None,
        *,
        initial_samples: int = 3,
        selection: str = 'mlei',
        likelihood_weight: float = 1.0,
        likelihood_groups: Sequence[int] = (),
        policy_groups: Sequence[int] = (),
        first_trial: str = 'best',
        group_pooling: str = 'sum',
        policy_spread: Sequence[float] = (),
        prediction_std: float = 0.0,
        gap_stds: Sequence[float] = (0.0,),
        gap_weights: Sequence[float] = (),
        gap_shrinkage: bool = False,
        acquisition: str = 'ei',
        ei_jitter: float = 0.0,
        ucb_kappa: float = 2.0,
        kernel: str = 'se',
        reward_unit: str = 'prior-spread',
        noise_variance: float = 1e-05,
        prior_scale_std: float = 0.0,
        prior_offset_std: float = 0.0,
        fit_hyperparameters: bool = True,
        share_hyperparameters: bool = False,
        fit_iterations: int = 300,
        fit_signal_variance: bool = True,
        fit_noise: bool = False,
        fit_tolerance: float = 0.0,
        length_scale_prior_shape: float = 0.0,
        length_scale_prior_rate: float = 0.0,
        warm_start: bool = False,
        restart_from_initial: bool = False,
        initial_length_scale: float = 1.0,
        initial_signal_std: float = 1.0,
        signal_scale: str = 'absolute',
        box_search: str = 'direct-bobyqa',
        global_evaluations: int = 1000,
        local_restarts: int = 4,
        local_evaluations: int = 200,
        random_candidates: int = 2000,
        local_candidates: int = 0,
        local_scale: float = 0.05,
        repeats: str = 'pair',
        threads: int = 0,
        seed: int = 0,
        # The prior-selection rules' own options (selection/registry.hpp), in their rules' order.
        policy_mixture: bool = True,
        fixed_prior: int = 0,
        combination_weight_std: float = 0.5,
        combination_offset_std: float = 0.5,
        pibo_beta: float = 5.0,
        pibo_prior: int = 0,
        pibo_initial: str = 'density',
    ) -> None: ...
    def run(self, objective: Callable[[np.ndarray], float], budget: int) -> Any: ...
    @property
    def trace(self) -> Any: ...
