#!/usr/bin/python3
"""Throughput and overhead of `vertisim sweep`'s local executor (docs/performance.md).

    /usr/bin/python3 tests/bench/sweep_throughput.py [--cli build/bin/vertisim] [--runs 200]
                                                     [--repeat 3] [--scenario scenarios/monterey.yaml]

A sweep of the default scenario, one variant, `--runs` seeds, is run with --jobs 1 and --jobs 2
into fresh folders (best of --repeat). Reported, from the wall clock and sweep.sqlite:

  runs/s            runs per second of the whole sweep (expansion and database included)
  speed-up          jobs 2 over jobs 1
  executor overhead per run, jobs 1: (sweep wall - sum of the runs' process walls) / runs: what
                    the sweep process adds between runs (fork/exec, waiting, one SQLite commit)
  run process       mean wall of one run's process (fork to reap): process start, loading the
                    plugin libraries, the scenario and the run
  day in process    mean `simulation.wall_s` of the runs: the day's simulation alone

Prints a Markdown table on stdout.
"""

import argparse
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run_sweep(cli, file, output, jobs):
    shutil.rmtree(output, ignore_errors=True)
    start = time.perf_counter()
    done = subprocess.run([cli, "--log-level", "warn", "sweep", file, "--jobs", str(jobs),
                           "--set", "output=" + output], capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit("sweep failed:\n" + done.stdout + done.stderr)
    db = sqlite3.connect(os.path.join(output, "sweep.sqlite"))
    runs, process = db.execute("SELECT count(*), sum(wall_s) FROM runs WHERE status='ok'").fetchone()
    day = db.execute("SELECT avg(value) FROM metrics WHERE metric='simulation.wall_s'").fetchone()[0]
    db.close()
    return {"wall": wall, "runs": runs, "process": process, "day": day}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "vertisim"))
    parser.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "monterey.yaml"))
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    work = tempfile.mkdtemp(prefix="vertisim-sweep-bench-")
    try:
        file = os.path.join(work, "bench.yaml")
        with open(file, "w") as f:
            f.write("name: bench\nscenario: %s\nvariants: {default: {}}\nreplications: %d\n"
                    % (os.path.abspath(args.scenario), args.runs))
        best = {}
        for jobs in (1, 2):
            results = [run_sweep(args.cli, file, os.path.join(work, "out%d" % jobs), jobs)
                       for _ in range(args.repeat)]
            best[jobs] = min(results, key=lambda r: r["wall"])
        one, two = best[1], best[2]
        n = one["runs"]
        print("| measure | jobs 1 | jobs 2 |")
        print("|---|---:|---:|")
        print("| runs/s | %.1f | %.1f |" % (n / one["wall"], n / two["wall"]))
        print("| speed-up | 1.00 | %.2f |" % (one["wall"] / two["wall"]))
        print("| sweep wall (%d runs) | %.2f s | %.2f s |" % (n, one["wall"], two["wall"]))
        print("| executor overhead per run | %.2f ms | |"
              % (1000 * (one["wall"] - one["process"]) / n))
        print("| run process (fork to reap), mean | %.1f ms | %.1f ms |"
              % (1000 * one["process"] / n, 1000 * two["process"] / n))
        print("| day in process (simulation.wall_s), mean | %.1f ms | %.1f ms |"
              % (1000 * one["day"], 1000 * two["day"]))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
