"""One renderer, hundreds of frames: memory stays flat, and arrays stay valid after later renders."""

import gc
import os

import numpy as np

import facet
from conftest import BUNNY


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_four_hundred_frames_on_one_renderer(bunny):
    scene = facet.Scene()
    scene.add(bunny, material="gold")
    scene.frame(azimuth=10)
    renderer = facet.Renderer()
    checksum = 0

    def frames(count, start):
        nonlocal checksum
        for k in range(count):
            frame = renderer.render(scene, 320, 240, mode="phong", samples=4 if k % 2 else 1,
                                    aovs=["depth", "normals", "ids"])
            checksum += int(frame.color[120, 160, 0]) + int(frame.instance_id.max())
            scene.frame(azimuth=start + k)

    frames(50, 0)  # the renderer's buffers and Python's caches grow to their size
    gc.collect()
    before = resident_bytes()
    frames(400, 50)
    gc.collect()
    grown = resident_bytes() - before
    # One frame's buffers (color, window depth, eye depth, normals, ids) are 320x240x28 bytes:
    # 2.1 MB. A leak of them, or of the views on them, would grow by 400 times that.
    assert grown < 4 * 2**20, f"resident memory grew by {grown / 2**20:.1f} MB over 400 frames"
    assert checksum > 0


def test_many_renderers_and_one_call_renders():
    for _ in range(3):  # warm up
        facet.render(BUNNY, 200, 150, aovs=["depth"])
    gc.collect()
    before = resident_bytes()
    for _ in range(150):
        facet.Renderer()
        frame = facet.render(BUNNY, 200, 150, aovs=["depth"])
        del frame
    gc.collect()
    grown = resident_bytes() - before
    assert grown < 4 * 2**20, f"resident memory grew by {grown / 2**20:.1f} MB over 150 renders"


def test_arrays_stay_valid_after_the_next_render(bunny):
    scene = facet.Scene()
    scene.add(bunny)
    scene.frame()
    renderer = facet.Renderer()
    first = renderer.render(scene, 160, 120, aovs=["depth"])
    color, depth = first.color, first.depth
    kept_color, kept_depth = color.copy(), depth.copy()
    del first  # the arrays alone keep the frame
    scene.frame(azimuth=90)
    second = renderer.render(scene, 160, 120, aovs=["depth"])
    assert not np.array_equal(second.color, kept_color)
    assert np.array_equal(color, kept_color) and np.array_equal(depth, kept_depth)
    # Once the first frame is let go, its buffers serve again, and the new frame is right.
    del color, depth
    scene.frame()
    third = renderer.render(scene, 160, 120, aovs=["depth"])
    assert np.array_equal(third.color, kept_color) and np.array_equal(third.depth, kept_depth)
