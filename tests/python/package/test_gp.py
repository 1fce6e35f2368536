"""mlei.GaussianProcess and mlei.Kernel against closed forms and finite differences."""
import numpy as np
import pytest

import mlei


def se(a, b, lengths, sf2=1.0):
    r2 = (((a[:, None, :] - b[None, :, :]) / lengths) ** 2).sum(axis=2)
    return sf2 * np.exp(-0.5 * r2)


def test_kernel_is_the_squared_exponential_and_matern():
    rng = np.random.default_rng(1)
    A, B = rng.uniform(size=(4, 3)), rng.uniform(size=(5, 3))
    k = mlei.Kernel(3)
    k.log_params = np.log([0.5, 1.0, 2.0, 1.5])
    np.testing.assert_allclose(k(A, B), se(A, B, np.array([0.5, 1.0, 2.0]), 1.5 ** 2), rtol=1e-13)
    m = mlei.Kernel(3, kernel="matern52")
    r = np.sqrt((((A[:, None, :] - B[None, :, :])) ** 2).sum(axis=2))
    np.testing.assert_allclose(m(A, B), (1 + np.sqrt(5) * r + 5 * r * r / 3) * np.exp(-np.sqrt(5) * r), rtol=1e-13)


def test_posterior_is_the_closed_form_with_a_prior_mean():
    rng = np.random.default_rng(2)
    X, U = rng.uniform(size=(6, 2)), rng.uniform(size=(4, 2))
    y, p, pu = rng.normal(size=6), rng.normal(size=6), rng.normal(size=4)
    gp = mlei.GaussianProcess(2, noise_variance=1e-3)
    gp.add(X, y, prior_values=p)
    K = se(X, X, np.ones(2)) + 1e-3 * np.eye(6)
    k = se(U, X, np.ones(2))
    mean, var = gp.predict(U, prior_values=pu)
    np.testing.assert_allclose(mean, pu + k @ np.linalg.solve(K, y - p), rtol=1e-10)
    np.testing.assert_allclose(var, 1 - np.einsum("ij,ji->i", k, np.linalg.solve(K, k.T)), atol=1e-12)
    sign, logdet = np.linalg.slogdet(K)
    r = y - p
    expected = -0.5 * r @ np.linalg.solve(K, r) - 0.5 * logdet - 3 * np.log(2 * np.pi)
    assert gp.log_likelihood() == pytest.approx(expected, rel=1e-12)


def test_likelihood_gradient_matches_finite_differences():
    rng = np.random.default_rng(3)
    gp = mlei.GaussianProcess(2, noise_variance=1e-2)
    gp.add(rng.uniform(size=(8, 2)), rng.normal(size=8))
    theta = np.log([0.4, 0.7, 1.3])
    gp.set_hyperparameters(theta)
    grad = gp.log_likelihood_gradient()
    h = 1e-6
    for i in range(3):
        up, down = theta.copy(), theta.copy()
        up[i] += h
        down[i] -= h
        gp.set_hyperparameters(up)
        f_up = gp.log_likelihood()
        gp.set_hyperparameters(down)
        f_down = gp.log_likelihood()
        assert grad[i] == pytest.approx((f_up - f_down) / (2 * h), rel=1e-5, abs=1e-7)


def test_fit_raises_the_likelihood():
    rng = np.random.default_rng(4)
    X = rng.uniform(size=(15, 1))
    gp = mlei.GaussianProcess(1)
    gp.add(X, np.sin(6 * X[:, 0]))
    s = gp.fit()
    assert s["final_log_likelihood"] > s["initial_log_likelihood"]
    assert gp.log_likelihood() == pytest.approx(s["final_log_likelihood"])


def test_bad_input_is_a_value_error_and_changes_nothing():
    gp = mlei.GaussianProcess(2)
    gp.add([[0.1, 0.2]], [1.0])
    with pytest.raises(ValueError, match="X: expected points of 2 values"):
        gp.add(np.zeros((3, 3)), np.zeros(3))
    with pytest.raises(ValueError, match="rewards: expected 2 values"):
        gp.add(np.zeros((2, 2)), np.zeros(3))
    with pytest.raises(ValueError):
        gp.add([[0.3, 0.3], [0.4, 0.4]], [0.0, np.nan])
    assert len(gp) == 1
    with pytest.raises(ValueError, match="unknown kernel|kernel"):
        mlei.GaussianProcess(2, kernel="rbf")
    assert issubclass(mlei.InputError, ValueError)
