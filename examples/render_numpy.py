"""facet from Python: render the bundled bunny to numpy arrays, and save them with numpy and the
standard library alone. (The README shows this file; the tests run it, so it stays true.)

    PYTHONPATH=build/python /usr/bin/python3 examples/render_numpy.py data/bunny.ply out/
"""

import pathlib
import struct
import sys
import zlib

import numpy as np

import facet


def save_png(path, rgb):
    """An 8-bit RGB PNG of an (H, W, 3) uint8 array, by the PNG specification and zlib."""
    height, width, _ = rgb.shape
    rows = b"".join(b"\0" + rgb[y].tobytes() for y in range(height))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
    pathlib.Path(path).write_bytes(png)


model, out = sys.argv[1], pathlib.Path(sys.argv[2])
out.mkdir(parents=True, exist_ok=True)

# One call, the CLI's options as keywords: `facet render MODEL --mode phong --material gold ...`
frame = facet.render(model, 640, 480, mode="phong", material="gold", azimuth=30, elevation=15,
                     aovs=["depth", "normals", "ids"])
save_png(out / "bunny.png", frame.color[..., :3])
np.save(out / "depth.npy", frame.depth)          # (480, 640) float32, scene units, 0 = nothing
np.save(out / "normals.npy", frame.normals)      # (480, 640, 3) float32, unit, world space
mask = frame.instance_id >= 0                    # (480, 640) int32, -1 = nothing
print(f"{mask.mean():.0%} of the pixels show the bunny, "
      f"{frame.depth[mask].min():.3f} to {frame.depth.max():.3f} units away")

# A scene of your own: meshes from numpy or files, placed, lit, framed, rendered many times.
mesh = facet.load_mesh(model)
scene = facet.Scene()
(x0, _, _), (x1, _, _) = mesh.bounds
beside = np.eye(4)
beside[0, 3] = 1.2 * (x1 - x0)  # a second bunny to the right of the first
left = scene.add(mesh, material="chrome")
right = scene.add(mesh, transform=beside,
                  material=facet.Material(diffuse=(0.8, 0.3, 0.2), specular=(1, 1, 1), shininess=40))
scene.lights.append(facet.Light(position=(1, 2, 3, 0)))
renderer = facet.Renderer()
for k in range(4):
    scene.frame(azimuth=90 * k, elevation=10)
    views = renderer.render(scene, 320, 240, mode="gouraud", samples=4, aovs=["ids"])
    save_png(out / f"pair_{k}.png", views.color[..., :3])
    print(f"view {k}: instance {left} covers {np.mean(views.instance_id == left):.1%}, "
          f"instance {right} {np.mean(views.instance_id == right):.1%}")
