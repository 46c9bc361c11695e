"""Cycles twin of bench/cycles_race/column.json (issue 15's race of Glow against Cycles).

    blender -b --factory-startup -P bench/cycles_race/cycles_twin.py -- \
        --preset bench/cycles_race/column.json --spp 256 --seed 1 -o out.exr [--step-rate 0.25]

Builds the scene of the Glow preset from nothing, with the preset as the one source of truth for
the camera, the floor, the strand and its emission, renders it on the CPU and writes a linear
float EXR (Rec.709, Blender's scene-linear, as Glow writes). It understands only what column.json
uses: a pinhole camera, a black constant environment, procedural planes with diffuse materials and
straight hand-drawn strands with constant emission along them (uniform field, alpha0 = eta,
beta P = 0, D = 0); anything else is refused rather than rendered wrong.

The glow (MODEL.md section 2, engine/discharge/glow_field.cpp):
    e(x) = c_x alpha0 Gamma0 exp(-r^2 / w^2) / (pi w^2) * colour / max(colour),   r <= R = w sqrt(ln 1/tau)
zero beyond the planes normal to the strand at its ends (GlowField::tubePoint: a cylinder cut
flat, not a capsule). Glow's e is radiance per unit length, which is what Cycles' volume Emission
closure adds per unit length (no density: absorption and scattering zero), so the twin is a
cylinder mesh holding exactly the active region with an Emission volume shader whose strength is
that Gaussian in the object-space distance to the axis.

The volume is heterogeneous (its strength varies in space), so Cycles ray-marches it: a step of
step_rate times a tenth of the mean side of the cylinder's bounding box (Cycles' rule for a
procedural volume), each step shaded at a random offset, an unbiased stratified estimate of the
line integral. The default step rate is Cycles' own, 1; race.py checks each run that it moves the
column's mean by under 0.1% against a 20x finer march.

After rendering it prints one line `cycles_twin: {json}` with the wall time of the render call
(scene sync and path tracing) and, with --overhead, of a 1-spp render call in the same process
after a warm-up one, which race.py takes away to leave the path tracing.
"""
import argparse
import json
import math
import sys
import time

import bpy
import mathutils

# Facets of the cylinder: the mesh is the polygon circumscribing the circle r = R, and the shader
# cuts at r = R itself, so the faceting never removes emission.
CYLINDER_SEGMENTS = 64


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="cycles_twin.py")
    p.add_argument("--preset", required=True)
    p.add_argument("--spp", type=int, required=True)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("-o", "--out", required=True)
    p.add_argument("--resolution", default=None, help="WxH (default: the preset's)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--step-rate", type=float, default=1.0,
                   help="volume step = step_rate * 0.1 * mean bounding-box side (Cycles' rule for procedural volumes)")
    p.add_argument("--overhead", action="store_true",
                   help="first render 1 spp twice (warm-up, then timed) to measure a render call's fixed cost")
    return p.parse_args(argv)


# --- Glow (y up) to Blender (z up) --------------------------------------------------------------
def to_blender(v):
    """Glow's world is y-up, Blender's z-up: a rotation of +90 degrees about x, (x, y, z) -> (x, -z, y)."""
    return mathutils.Vector((v[0], -v[2], v[1]))


def require(cond, what):
    if not cond:
        raise SystemExit("cycles_twin.py: the preset uses " + what + ", which this twin does not reproduce")


# --- the scene -----------------------------------------------------------------------------------
def add_camera(scene, cam, width, height):
    require(cam.get("projection", "pinhole") == "pinhole", "a camera other than pinhole")
    require(cam.get("exposure_ev", 0.0) == 0.0, "camera exposure")
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"  # Glow's fov_deg is the vertical field of view
    data.angle_y = math.radians(cam["fov_deg"])
    data.clip_start, data.clip_end = 1e-3, 1e4
    obj = bpy.data.objects.new("camera", data)
    scene.collection.objects.link(obj)
    pos, target, up = to_blender(cam["position"]), to_blender(cam["target"]), to_blender(cam["up"])
    forward = (target - pos).normalized()
    right = forward.cross(up).normalized()
    true_up = right.cross(forward)
    # Blender's camera looks down its -z with +y up: columns are its x, y, z axes in the world.
    rot = mathutils.Matrix((right, true_up, -forward)).transposed()
    obj.matrix_world = mathutils.Matrix.Translation(pos) @ rot.to_4x4()
    scene.camera = obj
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0


def add_black_world(scene, env):
    require(not env.get("image") and not env.get("studio", False), "an environment image or the studio")
    require(all(c * env.get("intensity", 1.0) == 0.0 for c in env.get("color", [0, 0, 0])), "a non-black environment")
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    bg = world.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    bg.inputs["Strength"].default_value = 0.0
    scene.world = world


def diffuse_material(albedo):
    """Glow's diffuse is Lambertian: Cycles' Diffuse BSDF at roughness 0 (Lambert), not Principled."""
    mat = bpy.data.materials.new("diffuse")
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.clear()
    bsdf = nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Color"].default_value = (albedo[0], albedo[1], albedo[2], 1.0)
    bsdf.inputs["Roughness"].default_value = 0.0
    out = nodes.new("ShaderNodeOutputMaterial")
    links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    return mat


