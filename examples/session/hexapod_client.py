#!/usr/bin/env python3
"""A robot client of `mlei session`, with Python's standard library only (docs/session.md).

It adapts the simulated hexapod, damaged, with maps built beforehand: each trial asks the session
for a gait, runs it (here with `mlei hexapod run`; on a robot, your own code), and tells the
distance walked. The session keeps its state in DIR: kill this script (or the session, or the
machine) at any point and run the same command again, and it continues where it stopped.

usage: hexapod_client.py --dir DIR --maps MAP [MAP ...] [--damage remove:1] [--trials 10]
                         [--mlei PATH] [--kill-after K]

--kill-after K kills the session with SIGKILL after K tells and exits with code 3 (a crash, to
try the resumption); the next run resumes.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
from pathlib import Path


class Session:
    """`mlei session` as a child process: one JSON request per line, one response per line."""

    def __init__(self, mlei, directory, maps):
        resume = (Path(directory) / "session.json").exists()
        args = [mlei, "session", "--dir", str(directory)] + (["--resume"] if resume else ["--maps", *maps])
        self.process = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
        self.resumed = resume

    def call(self, **request):
        self.process.stdin.write(json.dumps(request) + "\n")
        self.process.stdin.flush()
        line = self.process.stdout.readline()
        if not line:
            raise RuntimeError(f"mlei session ended (exit code {self.process.wait()})")
        response = json.loads(line)
        if not response["ok"]:
            raise RuntimeError(f"mlei session: {response['error']}")
        return response

    def close(self):
        self.process.stdin.close()
        self.process.wait()


def run_gait(mlei, genome, damage):
    """The robot: one 10 s episode of the simulator; returns the distance walked."""
    out = subprocess.run([mlei, "hexapod", "run", "--damage", damage, "--params", " ".join(map(repr, genome))],
                         check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        if line.startswith("reward:"):
            return float(line.split()[1])
    raise RuntimeError("mlei hexapod run printed no reward:\n" + out)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--dir", required=True, help="the session's folder")
    parser.add_argument("--maps", nargs="+", default=[], help="map files (priors); not needed to resume")
    parser.add_argument("--damage", default="remove:1", help="the robot's damage (mlei hexapod run --damage)")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--mlei", default="mlei", help="the mlei executable")
    parser.add_argument("--kill-after", type=int, default=-1, help="simulate a crash after this many tells")
    args = parser.parse_args(argv)

    session = Session(args.mlei, args.dir, args.maps)
    told = session.call(op="status")["trials"]
    if session.resumed:
        print(f"resumed {args.dir} after {told} trials")
    while told < args.trials:
        trial = session.call(op="ask")  # the same trial again if it was pending when we stopped
        distance = run_gait(args.mlei, trial["genome"], args.damage)
        session.call(op="tell", id=trial["id"], reward=distance)
        told = trial["id"]
        print(f"trial {told:2d}: map {trial['prior']}, cell {trial['cell']}, {distance:.3f} m")
        if told == args.kill_after:
            os.kill(session.process.pid, signal.SIGKILL)
            return 3
    best = session.call(op="best")
    print(f"best: trial {best['id']}, {best['reward']:.3f} m (map {best['prior']}, cell {best['cell']})")
    session.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
