"""What happens inside Optimizer.ask() when a Python prior fails or the user presses Ctrl-C: the
exception comes back as it was, from any thread and any search, and the optimiser is as before the
call; Ctrl-C stops a long ask within a fraction of a second; a vectorised prior is called with
batches in the box search; a NaN from a prior is refused everywhere, naming the prior and the point."""
import concurrent.futures
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import mlei

BOX = [(0.0, 1.0)] * 3


def bowl(x):
    return -float(((np.asarray(x) - 0.3) ** 2).sum())


class Flaky:
    """A vectorised prior that raises on its n-th call while armed (counting every call, whatever
    its size; the calls a tell makes are not counted)."""

    def __init__(self, fail_at=0):
        self.calls, self.fail_at, self.armed = 0, fail_at, True
        self.__name__ = "flaky"

    def __call__(self, X):
        if self.armed:
            self.calls += 1
            if self.calls == self.fail_at:
                raise KeyError(f"simulator lost on call {self.calls}")
        return -((X - 0.6) ** 2).sum(axis=1)


def told(options, prior=None, n=4):
    """An optimiser over BOX with n random trials told; its priors: a zero prior and `prior`."""
    opt = mlei.Optimizer(BOX, [mlei.ZeroPrior(), prior if prior is not None else Flaky()], seed=5,
                         initial_samples=n, **options)
    for _ in range(n):
        x = opt.ask().x
        opt.tell(x, bowl(x))
    return opt


SEARCHES = {
    "direct-bobyqa, 1 thread": (dict(threads=1), [1, 10, 200, 1500]),
    "direct-bobyqa, 2 threads": (dict(threads=2), [1, 10, 200, 1500]),
    # one call per ask: the candidates in one batch
    "random candidates": (dict(box_search="random", random_candidates=300, local_candidates=50, threads=2), [1, 3]),
}
CASES = [(search, fail_at) for search, (_, calls) in SEARCHES.items() for fail_at in calls]


@pytest.mark.parametrize("search,fail_at", CASES)
def test_a_prior_exception_comes_back_as_it_was_and_nothing_changes(search, fail_at):
    options = SEARCHES[search][0]
    prior = Flaky()
    opt = told(options, prior)
    prior.calls, prior.fail_at = 0, fail_at
    for _ in range(20):  # asks until the failing call comes
        before = [opt.model(p).log_params.copy() for p in range(2)]
        calls = prior.calls
        try:
            s = opt.ask()
        except KeyError as e:
            assert str(e) == f"'simulator lost on call {fail_at}'"  # the very exception
            break
        prior.armed = False
        opt.tell(s.x, bowl(s.x))
        prior.armed = True
    else:
        pytest.fail(f"{prior.calls} calls in 20 asks: call {fail_at} never came ({search})")
    assert calls < fail_at <= prior.calls
    # As before the failed call: the models' fitted hyper-parameters were not kept, and the next
    # ask is the one an optimiser that never failed makes.
    for p in range(2):
        np.testing.assert_array_equal(opt.model(p).log_params, before[p])
    prior.fail_at = 0
    twin = told(options)
    while twin.observations < opt.observations:
        s = twin.ask()
        twin.tell(s.x, bowl(s.x))
    np.testing.assert_array_equal(opt.ask().x, twin.ask().x)


def test_an_exception_raised_in_a_worker_thread_or_an_asking_thread_comes_back():
    if (os.cpu_count() or 1) < 2:
        pytest.skip("one CPU: the library runs no worker thread")
    main = threading.main_thread()
    asking, worker_called = threading.Event(), threading.Event()

    def prior(X):  # raises where a library worker thread calls it
        if threading.current_thread() is not main:
            worker_called.set()
            raise LookupError("raised off the main thread")
        if asking.is_set():
            worker_called.wait(10)  # the main thread's search waits until a worker has taken another
        return -((X - 0.6) ** 2).sum(axis=1)
    opt = mlei.Optimizer(BOX, [prior, prior, prior], seed=2, initial_samples=3, threads=3)
    for x in np.random.default_rng(0).random((3, 3)):
        opt.tell(x, bowl(x))
    asking.set()
    with pytest.raises(LookupError, match="raised off the main thread"):
        opt.ask()  # three searches on up to three threads: two of them off the main thread
    # ask() called from a thread of the user's own: the exception comes back there.
    flaky = Flaky(5)
    opt = told({"threads": 2}, flaky)
    flaky.calls = 0
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        with pytest.raises(KeyError, match="call 5"):
            pool.submit(opt.ask).result()


