#!/usr/bin/python3
"""Glow against Cycles on a twin scene (issue 15): time to equal RMSE per pixel class.

    /usr/bin/python3 bench/cycles_race/race.py [--glow build/release/glow] [--blender blender]
        [--out /tmp/cycles-race] [--doc docs/performance.md]

A benchmark, not a test (CI does not run it). It needs Debian's `blender`, `python3-numpy` and
`python3-openimageio` (`apt-get install blender python3-numpy python3-openimageio`). The scene is bench/cycles_race/column.json (a Gaussian neon column of
constant emission over a Lambertian floor, black environment); cycles_twin.py builds the same
scene in Cycles from that file. The run:

 1. converged references of both renderers (cached in --out, keyed by the preset, the spp and
    the seed, Glow's also by its build; --fresh renders them again);
 2. checks the two agree: the mean over each pixel class within 1% (else it stops), and that
    Cycles' ray-marching step is not biasing the column (step rate 1 against 0.05);
 3. Cycles at 256 spp: its RMSE per class against its own reference;
 4. the Glow spp that reaches that RMSE per class (powers of two, then bisection), and with the
    denoiser on the whole image;
 5. times both, interleaved, --reps times, medians, on --threads threads, start-up left out;
 6. prints the markdown table and, with --doc, writes it into that page's section
    "Glow against Cycles" (replacing the section if present).

Pixel classes (from Glow's converged reference buffers, which know where every sample went):
  whole image;  column: pixels any of whose camera rays crossed the active region (Emit > 0);
  lit floor: every camera ray hit the floor (Surface Albedo = the floor's) and none crossed it.

RMSE: over the class's pixels and the three channels, of an image against the same renderer's
own converged reference (another seed). Each renderer against its own reference, because a
twin differing by a fraction of a percent would otherwise count as error of one of them; the
agreement check bounds that difference. The reference's own noise adds var/n_ref to the mean
squared error of an n-spp image (var/n): the MSE is divided by 1 + n/n_ref to take it out
(for the denoised image, var is estimated from the same render's raw image). Times: Glow's own
path-tracing time (`render_seconds` of `glow render --json`: its stages, EXR writing and process
start-up excluded); Cycles' render call at 256 spp minus a 1-spp render call in the same Blender
process (after a warm-up render), scaled by 256/255 (session start-up and scene sync excluded).
The wall time of each whole process is reported beside them.
"""
import argparse
import datetime
import hashlib
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
PRESET = HERE / "column.json"
TWIN = HERE / "cycles_twin.py"
AGREEMENT = 0.01      # the issue's 1%
STEP_BIAS = 0.001     # Cycles' ray march must not move the column's mean by more than 0.1%
REF_SEED = 1000       # references use other seeds than the images they judge
TEST_SEED = 1
MAX_GLOW_SPP = 1 << 16
SECTION = "## Glow against Cycles"


# --- running the renderers -----------------------------------------------------------------------
def glow_render(args, spp, seed, out, denoise=False, uniform=False):
    cmd = [args.glow, "render", str(PRESET), "--spp", str(spp), "--seed", str(seed),
           "--threads", str(args.threads), "-o", str(out), "--json"]
    if denoise:
        cmd.append("--denoise")
    if uniform:  # every pixel spp samples, instead of the default adaptive rounds (docs/renderer.md)
        cmd += ["--set", "/render/adaptive=false"]
    start = time.perf_counter()
    res = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if res.returncode != 0:
        sys.exit("race.py: " + " ".join(cmd) + " failed:\n" + res.stderr + res.stdout)
    summary = json.loads(res.stdout)
    return {"render_seconds": summary["render_seconds"], "denoise_seconds": summary.get("denoise_seconds", 0.0),
            "stage_seconds": summary["stage_seconds"]["all"], "wall": wall}


def cycles_render(args, spp, seed, out, step_rate=1.0, overhead=False):
    cmd = [args.blender, "-b", "--factory-startup", "-t", str(args.threads), "-P", str(TWIN), "--",
           "--preset", str(PRESET), "--spp", str(spp), "--seed", str(seed), "-o", str(out),
           "--threads", str(args.threads), "--step-rate", str(step_rate)]
    if overhead:
        cmd.append("--overhead")
    start = time.perf_counter()
    res = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    line = next((l for l in res.stdout.splitlines() if l.startswith("cycles_twin: ")), None)
    if res.returncode != 0 or line is None:
        sys.exit("race.py: " + " ".join(cmd) + " failed:\n" + res.stdout[-3000:] + res.stderr[-3000:])
    report = json.loads(line[len("cycles_twin: "):])
    report["wall"] = wall
    return report


