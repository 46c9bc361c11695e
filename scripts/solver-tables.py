#!/usr/bin/env python3
"""The speed-and-accuracy tables of docs/solver.md, from bench/solver_bench.

    scripts/solver-tables.py [build/release/bench/solver_bench] > tables.md

Runs the benchmark (5 repetitions, medians of CPU time) and prints, for the closed-form strand and
the default neon strand, a table per policy: CPU time per solve / relative error / steps taken,
for every integrator and step count; then the 10,000-strand re-solve. The load average at the
start and the end is printed with them, since the machine is shared.

scripts/report.py imports run_bench and solve_row for its error-against-cost plot.
"""
import json
import os
import subprocess
import sys

INTEGRATORS = ["euler", "midpoint", "rk4", "rk45", "exponential"]
STEPS = [16, 64, 256, 1024, 4096]
POLICIES = ["raw", "default"]  # the benchmarks' third argument: 0 raw, 1 default


def run_bench(bench, repetitions=5, min_time=0.2, benchmark_filter=None):
    """The medians of solver_bench's rows, with the load average at the start and the end."""
    args = [bench, "--benchmark_format=json", f"--benchmark_repetitions={repetitions}",
            "--benchmark_report_aggregates_only=true", f"--benchmark_min_time={min_time}"]
    if benchmark_filter:
        args.append(f"--benchmark_filter={benchmark_filter}")
    load0 = os.getloadavg()[0]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    load1 = os.getloadavg()[0]
    benchmarks = json.loads(out)["benchmarks"]
    aggregate = "median" if repetitions > 1 else None
    rows = [b for b in benchmarks if b.get("aggregate_name") == aggregate or
            (aggregate is None and b.get("run_type", "iteration") == "iteration")]
    return rows, load0, load1


def solve_row(rows, prefix, integrator, steps, policy):
    """The row of BM_SolveStrand / BM_SolveNeonStrand for an integrator name, steps and policy name."""
    name = f"{prefix}/{INTEGRATORS.index(integrator)}/{steps}/{POLICIES.index(policy)}"
    return next(r for r in rows if r["run_name"] == name)


def fmt_time(us):
    return f"{us:.3g} µs" if us < 1000 else f"{us / 1000:.3g} ms"


def table(rows, prefix, policy, error_key="error"):
    print(f"Policy `{policy}`: CPU time per strand solve / relative error / steps actually taken\n")
    print("| integrator | " + " | ".join(str(s) for s in STEPS) + " |")
    print("|---|" + "---|" * len(STEPS))
    for name in INTEGRATORS:
        cells = []
        for s in STEPS:
            b = solve_row(rows, prefix, name, s, policy)
            cells.append(f"{fmt_time(b['cpu_time'])} / {b[error_key]:.1e} / {int(b['substeps'])}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print()


def main():
    bench = sys.argv[1] if len(sys.argv) > 1 else "build/release/bench/solver_bench"
    rows, load0, load1 = run_bench(bench)
    print(f"(load average {load0:.1f} at the start, {load1:.1f} at the end, on 2 cores)\n")
    print("### Closed-form strand\n")
    for p in ("raw", "default"):
        table(rows, "BM_SolveStrand", p)
    print("### Default neon strand: error of Gamma(L)\n")
    for p in ("raw", "default"):
        table(rows, "BM_SolveNeonStrand", p)
    print("### Default neon strand: error of Q(L)\n")
    for p in ("raw", "default"):
        table(rows, "BM_SolveNeonStrand", p, "power_error")
    print("### Re-solving a 10,000-strand scene\n")
    print("| threads | CPU time of the calling thread | wall time | per strand |")
    print("|---|---|---|---|")
    for r in rows:
        if r["run_name"].startswith("BM_ResolveScene"):
            threads = r["run_name"].split("/")[1]
            print(f"| {threads if threads != '0' else 'all (TBB default)'} | {r['cpu_time']:.3g} ms | "
                  f"{r['real_time']:.3g} ms | {r['per_strand_us'] * 1e6:.3g} µs |")


if __name__ == "__main__":
    main()
