#!/usr/bin/python3
"""docs/performance.md and its plots (docs/images/perf-*.png), measured in one run.

    nice -n 10 /usr/bin/python3 scripts/report.py [--build build/release] [--quick] [--out docs]

Debian's python3 (python3-matplotlib, python3-numpy; scripts/install-deps.sh). Everything on the
page comes from this run of the repo's own binaries: bench/solver_bench (integrators x steps, and
the accuracy target), `glow render --json` (render, denoise and stage times; the EXRs are read back
with the glow Python module's read_exr) and `glow solve --json` (the extreme sweep). Scenes it makes
(meshes of given face counts, the sweep's one-strand presets) go to a temporary folder, never into
the repo. --quick measures a small version of every section (a minute or two) to try it out; it
writes the same files, so write it elsewhere (--out /tmp/perf) or do not commit it.
"""
import argparse
import csv
import datetime
import importlib.util
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def load_solver_tables():
    spec = importlib.util.spec_from_file_location("solver_tables", ROOT / "scripts" / "solver-tables.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


solver_tables = load_solver_tables()


# ---------------------------------------------------------------------------------------------
# Helpers


def pareto_front(points):
    """Indices of the points (cost, error) no other point beats in both, by increasing cost.

    >>> pareto_front([(1, 5), (2, 1), (3, 3), (4, 0.5), (2, 6)])
    [0, 1, 3]
    """
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def fit_exponent(x, y):
    """Least-squares slope of log y against log x: the growth exponent (y ~ x^slope)."""
    return float(np.polyfit(np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), 1)[0])


def median(values):
    return float(np.median(np.asarray(values, float)))


def fmt_s(seconds):
    if seconds < 1e-3:
        return f"{seconds * 1e6:.3g} µs"
    if seconds < 1.0:
        return f"{seconds * 1e3:.3g} ms"
    return f"{seconds:.3g} s"


class Glow:
    """The glow executable and the Python module that reads its EXRs back."""

    def __init__(self, build, scratch):
        self.exe = str(build / "glow")
        self.scratch = scratch
        sys.path.insert(0, str(build / "python"))
        import glow  # noqa: E402  (the module of this build)
        self.module = glow

    def run(self, args):
        out = subprocess.run([self.exe, *args, "--json"], capture_output=True, text=True)
        if out.returncode != 0:
            raise RuntimeError(f"glow {' '.join(args)}: {out.stderr.strip()}")
        return json.loads(out.stdout)

    def render(self, preset, out_name, sets=(), extra=()):
        args = ["render", str(preset), "-o", str(self.scratch / out_name), *extra]
        for s in sets:
            args += ["--set", s]
        return self.run(args)

    def read(self, out_name):
        return self.module.read_exr(str(self.scratch / out_name))


def relative_rmse(image, reference):
    """RMSE over every pixel and channel, relative to the reference's mean."""
    return float(np.sqrt(np.mean((image.astype(np.float64) - reference) ** 2)) / np.mean(reference))


def save(fig, images, name):
    path = images / f"perf-{name}.png"
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return f"images/{path.name}"


HEADLINES = []  # one line per section for the top of the page, from its own figures

MARKERS = {"euler": "o", "midpoint": "s", "rk4": "^", "rk45": "D", "exponential": "v"}
COLOURS = {"euler": "tab:red", "midpoint": "tab:orange", "rk4": "tab:green", "rk45": "tab:purple",
           "exponential": "tab:blue"}


# ---------------------------------------------------------------------------------------------
# 1. Integrators x steps: error of the emitted power against cost (bench/solver_bench.cpp)


