"""Blender's glTF importer timed alone (the operator call, not Blender's start-up) on one file.

Usage: blender -b --factory-startup -P bench/blender_import_time.py -- FILE.glb
Prints `blender import: <seconds> s`; run it under /usr/bin/time -v for the process peak RSS.
"""
import sys
import time

import bpy
import numpy as np

np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
start = time.perf_counter()
bpy.ops.import_scene.gltf(filepath=path)
print(f"blender import: {time.perf_counter() - start:.2f} s")
