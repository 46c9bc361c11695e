# Imports what glow hands off into Blender 3.4 the documented way (docs/handoff.md) and says what
# Blender made of it: the strands as OBJ and PLY curves, the glow as a Volume object with the
# material docs/handoff.md describes; then renders the volume from the preset's camera with
# Cycles to an image (docs/images/blender-vdb.png).
#   blender -b --factory-startup --python scripts/blender/import_handoff.py -- \
#       PRESET.json STRANDS.obj STRANDS.ply GLOW.vdb OUT.png
# GLOW.vdb and OUT.png "-": the strands only (no volume, no render).
import json
import math
import sys

import bpy
import mathutils

preset_path, obj_path, ply_path, vdb_path, out_path = sys.argv[sys.argv.index("--") + 1:][:5]
preset = json.load(open(preset_path))
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene

# glow is Y-up, Blender Z-up: (x, y, z) -> (x, -z, y), what the OBJ importer's default axes do.
def to_blender(p):
    return mathutils.Vector((p[0], -p[2], p[1]))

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
volume.rotation_euler = (math.radians(90), 0, 0)  # Y-up grids into Blender's Z-up world
volume.data.grids.load()
for grid in volume.data.grids:
    print("BLENDER vdb grid: %s | %s | %d channels" % (grid.name, grid.data_type, grid.channels))

# Glow emits and does not absorb: density 0, emission colour from the "emission" grid, strength 1
# (Cycles integrates volume emission along the ray, as glow's renderer does).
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
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 32
scene.cycles.use_denoising = False  # Debian's Blender 3.4 is built without Open Image Denoise
scene.render.resolution_x = preset["render"]["width"]
scene.render.resolution_y = preset["render"]["height"]
scene.render.resolution_percentage = 50
scene.view_settings.view_transform = "Filmic"
scene.view_settings.exposure = camera_settings.get("exposure_ev", 0.0)
scene.render.filepath = out_path
bpy.ops.render.render(write_still=True)
print("BLENDER rendered:", out_path)