def integrators_section(cfg, images):
    reps, min_time = (1, 0.01) if cfg.quick else (3, 0.1)
    rows, load0, load1 = solver_tables.run_bench(str(cfg.build / "bench" / "solver_bench"), reps, min_time,
                                                 "BM_SolveNeonStrand")
    floor = 1e-16  # errors below double rounding are drawn at the floor
    points = []  # (cpu seconds, error, integrator, steps, policy, steps taken)
    for policy in solver_tables.POLICIES:
        for name in solver_tables.INTEGRATORS:
            for steps in solver_tables.STEPS:
                r = solver_tables.solve_row(rows, "BM_SolveNeonStrand", name, steps, policy)
                points.append((r["cpu_time"] * 1e-6, max(r["power_error"], floor), name, steps, policy,
                               int(r["substeps"])))
    targets = []
    for r in rows:
        if r["run_name"].startswith("BM_SolveNeonStrandToAccuracy/"):
            exponent = int(r["run_name"].split("/")[1])
            targets.append((r["cpu_time"] * 1e-6, max(r["power_error"], floor), 10.0 ** -exponent,
                            int(r["steps"]), int(r["substeps"]), r.get("label", "")))

    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharex=True, sharey=True)
    fronts = {}
    for ax, policy in zip(axes, solver_tables.POLICIES):
        mine = [p for p in points if p[4] == policy]
        for name in solver_tables.INTEGRATORS:
            pts = [p for p in mine if p[2] == name]
            ax.plot([p[0] * 1e6 for p in pts], [p[1] for p in pts], marker=MARKERS[name], color=COLOURS[name],
                    linestyle=":", linewidth=0.8, label=name)
            for p in pts:
                ax.annotate(str(p[3]), (p[0] * 1e6, p[1]), textcoords="offset points", xytext=(4, 3), fontsize=6,
                            color=COLOURS[name])
        front = [mine[i] for i in pareto_front([(p[0], p[1]) for p in mine])]
        fronts[policy] = front
        ax.step([p[0] * 1e6 for p in front], [p[1] for p in front], where="post", color="black", linewidth=1.2,
                alpha=0.6, label="Pareto front")
        ax.scatter([p[0] * 1e6 for p in front], [p[1] for p in front], s=90, facecolors="none", edgecolors="black",
                   linewidths=1.2)
        if policy == "default" and targets:
            ax.scatter([t[0] * 1e6 for t in targets], [t[1] for t in targets], marker="*", s=160, color="gold",
                       edgecolors="black", zorder=5, label="solver.accuracy target (its own choice)")
            for t in targets:
                ax.annotate(f"target {t[2]:.0e}", (t[0] * 1e6, t[1]), textcoords="offset points", xytext=(6, -10),
                            fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"policy {policy}" + (" (exactly the steps asked)" if policy == "raw" else
                                            " (error-controlled sub-steps)"))
        ax.set_xlabel("CPU time per strand solve [µs] (median)")
        ax.grid(True, which="major", alpha=0.3)
    axes[0].set_ylabel("relative error of the emitted power Q(L)")
    handles, labels = axes[1].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=7, fontsize=8, bbox_to_anchor=(0.5, -0.04))
    fig.suptitle("Default neon strand (L = 0.2 m, Townsend alpha, kappa = 1): every integrator at 16..4096 table "
                 "steps\n(numbers: table steps; errors below 1e-16 drawn at 1e-16)", fontsize=10)
    png = save(fig, images, "integrators")

    md = ["## Integrators x steps: error against cost", "",
          f"`bench/solver_bench --benchmark_filter=BM_SolveNeonStrand --benchmark_repetitions={reps} "
          f"--benchmark_min_time={min_time}` (medians of CPU time; load {load0:.1f} at its start, {load1:.1f} at "
          "its end). The strand is solver_bench's default neon strand; the error is that of the emitted power "
          "Q(L) against the exponential integrator at 2^16 raw steps (docs/solver.md \"Speed and accuracy\", "
          "whose tables come from the same benchmark through scripts/solver-tables.py). The stars are the "
          "same strand solved with `solver.accuracy` set (`BM_SolveNeonStrandToAccuracy`): the solver's own "
          "choice of integrator and table.", "", f"![Error against cost of every integrator]({png})", "",
          "The Pareto front (no other choice both cheaper and more accurate):", "",
          "| policy | integrator | table steps | steps taken | CPU time | error of Q(L) |", "|---|---|---|---|---|---|"]
    for policy in solver_tables.POLICIES:
        for p in fronts[policy]:
            md.append(f"| {policy} | {p[2]} | {p[3]} | {p[5]} | {fmt_s(p[0])} | {p[1]:.1e} |")
    if targets:
        md += ["", "With an accuracy target instead (the solver's choice, engine/discharge/accurate_solve.h). Its "
               "target also holds for the visible current and the width between the table's nodes, and it "
               "estimates its own error, where the fixed choices here are judged on Q(L) alone against the "
               "reference (the test AccuracyTarget.CostsAtMostTwiceTheCheapestFixedChoiceThatMeetsIt judges both "
               "alike, in coefficient evaluations):", "",
               "| solver.accuracy | error of Q(L) | met | CPU time | table steps | steps taken | cheapest fixed choice that meets it | its time | ratio | choice |",
               "|---|---|---|---|---|---|---|---|---|---|"]
        for t in targets:
            meeting = [p for p in points if p[1] <= t[2]]
            cheapest = min(meeting, key=lambda p: p[0]) if meeting else None
            cheap = (f"{cheapest[2]} {cheapest[3]} {cheapest[4]} | {fmt_s(cheapest[0])} | {t[0] / cheapest[0]:.1f}x"
                     if cheapest else "none | | ")
            md.append(f"| {t[2]:.0e} | {t[1]:.1e} | {'yes' if t[1] <= t[2] else 'no'} | {fmt_s(t[0])} | {t[3]} | "
                      f"{t[4]} | {cheap} | {t[5]} |")
    md.append("")
    within = [p for p in points if p[1] <= 1e-3]
    best = min(within, key=lambda p: p[0])
    euler = min((p for p in within if p[2] == "euler"), key=lambda p: p[0], default=None)
    target = next((t for t in targets if t[2] == 1e-3), None)
    HEADLINES.append(
        f"Integrators: the cheapest solve of the neon strand with Q(L) within 1e-3 is {best[2]} at {best[3]} steps "
        f"({best[4]}), {fmt_s(best[0])}; "
        + (f"Euler's cheapest is {euler[3]} steps ({euler[4]}), {fmt_s(euler[0])}, {euler[0] / best[0]:.0f}x as long"
           if euler else "Euler meets it at none of the step counts")
        + (f"; `solver.accuracy` 1e-3 takes {fmt_s(target[0])} ({target[0] / best[0]:.1f}x the cheapest) and "
           f"reaches {target[1]:.1e}." if target else "."))
    return md


# ---------------------------------------------------------------------------------------------
# 2. Cached against point-wise evaluation in a render


