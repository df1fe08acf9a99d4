"""blender_export.py: a scene file's OBJ meshes, camera and sun through Blender's own glTF exporter.

  blender -b --factory-startup -P scenes/tools/blender_export.py -- SCENE.json OUT.glb

Imports each mesh of the scene file with Blender's OBJ importer (its defaults: -Z forward, Y up),
adds the scene file's camera (its vertical field of view, the image's aspect ratio as the render
resolution) and its sun (a Blender sun of strength = the disc's irradiance in W/m^2, its colour
normalised, its angle the disc's diameter), then exports with export_scene.gltf at its defaults
(cameras and lights on). The sky has no glTF counterpart and is left out. For checking that a
Blender export renders lit as the hand-written scene (perf/results/gltf.md).
"""
import json
import math
import os
import sys

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index('--') + 1:]
scene_file, out = args[0], args[1]
desc = json.load(open(scene_file))
base = os.path.dirname(os.path.abspath(scene_file))


def to_blender(v):
    """The scene file's Y-up coordinates in Blender's Z-up ones (as the OBJ importer turns them)."""
    return Vector((v[0], -v[2], v[1]))


def resolve(relative):
    """As the asset search path does: the scene's folder, ICRENDER_ASSETS, then ../shared/scenes."""
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    folders = [base] + [f for f in os.environ.get('ICRENDER_ASSETS', '').split(':') if f]
    folders += [os.path.join(os.getcwd(), '..', 'shared', 'scenes'), os.path.join(repo, '..', 'shared', 'scenes')]
    for folder in folders:
        if os.path.isfile(os.path.join(folder, relative)):
            return os.path.join(folder, relative)
    sys.exit('blender_export: %s not found in %s' % (relative, ', '.join(folders)))


bpy.ops.wm.read_factory_settings(use_empty=True)
for mesh in desc['meshes']:
    bpy.ops.wm.obj_import(filepath=resolve(mesh['file']))

cam = desc['camera']
width, height = cam.get('width', 600), cam.get('height', 400)
scene = bpy.context.scene
scene.render.resolution_x, scene.render.resolution_y = width, height
camera_data = bpy.data.cameras.new('camera')
camera_data.sensor_fit = 'VERTICAL'
camera_data.angle_y = math.radians(cam.get('fov', 45))
camera = bpy.data.objects.new('camera', camera_data)
scene.collection.objects.link(camera)
eye = to_blender(cam['eye'])
camera.location = eye
camera.rotation_mode = 'QUATERNION'
camera.rotation_quaternion = (to_blender(cam['look_at']) - eye).to_track_quat('-Z', 'Y')
scene.camera = camera

sun = desc.get('sun')
if sun:
    radius = math.radians(sun.get('angular_radius_deg', 0.27))
    irradiance = [r * 2 * math.pi * (1 - math.cos(radius)) for r in sun['radiance']]
    light_data = bpy.data.lights.new('sun', 'SUN')
    light_data.energy = max(irradiance)
    light_data.color = [e / max(irradiance) for e in irradiance]
    light_data.angle = 2 * radius
    light = bpy.data.objects.new('sun', light_data)
    scene.collection.objects.link(light)
    light.rotation_mode = 'QUATERNION'
    light.rotation_quaternion = (-to_blender(sun['direction'])).to_track_quat('-Z', 'Y')

bpy.ops.export_scene.gltf(filepath=out, export_format='GLB' if out.lower().endswith('.glb') else 'GLTF_SEPARATE',
                          export_cameras=True, export_lights=True)
