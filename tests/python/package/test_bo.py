"""mlei.Optimizer: the options, the priors, ask/tell and the trace, errors for bad input, and the
same suggestions as the C++ library (`mlei arm`) for the same seed."""
import csv
import threading

import numpy as np
import pandas as pd
import pytest

import mlei

BOUNDS = [(-np.pi, np.pi)] * 5


def arm_reward(target):
    arm = mlei.arm.PlanarArm()
    return lambda q: float(arm.reward(q, target)[0])


def test_options_are_the_libraries_with_its_defaults_and_errors():
    d = mlei.default_options()
    assert list(d) == mlei.option_keys()
    assert d["initial_samples"] == 3 and d["selection"] == "mlei" and d["noise_variance"] == 1e-5
    opt = mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], seed=4, initial_samples=2)
    assert opt.options["seed"] == 4 and opt.options["initial_samples"] == 2
    with pytest.raises(ValueError, match="unknown option 'initial_sample'"):
        mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], initial_sample=2)
    with pytest.raises(ValueError, match="'initial_samples' has the wrong type"):
        mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], initial_samples=2.5)
    with pytest.raises(ValueError, match="selection"):
        mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], selection="best")
    with pytest.raises(ValueError, match="fixed prior 3 is not one of the 1 priors"):
        mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], selection="fixed", fixed_prior=3)
    # NumPy scalars are numbers.
    assert mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], seed=np.uint64(7)).options["seed"] == 7


