#!/usr/bin/python3
"""Glow's RMSE per pixel class of the race's scene at given sample counts, uniform and adaptive.

    /usr/bin/python3 bench/cycles_race/spp_ladder.py [--glow build/release/glow] [--spp 4,8,16,19,32]
        [--ref /tmp/cycles-race/ref-glow-....exr]

What race.py's bisection reads, one line per count: render_seconds and the RMSE of the whole image,
the lit floor and the column against a converged Glow reference (race.py's cached one, the newest
in /tmp/cycles-race unless --ref; it classes the pixels as race.py does), the reference's own noise
taken out as race.py does, and each class's mean Sample Count. A benchmark, not a test. It shows
what a Sobol net does for the column's pixels (their error at powers of two against the counts
between) and what adaptive sampling does with the same budget (docs/renderer.md "Adaptive sampling").
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def channels(path, names):
    buf = oiio.ImageBuf(str(path))
    pixels = buf.get_pixels(oiio.FLOAT)
    have = list(buf.spec().channelnames)
    return np.stack([pixels[:, :, have.index(n)] for n in names], -1).astype(np.float64)


def rgb(path, layer):
    return channels(path, [f"ViewLayer.{layer}.{c}" for c in "RGB"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--glow", default=str(ROOT / "build/release/glow"))
    ap.add_argument("--spp", default="4,8,16,19,32")
    ap.add_argument("--ref", help="a converged Glow render of column.json (default: race.py's newest)")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    ref_path = Path(args.ref) if args.ref else max(Path("/tmp/cycles-race").glob("ref-glow-*.exr"),
                                                   key=lambda p: p.stat().st_mtime, default=None)
    if ref_path is None or not ref_path.is_file():
        sys.exit("spp_ladder: no reference; run race.py once, or give --ref")
    ref_spp = int(oiio.ImageBuf(str(ref_path)).spec().get_string_attribute("glow:spp") or 16384)
    ref = rgb(ref_path, "Combined")
    column = rgb(ref_path, "Emit").sum(-1) > 0
    floor = np.all(np.abs(rgb(ref_path, "Surface Albedo") - 0.8) <= 1e-6, -1) & ~column
    classes = {"whole": np.ones_like(column), "floor": floor, "column": column}
    print(f"reference {ref_path} ({ref_spp} spp); glow {args.glow}")
    with tempfile.TemporaryDirectory() as tmp:
        for spp in (int(s) for s in args.spp.split(",")):
            for mode in ("uniform", "adaptive"):
                out = Path(tmp) / f"{mode}-{spp}.exr"  # a name of its own: OIIO caches images by name
                cmd = [args.glow, "render", str(HERE / "column.json"), "--spp", str(spp), "--seed", "1",
                       "--threads", str(args.threads), "-o", str(out), "--json",
                       "--set", f"/render/adaptive={'true' if mode == 'adaptive' else 'false'}"]
                run = subprocess.run(cmd, capture_output=True, text=True)
                if run.returncode:
                    sys.exit(run.stderr)
                img = rgb(out, "Combined")
                count = channels(out, ["ViewLayer.Sample Count.X"])[..., 0]
                noise_out = 1.0 + spp / ref_spp  # the reference's own noise, as race.py takes it out
                cells = [f"{name} {np.sqrt(np.mean((img[m] - ref[m]) ** 2) / noise_out):.5f} (n {count[m].mean():.1f})"
                         for name, m in classes.items()]
                seconds = json.loads(run.stdout)["render_seconds"]
                print(f"{spp:5d} spp {mode:8s} {seconds:7.3f} s  " + "  ".join(cells), flush=True)


if __name__ == "__main__":
    main()
