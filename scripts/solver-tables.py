#!/usr/bin/env python3
"""The speed-and-accuracy tables of docs/solver.md, from bench/solver_bench.

    scripts/solver-tables.py [build/release/bench/solver_bench] > tables.md

Runs the benchmark (5 repetitions, medians of CPU time) and prints, for the closed-form strand and
the default neon strand, a table per policy: CPU time per solve / relative error / steps taken,
for every integrator and step count; then the 10,000-strand re-solve. The load average at the
start and the end is printed with them, since the machine is shared.
"""
import json
import os
import subprocess
import sys

bench = sys.argv[1] if len(sys.argv) > 1 else "build/release/bench/solver_bench"
load0 = os.getloadavg()[0]
out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_repetitions=5",
                      "--benchmark_report_aggregates_only=true", "--benchmark_min_time=0.2"],
                     check=True, capture_output=True, text=True).stdout
load1 = os.getloadavg()[0]
rows = [b for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"]
integrators = ["euler", "midpoint", "rk4", "rk45", "exponential"]
steps = [16, 64, 256, 1024, 4096]


def fmt_time(us):
    return f"{us:.3g} µs" if us < 1000 else f"{us / 1000:.3g} ms"


def table(prefix, policy, error_key="error"):
    print(f"Policy `{policy}`: CPU time per strand solve / relative error / steps actually taken\n")
    print("| integrator | " + " | ".join(str(s) for s in steps) + " |")
    print("|---|" + "---|" * len(steps))
    pol = 0 if policy == "raw" else 1
    for i, name in enumerate(integrators):
        cells = []
        for s in steps:
            b = next(r for r in rows if r["run_name"] == f"{prefix}/{i}/{s}/{pol}")
            cells.append(f"{fmt_time(b['cpu_time'])} / {b[error_key]:.1e} / {int(b['substeps'])}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()


print(f"(load average {load0:.1f} at the start, {load1:.1f} at the end, on 2 cores)\n")
print("### Closed-form strand\n")
for p in ("raw", "default"):
    table("BM_SolveStrand", p)
print("### Default neon strand: error of Gamma(L)\n")
for p in ("raw", "default"):
    table("BM_SolveNeonStrand", p)
print("### Default neon strand: error of Q(L)\n")
for p in ("raw", "default"):
    table("BM_SolveNeonStrand", p, "power_error")
print("### Re-solving a 10,000-strand scene\n")
print("| threads | CPU time of the calling thread | wall time | per strand |")
print("|---|---|---|---|")
for r in rows:
    if r["run_name"].startswith("BM_ResolveScene"):
        threads = r["run_name"].split("/")[1]
        print(f"| {threads if threads != '0' else 'all (TBB default)'} | {r['cpu_time']:.3g} ms | "
              f"{r['real_time']:.3g} ms | {r['per_strand_us'] * 1e6:.3g} µs |")