def test_a_prior_exception_on_a_candidate_set_or_a_tell_comes_back_too():
    grid = np.random.default_rng(1).random((50, 3))
    with pytest.raises(KeyError, match="call 1"):
        mlei.Optimizer(BOX, [Flaky(1)], candidates=grid)
    opt = mlei.Optimizer(BOX, [Flaky(1)], seed=1)
    with pytest.raises(KeyError, match="call 1"):
        opt.tell(np.full(3, 0.5), -1.0)
    assert opt.observations == 0


def test_a_vectorised_prior_gets_arrays_in_the_box_search():
    shapes = []

    def prior(X):
        shapes.append(X.shape)
        return -((X - 0.6) ** 2).sum(axis=1)
    opt = mlei.Optimizer(BOX, [prior], seed=5, initial_samples=3)
    opt.run(bowl, 3 + 5)  # 5 asks of the box search (DIRECT-L, then BOBYQA from 6 starts)
    points = sum(n for n, _ in shapes)
    singles = sum(1 for n, _ in shapes if n == 1)
    print(f"5 asks: {len(shapes)} calls for {points} points, {singles} of them of shape (1, 3)")
    assert all(d == 3 for _, d in shapes)
    assert len(shapes) < points / 4  # one point per call before
    assert singles < len(shapes) / 2
    assert max(n for n, _ in shapes) >= 6  # a DIRECT iteration, or the 6 local searches' next points


def test_a_nan_from_a_prior_is_refused_everywhere_naming_the_prior_and_the_point():
    def holey(X):
        v = -((X - 0.6) ** 2).sum(axis=1)
        v[X[:, 0] > 0.7] = np.nan  # a hole in a corner the search will visit
        return v
    def three_told(**options):  # three trials away from the hole, then the box search
        opt = mlei.Optimizer(BOX, [mlei.ZeroPrior(), holey], seed=5, initial_samples=3, **options)
        for x in ([0.1, 0.2, 0.3], [0.4, 0.1, 0.2], [0.3, 0.5, 0.1]):
            opt.tell(x, bowl(x))
        return opt
    opt = three_told()
    with pytest.raises(ValueError, match=r"'holey' gave nan at x = \(0\.833333333, 0\.5, 0\.5\) in the box search"):
        opt.ask()  # DIRECT's first division already samples x_0 = 5/6
    assert opt.observations == 3
    with pytest.raises(ValueError, match=r"prior 'holey' gave nan at x = \(0\.9, 0\.5, 0\.5\) at the told point"):
        opt.tell([0.9, 0.5, 0.5], -1.0)
    with pytest.raises(ValueError, match=r"prior 'holey' gave nan at x = \(0\.[7-9].* in the box search"):
        three_told(box_search="random", random_candidates=200).ask()
    with pytest.raises(ValueError, match=r"prior 'holey' gave nan at x = \(0\.8, 0\.1, 0\.1\): a prior's value"):
        mlei.FunctionPrior(holey, name="holey")(np.array([[0.1, 0.1, 0.1], [0.8, 0.1, 0.1]]))  # called from Python
    grid = np.array([[0.1, 0.2, 0.3], [0.8, 0.1, 0.1]])
    with pytest.raises(ValueError, match=r"prior 'holey' gave nan at x = \(0\.8, 0\.1, 0\.1\) on the candidate set"):
        mlei.Optimizer(BOX, [holey], candidates=grid)
    holey = mlei.FunctionPrior(lambda x: float("nan") if x[0] > 0.7 else 0.0, name="scalar", vectorized=False)
    with pytest.raises(ValueError, match=r"prior 'scalar' gave nan at x = \(0\.[7-9]"):
        three_told().ask()