def test_bad_bounds_priors_and_rewards():
    with pytest.raises(ValueError, match="bounds"):
        mlei.Optimizer([(0, 1, 2)], [mlei.ZeroPrior()])
    with pytest.raises(ValueError, match="lower|upper|bound"):
        mlei.Optimizer([(1.0, 0.0)], [mlei.ZeroPrior()])
    with pytest.raises(ValueError, match=r"priors\[1\]: expected an mlei.Prior, a callable or a number, got str"):
        mlei.Optimizer(BOUNDS, [mlei.ZeroPrior(), "flat"])
    with pytest.raises(ValueError, match="not callable"):
        mlei.FunctionPrior(3)
    opt = mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()], seed=1)
    s = opt.ask()
    with pytest.raises(ValueError, match="NaN|finite"):
        opt.tell(s.x, float("nan"))
    with pytest.raises(ValueError, match="x: expected 5 values, got 3"):
        opt.tell([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match="outside"):
        opt.tell(np.full(5, 4.0), 1.0)
    assert opt.observations == 0
    opt.tell(s.x, -1.0)
    assert opt.observations == 1


def test_a_prior_that_fails_names_itself_and_nothing_is_told():
    def broken(X):
        return np.full(X.shape[0], np.nan)

    def wrong_size(X):
        return np.zeros(X.shape[0] + 1)

    def raises(X):
        raise RuntimeError("simulator down")
    for prior, error, message in [(broken, ValueError, r"prior 'broken' gave nan at x = \("),
                                  (wrong_size, ValueError, "prior 'wrong_size': expected 1 values, got 2"),
                                  (raises, RuntimeError, "simulator down")]:
        opt = mlei.Optimizer(BOUNDS, [prior], seed=1, initial_samples=1)
        with pytest.raises(error, match=message):
            opt.tell(opt.ask().x, -1.0)  # the prior's value at the point goes into the GP
        assert opt.observations == 0


def test_a_vectorised_prior_gets_whole_batches():
    shapes = []

    def prior(X):
        shapes.append(X.shape)
        return -np.abs(X).sum(axis=1)
    opt = mlei.Optimizer([(-1, 1)] * 2, [prior], seed=3, initial_samples=2, box_search="random",
                         random_candidates=500, local_candidates=100)
    opt.run(lambda x: -float(np.abs(x).sum()), 4)
    assert (600, 2) in shapes
    calls = []
    scalar = mlei.FunctionPrior(lambda x: calls.append(x.shape) or -float(np.abs(x).sum()), vectorized=False)
    np.testing.assert_allclose(scalar(np.ones((3, 2))), [-2, -2, -2])
    assert calls == [(2,)] * 3


def test_the_trace_is_a_data_frame_and_a_seed_repeats_it():
    priors = [mlei.ZeroPrior(), mlei.ConstantPrior(-2.0)]
    runs = []
    for _ in range(2):
        opt = mlei.Optimizer(BOUNDS, priors, seed=11, threads=2)
        runs.append(opt.run(arm_reward([3.0, 3.0]), 6))
    a, b = runs
    assert isinstance(a, pd.DataFrame) and len(a) == 6
    assert list(a.columns[:7]) == ["iteration", "x_0", "x_1", "x_2", "x_3", "x_4", "reward"]
    assert {"best_reward", "prior", "prior_name", "random", "log_likelihood_0", "log_likelihood_1"} <= set(a.columns)
    assert a["random"].tolist() == [True] * 3 + [False] * 3
    pd.testing.assert_frame_equal(a.drop(columns="seconds"), b.drop(columns="seconds"))
    assert (a["best_reward"].diff().dropna() >= 0).all()


def test_finite_candidates_and_the_repeat_rule():
    grid = np.linspace(0, 1, 11)[:, None]
    opt = mlei.Optimizer([(0, 1)], [lambda X: -(X[:, 0] - 0.3) ** 2], candidates=grid, initial_samples=0)
    seen = set()
    for _ in range(11):
        s = opt.ask()
        assert 0 <= s.candidate < 11 and not s.repeat
        assert s.candidate not in seen
        seen.add(s.candidate)
        np.testing.assert_array_equal(s.x, grid[s.candidate])
        opt.tell(s.x, -float((s.x[0] - 0.3) ** 2))
    assert opt.ask().repeat
    with pytest.raises(ValueError, match="candidates: expected points of 1 values"):
        mlei.Optimizer([(0, 1)], [mlei.ZeroPrior()], candidates=np.zeros((3, 2)))


def test_the_prior_combination_weighs_the_prior_the_rewards_follow():
    grid = np.linspace(0, 1, 6)[:, None]
    a = lambda X: np.sin(4 * X[:, 0])
    b = lambda X: np.cos(4 * X[:, 0])
    opt = mlei.Optimizer([(0, 1)], [a, b], candidates=grid, initial_samples=0, selection="combine",
                         fit_hyperparameters=False, reward_unit="absolute")
    np.testing.assert_allclose(opt.combination_weights, [0.5, 0.5, 0.0])
    for x in grid[::2]:
        opt.tell(x, float(np.sin(4 * x[0])))
    w = opt.combination_weights
    assert w[0] > 0.8 and abs(w[1]) < 0.2
    assert opt.ask().prior == 0
    assert mlei.Optimizer([(0, 1)], [a], candidates=grid).combination_weights.size == 0
    with pytest.raises(ValueError, match="needs a finite candidate set"):
        mlei.Optimizer([(0, 1)], [a, b], selection="combine")


def test_ask_releases_the_gil():
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
    opt = mlei.Optimizer(BOUNDS, [mlei.ZeroPrior()] * 4, seed=2, threads=1, box_search="random",
                         random_candidates=20000, local_candidates=20000)
    opt.run(arm_reward([3.0, 3.0]), 3)
    t = threading.Thread(target=count)
    t.start()
    try:
        before = ticks[0]
        opt.ask()  # fits 4 GPs and scores 4 x 40000 points in C++
        during = ticks[0] - before
    finally:
        stop.set()
        t.join()
    assert during > 1000  # a held GIL would have let the counter run only at the call's edges


def read_episodes(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_the_same_suggestions_as_the_command_line(cli, tmp_path):
    """`mlei arm --variants mlei` and the package with the same options, seeds and priors (the
    library's own arm priors, called from Python) make the same trials bit for bit."""
    cli("arm", "--variants", "mlei", "--replicates", 2, "--iterations", 4, "--threads", 1, "--out", tmp_path,
        "--quiet")
    rows = read_episodes(tmp_path / "episodes.csv")
    arm = mlei.arm.PlanarArm()
    targets = mlei.arm.paper_prior_targets(5)
    priors = [mlei.ZeroPrior()] + [mlei.FunctionPrior(lambda X, t=t: arm.reward(X, t), name=f"t{k}")
                                   for k, t in enumerate(targets)]
    for r in range(2):
        options = mlei.arm.bo_options("mlei")
        options.update(initial_samples=3, selection="mlei", threads=1, seed=mlei.derive_seed(1, [r]))
        trace = mlei.Optimizer(BOUNDS, priors, **options).run(arm_reward([3.0, 3.0]), 7)
        mine = [row for row in rows if int(row["replicate"]) == r]
        assert len(mine) == 7
        for e, row in enumerate(mine):
            q = np.array([float(row[f"q{j}"]) for j in range(5)])
            np.testing.assert_array_equal(trace.loc[e, [f"x_{j}" for j in range(5)]].to_numpy(dtype=float), q)


def test_told_predictions_are_the_priors_values_at_the_observation():
    # Two constant priors; prior 1 is told it predicted the reward exactly, prior 0 nothing (None).
    opt = mlei.Optimizer(BOUNDS, [0.0, 5.0], seed=1, initial_samples=1, fit_hyperparameters=False,
                         reward_unit="absolute")
    same = mlei.Optimizer(BOUNDS, [0.0, 5.0], seed=1, initial_samples=1, fit_hyperparameters=False,
                          reward_unit="absolute")
    x = opt.ask().x
    same.ask()
    opt.tell(x, 2.0, predictions=[None, 2.0])
    same.tell(x, 2.0)
    s, t = opt.ask(), same.ask()
    # Prior 1's residual is now 0 instead of -3: it is far likelier than without the prediction.
    assert s.log_likelihoods[1] > t.log_likelihoods[1] + 1
    assert s.log_likelihoods[0] == pytest.approx(t.log_likelihoods[0])
    for bad, message in [([1.0], "predictions for 2 priors"), ([1.0, "a"], "not a number or None"),
                         (3.0, "one number \\(or None\\) per prior"), ([1.0, float("inf")], "infinite")]:
        with pytest.raises(ValueError, match=message):
            opt.tell(s.x, 1.0, predictions=bad)
    assert opt.observations == 1


def test_the_gap_prior_learns_each_priors_gap_from_the_trials():
    # Over 200 cells of a line, one prior is the truth, one the truth with noise of 0.3 per cell.
    rng = np.random.default_rng(3)
    cells = (np.arange(200) + 0.5) / 200
    truth = np.sin(6 * cells)
    noisy = truth + 0.3 * rng.standard_normal(200)
    table = lambda values: (lambda X: np.interp(X[:, 0], cells, values))
    opt = mlei.Optimizer([(0, 1)], [table(truth), table(noisy)], candidates=cells[:, None], initial_samples=0,
                         reward_unit="absolute", fit_hyperparameters=False, initial_length_scale=0.5,
                         initial_signal_std=0.1, gap_stds=[0, 0.1, 0.2, 0.3, 0.5, 1], seed=2)
    for i in rng.choice(200, 20, replace=False):
        opt.tell(cells[i:i + 1], truth[i])
    s = opt.ask()
    assert s.gap_stds.shape == (2,)
    assert s.gap_stds[0] < 0.05 < 0.15 < s.gap_stds[1] < 0.5
    assert s.log_likelihoods[0] > s.log_likelihoods[1]
    opt.tell(s.x, float(np.interp(s.x[0], cells, truth)))
    trace = opt.trace
    assert {"gap_0", "gap_1"} <= set(trace.columns) and np.isnan(trace.gap_0.iloc[0])
    # Over the box (no candidates), the same learned gaps: the continuous search maximises the
    # mixture's EI.
    box = mlei.Optimizer([(0, 1)], [lambda X: np.sin(6 * X[:, 0]), lambda X: -np.sin(6 * X[:, 0])], initial_samples=1,
                         reward_unit="absolute", fit_hyperparameters=False, initial_length_scale=0.5,
                         initial_signal_std=0.1, gap_stds=[0, 0.1, 0.3, 1], seed=2)
    for x in rng.uniform(0, 1, 12):
        box.tell([x], float(np.sin(6 * x)))
    b = box.ask()
    assert b.gap_stds[0] < 0.05 and b.gap_stds[1] > 0.3 and b.prior == 0
    with pytest.raises(ValueError, match="gap values must be increasing"):
        mlei.Optimizer([(0, 1)], [0.0], candidates=cells[:, None], gap_stds=[0.5, 0.1])
    with pytest.raises(ValueError, match="weights for 2 values"):
        mlei.Optimizer([(0, 1)], [0.0], candidates=cells[:, None], gap_stds=[0, 0.5], gap_weights=[1])