def render_modes_section(cfg, glow, images):
    width, height, spp = (96, 54, 2) if cfg.quick else (240, 135, 8)
    reps = 1 if cfg.quick else 5
    step_counts = [16] if cfg.quick else [16, 256]
    preset = ROOT / "resources" / "default.json"
    res = ["--resolution", f"{width}x{height}", "--spp", str(spp)]

    configs = []
    for steps in step_counts:
        for mode in ("cached", "pointwise"):
            for integrator in ("euler", "rk4"):
                configs.append((integrator, mode, "raw", steps))
    for integrator in ("euler", "rk4"):
        configs.append((integrator, "cached", "default", 16))
    # Every configuration once per round, the rounds one after another, so that a change of the
    # machine's load falls on all of them alike (the ratios are what the section reports).
    runs = [("reference", [], None), ("reference-seed", [], 8)]  # the preset as saved, and another seed
    for c in configs:
        integrator, mode, policy, steps = c
        runs.append(("-".join(map(str, c)), [f"/discharge/solver/integrator={integrator}",
                                             f"/discharge/solver/mode={mode}", f"/discharge/solver/policy={policy}",
                                             f"/discharge/solver/steps={steps}"], None))
    times = {tag: [] for tag, _, _ in runs}
    for _ in range(reps):
        for tag, sets, seed in runs:
            j = glow.render(preset, f"modes-{tag}.exr", sets, res + (["--seed", str(seed)] if seed else []))
            times[tag].append((j["render_seconds"], j["stage_seconds"]["discharge"], j["solver"]["flags"]))

    def measured(tag):
        buffers = glow.read(f"modes-{tag}.exr")
        return {"render": median([t[0] for t in times[tag]]), "solve": median([t[1] for t in times[tag]]),
                "image": buffers["beauty"], "emission": buffers["emission"], "flags": times[tag][0][2]}

    reference = measured("reference")
    other_seed = measured("reference-seed")
    noise = relative_rmse(other_seed["image"], reference["image"])
    emission_noise = relative_rmse(other_seed["emission"], reference["emission"])
    results = {}
    for c in configs:
        r = measured("-".join(map(str, c)))
        r["difference"] = relative_rmse(r["image"], reference["image"])
        r["emission_difference"] = relative_rmse(r["emission"], reference["emission"])
        r["brightness"] = float(np.mean(r["image"]) / np.mean(reference["image"]))
        results[c] = r

    labels = [f"{i} {m}\n{p}, {s} steps" for (i, m, p, s) in configs]
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(13, 5))
    x = np.arange(len(configs))
    render = [results[c]["render"] for c in configs]
    solve = [results[c]["solve"] for c in configs]
    colours = [COLOURS[c[0]] for c in configs]
    a0.bar(x - 0.2, render, width=0.4, color=colours, label="render (path tracing)")
    a0.bar(x + 0.2, solve, width=0.4, color=colours, alpha=0.35, hatch="//", edgecolor="grey",
           label="solve (discharge stage)")
    a0.axhline(reference["render"], color="tab:blue", linestyle="--", linewidth=1,
               label="render time of the preset as saved (exponential, cached)")
    a0.set_xticks(x, labels, fontsize=7, rotation=45, ha="right")
    a0.set_yscale("log")
    a0.set_ylabel("wall time [s] (median)")
    a0.set_title(f"default scene, {width}x{height}, {spp} spp, 2 threads")
    a0.legend(fontsize=8)
    a1.bar(x, [max(results[c]["emission_difference"], 1e-9) for c in configs], color=colours)
    for xi, c in zip(x, configs):
        a1.annotate(f"mean {results[c]['brightness']:.3f}x", (xi, max(results[c]["emission_difference"], 1e-9)),
                    textcoords="offset points", xytext=(0, 3), ha="center", fontsize=7)
    a1.axhline(emission_noise, color="black", linestyle="--", linewidth=1,
               label="for scale: the preset's own sampling noise (another seed)")
    a1.set_xticks(x, labels, fontsize=7, rotation=45, ha="right")
    a1.set_yscale("log")
    a1.set_ylabel("relative RMSE of the Emit pass (same seed)")
    a1.set_title("image difference against the preset as saved\n(numbers: mean brightness over the preset's)",
                 fontsize=10)
    a1.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    png = save(fig, images, "render-modes")

    md = ["## Cached against point-wise evaluation in a render", "",
          f"`glow render resources/default.json --resolution {width}x{height} --spp {spp} --set "
          "/discharge/solver/mode=MODE --set /discharge/solver/integrator=I --set /discharge/solver/policy=P --set "
          f"/discharge/solver/steps=N --json`, {reps} rounds of every configuration in turn (medians). Render time is `render_seconds` "
          "(path tracing), solve time the `discharge` stage of `stage_seconds`. The image difference is the RMSE "
          "of the Emit pass (the glow the camera sees directly) over every pixel and channel against the preset as "
          "saved (exponential integrator, 16 steps, default policy, cached) at the same seed, relative to its "
          "mean: camera rays take the same samples whatever the solver, so this is the solver's difference, "
          "not noise (the preset with another seed differs by the noise line). The whole image's RMSE (Combined, "
          "same seed) is in the table too; its light paths choose strands by their power, so it mixes noise into "
          "a solver change. Mean brightness: the Combined image's mean over the preset's.", "",
          f"![Render time and image difference, cached and point-wise]({png})", "",
          "| integrator | mode | policy | steps | render | solve | Emit RMSE | Combined RMSE | mean brightness | solver flags |",
          "|---|---|---|---|---|---|---|---|---|---|",
          f"| exponential | cached | default | 16 | {fmt_s(reference['render'])} | {fmt_s(reference['solve'])} | "
          f"(reference; another seed: {emission_noise:.2e}) | (another seed: {noise:.2e}) | 1 | {reference['flags']} |"]
    for c in configs:
        r = results[c]
        md.append(f"| {c[0]} | {c[1]} | {c[2]} | {c[3]} | {fmt_s(r['render'])} | {fmt_s(r['solve'])} | "
                  f"{r['emission_difference']:.2e} | {r['difference']:.2e} | {r['brightness']:.3f} | {r['flags']} |")
    md += ["", "RK4 over Euler, render time:", "", "| steps | point-wise | cached | point-wise over cached (Euler, RK4) |",
           "|---|---|---|---|"]
    ratios = {}
    for steps in step_counts:
        pw = results[("rk4", "pointwise", "raw", steps)]["render"] / results[("euler", "pointwise", "raw", steps)]["render"]
        ca = results[("rk4", "cached", "raw", steps)]["render"] / results[("euler", "cached", "raw", steps)]["render"]
        pe = results[("euler", "pointwise", "raw", steps)]["render"] / results[("euler", "cached", "raw", steps)]["render"]
        pr = results[("rk4", "pointwise", "raw", steps)]["render"] / results[("rk4", "cached", "raw", steps)]["render"]
        ratios[steps] = (pw, ca)
        md.append(f"| {steps} | {pw:.2f} | {ca:.2f} | {pe:.1f}x, {pr:.1f}x |")
    reproduced = all(r[0] > 3.0 for r in ratios.values())
    md += ["", "The supplement (Fig. 3) reports RK4 point-wise taking more than three times as long as Euler "
           f"point-wise. Here RK4 point-wise takes {', '.join(f'{r[0]:.2f}x' for r in ratios.values())} Euler's "
           f"render time (at {', '.join(map(str, ratios))} steps): "
           + ("reproduced." if reproduced else
              "not reproduced. Glow's fixed-step explicit methods sample the coefficients at all five step nodes "
              "of engine/discharge/step_quadrature.h and take the exponential integrator's result on them as the "
              "step's error estimate, under the raw policy too (docs/solver.md \"Integrators\"), so a Euler "
              "step costs about what an RK4 step costs; the paper's Euler evaluates the coefficients once per "
              "step.")
           + f" Cached, RK4 renders in {', '.join(f'{r[1]:.2f}x' for r in ratios.values())} Euler's time: the "
           "lookups interpolate the table whatever the integrator, and the integrator's cost moves into the "
           "solve, once per edit (the solve column).", ""]
    paper = results[("euler", "pointwise", "raw", step_counts[0])]
    HEADLINES.append(
        f"Cached against point-wise: RK4 point-wise renders in {', '.join(f'{r[0]:.2f}x' for r in ratios.values())} "
        f"Euler point-wise's time at {', '.join(map(str, ratios))} steps (the supplement: more than 3x), cached in "
        f"{', '.join(f'{r[1]:.2f}x' for r in ratios.values())}; raw Euler at {step_counts[0]} steps renders the "
        f"default scene at {paper['brightness']:.2f} of its brightness.")
    return md


