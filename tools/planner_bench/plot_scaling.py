#!/usr/bin/env python3
"""Scaling plot of NAMO-PLAN on building floors from planner_bench's JSON.

  build/host/bench/planner_bench --benchmark_filter=BM_Building \
      --benchmark_out=bench.json --benchmark_out_format=json
  /usr/bin/python3 tools/planner_bench/plot_scaling.py bench.json out.png

Left: median CPU time [ms] and memory [MiB] against floor area (10 movables);
right: the same against the number of movables (400 m^2). One point per
generated floor (median of 3 runs), the line through the medians over seeds.
Prints the table it plots. Needs python3-matplotlib (Debian).
"""
import json
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        data = json.load(f)
    rows = []
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median" or not b["name"].startswith("BM_BuildingSweep"):
            continue
        args = dict(kv.split(":") for kv in b["run_name"].split("/")[1:])
        rows.append({"area": int(args["area"]), "movables": int(args["movables"]), "seed": int(args["seed"]),
                     "ms": b["cpu_time"], "mib": b["memory_KiB"] / 1024.0, "solved": b["solved"],
                     "res": b["resolution_mm"]})
    return rows


def series(rows, key, fixed_key, fixed_value):
    sel = [r for r in rows if r[fixed_key] == fixed_value]
    xs = sorted({r[key] for r in sel})
    return xs, sel, [statistics.median([r["ms"] for r in sel if r[key] == x]) for x in xs], \
        [statistics.median([r["mib"] for r in sel if r[key] == x]) for x in xs]


def main():
    rows = load(sys.argv[1])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, fixed_key, fixed_value, label in (
            (axes[0], "area", "movables", 10, "floor area [m$^2$] (10 movables)"),
            (axes[1], "movables", "area", 400, "movables (400 m$^2$)")):
        xs, sel, ms, mib = series(rows, key, fixed_key, fixed_value)
        ax.plot([r[key] for r in sel], [r["ms"] for r in sel], "o", color="tab:blue", alpha=0.4)
        ax.plot(xs, ms, "-o", color="tab:blue", label="time (median)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(xs)
        ax.set_xticklabels([str(x) for x in xs])
        ax.set_xlabel(label)
        ax.set_ylabel("planning time [ms CPU]", color="tab:blue")
        ax.grid(True, which="both", alpha=0.3)
        ax2 = ax.twinx()
        ax2.plot(xs, mib, "-s", color="tab:red", label="memory")
        ax2.set_ylabel("planner memory [MiB]", color="tab:red")
        ax2.set_ylim(0, max(mib) * 1.3)
        print(f"{'area m2':>8} {'movables':>8} {'time ms':>9} {'memory MiB':>10}  (by {key})")
        for x, t, m in zip(xs, ms, mib):
            a = x if key == "area" else fixed_value
            n = x if key == "movables" else fixed_value
            print(f"{a:>8} {n:>8} {t:>9.1f} {m:>10.2f}")
    fig.suptitle("NAMO-PLAN on generated building floors (robot radius 0.3 m, 5 cm grid up to 400 m$^2$)")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
