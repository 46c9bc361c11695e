# Imports what glow hands off into Blender 3.4 the documented way (docs/handoff.md) and says what
# Blender made of it: the strands as OBJ and PLY curves, the glow as a Volume object with the
# material docs/handoff.md describes; then renders the volume, with the OBJ strands as thin blue
# curves for reference, from the preset's camera to an image (docs/images/blender-vdb.png).
#   blender -b --factory-startup --python scripts/blender/import_handoff.py -- \
#       PRESET.json STRANDS.obj STRANDS.ply GLOW.vdb OUT.png [eevee|cycles]
# GLOW.vdb and OUT.png "-": the strands only (no volume, no render).
# eevee (the default): 960x540 in about 4 minutes on 2 busy cores, in Mesa's software OpenGL (no
# GPU or display needed). EEVEE and Workbench copy each grid into a dense 3D texture over its
# active bounding box, so export with a coarser --voxel (check-handoff.sh uses 0.006: about
# 1015x408x407 voxels for the default scene, Blender's peak 3.7 GB); the default voxel (0.003:
# 2023x823x800 voxels, 21 GB as floats) does not fit. cycles: reads the grids sparsely (any
# voxel size), 480x270 at 32 samples, most of an hour on 2 busy cores.
import json
import math
import sys

import bpy
import mathutils

args = sys.argv[sys.argv.index("--") + 1:]
preset_path, obj_path, ply_path, vdb_path, out_path = args[:5]
engine = args[5] if len(args) > 5 else "eevee"
if engine not in ("eevee", "cycles"):
    sys.exit("import_handoff.py: the engine is eevee or cycles, not " + engine)
preset = json.load(open(preset_path))
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene

# glow is Y-up, Blender Z-up: (x, y, z) -> (x, -z, y), what the OBJ importer's default axes do
# (forward -Z, up Y), and what a rotation of +90 degrees about X does.
def to_blender(p):
    return mathutils.Vector((p[0], -p[2], p[1]))

def world_bounds(obj):
    corners = [obj.matrix_world @ mathutils.Vector(c) for c in obj.bound_box]
    return ([round(min(c[i] for c in corners), 2) for i in range(3)],
            [round(max(c[i] for c in corners), 2) for i in range(3)])

bpy.ops.wm.obj_import(filepath=obj_path)
obj = bpy.context.selected_objects[0]
print("BLENDER obj: object %s, %d vertices, %d edges" % (obj.name, len(obj.data.vertices), len(obj.data.edges)))
obj.hide_render = True

bpy.ops.import_mesh.ply(filepath=ply_path)
ply = bpy.context.selected_objects[0]
ply.rotation_euler = (math.radians(90), 0, 0)  # the PLY importer keeps the file's axes
print("BLENDER ply: object %s, %d vertices, %d edges" % (ply.name, len(ply.data.vertices), len(ply.data.edges)))
ply.hide_render = True
if vdb_path == "-":
    sys.exit(0)

bpy.ops.object.volume_import(filepath=vdb_path, align="WORLD", location=(0, 0, 0))
volume = bpy.context.selected_objects[0]
# The grids are in glow's Y-up world; Blender imports them as they are (glow's up along Blender's
# Y), so the object is rotated +90 degrees about X, as the OBJ importer converts the strands.
volume.rotation_euler = (math.radians(90), 0, 0)
volume.data.grids.load()
for grid in volume.data.grids:
    print("BLENDER vdb grid: %s | %s | %d channels" % (grid.name, grid.data_type, grid.channels))
bpy.context.view_layer.update()
print("BLENDER vdb world bounds: min %s max %s" % world_bounds(volume))
print("BLENDER obj world bounds: min %s max %s" % world_bounds(obj))

# Glow emits and does not absorb: density 0, emission colour from the "emission" grid, strength 1
# (Cycles and EEVEE integrate volume emission along the ray, as glow's renderer does).
material = bpy.data.materials.new("glow")
material.use_nodes = True
nodes, links = material.node_tree.nodes, material.node_tree.links
nodes.clear()
output = nodes.new("ShaderNodeOutputMaterial")
principled = nodes.new("ShaderNodeVolumePrincipled")
attribute = nodes.new("ShaderNodeAttribute")
attribute.attribute_name = "emission"
principled.inputs["Density"].default_value = 0.0
principled.inputs["Emission Strength"].default_value = 1.0
links.new(attribute.outputs["Color"], principled.inputs["Emission Color"])
links.new(principled.outputs["Volume"], output.inputs["Volume"])
volume.data.materials.append(material)

# For reference in the picture: the OBJ strands as curves of radius 2 mm, emitting a pale blue
# (the OBJ's loose edges would not render).
bpy.ops.object.select_all(action="DESELECT")
obj.select_set(True)
bpy.context.view_layer.objects.active = obj
bpy.ops.object.convert(target="CURVE")
strands = bpy.context.view_layer.objects.active
strands.data.bevel_depth = 0.002
strands.hide_render = False
strands_material = bpy.data.materials.new("strands")
strands_material.use_nodes = True
bsdf = strands_material.node_tree.nodes["Principled BSDF"]
bsdf.inputs["Base Color"].default_value = (0, 0, 0, 1)
bsdf.inputs["Emission"].default_value = (0.36, 0.72, 1.2, 1)
strands.data.materials.append(strands_material)

camera_settings = preset["camera"]
camera_data = bpy.data.cameras.new("glow camera")
camera_data.sensor_fit = "VERTICAL"
camera_data.angle_y = math.radians(camera_settings["fov_deg"])
camera = bpy.data.objects.new("glow camera", camera_data)
scene.collection.objects.link(camera)
camera.location = to_blender(camera_settings["position"])
direction = to_blender(camera_settings["target"]) - camera.location
camera.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
scene.camera = camera

world = bpy.data.worlds.new("black")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
scene.world = world
scene.render.resolution_x = preset["render"]["width"]
scene.render.resolution_y = preset["render"]["height"]
if engine == "eevee":
    scene.render.engine = "BLENDER_EEVEE"
    scene.render.resolution_percentage = 100
    eevee = scene.eevee
    eevee.taa_render_samples = 32
    eevee.use_bloom = False
    # EEVEE integrates volumes on a froxel grid (2x2-pixel tiles, 128 slices); the slices are
    # spread evenly over the depths the volume's bounding box covers, not over 0.1..100.
    eevee.volumetric_tile_size = "2"
    eevee.volumetric_samples = 128
    eevee.volumetric_sample_distribution = 0.0
    corners = [volume.matrix_world @ mathutils.Vector(c) for c in volume.bound_box]
    distances = [(c - camera.location).length for c in corners]
    eevee.volumetric_start = max(0.1, min(distances) - 0.5)
    eevee.volumetric_end = max(distances) + 0.5
else:
    scene.render.engine = "CYCLES"
    scene.render.resolution_percentage = 50
    scene.cycles.device = "CPU"
    scene.cycles.samples = 32
    scene.cycles.use_denoising = False  # Debian's Blender 3.4 is built without Open Image Denoise
scene.view_settings.view_transform = "Filmic"
scene.view_settings.exposure = camera_settings.get("exposure_ev", 0.0)
scene.render.dither_intensity = 0.0  # no noise added to the 8-bit PNG (it compresses better)
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGB"
scene.render.image_settings.compression = 100
scene.render.filepath = out_path
bpy.ops.render.render(write_still=True)
print("BLENDER rendered with %s: %s" % (scene.render.engine, out_path))
