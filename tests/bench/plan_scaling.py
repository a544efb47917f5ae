#!/usr/bin/env python3
"""The fleet planner's scaling table: `vertisim plan` on shipped scenarios over a grid of SoC
levels and step lengths, one solve each, with a time limit; prints a Markdown table (time,
status, fleet and bound, rows and columns) from each solve's plan_summary.json.

    tests/bench/plan_scaling.py build/bin/vertisim scenarios/monterey.yaml \\
        scenarios/bay-area-3.yaml scenarios/bay-area-5.yaml --levels 8 16 32 --steps 5 10 15 \\
        --time-limit 120

Solves run one after another (each is single-threaded); the table is what docs/performance.md
records. Standard library only.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
import time


def solve(vertisim, scenario, levels, step, limit, out, extra):
    cmd = [vertisim, "plan", scenario, "--levels", str(levels), "--step", str(step),
           "--set", f"plugins.planner.params.time_limit={limit} s", "-o", str(out)] + extra
    t0 = time.monotonic()
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - t0
    summary = out / "plan_summary.json"
    if not summary.exists():
        return {"status": f"exit {run.returncode}", "wall": wall, "output": run.stdout}
    s = json.loads(summary.read_text())
    s["wall"] = wall
    return s


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("vertisim")
    p.add_argument("scenarios", nargs="+")
    p.add_argument("--levels", type=int, nargs="+", default=[8, 16, 32])
    p.add_argument("--steps", type=float, nargs="+", default=[5, 10, 15], help="minutes")
    p.add_argument("--time-limit", type=float, default=120.0, help="seconds per solve")
    p.add_argument("--set", action="append", default=[], help="passed on to vertisim plan")
    p.add_argument("--plugin-path", help="passed on to vertisim")
    a = p.parse_args()
    extra = [x for s in a.set for x in ("--set", s)]
    if a.plugin_path:
        extra += ["--plugin-path", a.plugin_path]
    print("| scenario | V | step | K | rows | columns (integer) | status | fleet | bound | wall s |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: |")
    with tempfile.TemporaryDirectory(prefix="plan-scaling-") as tmp:
        for scenario in a.scenarios:
            name = pathlib.Path(scenario).stem
            inputs = subprocess.run([a.vertisim, "plan-inputs", scenario] + extra,
                                    stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
            vertiports = json.loads(inputs.stdout)["vertiports"] if inputs.returncode == 0 else "–"
            for step in a.steps:
                for levels in a.levels:
                    out = pathlib.Path(tmp) / f"{name}-{step:g}-{levels}"
                    s = solve(a.vertisim, scenario, levels, step, a.time_limit, out, extra)
                    fleet = s.get("fleet_size") or "–"
                    bound = s.get("best_bound")
                    bound = f"{bound:.4f}" if isinstance(bound, (int, float)) else "–"
                    rows = s.get("rows", "–")
                    cols = f"{s.get('columns', '–')} ({s.get('integer_columns', '–')})"
                    print(f"| {name} | {vertiports} | {step:g} min | {levels} | {rows} | {cols} | "
                          f"{s['status']} | {fleet} | {bound} | {s['wall']:.1f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
