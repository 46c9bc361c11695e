#!/usr/bin/env python3
"""A wedge written in Python (docs/python.md): the default scene's emitted power against alpha0.

    PYTHONPATH=build/release/python python3 scripts/python-wedge-alpha0.py [OUT.png]

For 13 values of alpha0 from 1 to 1000 per metre (log-spaced), it solves the strands and renders
a small preview, and plots the solver's total emitted power and the image's mean glow emission
(the camera-visible emission buffer) against alpha0, on log axes. Writes
docs/images/power-vs-alpha0.png by default and prints the table it plots.
"""
import datetime
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import glow

repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(repo, "docs", "images", "power-vs-alpha0.png")

scene = glow.Scene(os.path.join(repo, "resources", "default.json"))
assert scene.get("/discharge/ionization") == "direct", "alpha0 is the root ionisation only with direct ionisation"
alphas = np.logspace(0, 3, 13)
power, image_emission = [], []
start = time.time()
for a in alphas:
    scene.set("/discharge/alpha0", float(a))
    power.append(scene.solve().total_power)
    frame = scene.render(spp=8, resolution=(160, 90))
    image_emission.append(float(frame["emission"].mean()))
    print(f"alpha0 = {a:8.3f} /m   total power = {power[-1]:.4e}   mean image emission = {image_emission[-1]:.4e}")
seconds = time.time() - start
print(f"{len(alphas)} points in {seconds:.1f} s; stages: {scene.stage_counters}")

fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
ax.loglog(alphas, power, "o-", color="#d9480f", label="solver: total emitted power (all strands)")
ax.set_xlabel(r"$\alpha_0$, ionisation coefficient at the root [1/m]")
ax.set_ylabel("total emitted power [renderer units]", color="#d9480f")
ax2 = ax.twinx()
ax2.loglog(alphas, image_emission, "s--", color="#1c7ed6", label="render: mean emission of the 160x90 image")
ax2.set_ylabel("mean image emission (linear RGB)", color="#1c7ed6")
ax.axvline(100.0, color="grey", lw=0.8, ls=":")
ax.text(100.0, ax.get_ylim()[0], "  default.json", color="grey", va="bottom", fontsize=8)
lines = ax.get_lines()[:1] + ax2.get_lines()
ax.legend(lines, [l.get_label() for l in lines], loc="upper left", fontsize=8)
ax.set_title("default scene: emitted power against alpha0 (glow Python module)", fontsize=10)
load = os.getloadavg()[0]
fig.text(0.01, 0.01, f"scripts/python-wedge-alpha0.py, {datetime.date.today()}, {seconds:.0f} s, load {load:.1f}",
         fontsize=6, color="grey")
fig.tight_layout()
fig.savefig(out)
print(f"wrote {out}")
