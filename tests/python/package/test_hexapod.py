"""mlei.hexapod: the same episodes as `mlei hexapod run`, the same in batches and threads, the GIL
released, errors for bad parameters."""
import json
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import mlei

pytestmark = pytest.mark.skipif(not mlei.has_hexapod, reason="built without the hexapod")

TRIPOD = np.array([1.0, 0.0, 0.5, 0.25, 0.25, 0.5, 1.0, 0.5, 0.5, 0.25, 0.75, 0.5] * 3)  # 36 values


def gaits(n, size, seed=1):
    return np.random.default_rng(seed).uniform(size=(n, size))


@pytest.mark.parametrize("env,damage,ctrl", [("flat", "none", 36), ("easy_stairs", "remove:1", 54)])
def test_the_same_episode_as_the_command_line(cli, env, damage, ctrl):
    params = TRIPOD if ctrl == 36 else gaits(1, 54)[0]
    r = mlei.hexapod.simulate(params, env=env, damage=damage, ctrl=ctrl, duration=3.0)
    out = cli("hexapod", "run", "--params", " ".join(repr(float(v)) for v in params), "--env", env, "--damage",
              damage, "--ctrl", ctrl, "--duration", 3)
    lines = dict(line.split(": ", 1) for line in out.splitlines())
    assert lines["reward"] == f"{r['reward']:.6g}"
    assert lines["alive"] == ("true" if r["alive"] else "false")
    assert lines["end"].startswith(r["end"])
    assert [float(v) for v in lines["orientation"].split()] == pytest.approx(r["orientation"], abs=1e-6)
    assert [float(v) for v in lines["duty_cycle"].split()] == pytest.approx(r["duty_cycle"], abs=1e-6)


def test_batches_and_threads_give_the_same_bits():
    P = gaits(6, 54, seed=2)
    batch = mlei.hexapod.simulate_batch(P, duration=2.0, threads=2)
    with ThreadPoolExecutor(max_workers=3) as pool:
        singles = list(pool.map(lambda p: mlei.hexapod.simulate(p, duration=2.0), P))
    np.testing.assert_array_equal(batch["reward"], [s["reward"] for s in singles])
    np.testing.assert_array_equal(batch["orientation"], [s["orientation"] for s in singles])
    assert batch["end"] == [s["end"] for s in singles]


def test_simulate_releases_the_gil():
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
    t = threading.Thread(target=count)
    t.start()
    try:
        before = ticks[0]
        mlei.hexapod.simulate(np.zeros(54), duration=600.0)  # standing still: one call of about 1 s
        during = ticks[0] - before
    finally:
        stop.set()
        t.join()
    assert during > 1000


def test_trajectory_and_bad_input():
    r = mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=1.0, trajectory=True)
    assert set(r["trajectory"]) == {"t", "x", "y", "z", "roll", "pitch", "yaw", "contact"}
    assert r["trajectory"]["contact"].shape[1] == 6
    with pytest.raises(ValueError, match="36"):
        mlei.hexapod.simulate(TRIPOD[:30], ctrl=36)
    with pytest.raises(ValueError):
        mlei.hexapod.simulate(np.full(54, 2.0))
    with pytest.raises(ValueError, match="moon"):
        mlei.hexapod.simulate(TRIPOD, ctrl=36, env="moon")
    with pytest.raises(ValueError, match="remove:9"):
        mlei.hexapod.simulate(TRIPOD, ctrl=36, damage="remove:9")
    assert mlei.hexapod.parameter_count(36) == 36 and "hard_stairs" in mlei.hexapod.environments()


def test_ctrl_c_stops_a_batch():
    import os
    import signal
    import time
    # Ctrl-C raises KeyboardInterrupt even where this process inherited SIGINT ignored (started
    # from a shell's background job).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            mlei.hexapod.simulate_batch(np.zeros((2000, 54)), duration=60.0, threads=1)  # about 4 min uninterrupted
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert time.monotonic() - start < 60


def test_a_random_reality_is_seeded_and_the_same_as_the_command_line(cli):
    r = mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=2.0, reality="random:3")
    again = mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=2.0, reality="random:3")
    assert r["reward"] == again["reward"]
    assert r["reward"] != mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=2.0)["reward"]
    assert r["reward"] != mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=2.0, reality="random:4")["reward"]
    out = cli("hexapod", "run", "--params", " ".join(repr(float(v)) for v in TRIPOD), "--ctrl", 36, "--duration", 2,
              "--reality", "random:3")
    lines = dict(line.split(": ", 1) for line in out.splitlines())
    assert lines["reality"] == "random:3"
    assert lines["physics"] == mlei.hexapod.describe_reality("random:3")
    assert lines["reward"] == f"{r['reward']:.6g}"
    batch = mlei.hexapod.simulate_batch(np.stack([TRIPOD, TRIPOD]), ctrl=36, duration=2.0, reality="random:3")
    np.testing.assert_array_equal(batch["reward"], [r["reward"]] * 2)


def test_a_reality_file_and_its_factors(tmp_path):
    factors = mlei.hexapod.reality_factors("random:3")
    assert factors["dt"] == 0.002 and len(factors["joint_offset"]) == 18 and len(factors["leg_strength"]) == 6
    assert all(abs(v) <= 0.05 for v in factors["joint_offset"])
    path = tmp_path / "robot.json"
    path.write_text(json.dumps(factors))
    # The factors written back are the same reality, to the bit.
    expected = mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=1.0, reality="random:3")["reward"]
    assert mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=1.0, reality=path)["reward"] == expected
    # The cache knows the file by its factors: edited, it is another reality.
    factors["leg_strength"] = 0.5
    path.write_text(json.dumps(factors))
    assert mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=1.0, reality=str(path))["reward"] != expected
    path.write_text(json.dumps({"servo_kp": 500}))
    with pytest.raises(ValueError, match=r"servo_kp 500 is outside its allowed range \[1, 100\]"):
        mlei.hexapod.simulate(TRIPOD, ctrl=36, duration=1.0, reality=path)
    with pytest.raises(ValueError, match="SEED must be an unsigned integer"):
        mlei.hexapod.simulate(TRIPOD, ctrl=36, reality="random:-3")
    with pytest.raises(ValueError, match="unknown key"):
        path.write_text('{"stiffness": 3}')
        mlei.hexapod.reality_factors(path)
    assert mlei.hexapod.describe_reality("simulator") == "the map simulator"
    assert mlei.hexapod.realities() == ["simulator", "default"]
