#!/usr/bin/env python3
"""The table of docs/editor.md from scripts/live-edit-bench.sh's results.jsonl: per edit kind
the median over every rep of both rounds, before and after, and their ratio."""
import json
import statistics
import sys

lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip().startswith("{")]
reps = {}
extra = {}
for l in lines:
    if "edit" in l:
        reps.setdefault((l["label"], l["edit"]), []).append(l)
    elif "proxy_median_ms" in l:
        extra["proxy"] = l
    elif "preset_to_text_ms" in l:
        extra.setdefault("serialise", {}).setdefault(l["label"], []).append(l["preset_to_text_ms"])
        if "render_niceness" in l:
            extra["niceness"] = l["render_niceness"]
    elif "load_before" in l or "load_after" in l:
        extra.update(l)

kinds = ["exposure", "camera_orbit_step", "material", "strand_count", "alpha0", "mesh_transform"]
print("| edit | before: first frame / first full pass (CPU) | after: first frame / first full pass (CPU) | after: stage update | restarts before / after | first full pass before / after |")
print("|---|---|---|---|---|---|")
for k in kinds:
    b, a = reps.get(("before", k), []), reps.get(("after", k), [])
    if not b or not a:
        continue
    med = lambda rows, key: statistics.median(r[key] for r in rows)
    bf, bp, af, ap = med(b, "first_frame_ms"), med(b, "first_full_pass_ms"), med(a, "first_frame_ms"), med(a, "first_full_pass_ms")
    bc, ac = med(b, "first_full_pass_cpu_ms"), med(a, "first_full_pass_cpu_ms")
    restarts = max(r.get("restarts", 0) for r in a)
    note = ""
    if k == "exposure":
        note = "; shown by the UI in %.1f ms (%.1f ms CPU)" % (statistics.median(r["display_ms"] for r in a),
                                                             statistics.median(r.get("display_cpu_ms", -1) for r in a))
    update = "%.1f ms" % med(a, "stage_update_ms") if all("stage_update_ms" in r for r in a) else "-"
    print("| %s | %.0f / %.0f ms (%.0f ms) | %.0f / %.0f ms (%.0f ms)%s | %s | 1* / %d | %.1fx |" % (k.replace("_", " "), bf, bp, bc, af, ap, ac, note, update, restarts, bp / max(ap, 1e-3)))
print()
print("\\* before the split the live session restarted the accumulation on every submitted scene "
      "(engine/pipeline/live_session.cpp at c9601de has no restart counter; the code restarts unconditionally).")
print()
runs = {lab: len(v) for lab, v in extra.get("serialise", {}).items()}
per_kind = {lab: len(reps.get((lab, kinds[0]), [])) for lab in ("before", "after")}
print("medians over %d edits per kind and build (%d runs of each build, alternating); render threads at nice %s."
      % (per_kind["after"], runs.get("after", 0), extra.get("niceness", 19)))
print()
if "serialise" in extra:
    s = extra["serialise"]
    print("edit detection per UI frame: before 3 x presetToText = %.2f ms; after a revision compare (0 ms)" % (3 * statistics.median(s.get("before", [0]))))
if "proxy" in extra:
    p = extra["proxy"]
    print("drag proxy: wall median %.2f ms, p99 %.2f ms; CPU (UI + OpenGL threads) median %.2f ms, p99 %.2f ms; over %d frames (UI frame median %.2f ms, p99 %.2f ms)" % (p["proxy_median_ms"], p["proxy_p99_ms"], p["proxy_cpu_median_ms"], p["proxy_cpu_p99_ms"], p["proxy_frames"], p["ui_frame_median_ms"], p["ui_frame_p99_ms"]))
for k in ("load_before", "load_after"):
    if k in extra:
        print("%s: %s" % (k, extra[k].strip()))