# ---------------------------------------------------------------------------------------------
# 3. Samples per pixel against error and time, raw and denoised


def spp_section(cfg, glow, images):
    width, height = (96, 54) if cfg.quick else (256, 144)
    spps = [1, 2, 4, 8] if cfg.quick else [1, 2, 4, 8, 16, 32, 64]
    ref_spp = 64 if cfg.quick else 1024
    preset = ROOT / "resources" / "default.json"
    res = ["--resolution", f"{width}x{height}"]
    ref_json = glow.render(preset, "spp-reference.exr", extra=res + ["--spp", str(ref_spp), "--seed", "1000"])
    reference = glow.read("spp-reference.exr")["beauty"].astype(np.float64)
    rows = []
    for n in spps:
        j = glow.render(preset, f"spp-{n}.exr", extra=res + ["--spp", str(n), "--denoise"])
        buffers = glow.read(f"spp-{n}.exr")
        rows.append({"spp": n, "raw": relative_rmse(buffers["beauty"], reference),
                     "denoised": relative_rmse(buffers["denoised"], reference), "render": j["render_seconds"],
                     "denoise": j["denoise_seconds"]})
    slope_raw = fit_exponent([r["spp"] for r in rows], [r["raw"] for r in rows])
    slope_den = fit_exponent([r["spp"] for r in rows], [r["denoised"] for r in rows])

    fig, (a0, a1) = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    s = np.array([r["spp"] for r in rows], float)
    raw = np.array([r["raw"] for r in rows])
    den = np.array([r["denoised"] for r in rows])
    a0.plot(s, raw, "o-", color="tab:red", label=f"raw (fitted slope {slope_raw:.2f})")
    a0.plot(s, den, "s-", color="tab:blue", label=f"denoised, builtin (fitted slope {slope_den:.2f})")
    a0.plot(s, raw[0] * s ** -0.5, ":", color="grey", label="slope -1/2 (Monte Carlo)")
    a0.set_xscale("log", base=2)
    a0.set_yscale("log")
    a0.set_xlabel("samples per pixel")
    a0.set_ylabel(f"relative RMSE against {ref_spp} spp (another seed)")
    a0.legend(fontsize=8)
    a0.grid(True, which="both", alpha=0.3)
    t_raw = np.array([r["render"] for r in rows])
    t_den = t_raw + np.array([r["denoise"] for r in rows])
    a1.plot(t_raw, raw, "o-", color="tab:red", label="raw: render time")
    a1.plot(t_den, den, "s-", color="tab:blue", label="denoised: render + denoise time")
    for r, tr, td in zip(rows, t_raw, t_den):
        a1.annotate(f"{r['spp']}", (tr, r["raw"]), textcoords="offset points", xytext=(4, 3), fontsize=7)
        a1.annotate(f"{r['spp']}", (td, r["denoised"]), textcoords="offset points", xytext=(4, 3), fontsize=7)
    a1.set_xscale("log")
    a1.set_xlabel("wall time [s] (numbers: spp)")
    # The RMSE spans about a decade: label the 1-2-3-5 ticks, not only the powers of ten.
    label = matplotlib.ticker.FuncFormatter(
        lambda v, _: f"{v:g}" if v > 0 and round(v / 10 ** math.floor(math.log10(v))) in (1, 2, 3, 5) else "")
    for axis in (a0.yaxis,):
        axis.set_major_formatter(label)
        axis.set_minor_formatter(label)
    a1.legend(fontsize=8)
    a1.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"default scene at {width}x{height}, 2 threads", fontsize=10)
    png = save(fig, images, "spp")

    md = ["## Samples per pixel against error and time", "",
          f"`glow render resources/default.json --resolution {width}x{height} --spp N --denoise --json` for N in "
          f"{', '.join(map(str, spps))} (one render gives both: the raw image is the EXR's Noisy Image, the "
          f"denoised one Combined), against `--spp {ref_spp} --seed 1000` (its own noise is 1/{ref_spp} of a "
          "1-spp image's variance, so it adds a few percent to the RMSE at the highest N). Relative RMSE over "
          "every pixel and channel, relative to the reference's mean. Times: `render_seconds` and "
          f"`denoise_seconds` (the reference took {fmt_s(ref_json['render_seconds'])}).", "",
          f"![RMSE against samples per pixel and time]({png})", "",
          "| spp | raw RMSE | denoised RMSE | render | denoise |", "|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['spp']} | {r['raw']:.3e} | {r['denoised']:.3e} | {fmt_s(r['render'])} | {fmt_s(r['denoise'])} |")
    md += ["", f"Least-squares slope of log RMSE against log spp: raw {slope_raw:.3f} (Monte Carlo: -1/2), "
           f"denoised {slope_den:.3f}.", ""]
    mid = rows[len(rows) // 2]
    HEADLINES.append(
        f"Samples per pixel: raw RMSE falls as spp^{slope_raw:.2f} (Monte Carlo: -1/2); at {mid['spp']} spp the "
        f"builtin denoiser takes it from {mid['raw']:.2f} to {mid['denoised']:.2f} (relative to the mean) in "
        f"{fmt_s(mid['denoise'])} on top of a {fmt_s(mid['render'])} render.")
    return md


# ---------------------------------------------------------------------------------------------
# 4. Scaling with strands and mesh faces


def write_torus_obj(path, faces):
    """A rippled torus with about `faces` triangles (its curvature varies, so it has sharp vertices)."""
    quads = max(faces // 2, 12)
    nv = max(3, int(round(math.sqrt(quads / 3.0))))
    nu = max(4, int(round(quads / nv)))
    u = np.linspace(0.0, 2 * np.pi, nu, endpoint=False)
    v = np.linspace(0.0, 2 * np.pi, nv, endpoint=False)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    r = 0.3 + 0.04 * np.sin(7 * uu) * np.sin(5 * vv)
    xyz = np.stack([(1 + r * np.cos(vv)) * np.cos(uu), r * np.sin(vv) + 0.6, (1 + r * np.cos(vv)) * np.sin(uu)], -1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * nv + j + 1
    b = ((i + 1) % nu) * nv + j + 1
    c = ((i + 1) % nu) * nv + (j + 1) % nv + 1
    d = i * nv + (j + 1) % nv + 1
    tris = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    with open(path, "w") as f:
        np.savetxt(f, xyz.reshape(-1, 3), fmt="v %.6f %.6f %.6f")
        np.savetxt(f, tris, fmt="f %d %d %d")
    return len(tris)


STAGES = {"discharge": "solve (discharge)", "strands": "strands (sharpness, roots, curves)",
          "glow_light": "glow light (bounds, power sampling)", "surfaces": "surfaces (Embree BVH)",
          "meshes": "reading the mesh (OBJ)", "all": "all stages"}


STAGE_COLOURS = {"discharge": "tab:red", "strands": "tab:orange", "glow_light": "tab:purple",
                 "surfaces": "tab:green", "meshes": "tab:blue", "all": "black"}


def scaling_section(cfg, glow, images, scratch):
    reps = 1 if cfg.quick else 3
    strand_counts = [100, 1000, 10000] if cfg.quick else [100, 300, 1000, 3000, 10000, 30000, 100000]
    face_counts = [1000, 10000, 100000] if cfg.quick else [1000, 3000, 10000, 30000, 100000, 300000, 1000000]
    fit_from = {"strands": 1000, "faces": 10000}
    preset = ROOT / "resources" / "default.json"
    tiny = ["--resolution", "16x16", "--spp", "1"]

    def stages(p, sets):
        runs = [glow.render(p, "scaling.exr", sets, tiny) for _ in range(reps)]
        out = {k: median([r["stage_seconds"][k] for r in runs]) for k in runs[0]["stage_seconds"]}
        out["count"] = runs[0]["strands"]
        return out

    by_strands = []
    for n in strand_counts:  # the default scene's three meshes with strands, in its proportions 4:3:3
        a, b = n * 4 // 10, n * 3 // 10
        by_strands.append((n, stages(preset, [f"/meshes/1/strands/count={a}", f"/meshes/2/strands/count={b}",
                                              f"/meshes/3/strands/count={n - a - b}"])))
    scene = json.loads(preset.read_text())
    by_faces = []
    for f in face_counts:
        obj = scratch / f"torus-{f}.obj"
        made = write_torus_obj(obj, f)
        mesh = {"name": "torus", "source": {"file": str(obj)}, "material": {"type": "conductor", "metal": "copper"},
                "strands": {"count": 1000, "threshold": 1.0, "length": 0.1, "seed": 1}}
        scene["meshes"] = [mesh]
        scene.pop("strands", None)
        p = scratch / f"torus-{f}.json"
        p.write_text(json.dumps(scene))
        by_faces.append((made, stages(p, [])))

    def panel(ax, data, keys, xlabel, fit_min):
        fits = {}
        for k in keys:
            xs = [x for x, s in data]
            ys = [max(s[k], 1e-7) for x, s in data]
            sel = [(x, y) for x, y in zip(xs, ys) if x >= fit_min]
            fits[k] = fit_exponent(*zip(*sel))
            ax.plot(xs, ys, "o-", color=STAGE_COLOURS[k], label=f"{STAGES[k]}: ∝ x^{fits[k]:.2f}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("wall time [s] (median)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, title=f"exponents fitted from x >= {fit_min:g}", title_fontsize=7)
        return fits

    fig, (a0, a1) = plt.subplots(1, 2, figsize=(12, 5))
    strand_keys = ["discharge", "strands", "glow_light", "all"]
    face_keys = ["meshes", "strands", "surfaces", "discharge", "all"]
    fs = panel(a0, by_strands, strand_keys, "strands in the scene", fit_from["strands"])
    a0.set_title("default scene, strand counts scaled (solve + render preparation)", fontsize=9)
    ff = panel(a1, by_faces, face_keys, "mesh triangles (rippled torus OBJ, 1000 strands)", fit_from["faces"])
    a1.set_title("one mesh of growing face count", fontsize=9)
    fig.tight_layout()
    png = save(fig, images, "scaling")

    md = ["## Scaling with strands and mesh faces", "",
          f"`glow render PRESET --resolution 16x16 --spp 1 --json`, {reps} times each (medians of the "
          "`stage_seconds` it reports: the stages the editor and `glow render` build before the first sample). "
          "Strands: resources/default.json with its three meshes' `strands.count` scaled together (`--set "
          "/meshes/1/strands/count=...`; plus its hand-drawn neon column). Faces: a rippled torus written as OBJ "
          "into a temporary folder, 1000 strands on it. The growth exponent is the least-squares slope of log "
          "time against log size over the points at or above the size named in the legend (below it fixed "
          "costs dominate).", "", f"![Stage times against strands and faces]({png})", "",
          "| stage | exponent in strands | exponent in faces |", "|---|---|---|"]
    for k in ["discharge", "strands", "glow_light", "surfaces", "meshes", "all"]:
        cells = [f"{fits[k]:.2f}" if k in fits else "" for fits in (fs, ff)]
        md.append(f"| {STAGES[k]} | {cells[0]} | {cells[1]} |")
    md += ["", "| strands | solve | strand generation | glow light | all stages |", "|---|---|---|---|---|"]
    for n, s in by_strands:
        md.append(f"| {s['count']} | {fmt_s(s['discharge'])} | {fmt_s(s['strands'])} | {fmt_s(s['glow_light'])} | "
                  f"{fmt_s(s['all'])} |")
    md += ["", "| triangles | strands | reading | strand generation | surfaces | solve | all stages |",
           "|---|---|---|---|---|---|---|"]
    for f, s in by_faces:
        md.append(f"| {f} | {s['count']} | {fmt_s(s['meshes'])} | {fmt_s(s['strands'])} | {fmt_s(s['surfaces'])} | "
                  f"{fmt_s(s['discharge'])} | {fmt_s(s['all'])} |")
    md.append("")
    HEADLINES.append(
        f"Scaling: the solve grows as strands^{fs['discharge']:.2f} and all stages as strands^{fs['all']:.2f} "
        f"({by_strands[-1][1]['count']} strands: {fmt_s(by_strands[-1][1]['all'])}); with faces all stages grow "
        f"as faces^{ff['all']:.2f} ({by_faces[-1][0]} triangles: {fmt_s(by_faces[-1][1]['all'])}).")
    return md


# ---------------------------------------------------------------------------------------------
# 5. The extreme sweep (tests/discharge/stability_sweep_test.cpp) through glow solve


SWEPT = {"alpha0": "alpha0", "eta": "eta", "recombination": "beta P / v0", "diffusion": "D"}
LENGTH_STEPS = [(1e-6, 1), (1e-3, 40), (1.0, 3), (1e3, 1000), (1e3, 1)]  # as the test pairs them


def sweep_strand(swept, value, length, steps):
    """StabilitySweep's sweptStrand as a hand-drawn strand: a straight tip-field strand, kappa 0.5,
    about 5 e-folds of growth unless alpha0 is swept, one coefficient swept."""
    d = {"ionization": "direct", "alpha0": 5.0 / length, "kappa": 0.5, "eta": 0.0, "drift_speed": 1e5,
         "beta": 1e-10, "ion_density": 0.0, "diffusion": 1e-2, "field": "tip", "falloff_length": 0.25 * length,
         "root_current": 1.0, "root_width": 1e-2 * length, "solver": {"steps": steps}}
    if swept == "alpha0":
        d["alpha0"] = value
    elif swept == "eta":
        d["eta"] = value
    elif swept == "recombination":
        d["ion_density"] = value * d["drift_speed"] / d["beta"]
    else:
        d["diffusion"] = value
    points = [[length * k / 3.0, 0.0, 0.0] for k in range(4)]
    return {"points": points, "discharge": d}


def read_solve_csv(path):
    """Per strand: Q(L), whether every value is finite and non-negative, its flags and estimate."""
    out = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            i = int(row["strand"])
            values = [float(row[k]) for k in ("gamma", "w", "power", "cumulative_power", "active_radius")]
            sane = all(math.isfinite(v) and v >= 0.0 for v in values)
            s = out.setdefault(i, {"sane": True})
            s["sane"] = s["sane"] and sane
            s["Q"] = float(row["cumulative_power"])
            s["substeps"] = int(row["substeps"])
            s["estimate"] = float(row["estimated_error"])
            for flag in ("clamped", "saturated", "unstable", "step_limit", "inaccurate"):
                s[flag] = row[flag] == "1"
    return out


def sweep_section(cfg, glow, scratch):
    values = [0.0] + [10.0 ** e for e in range(-6, 8)]
    cases, skipped = [], 0
    for swept in SWEPT:
        for value in values:
            if swept == "diffusion" and value > 1e6:  # outside the preset's range of diffusion
                skipped += len(LENGTH_STEPS)
                continue
            for length, steps in LENGTH_STEPS:
                cases.append((swept, value, length, steps))
    if cfg.quick:
        cases = cases[::7]

    def preset(name, step_of):
        strands = [sweep_strand(sw, v, L, step_of(n)) for sw, v, L, n in cases]
        p = scratch / f"{name}.json"
        p.write_text(json.dumps({"format": "glow-preset", "version": 1, "discharge": {"ionization": "direct"},
                                 "strands": strands}))
        return p

    swept_preset = preset("sweep", lambda n: n)
    # The test's reference: the exponential integrator on a refinement of the same nodes.
    reference_preset = preset("sweep-reference", lambda n: n * max(1, 4096 // n))

    def solve(p, name, args):
        start = time.monotonic()
        j = glow.run(["solve", str(p), "-o", str(scratch / f"{name}.csv"), *args])
        return read_solve_csv(scratch / f"{name}.csv"), time.monotonic() - start, j

    reference, _, _ = solve(reference_preset, "reference", ["--integrator", "exponential", "--policy", "default"])
    runs = [(f"{i}, {p}", ["--integrator", i, "--policy", p]) for i in solver_tables.INTEGRATORS for p in ("raw", "default")]
    runs.append(("solver.accuracy 1e-3 (its own choice)", ["--accuracy", "1e-3"]))
    md = ["## The extreme sweep", "",
          "The strands of tests/discharge/stability_sweep_test.cpp (`StabilitySweep.*`) as hand-drawn strands of "
          f"one preset ({len(cases)} strands): alpha0, eta, beta P / v0 and D each at 0 and 1e-6 .. 1e7, each on "
          "straight tip-field strands of length and table steps (1e-6 m, 1), (1e-3 m, 40), (1 m, 3), (1e3 m, "
          "1000), (1e3 m, 1) (the test's four 10^5-step cases are left out); kappa 0.5, about 5 e-folds of growth where alpha0 is not swept"
          + (f"; D = 1e7 is outside the preset's range of `diffusion` (at most 1e6), so its {skipped} strands "
             "are left out" if skipped else "") + ". Each row is one `glow solve sweep.json --integrator I "
          "--policy P -o sweep.csv --json` (the last `--accuracy 1e-3`); the reference is the exponential "
          "integrator on a table 4096/steps times finer (the test's), default policy. Q error: |Q(L) - Q_ref| / "
          "Q_ref over the strands no flag (unstable, clamped, step-limit, inaccurate) warns about; within 1%: "
          "how many of those meet 1%.", "",
          "| run | strands | finite and non-negative | unstable | clamped | saturated | step-limit | inaccurate | "
          "unflagged: worst Q error | unflagged within 1% | worst own estimate | steps taken | wall time |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    all_sane, solves, default_within, default_unflagged = True, 0, 0, 0
    for label, args in runs:
        result, seconds, j = solve(swept_preset, "run", args)
        flags = {f: sum(s[f] for s in result.values()) for f in ("unstable", "clamped", "saturated", "step_limit",
                                                                  "inaccurate")}
        errors = []
        for i, s in result.items():
            if s["unstable"] or s["clamped"] or s["step_limit"] or s["inaccurate"]:
                continue
            q, qr = s["Q"], reference[i]["Q"]
            errors.append(abs(q - qr) / qr if qr > 0 else (0.0 if q == 0 else math.inf))
        sane = sum(s["sane"] for s in result.values())
        within = sum(e <= 0.01 for e in errors)
        worst_estimate = max(s["estimate"] for s in result.values())
        all_sane = all_sane and sane == len(result)
        solves += len(result)
        if "default" in label:
            default_within += within
            default_unflagged += len(errors)
        md.append(f"| {label} | {len(result)} | {sane} | {flags['unstable']} | {flags['clamped']} | "
                  f"{flags['saturated']} | {flags['step_limit']} | {flags['inaccurate']} | "
                  f"{max(errors) if errors else 0:.1e} | {within} of {len(errors)} | {worst_estimate:.1e} | "
                  f"{j['solver']['substeps']} | {fmt_s(seconds)} |")
    md.append("")
    HEADLINES.append(
        f"Extreme sweep: {solves} solves through `glow solve`, "
        + ("every value finite and non-negative" if all_sane else "NOT every value finite and non-negative")
        + f"; under the default policy {default_within} of {default_unflagged} unflagged strands within 1% of the "
        "reference.")
    return md


# ---------------------------------------------------------------------------------------------


def run_timed(args):
    """Wall and CPU (user + system) seconds of one run of `args`, its output discarded."""
    start = time.monotonic()
    child = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(args)} failed")
    return time.monotonic() - start, usage.ru_utime + usage.ru_stime


def shared_libraries(path):
    """The shared libraries the loader maps to start `path` (ldd's list, the vDSO left out)."""
    out = subprocess.run(["ldd", str(path)], capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if "=>" in line or line.strip().startswith("/"))


def startup_section(cfg, glow, scratch):
    runs = 5 if cfg.quick else 21
    default = ROOT / "resources" / "default.json"
    commands = [
        ("`glow --help`", [glow.exe, "--help"], 0.05),
        ("`glow --version`", [glow.exe, "--version"], None),
        ("`glow render` default scene, 64x36, 1 spp (EXR and PNG)",
         [glow.exe, "render", str(default), "--resolution", "64x36", "--spp", "1", "-o", str(scratch / "s.exr"),
          "--png", str(scratch / "s.png"), "--quiet"], 0.2),
        ("`glow export-vdb` default scene, voxel 0.03 (loads the OpenVDB module)",
         [glow.exe, "export-vdb", str(default), "-o", str(scratch / "s.vdb"), "--voxel", "0.03", "--quiet"], None),
    ]
    libraries = shared_libraries(glow.exe)
    module = cfg.build / "lib" / "glow" / "libglow_vdb.so"
    md = ["## Start-up", "",
          f"What a short command costs before it does anything (issue 15: wedges and farm shards of small images "
          f"pay it per image). Each command run {runs} times in a row; wall time and the CPU time the kernel "
          f"accounts to it (user + system, `wait4`). `glow` maps {libraries} shared libraries at start (`ldd`); "
          f"the OpenVDB writer is a module (`lib/glow/libglow_vdb.so`, whose `ldd` lists {shared_libraries(module)}) that only "
          "`glow export-vdb` loads, and images go through OpenEXR, libpng and FreeType, not OpenImageIO (whose "
          "library alone maps about 260).", "",
          "| command | median wall | 90th percentile wall | median CPU | target |",
          "|---|---|---|---|---|"]
    medians = {}
    for label, args, target in commands:
        walls, cpus = zip(*(run_timed(args) for _ in range(runs)))
        walls = sorted(walls)
        medians[label] = median(walls)
        md.append(f"| {label} | {fmt_s(median(walls))} | {fmt_s(walls[int(0.9 * (len(walls) - 1))])} | "
                  f"{fmt_s(median(cpus))} | {'under ' + fmt_s(target) if target else ''} |")
    md.append("")
    help_label, render_label = commands[0][0], commands[2][0]
    HEADLINES.append(
        f"Start-up: {help_label} {fmt_s(medians[help_label])} ({libraries} shared libraries), a 64x36 1-spp render "
        f"{fmt_s(medians[render_label])} (median wall; targets 0.05 s and 0.2 s).")
    return md


# Sections of the page that other commands measure and write (bench/cycles_race/race.py: it needs
# Blender and a quarter of an hour), kept as they are when this script rewrites the page.
KEPT_SECTIONS = ["## Glow against Cycles"]


def kept_sections(page):
    if not page.exists():
        return ""
    text, kept = page.read_text(), ""
    for title in KEPT_SECTIONS:
        start = text.find("\n" + title + "\n")
        if start >= 0:
            end = text.find("\n## ", start + 1)
            kept += "\n\n" + text[start + 1:end + 1 if end >= 0 else len(text)].rstrip("\n") + "\n"
    return kept


def machine():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    return cpu, os.cpu_count()


def git_revision():
    rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    return rev + (" (with uncommitted changes)" if dirty else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build/release", help="build tree (default build/release)")
    parser.add_argument("--quick", action="store_true", help="a small version of every section, to try it out")
    parser.add_argument("--out", default=str(ROOT / "docs"), help="folder of performance.md (images/ beside it)")
    cfg = parser.parse_args()
    cfg.build = Path(cfg.build).resolve()
    out = Path(cfg.out)
    images = out / "images"
    images.mkdir(parents=True, exist_ok=True)
    start, wall0 = datetime.datetime.now(), time.monotonic()
    revision = git_revision()  # before the run writes its own (tracked) outputs
    load0 = os.getloadavg()
    cpu, cores = machine()
    command = "nice -n 10 /usr/bin/python3 scripts/report.py" + (" --quick" if cfg.quick else "")
    with tempfile.TemporaryDirectory(prefix="glow-report-") as tmp:
        scratch = Path(tmp)
        glow = Glow(cfg.build, scratch)
        body = []
        for name, section in [("integrators", lambda: integrators_section(cfg, images)),
                              ("render modes", lambda: render_modes_section(cfg, glow, images)),
                              ("spp", lambda: spp_section(cfg, glow, images)),
                              ("scaling", lambda: scaling_section(cfg, glow, images, scratch)),
                              ("sweep", lambda: sweep_section(cfg, glow, scratch)),
                              ("start-up", lambda: startup_section(cfg, glow, scratch))]:
            t0 = time.monotonic()
            print(f"report: {name} ...", file=sys.stderr, flush=True)
            body += section()
            # After a blank line: right below a table it would be read as one more row.
            body.insert(len(body) - 1, f"\n(section measured in {time.monotonic() - t0:.0f} s, load average "
                                       f"{os.getloadavg()[0]:.1f} at its end)")
    load1 = os.getloadavg()
    minutes = (time.monotonic() - wall0) / 60.0
    head = ["# Performance", "",
            "Measured, plotted and written by one command; nothing on this page is typed by hand:", "",
            f"    {command}", "",
            f"- machine: {cpu}, {cores} cores (`nproc`), {platform.system()} {platform.release()}; shared with "
            "other engineers' builds, so absolute times are pessimistic and noisy, ratios measured side by side "
            "hold better",
            f"- date: {start:%Y-%m-%d %H:%M}; git revision {revision}; build `{os.path.relpath(cfg.build, ROOT)}`",
            f"- load average (1, 5, 15 min): {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f} at the start, "
            f"{load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f} at the end; niceness {os.nice(0)}; the whole run took "
            f"{minutes:.1f} min" + (" (`--quick`: a small version of every section)" if cfg.quick else ""), "",
            "Sections: [integrators x steps](#integrators-x-steps-error-against-cost), "
            "[cached against point-wise](#cached-against-point-wise-evaluation-in-a-render), "
            "[samples per pixel](#samples-per-pixel-against-error-and-time), "
            "[scaling](#scaling-with-strands-and-mesh-faces), [the extreme sweep](#the-extreme-sweep), "
            "[start-up](#start-up).", "",
            "In short (each from its section below):", ""] + [f"- {h}" for h in HEADLINES] + [""]
    page = out / "performance.md"
    kept = kept_sections(page)
    if kept:
        i = next(i for i, line in enumerate(head) if line.startswith("Sections: "))
        head[i] = head[i][:-1] + ", [Glow against Cycles](#glow-against-cycles) (its own command, bench/cycles_race/race.py)."
    page.write_text("\n".join(head + body) + kept)
    print(f"report: wrote {out / 'performance.md'} in {minutes:.1f} min", file=sys.stderr)


if __name__ == "__main__":
    main()