# --- images ----------------------------------------------------------------------------------------
def read_channels(path, names):
    buf = oiio.ImageBuf(str(path))
    pixels = buf.get_pixels(oiio.FLOAT)
    have = list(buf.spec().channelnames)
    return np.stack([pixels[:, :, have.index(n)] for n in names], axis=-1).astype(np.float64)


def glow_beauty(path, raw=False):
    layer = "ViewLayer.Noisy Image" if raw else "ViewLayer.Combined"
    return read_channels(path, [layer + c for c in (".R", ".G", ".B")])


def cycles_beauty(path):
    return read_channels(path, ["R", "G", "B"])


def cycles_own_render_time(path):
    """Cycles' own render time from its EXR metadata (centiseconds), a cross-check."""
    text = oiio.ImageBuf(str(path)).spec().get_string_attribute("cycles.ViewLayer.render_time")
    m = re.fullmatch(r"(?:(\d+):)?(\d+):(\d+(?:\.\d+)?)", text.strip())
    return (int(m.group(1) or 0) * 3600 + int(m.group(2)) * 60 + float(m.group(3))) if m else float("nan")


def pixel_classes(glow_reference, floor_albedo):
    emit = read_channels(glow_reference, ["ViewLayer.Emit.R", "ViewLayer.Emit.G", "ViewLayer.Emit.B"]).sum(-1)
    surface = read_channels(glow_reference, ["ViewLayer.Surface Albedo." + c for c in "RGB"])
    column = emit > 0.0
    # The surface albedo is the mean over the pixel's samples: the floor's only if all hit it.
    on_floor = np.all(np.abs(surface - np.asarray(floor_albedo)) <= 1e-6, axis=-1)
    return {"whole image": np.ones_like(column), "lit floor": on_floor & ~column, "column": column}


def class_mse(image, reference, mask):
    return float(np.mean((image[mask] - reference[mask]) ** 2))


def rmse(image, reference, mask, n, n_ref):
    """RMSE of an n-spp image, the reference's own noise (var/n_ref against var/n) taken out."""
    return (class_mse(image, reference, mask) / (1.0 + n / n_ref)) ** 0.5


def denoised_rmse(denoised, raw, reference, mask, n, n_ref):
    # var per sample from the raw image of the same render: MSE_raw = var (1/n + 1/n_ref).
    var = class_mse(raw, reference, mask) / (1.0 / n + 1.0 / n_ref)
    return max(class_mse(denoised, reference, mask) - var / n_ref, 0.0) ** 0.5


# --- steps ------------------------------------------------------------------------------------------
def preset_key(args):
    digest = hashlib.sha256(PRESET.read_bytes() + TWIN.read_bytes()).hexdigest()[:12]
    return digest


def glow_key(args):
    """The preset's key and the Glow build's: a reference rendered by another build may not be converged to
    the same image (a change of the sampler changes the noise, a change of the model the mean)."""
    return hashlib.sha256(preset_key(args).encode() + Path(args.glow).read_bytes()).hexdigest()[:12]


def references(args, render=True):
    key = preset_key(args)
    glow_ref = args.out / f"ref-glow-{glow_key(args)}-{args.glow_ref_spp}spp-seed{REF_SEED}.exr"
    cycles_ref = args.out / f"ref-cycles-{key}-{args.cycles_ref_spp}spp-seed{REF_SEED}.exr"
    if not render:
        if not (glow_ref.exists() and cycles_ref.exists()):
            sys.exit(f"race.py: no cached references {glow_ref.name}, {cycles_ref.name} in {args.out}")
        return glow_ref, cycles_ref
    timings = {}
    if args.fresh or not glow_ref.exists():
        timings["glow"] = glow_render(args, args.glow_ref_spp, REF_SEED, glow_ref)["render_seconds"]
    if args.fresh or not cycles_ref.exists():
        timings["cycles"] = cycles_render(args, args.cycles_ref_spp, REF_SEED, cycles_ref)["render_seconds"]
    for who, t in timings.items():
        print(f"reference {who}: rendered in {t:.1f} s", flush=True)
    return glow_ref, cycles_ref


