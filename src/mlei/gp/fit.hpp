#pragma once
// Hyper-parameter fitting by RPROP (iRprop-) on the log marginal likelihood, as in the paper
// (300 iterations, from signal std 1, length scales 1, noise 1e-5).
#include <vector>

#include "mlei/gp/gaussian_process.hpp"

namespace mlei::gp {

struct FitOptions {
  int iterations = 300;
  /// Also fit the noise variance (the paper keeps it fixed).
  bool fit_noise = false;
  /// Fit the signal variance sigma_f^2; false keeps sigma_f at initial_signal_std (the paper's
  /// code fits only the length scales, with sigma_f^2 = 1).
  bool fit_signal_variance = true;
  /// Where a fit starts: from the initial values below, or (warm start, the paper's code) from the
  /// GP's current hyper-parameters, i.e. the previous fit.
  bool warm_start = false;
  /// With warm_start, also run RPROP from the initial values and keep the likelier result. A
  /// warm-started length scale that reached its bound can sit where its gradient is exactly 0
  /// (every kernel entry with the other points underflows) and never leave; the second start
  /// gets it out.
  bool restart_from_initial = false;
  /// The initial hyper-parameters, in the unit cube the GP's inputs live in (the paper: 1 and 1).
  double initial_length_scale = 1.0;
  double initial_signal_std = 1.0;
  /// Stop early once every |gradient| component is below this.
  double gradient_tolerance = 1e-9;
  /// Stop early once the best log-likelihood has gained less than this x max(1, |its value|) over
  /// the last 10 iterations: a fit of many observations then costs the iterations it needs rather
  /// than all `iterations` O(n^3) steps. 0 (the default, the paper's code): always `iterations`.
  double relative_tolerance = 0.0;
  // RPROP step sizes (in log space) and factors; Limbo's defaults.
  double delta0 = 0.1, delta_min = 1e-6, delta_max = 50, eta_minus = 0.5, eta_plus = 1.2;
  /// Log hyper-parameters are kept in [log_min, log_max] (length scales and sf in [1e-3, 1e3]
  /// over the unit cube) so a degenerate data set cannot send them to infinity.
  double log_min = -6.907755, log_max = 6.907755;
  /// Range of log(noise variance) when it is fitted.
  double log_noise_min = -23.0, log_noise_max = 2.0;
  /// A Gamma(shape, rate) hyper-prior on every length scale (over the unit cube), maximised with the
  /// likelihood (MAP-II): shape 0 (the default, the paper's code) fits by maximum likelihood alone.
  /// BoTorch's SingleTaskGP uses Gamma(3, 6), whose mode is a third of the cube.
  double length_scale_prior_shape = 0.0, length_scale_prior_rate = 0.0;
};

struct FitSummary {
  double initial_log_likelihood = 0;
  double final_log_likelihood = 0;
  int iterations = 0;
};

/// Fits one GP's hyper-parameters and refactorises it. A GP with no observation is left as is.
FitSummary fit_hyperparameters(GaussianProcess& gp, const FitOptions& options = {});

/// The kernel log-params of the initial hyper-parameters (length scales, then sigma_f).
Vector initial_log_params(int dim, const FitOptions& options);

/// Fits one set of hyper-parameters shared by GPs that hold the same points (one per prior), by
/// maximising the sum of their log-likelihoods, and sets it on all of them.
FitSummary fit_shared_hyperparameters(std::vector<GaussianProcess*> gps, const FitOptions& options = {});

}  // namespace mlei::gp
