#pragma once
// Acquisition functions of a Gaussian predictive distribution N(mu, sigma^2), for maximisation.
//   EI(mu, sigma; M) = (mu - M) Phi(z) + sigma phi(z),  z = (mu - M) / sigma   (paper eq. 7)
// log EI is computed without ever forming EI, so it stays finite (and accurate) where EI
// underflows to 0: for z = -40, EI ~ 1e-350 but log EI ~ -805.

#include <Eigen/Core>

namespace mlei::acquisition {

/// h(z) = phi(z) + z Phi(z), so that EI = sigma h(z).
double ei_h(double z);
/// log h(z), accurate for every finite z (relative error ~1e-12 or better in h).
double log_ei_h(double z);

/// EI for best observed value `best` and exploration jitter xi (EI of mu - xi). 0 if sigma = 0
/// and mu - xi <= best.
double expected_improvement(double mu, double sigma, double best, double xi = 0.0);
/// log of expected_improvement(); -inf only where EI is exactly 0 (sigma = 0 and no improvement).
double log_expected_improvement(double mu, double sigma, double best, double xi = 0.0);
/// An upper bound of log EI that needs no error function, tight in the tails:
///   z >= 0: h(z) <= z + phi(0);
///   z <  0: h(z) = phi(z) (1 - |z| R(|z|)) < phi(z) / (1 + z^2), by Gordon's bound on the
///           Mills ratio R(x) > x / (1 + x^2); the ratio to the true value tends to 1 as z -> -inf.
double log_expected_improvement_bound(double mu, double sigma, double best, double xi = 0.0);
/// The same bound for arrays of means and standard deviations, vectorised.
Eigen::ArrayXd log_expected_improvement_bound(const Eigen::ArrayXd& mu, const Eigen::ArrayXd& sigma, double best,
                                              double xi = 0.0);

/// Upper confidence bound mu + kappa sigma.
inline double upper_confidence_bound(double mu, double sigma, double kappa) { return mu + kappa * sigma; }

}  // namespace mlei::acquisition