def agreement(glow_ref, cycles_ref, classes):
    """Relative difference of the class means (Glow / Cycles - 1), all channels and per channel."""
    g, c = glow_beauty(glow_ref), cycles_beauty(cycles_ref)
    rows = {}
    for name, mask in classes.items():
        gm, cm = g[mask].mean(axis=0), c[mask].mean(axis=0)
        rows[name] = {"glow_mean": gm.tolist(), "cycles_mean": cm.tolist(),
                      "difference": float(gm.sum() / cm.sum() - 1.0),
                      "per_channel": (gm / cm - 1.0).tolist(), "pixels": int(mask.sum()),
                      # Pixel by pixel, not only the mean: the profile's shape (the floor's figure is
                      # mostly Cycles' reference noise there).
                      "pixel_rms": float(np.sqrt(np.mean((g[mask] - c[mask]) ** 2)) / cm.mean())}
    return rows


def step_bias(args, classes):
    """Cycles' column mean at the default step rate against a 20x finer march, same seed."""
    coarse, fine = args.out / "cycles-step1.exr", args.out / "cycles-step0.05.exr"
    cycles_render(args, args.step_check_spp, 7, coarse, step_rate=1.0)
    cycles_render(args, args.step_check_spp, 7, fine, step_rate=0.05)
    mask = classes["column"]
    a, b = cycles_beauty(coarse)[mask].mean(), cycles_beauty(fine)[mask].mean()
    return float(a / b - 1.0)


def glow_errors(args, spp, glow_ref, classes, denoise=False, uniform=False):
    """RMSE per class of Glow at spp (cached per spp): raw, or denoised for the whole image."""
    kind = ("denoised" if denoise else "raw") + ("-uniform" if uniform else "")
    cache = args.glow_errors_cache.setdefault(kind, {})
    if spp not in cache:
        out = args.out / f"glow-{kind}-{spp}spp.exr"
        glow_render(args, spp, TEST_SEED, out, denoise=denoise, uniform=uniform)
        ref = glow_beauty(glow_ref)
        if denoise:
            raw, den = glow_beauty(out, raw=True), glow_beauty(out)
            cache[spp] = {n: denoised_rmse(den, raw, ref, m, spp, args.glow_ref_spp) for n, m in classes.items()}
        else:
            img = glow_beauty(out)
            cache[spp] = {n: rmse(img, ref, m, spp, args.glow_ref_spp) for n, m in classes.items()}
    return cache[spp]


def spp_to_reach(args, target, cls, glow_ref, classes, denoise=False, uniform=False):
    """The least spp whose RMSE meets target: doubling to a bracket, then bisection."""
    err = lambda n: glow_errors(args, n, glow_ref, classes, denoise, uniform)[cls]
    if err(1) <= target:
        return 1
    lo, hi = 1, 2
    while err(hi) > target:
        lo, hi = hi, hi * 2
        if hi > MAX_GLOW_SPP:
            sys.exit(f"race.py: Glow does not reach {target:.4g} on {cls} by {MAX_GLOW_SPP} spp")
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if err(mid) <= target else (mid, hi)
    return hi


def timed_runs(args, rows):
    """Interleaved repetitions: Cycles at its spp, then each Glow row at its spp."""
    cycles, glow = [], {r["label"]: [] for r in rows}
    loads = []
    for rep in range(args.reps):
        loads.append(load_average())
        c = cycles_render(args, args.cycles_spp, TEST_SEED, args.out / "cycles-timed.exr", overhead=True)
        n = args.cycles_spp
        c["trace"] = (c["render_seconds"] - c["overhead_seconds"]) * n / (n - 1)
        c["own"] = cycles_own_render_time(args.out / "cycles-timed.exr")
        cycles.append(c)
        for r in rows:
            g = glow_render(args, r["spp"], TEST_SEED, args.out / "glow-timed.exr", denoise=r["denoise"],
                            uniform=r["uniform"])
            g["trace"] = g["render_seconds"] + g["denoise_seconds"]
            if not r["denoise"]:
                # An EXR makes Glow trace the glow's level set for its feature buffers (docs/cli.md),
                # which Cycles without denoising passes does not do; a PNG alone skips it.
                g["png_trace"] = glow_render(args, r["spp"], TEST_SEED, args.out / "glow-timed.png",
                                             uniform=r["uniform"])["render_seconds"]
            glow[r["label"]].append(g)
        print(f"rep {rep + 1}/{args.reps}: cycles {c['trace']:.3f} s;"
              + "".join(f" {k} {v[-1]['trace']:.3f} s;" for k, v in glow.items()), flush=True)
    return cycles, glow, loads


