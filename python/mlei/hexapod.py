"""mlei.hexapod: episodes of the simulated 18-DOF hexapod (the paper's second experiment).

    r = mlei.hexapod.simulate(params, env="easy_stairs", damage="remove:1", ctrl=54)
    r["reward"], r["orientation"], r["duty_cycle"], r["alive"]

Every call releases the GIL: a concurrent.futures.ThreadPoolExecutor runs episodes in parallel,
and simulate_batch runs an (n, p) array of parameters on the library's own threads. The results are
those of the C++ library (and `mlei hexapod run`) for the same inputs, bit for bit.
"""
from __future__ import annotations

import json
import os

from . import _mlei

_core = _mlei.hexapod


def simulate(params, env: str = "flat", damage: str = "none", ctrl: int | str = 54, duration: float = 10.0,
             reality: str | os.PathLike = "simulator", trajectory: bool = False) -> dict:
    """One episode: `params` (36 or 54 values in [0, 1], see ctrl) run open loop for `duration` s in the
    1 m corridor on terrain `env` ("flat", "easy_stairs", "medium_stairs", "hard_stairs") with `damage`
    ("none", "remove:1", "shorten:3", "remove:0,shorten:4", ...) and the physics `reality`: a preset
    ("simulator", or "default": a robot the maps were not built on), "random:SEED" (every factor drawn
    around the simulator, a carefully built robot) or the path of a JSON file of factors, as
    `mlei hexapod run --reality` (docs/hexapod-experiments.md); a bad one raises ValueError naming the
    key and its allowed range.

    Returns a dict: reward (m along +x; -1 if the robot turned over), orientation and duty_cycle (the
    two 6-D descriptors), alive, end (why it stopped), time, distance, and with trajectory=True the
    torso's trajectory (a dict of arrays t, x, y, z, roll, pitch, yaw, contact)."""
    return _core.simulate(params, env, damage, str(ctrl), duration, str(reality), trajectory)


def simulate_batch(params, env: str = "flat", damage: str = "none", ctrl: int | str = 54, duration: float = 10.0,
                   reality: str | os.PathLike = "simulator", threads: int = 0) -> dict:
    """simulate() for every row of an (n, p) array, on `threads` threads (0: all cores). Returns a dict of
    arrays: reward (n,), orientation (n, 6), duty_cycle (n, 6), alive (n,), end (list), time, distance.
    Ctrl-C stops it between groups of episodes."""
    return _core.simulate_batch(params, env, damage, str(ctrl), duration, str(reality), threads)


def reality_factors(spec: str | os.PathLike) -> dict:
    """The factors of a reality spec (a preset, "random:SEED" or a JSON file) as a dict, every factor in
    full: dt, servo_kp, servo_force_limit, speed_limit, friction, torso_mass_scale, leg_mass_scale,
    joint_offset (18 values, rad) and leg_strength (6). Written with json.dump, it is a reality file
    that gives the same episodes."""
    return json.loads(_core.reality_json(str(spec)))


def describe_reality(spec: str | os.PathLike) -> str:
    """One line naming every factor of the reality that differs from the map simulator."""
    return _core.describe_reality(str(spec))


def parameter_count(ctrl: int | str = 54) -> int:
    """36 or 54."""
    return _core.parameter_count(str(ctrl))


environments = _core.environments
realities = _core.realities  # the presets' names

__all__ = ["describe_reality", "environments", "parameter_count", "realities", "reality_factors", "simulate",
           "simulate_batch"]