def add_plane(scene, mesh):
    src = mesh["source"]
    require(src.get("procedural") == "plane", "a mesh other than a procedural plane")
    require(mesh.get("strands", {}).get("count", 0) == 0, "strands grown on a mesh")
    require(mesh.get("material", {}).get("type", "diffuse") == "diffuse", "a material other than diffuse")
    tr = mesh.get("transform", {})
    require(tr.get("rotate_deg", [0, 0, 0]) == [0, 0, 0] and tr.get("scale", [1, 1, 1]) == [1, 1, 1],
            "a rotated or scaled plane")
    sx, sz = src.get("size", [10.0, 10.0])
    t = tr.get("translate", [0.0, 0.0, 0.0])
    # Glow's plane: centred, extent x and z, facing +y (Blender: x and y, facing +z).
    corners = [to_blender((t[0] + a * sx / 2, t[1], t[2] + b * sz / 2)) for a, b in ((-1, 1), (1, 1), (1, -1), (-1, -1))]
    data = bpy.data.meshes.new(mesh.get("name", "plane"))
    data.from_pydata([tuple(c) for c in corners], [], [(0, 1, 2, 3)])
    data.update()
    obj = bpy.data.objects.new(data.name, data)
    obj.data.materials.append(diffuse_material(mesh.get("material", {}).get("albedo", [0.8, 0.8, 0.8])))
    scene.collection.objects.link(obj)


def constant_glow(d):
    """The strand's constant emission: (power per unit length c_x alpha0 Gamma0, w, R, colour)."""
    require(d.get("ionization") == "direct", "Townsend ionisation")
    require(d.get("field") == "uniform", "a tip field (alpha and v vary along s)")
    require(d.get("eta", 0.0) == d.get("alpha0", 1000.0), "alpha0 != eta (Gamma grows or decays along s)")
    require(d.get("beta", 2e-13) * d.get("ion_density", 1e15) == 0.0, "recombination (beta P != 0)")
    require(d.get("diffusion", 0.1) == 0.0, "diffusion (the width grows along s)")
    require(not d.get("ion_density_profile"), "an ion density profile")
    require(d.get("colour") is not None, "the gas's own colour (set discharge.colour)")
    power = d.get("intensity_scale", 1e-9) * d.get("alpha0", 1000.0) * d.get("root_current", 1.0)
    w = d.get("root_width", 1e-3)
    radius = w * math.sqrt(math.log(1.0 / d.get("cutoff", 1e-3)))
    c = d["colour"]
    peak = max(c)  # Glow uses the colour with its largest component 1 (emissionColour)
    return power, w, radius, [x / peak for x in c]


def math_node(nodes, op, a=None, b=None):
    n = nodes.new("ShaderNodeMath")
    n.operation = op
    for i, v in enumerate((a, b)):
        if isinstance(v, (int, float)):
            n.inputs[i].default_value = v
    return n


def glow_material(power, w, radius, colour, step_rate):
    """Emission volume: strength = power exp(-r^2/w^2) / (pi w^2) [r^2 < R^2], r from the object's z axis."""
    mat = bpy.data.materials.new("glow")
    mat.use_nodes = True
    mat.cycles.homogeneous_volume = False
    mat.cycles.volume_step_rate = step_rate
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.clear()
    coords = nodes.new("ShaderNodeTexCoord")
    xyz = nodes.new("ShaderNodeSeparateXYZ")
    links.new(coords.outputs["Object"], xyz.inputs[0])
    x2 = math_node(nodes, "MULTIPLY")
    links.new(xyz.outputs["X"], x2.inputs[0]); links.new(xyz.outputs["X"], x2.inputs[1])
    y2 = math_node(nodes, "MULTIPLY")
    links.new(xyz.outputs["Y"], y2.inputs[0]); links.new(xyz.outputs["Y"], y2.inputs[1])
    r2 = math_node(nodes, "ADD")
    links.new(x2.outputs[0], r2.inputs[0]); links.new(y2.outputs[0], r2.inputs[1])
    scaled = math_node(nodes, "MULTIPLY", None, -1.0 / (w * w))
    links.new(r2.outputs[0], scaled.inputs[0])
    gauss = math_node(nodes, "EXPONENT")
    links.new(scaled.outputs[0], gauss.inputs[0])
    inside = math_node(nodes, "LESS_THAN", None, radius * radius)  # 1 where r^2 < R^2
    links.new(r2.outputs[0], inside.inputs[0])
    cut = math_node(nodes, "MULTIPLY")
    links.new(gauss.outputs[0], cut.inputs[0]); links.new(inside.outputs[0], cut.inputs[1])
    strength = math_node(nodes, "MULTIPLY", None, power / (math.pi * w * w))
    links.new(cut.outputs[0], strength.inputs[0])
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (colour[0], colour[1], colour[2], 1.0)
    links.new(strength.outputs[0], emission.inputs["Strength"])
    out = nodes.new("ShaderNodeOutputMaterial")
    links.new(emission.outputs["Emission"], out.inputs["Volume"])  # nothing on Surface: a bare boundary
    return mat