# --- the machine ----------------------------------------------------------------------------------
def load_average():
    return Path("/proc/loadavg").read_text().split()[:3]


def versions(args):
    blender = subprocess.run([args.blender, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    glow = subprocess.run([args.glow, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    cpu = next((l.split(":", 1)[1].strip() for l in Path("/proc/cpuinfo").read_text().splitlines()
                if l.startswith("model name")), platform.processor())
    return {"blender": blender, "glow": glow, "git": rev.stdout.strip(), "cpu": cpu, "nproc": os.cpu_count(),
            "kernel": platform.release()}


# --- the report -----------------------------------------------------------------------------------
def fmt_time(t):
    return f"{t * 1000:.0f} ms" if t < 1.0 else f"{t:.2f} s"


def scene_sentence(res):
    """What column.json holds, from the file the run used."""
    p = res.get("preset") or json.loads(PRESET.read_text())
    d, floor, strand = p["discharge"], p["meshes"][0], p["strands"][0]["points"]
    power = d["intensity_scale"] * d["alpha0"] * d["root_current"]
    size, albedo = floor["source"]["size"], floor["material"]["albedo"]
    return ("The scene, [bench/cycles_race/column.json](../bench/cycles_race/column.json): one straight hand-drawn "
            "strand of constant emission (uniform field, alpha0 = eta so Gamma is constant, no diffusion so w is "
            f"constant; length {abs(strand[3][1] - strand[0][1]):g}, w = {d['root_width']:g}, "
            f"tau = {d['cutoff']:g}, c_x alpha Gamma = {power:g}, colour {d['colour']}) standing "
            f"{min(strand[0][1], strand[3][1]):g} above a Lambertian floor of {size[0]:g} x {size[1]:g} (albedo "
            f"{albedo[0]:g}), black environment, {res['resolution']}, `max_depth` {p['render']['max_depth']} "
            "(nothing else in the scene: deeper paths carry no light).")


def markdown(res):
    v, a = res["versions"], res["agreement"]
    lines = [SECTION, "",
             "Measured by one command; nothing in this section is typed by hand:", "",
             "    " + res["command"], ""] + (
                ["(This section was written again from that run's `race.json` and cached references by "
                 "`race.py --report-only`: the same measurements.)", ""] if res.get("rewritten") else []) + [

             f"- machine: {v['cpu']}, {v['nproc']} cores (`nproc`), Linux {v['kernel']}; shared with another "
             "engineer's builds, so absolute times move with the load; both renderers ran interleaved, side by side",
             f"- date: {res['date']}; git revision {v['git']}; {v['glow']} (`{res['glow_binary']}`); {v['blender']} "
             "(Debian's `blender`, Cycles on the CPU)",
             f"- load average (1, 5, 15 min): {' '.join(res['load_start'])} at the start, "
             f"{' '.join(res['load_end'])} at the end; the whole run took {res['minutes']:.1f} min",
             f"- threads: {res['threads']} for both (`glow render --threads {res['threads']}`, "
             f"`blender -t {res['threads']}`); {res['reps']} interleaved repetitions, medians; Cycles' sampling "
             f"pattern {res['cycles_pattern']} (its default)", "",
             scene_sentence(res) + " "
             "[bench/cycles_race/cycles_twin.py](../bench/cycles_race/cycles_twin.py) builds its twin in Cycles "
             "from the same file: the same pinhole camera (vertical field of view), Diffuse BSDF (Lambert, not "
             "Principled), a box pixel filter of 1 px, the column as a cylinder mesh around the active region, "
             "cut flat at the strand's ends as Glow cuts it, with an Emission volume shader (no density) whose "
             "strength is Glow's Gaussian of the distance to the axis; no denoising, no adaptive sampling, no "
             "clamping, view transform Standard, 32-bit linear EXR.", "",
             f"Converged references: Glow {res['glow_ref_spp']} spp, Cycles {res['cycles_ref_spp']} spp (seed "
             f"{REF_SEED}). Their class means agree within {AGREEMENT:.0%} (Glow / Cycles - 1, all channels):", "",
             "| pixel class | pixels | Glow mean (R) | Cycles mean (R) | difference | pixel by pixel: RMS difference / mean |",
             "|---|---|---|---|---|---|"]
    for name, row in a.items():
        lines.append(f"| {name} | {row['pixels']} | {row['glow_mean'][0]:.5g} | {row['cycles_mean'][0]:.5g} | "
                     f"{row['difference']:+.3%} | {row['pixel_rms']:.2%} |")
    lines += ["", f"Cycles' ray march (heterogeneous volume, step rate 1: a step of a tenth of the mean side of "
              f"the cylinder's box, Cycles' rule for procedural volumes, with a random offset per ray, so unbiased) "
              f"moves the column's mean by {res['step_bias']:+.4%} against step rate 0.05 "
              f"({res['step_check_spp']} spp, same seed; limit {STEP_BIAS:.1%}).", "",
              f"Time to Cycles' {res['cycles_spp']}-spp RMSE per pixel class (RMSE over the class's pixels and "
              "channels, each renderer against its own converged reference, the reference's own noise taken out; "
              "in brackets relative to the class's mean). Glow time: its path-tracing time (`render_seconds`); "
              f"Cycles time: its {res['cycles_spp']}-spp render call minus a 1-spp one in the same process; process "
              "start-up excluded from both (wall times below):", "",
              f"| pixel class | Cycles {res['cycles_spp']}-spp RMSE | Glow spp to reach it (adaptive: the average) | Glow RMSE there | "
              "Glow time | Cycles time | Glow/Cycles |",
              "|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        lines.append(f"| {r['label']} | {r['target']:.4g} ({r['target_rel']:.2%}) | {r['spp']} | "
                     f"{r['glow_rmse']:.4g} | {fmt_time(r['glow_time'])} | {fmt_time(r['cycles_time'])} | "
                     f"{r['glow_time'] / r['cycles_time']:.3f} |")
    w = res["walls"]
    lines += ["", f"Whole processes (medians of wall time, start-up included): Blender {fmt_time(w['cycles'])} "
              f"(a warm-up and a 1-spp render besides the {res['cycles_spp']}-spp one: start-up, sync and those "
              f"two renders {fmt_time(w['cycles_overhead'])}); "
              + "; ".join(f"`glow render` for {k} {fmt_time(t)}" for k, t in w["glow"].items())
              + f". Cycles' own render time in its EXR metadata (centiseconds): {fmt_time(w['cycles_own'])}. "
              f"Load average at each repetition's start: {', '.join(l[0] for l in res['loads'])}.", "",
              "Glow above writes an EXR, whose feature buffers make it trace the glow's level set on camera rays "
              "near the strand (docs/cli.md, `-o`); Cycles writes no such passes. The same Glow renders written "
              "as a PNG alone (no feature buffers; interleaved in the same repetitions): "
              + "; ".join(f"{r['label']} {fmt_time(r['glow_png_time'])} "
                          f"({r['glow_png_time'] / r['cycles_time']:.3f} of Cycles' time)"
                          for r in res["rows"] if "glow_png_time" in r) + ".", ""]
    lines += [what_it_shows(res), ""] + res["notes"]
    return "\n".join(lines).rstrip("\n") + "\n"


def what_it_shows(res):
    """The reading of the table, its figures taken from the run."""
    w, h = (int(x) for x in res["resolution"].split("x"))
    row = {r["label"]: r for r in res["rows"]}
    col, floor = row["column"], row["lit floor"]
    glow_rate = col["spp"] * w * h / col["glow_time"] / 1e6
    cycles_rate = res["cycles_spp"] * w * h / col["cycles_time"] / 1e6
    return (f"Reading it: on the floor Glow needs {floor['spp']} spp for what Cycles reaches at "
            f"{res['cycles_spp']}, because Glow samples the glow as a light (next-event estimation with MIS, "
            "docs/renderer.md) where Cycles finds an emissive volume only when a BSDF-sampled ray happens to "
            "cross it (as we read Cycles 3.4, it does not light-sample volume emission; not checked in its "
            "source, but the floor's 34% noise at 256 spp agrees). On the column's own pixels both estimate "
            f"the same line integral through each pixel's footprint: Glow needs {col['spp']} spp against "
            f"Cycles' {res['cycles_spp']}, at {glow_rate:.2f} M samples/s against Cycles' {cycles_rate:.2f} "
            "M samples/s (the whole frame's samples over the time, this run)." + adaptive_sentence(row))


def adaptive_sentence(row):
    """What adaptive sampling (the default) changed, when the run has the uniform rows."""
    pairs = [(name, row[name], row.get(name + ", Glow uniform")) for name in ("whole image", "lit floor", "column")]
    pairs = [p for p in pairs if p[2]]
    if not pairs:
        return ""
    return (" Adaptive sampling (Glow's default, docs/renderer.md) against uniform, the same spp on average: "
            + "; ".join(f"{n} {a['spp']} against {u['spp']} spp, {fmt_time(a['glow_time'])} against "
                        f"{fmt_time(u['glow_time'])}" for n, a, u in pairs)
            + " (the counts follow the noise a viewer sees, sigma / sqrt(mu), measured by a pilot: the column's"
            " pixels take up to 16 times the average, each in a whole Sobol net).")


def write_doc(path, text):
    """Replace the section in the page (up to the next `## `), or append it."""
    page = path.read_text()
    start = page.find(SECTION + "\n")
    if start < 0:
        page = page.rstrip("\n") + "\n\n" + text
    else:
        nxt = page.find("\n## ", start + len(SECTION))
        page = page[:start] + text + (page[nxt + 1:] if nxt >= 0 else "")
    path.write_text(page)


# --- main -------------------------------------------------------------------------------------------
def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--glow", default=os.environ.get("GLOW", str(ROOT / "build/release/glow")),
                   help="the glow binary under test (env GLOW; default build/release/glow)")
    p.add_argument("--blender", default=os.environ.get("BLENDER", "blender"))
    p.add_argument("--out", type=Path, default=Path("/tmp/cycles-race"), help="images and cached references")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--cycles-spp", type=int, default=256)
    p.add_argument("--glow-ref-spp", type=int, default=8192)
    p.add_argument("--cycles-ref-spp", type=int, default=16384)
    p.add_argument("--step-check-spp", type=int, default=1024)
    p.add_argument("--fresh", action="store_true", help="render the references again")
    p.add_argument("--no-denoise", action="store_true", help="leave out the denoised row")
    p.add_argument("--no-uniform", action="store_true", help="leave out the rows of Glow sampling uniformly")
    p.add_argument("--report-only", action="store_true", help="only write the report again from --out/race.json")
    p.add_argument("--doc", type=Path, help="write the section into this page (docs/performance.md)")
    return p.parse_args()


def report_only(args):
    """Write the section again from a finished run's race.json (no new measurement)."""
    res = json.loads((args.out / "race.json").read_text())
    if any("pixel_rms" not in r for r in res["agreement"].values()):
        # A run from before the pixel-by-pixel figure: compute it from that run's cached references.
        args.glow_ref_spp, args.cycles_ref_spp = res["glow_ref_spp"], res["cycles_ref_spp"]
        glow_ref, cycles_ref = references(args, render=False)
        preset = res.get("preset") or json.loads(PRESET.read_text())
        classes = pixel_classes(glow_ref, preset["meshes"][0]["material"]["albedo"])
        res["agreement"] = agreement(glow_ref, cycles_ref, classes)
    res["rewritten"] = True
    text = markdown(res)
    print(text)
    if args.doc:
        write_doc(args.doc, text)


def main():
    args = parse_args()
    if args.report_only:
        return report_only(args)
    args.glow = shutil.which(args.glow) or args.glow
    args.out.mkdir(parents=True, exist_ok=True)
    args.glow_errors_cache = {}
    began, load_start = time.time(), load_average()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    preset = json.loads(PRESET.read_text())
    res = {"command": "/usr/bin/python3 bench/cycles_race/race.py " + " ".join(sys.argv[1:]),
           "versions": versions(args), "date": date, "load_start": load_start, "glow_binary": args.glow,
           "threads": args.threads, "reps": args.reps, "cycles_spp": args.cycles_spp,
           "glow_ref_spp": args.glow_ref_spp, "cycles_ref_spp": args.cycles_ref_spp,
           "step_check_spp": args.step_check_spp,
           "resolution": f"{preset['render']['width']}x{preset['render']['height']}", "notes": [],
           "preset": preset}
    print(f"glow {args.glow}; load {' '.join(load_start)}", flush=True)

    glow_ref, cycles_ref = references(args)
    classes = pixel_classes(glow_ref, preset["meshes"][0]["material"]["albedo"])
    res["agreement"] = agreement(glow_ref, cycles_ref, classes)
    for name, row in res["agreement"].items():
        print(f"agreement {name}: {row['difference']:+.4%} ({row['pixels']} pixels; per channel "
              + ", ".join(f"{x:+.4%}" for x in row["per_channel"]) + ")", flush=True)
    if any(abs(r["difference"]) > AGREEMENT for r in res["agreement"].values()):
        sys.exit("race.py: the converged images disagree by more than 1%: fix the twin before timing")
    res["step_bias"] = step_bias(args, classes)
    print(f"Cycles step rate 1 against 0.05, column mean: {res['step_bias']:+.4%}", flush=True)
    if abs(res["step_bias"]) > STEP_BIAS:
        sys.exit("race.py: Cycles' volume step biases the column: lower --step-rate in the twin")

    cycles_img = args.out / f"cycles-{args.cycles_spp}spp.exr"
    cycles_render(args, args.cycles_spp, TEST_SEED, cycles_img)
    c, cref = cycles_beauty(cycles_img), cycles_beauty(cycles_ref)
    rows = []
    for name, mask in classes.items():
        target = rmse(c, cref, mask, args.cycles_spp, args.cycles_ref_spp)
        rows.append({"label": name, "class": name, "denoise": False, "uniform": False, "target": target,
                     "target_rel": target / float(cref[mask].mean())})
    if not args.no_denoise:
        whole = rows[0]
        rows.append(dict(whole, label="whole image, Glow denoised", denoise=True))
    if not args.no_uniform:
        # The same classes with Glow's adaptive sampling off (render.adaptive false): what it buys.
        rows += [dict(r, label=r["label"] + ", Glow uniform", uniform=True) for r in rows if not r["denoise"]]
    for r in rows:
        r["spp"] = spp_to_reach(args, r["target"], r["class"], glow_ref, classes, r["denoise"], r["uniform"])
        r["glow_rmse"] = glow_errors(args, r["spp"], glow_ref, classes, r["denoise"], r["uniform"])[r["class"]]
        print(f"{r['label']}: Cycles {args.cycles_spp} spp RMSE {r['target']:.4g}; Glow reaches it at "
              f"{r['spp']} spp ({r['glow_rmse']:.4g})", flush=True)
        if r["spp"] == 1:
            res["notes"].append(f"- {r['label']}: Glow's 1-spp image is already below the target "
                                f"(RMSE {r['glow_rmse']:.4g}), so its time is an upper bound.")

    cycles, glow, loads = timed_runs(args, rows)
    cycles_time = statistics.median(x["trace"] for x in cycles)
    for r in rows:
        r["glow_time"] = statistics.median(x["trace"] for x in glow[r["label"]])
        if not r["denoise"]:
            r["glow_png_time"] = statistics.median(x["png_trace"] for x in glow[r["label"]])
        r["cycles_time"] = cycles_time
    res["rows"], res["loads"] = rows, loads
    res["cycles_pattern"] = cycles[0].get("sampling_pattern", "?")
    res["walls"] = {"cycles": statistics.median(x["wall"] for x in cycles),
                    "cycles_overhead": statistics.median(x["wall"] - x["render_seconds"] for x in cycles),
                    "cycles_own": statistics.median(x["own"] for x in cycles),
                    "glow": {k: statistics.median(x["wall"] for x in v) for k, v in glow.items()}}
    res["load_end"] = load_average()
    res["minutes"] = (time.time() - began) / 60.0
    res["glow_errors"] = args.glow_errors_cache
    (args.out / "race.json").write_text(json.dumps(res, indent=1, default=str))
    text = markdown(res)
    print("\n" + text)
    if args.doc:
        write_doc(args.doc, text)
        print(f"wrote {args.doc}")


if __name__ == "__main__":
    main()
