"""The `glow` Python module (app/python/glow_module.cpp), run by ctest (python.glow).

It checks that the module does what the command line does: edits validated like a load,
the solve's tables agree with its summary and respond to the physics, renders give every
buffer with the sample count asked for, and a render equals `glow render`'s EXR bit for bit.
"""
import os
import subprocess
import tempfile

import numpy as np
import pytest

import glow

DEFAULT = os.path.join(os.environ["GLOW_SOURCE_DIR"], "resources", "default.json")


def small_scene():
    """The default scene at a small size, with fewer strands: fast to solve and render."""
    s = glow.Scene(DEFAULT)
    s.set("/render/width", 48)
    s.set("/render/height", 27)
    for mesh in (1, 2, 3):
        s.set(f"/meshes/{mesh}/strands/count", 30)
    return s


def test_set_is_validated_like_a_load():
    s = glow.Scene(DEFAULT)
    s.set("/discharge/alpha0", 30)
    assert s.get("/discharge/alpha0") == 30
    s.set("/discharge/solver/integrator", "rk4")
    assert s.preset["discharge"]["solver"]["integrator"] == "rk4"
    s.set("/camera/position", (1.0, 2.0, 3.0))
    assert s.get("/camera/position") == [1.0, 2.0, 3.0]
    s.set("/discharge/alpha0", np.float64(12.5))
    assert s.get("/discharge/alpha0") == 12.5
    before = s.text()
    with pytest.raises(glow.GlowError, match=r"\$\.discharge\.alpha0: value -1 is outside the allowed range"):
        s.set("/discharge/alpha0", -1)
    with pytest.raises(glow.GlowError, match=r"\$\.camera\.fov: unknown key.*fov_deg"):
        s.set("/camera/fov", 40)
    with pytest.raises(glow.GlowError, match=r"\"rk5\" is not one of"):
        s.set("/discharge/solver/integrator", "rk5")
    with pytest.raises(glow.GlowError, match=r"not a JSON pointer"):
        s.set("discharge/alpha0", 3)
    assert s.text() == before, "a failed edit changed the scene"
    with pytest.raises(KeyError):
        s.get("/discharge/nothing")


def test_solve_tables_agree_with_the_summary_and_the_physics():
    s = small_scene()
    s.set("/discharge/ionization", "direct")
    powers = []
    for alpha0 in (10.0, 100.0, 1000.0):
        s.set("/discharge/alpha0", alpha0)
        solve = s.solve()
        strands = solve.strands
        assert len(strands["power"]) == solve.summary["strands"] + solve.summary["skipped_strands"]
        assert strands["power"].dtype == np.float64
        assert np.isclose(strands["power"].sum(), solve.total_power, rtol=1e-12)
        profile = solve.profile
        # The last node of each strand holds its cumulative (total) power.
        for i in np.unique(profile["strand"])[:5]:
            rows = profile["strand"] == i
            assert np.isclose(profile["cumulative_power"][rows][-1], strands["power"][i], rtol=1e-9)
            assert np.all(np.diff(profile["s"][rows]) > 0)
        assert set(strands["integrator"]) == {s.get("/discharge/solver/integrator")}
        powers.append(solve.total_power)
    # More ionisation at the root, more light.
    assert powers[0] < powers[1] < powers[2]
    # Only the physics changed: strands built once, solved three times.
    counters = s.stage_counters
    assert counters["strand_builds"] == 1 and counters["glow_solves"] == 3


def test_render_gives_every_buffer_for_samples_or_seconds():
    s = small_scene()
    r = s.render(spp=3)
    assert r.spp == 3 and (r.width, r.height) == (48, 27)
    b = r.buffers
    for name in ("beauty", "albedo", "normal", "emission", "surface_albedo", "surface_normal"):
        assert b[name].shape == (27, 48, 3) and b[name].dtype == np.float32, name
    for name in ("depth", "variance", "emission_variance", "scattered_variance", "surface_depth"):
        assert b[name].shape == (27, 48), name
    assert b["sample_count"].dtype == np.uint32 and np.all(b["sample_count"] == 3)
    assert np.all(np.isfinite(b["beauty"])) and b["beauty"].max() > 0
    assert "denoised" not in b
    assert r.samples == 48 * 27 * 3
    # By time: at least one pass, no more than the time allows (with slack for one pass).
    timed = s.render(seconds=0.5, resolution=(24, 14))
    assert timed.spp >= 1 and (timed.width, timed.height) == (24, 14)
    assert timed.seconds < 0.5 + 5.0
    d = s.render(spp=2, denoise=True)
    assert d["denoised"].shape == (27, 48, 3)
    region = s.render(spp=2, region=(10, 5, 30, 20))
    assert region["beauty"].shape == (15, 20, 3)
    # A region holds exactly the whole frame's pixels.
    whole = s.render(spp=2)
    assert np.array_equal(region["beauty"], whole["beauty"][5:20, 10:30])
    with pytest.raises(glow.GlowError, match="region"):
        s.render(spp=1, region=(0, 0, 100, 5))
    with pytest.raises(glow.GlowError, match=r"\$\.render\.width"):
        s.render(spp=1, resolution=(0, 10))


def test_a_render_equals_glow_renders_exr_bit_for_bit():
    s = small_scene()
    with tempfile.TemporaryDirectory() as tmp:
        preset = os.path.join(tmp, "scene.json")
        s.save(preset)
        out = os.path.join(tmp, "cli.exr")
        subprocess.run([os.environ["GLOW_CLI"], "render", preset, "--spp", "2", "-o", out], check=True,
                       capture_output=True)
        r = glow.Scene(preset).render(spp=2)
        mine = os.path.join(tmp, "py.exr")
        r.write_exr(mine)
        r.write_png(os.path.join(tmp, "py.png"))
        assert os.path.getsize(os.path.join(tmp, "py.png")) > 0
        theirs, ours = glow.read_exr(out), glow.read_exr(mine)
        assert theirs.keys() == ours.keys()
        for name in theirs:
            if name == "preset":
                assert theirs[name] == ours[name]
            else:
                assert np.array_equal(theirs[name], ours[name]), name


def test_a_python_wedge_matches_glow_wedge():
    """The loop docs/python.md shows, against glow wedge's solver figures."""
    s = small_scene()
    s.set("/discharge/ionization", "direct")
    alphas = [20.0, 200.0]
    mine = []
    for a in alphas:
        s.set("/discharge/alpha0", a)
        mine.append(s.solve().total_power)
    with tempfile.TemporaryDirectory() as tmp:
        preset = os.path.join(tmp, "scene.json")
        s.save(preset)
        subprocess.run([os.environ["GLOW_CLI"], "wedge", preset, "--vary", "/discharge/alpha0=20,200",
                        "--resolution", "8x4", "--spp", "1", "-o", os.path.join(tmp, "w")], check=True,
                       capture_output=True)
        import json
        with open(os.path.join(tmp, "w", "wedge.json")) as f:
            manifest = json.load(f)
    theirs = [p["solver"]["total_power"] for p in manifest["points"]]
    assert mine == theirs