def add_strand(scene, strand, discharge, step_rate):
    d = dict(discharge)
    d.update(strand.get("discharge", {}))
    power, w, radius, colour = constant_glow(d)
    q = strand["points"]
    length = math.dist(q[0], q[3])
    for i in (1, 2):  # straight (checked in double precision: mathutils is single)
        even = [q[0][k] + (q[3][k] - q[0][k]) * i / 3.0 for k in range(3)]
        require(math.dist(q[i], even) <= 1e-9 * length, "a curved strand")
    p = [to_blender(x) for x in q]
    axis = p[3] - p[0]
    ring = radius / math.cos(math.pi / CYLINDER_SEGMENTS)
    data = bpy.data.meshes.new("glow")
    verts, faces = [], []
    for k in range(CYLINDER_SEGMENTS):
        a = 2.0 * math.pi * k / CYLINDER_SEGMENTS
        verts += [(ring * math.cos(a), ring * math.sin(a), 0.0), (ring * math.cos(a), ring * math.sin(a), length)]
    for k in range(CYLINDER_SEGMENTS):
        j = (k + 1) % CYLINDER_SEGMENTS
        faces.append((2 * k, 2 * j, 2 * j + 1, 2 * k + 1))
    faces.append(tuple(2 * k for k in reversed(range(CYLINDER_SEGMENTS))))  # flat caps at the ends, as Glow cuts
    faces.append(tuple(2 * k + 1 for k in range(CYLINDER_SEGMENTS)))
    data.from_pydata(verts, [], faces)
    data.update()
    obj = bpy.data.objects.new("glow", data)
    rot = axis.normalized().to_track_quat("Z", "Y").to_matrix().to_4x4()
    obj.matrix_world = mathutils.Matrix.Translation(p[0]) @ rot
    obj.data.materials.append(glow_material(power, w, radius, colour, step_rate))
    scene.collection.objects.link(obj)


# --- render settings -----------------------------------------------------------------------------
def configure_cycles(scene, render, spp, seed, threads, step_rate):
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = spp
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.seed = seed
    c.pixel_filter_type = "BOX"  # Glow's box filter of one pixel
    c.filter_width = 1.0
    # Glow's max_depth counts scattering vertices after the camera; here a diffuse bounce each.
    depth = render.get("max_depth", 8)
    c.max_bounces = depth
    c.diffuse_bounces = depth
    c.glossy_bounces = c.transmission_bounces = c.volume_bounces = 0
    c.transparent_max_bounces = 64  # the glow's bare boundary is crossed, not a bounce in Glow
    c.sample_clamp_direct = 0.0  # no clamping: Glow's estimates are unbiased
    c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0
    c.caustics_reflective = c.caustics_refractive = True
    c.volume_step_rate = 1.0  # the material's rate sets the step (glow_material)
    c.volume_max_steps = 4096
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"  # no Filmic: the EXR is scene-linear anyway
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.sequencer_colorspace_settings.name = "Linear"
    img = scene.render.image_settings
    img.file_format = "OPEN_EXR"
    img.color_depth = "32"
    img.color_mode = "RGBA"
    img.exr_codec = "ZIP"
    scene.render.use_compositing = False
    scene.render.use_sequencer = False


def build(args):
    with open(args.preset) as f:
        preset = json.load(f)
    require(preset.get("format") == "glow-preset" and preset.get("version") == 1, "another format")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    render = preset.get("render", {})
    width, height = render.get("width", 960), render.get("height", 540)
    if args.resolution:
        width, height = (int(x) for x in args.resolution.lower().split("x"))
    add_camera(scene, preset["camera"], width, height)
    add_black_world(scene, preset.get("environment", {}))
    for mesh in preset.get("meshes", []):
        add_plane(scene, mesh)
    for strand in preset.get("strands", []):
        add_strand(scene, strand, preset.get("discharge", {}), args.step_rate)
    configure_cycles(scene, render, args.spp, args.seed, args.threads, args.step_rate)
    return scene


def render_seconds(scene, spp):
    scene.cycles.samples = spp
    start = time.perf_counter()
    bpy.ops.render.render(write_still=False)
    return time.perf_counter() - start


def main():
    args = parse_args()
    scene = build(args)
    report = {"spp": args.spp, "seed": args.seed, "step_rate": args.step_rate, "out": args.out,
              "blender": bpy.app.version_string, "sampling_pattern": scene.cycles.sampling_pattern}
    if args.overhead:
        # A render call pays session start-up and scene sync besides its samples: a warm-up
        # render, then a 1-spp one, measure it, so that race.py can take it away.
        report["warmup_seconds"] = render_seconds(scene, 1)
        report["overhead_seconds"] = render_seconds(scene, 1)
    report["render_seconds"] = render_seconds(scene, args.spp)
    bpy.data.images["Render Result"].save_render(args.out, scene=scene)
    print("cycles_twin: " + json.dumps(report), flush=True)


main()
