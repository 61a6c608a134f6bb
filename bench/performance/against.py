#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The performance benchmark's meshes timed with this build and another, side by side.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/performance/against.py \
        OTHER_PYTHONPATH [ROUNDS]

OTHER_PYTHONPATH is another build's Python packages (its build/lib/python3/dist-packages,
say of the commit a change started from: `git worktree add ../before REV`, then build
it). For each mesh of run.py but the 2 m pipe (there for its memory), and one and two
threads, run.py's worker runs in a fresh process with each build in turn, ROUNDS
times (3), alternating so that the machine's drift falls on both; each worker times
the three filters (median of 5 passes). Prints the median over the rounds of each
build's time and of their ratio, this build over the other, round by round.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run  # noqa: E402  (the meshes and the worker)


def worker(pythonpath, path, threads, extra):
    """run.py's worker on `path` with the build at `pythonpath`: its filters' time."""
    env = dict(os.environ, PYTHONPATH=pythonpath)
    out = subprocess.run(
        [sys.executable, run.__file__, "--worker", path, str(threads)] + extra,
        check=True,
        capture_output=True,
        text=True,
        env=env,
    ).stdout
    return json.loads(out.strip().splitlines()[-1])["total"]


def main():
    other = os.path.abspath(sys.argv[1])
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    this = os.environ.get("PYTHONPATH", "")
    print("| mesh | threads | this build s | other build s | this / other |")
    print("|---|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as folder:
        for name, path, _ in run.make_meshes(folder):
            if name.startswith("diagonal pipe 2 m"):
                continue
            extra = ["15", "1"] if name.startswith("diagonal") else []
            for threads in (1, 2):
                ours, theirs, ratios = [], [], []
                for _ in range(rounds):
                    a = worker(this, path, threads, extra)
                    b = worker(other, path, threads, extra)
                    ours.append(a)
                    theirs.append(b)
                    ratios.append(a / b)
                print(
                    "| %s | %d | %.3f | %.3f | %.2f |"
                    % (
                        name,
                        threads,
                        statistics.median(ours),
                        statistics.median(theirs),
                        statistics.median(ratios),
                    ),
                    flush=True,
                )


if __name__ == "__main__":
    main()