# Ctrl-C: a child process runs a long ask and reports; the test sends SIGINT and times the stop.
# Each child makes Ctrl-C raise KeyboardInterrupt itself: a process started from a shell's
# background job (e.g. `scripts/test.sh &`) inherits SIGINT ignored, and Python then installs no
# handler of its own.
CHILD = textwrap.dedent("""
    import signal, sys, time, numpy as np, mlei
    signal.signal(signal.SIGINT, signal.default_int_handler)
    kind, threads = sys.argv[1], int(sys.argv[2])
    rng = np.random.default_rng(3)
    # 400 observations: with a C++ prior, the fit (RPROP's 300 iterations) takes seconds; with a
    # Python prior, no fit, and the search (DIRECT with 100 000 evaluations per prior) does.
    if kind == "python":
        prior = lambda X: -((X - 0.6) ** 2).sum(axis=1)
        options = dict(fit_hyperparameters=False, global_evaluations=100000)
    else:
        prior = mlei.ConstantPrior(-0.1)
        options = {}
    if kind == "gp":  # GaussianProcess.fit alone, on 400 points
        gp = mlei.GaussianProcess(4)
        X = rng.random((400, 4))
        gp.add(X, -((X - 0.3) ** 2).sum(axis=1))
        before = gp.log_params.copy()
        print("asking", flush=True)
        start = time.monotonic()
        try:
            gp.fit()
            print("finished", time.monotonic() - start, flush=True)
        except KeyboardInterrupt:
            print("interrupted", time.monotonic() - start, 300, np.array_equal(gp.log_params, before), flush=True)
        sys.exit(0)
    opt = mlei.Optimizer([(0, 1)] * 4, [prior, mlei.ZeroPrior()], seed=1, threads=threads, **options)
    for x in rng.random((400, 4)):
        opt.tell(x, -float(((x - 0.3) ** 2).sum()))
    before = [opt.model(p).log_params.copy() for p in range(2)]
    print("asking", flush=True)
    start = time.monotonic()
    try:
        opt.ask()
        print("finished", time.monotonic() - start, flush=True)
    except KeyboardInterrupt:
        stopped = time.monotonic()
        same = all(np.array_equal(opt.model(p).log_params, before[p]) for p in range(2))
        print("interrupted", stopped - start, opt.observations, same, flush=True)
""")


@pytest.mark.parametrize("kind,threads", [("python", 1), ("python", 2), ("cxx", 1), ("cxx", 2), ("gp", 1)])
def test_ctrl_c_stops_a_long_ask_at_once_and_leaves_the_optimiser_as_it_was(kind, threads, tmp_path):
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    p = subprocess.Popen([sys.executable, str(script), kind, str(threads)], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    try:
        assert p.stdout.readline().strip() == "asking"
        time.sleep(0.5)  # well inside the ask (its fit, or its search with a Python prior)
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        line = p.stdout.readline().split()
        latency = time.monotonic() - sent
        p.wait(timeout=60)
    finally:
        p.kill()
    assert line[0] == "interrupted", f"{kind} prior, {threads} threads: the ask ran on: {line}"
    assert line[2] == ("300" if kind == "gp" else "400") and line[3] == "True"  # nothing told, the models as before
    # Stopping rather than finishing is the behaviour; how soon is measured, not asserted (a loaded
    # machine may take long): 0.004-0.07 s on the 2-core test machine.
    print(f"Ctrl-C, {kind} prior, {threads} threads: stopped {latency:.3f} s after SIGINT")


SLOW_HANDLER = textwrap.dedent("""
    import signal, sys, time, numpy as np, mlei
    signal.signal(signal.SIGINT, signal.default_int_handler)
    def prior(X):
        try:
            time.sleep(0.02)  # Python code: on the main thread, this is where SIGINT is handled
        except KeyboardInterrupt:
            time.sleep(0.2)  # the KeyboardInterrupt reaches the C++ loop after the workers' stop
            raise
        return -((X - 0.6) ** 2).sum(axis=1)
    opt = mlei.Optimizer([(0, 1)] * 2, [prior, prior], seed=1, threads=2, fit_hyperparameters=False,
                         global_evaluations=20000)
    for x in np.random.default_rng(3).random((20, 2)):
        opt.tell(x, -float(((x - 0.3) ** 2).sum()))
    print("asking", flush=True)
    try:
        opt.ask()
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("interrupted", opt.observations, flush=True)
""")


def test_ctrl_c_inside_a_python_prior_on_the_main_thread_wins_over_the_workers_stop(tmp_path):
    # The race CI hit with two threads: Python raises KeyboardInterrupt inside the prior that the
    # main thread runs while the worker sees the stop flag and throws first. The parallel loop
    # used to let the worker's exception out; the KeyboardInterrupt was lost, the ask started
    # over and finished. Here the handler's delay makes that order certain.
    script = tmp_path / "child.py"
    script.write_text(SLOW_HANDLER)
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    try:
        assert p.stdout.readline().strip() == "asking"
        time.sleep(0.3)
        p.send_signal(signal.SIGINT)
        line = p.stdout.readline().split()
        p.wait(timeout=120)
    finally:
        p.kill()
    assert line == ["interrupted", "20"]
