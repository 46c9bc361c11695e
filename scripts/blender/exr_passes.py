# Opens an EXR in Blender the way a compositor user does (an Image node in the compositor) and
# prints every view layer and pass Blender sees, with the socket type it gives each (Color,
# Vector, Value). Run through scripts/blender/check-exr.sh, which renders the file and compares
# the list with the passes glow writes (docs/renderer.md "EXR layers").
#   blender -b --factory-startup --python scripts/blender/exr_passes.py -- FILE.exr
import sys

import bpy

path = sys.argv[sys.argv.index("--") + 1]
image = bpy.data.images.load(path)
scene = bpy.context.scene
scene.use_nodes = True
tree = scene.node_tree
node = tree.nodes.new("CompositorNodeImage")
node.image = image  # loads the file: the image's type is known from here on
print("BLENDER image type:", image.type)  # MULTILAYER when Blender reads it as layers and passes
print("BLENDER view layer:", node.layer)
for socket in node.outputs:
    if socket.enabled:
        print("BLENDER pass: %s | %s" % (socket.name, socket.type))
