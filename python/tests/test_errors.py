"""Every bad input is a facet.Error (a ValueError) whose message names the field, keyword or
file and the problem, in the library's and Python's words, never a command-line flag."""

import math

import numpy as np
import pytest

import facet
from conftest import BUNNY

QUAD = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
TRIS = [(0, 1, 2), (0, 2, 3)]


def raises(match, call, *args, **kwargs):
    with pytest.raises(facet.Error, match=match) as info:
        call(*args, **kwargs)
    assert "--" not in str(info.value), str(info.value)
    return str(info.value)


def test_error_is_a_value_error():
    assert issubclass(facet.Error, ValueError)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"positions": [(0, 0, math.nan), (1, 0, 0), (0, 1, 0)]}, r"positions: row 0 holds NaN"),
        ({"positions": [(0, 0, 0), (1, 0, math.inf), (0, 1, 0)]}, r"positions: row 1 holds an infinity"),
        ({"positions": [(0, 0), (1, 0), (0, 1)]}, r"positions: must have shape \(N, 3\)"),
        ({"positions": "abc"}, r"positions: holds <U3, not numbers"),
        ({"triangles": [(0, 1, 7)]}, r"triangles: row 0 names vertex 7 of a mesh of 3 vertices"),
        ({"triangles": [(0, -1, 2)]}, r"triangles: row 0 names vertex -1"),
        ({"triangles": [(0.0, 1.0, 2.0)]}, r"triangles: must be an integer array"),
        ({"triangles": [(0, 1)]}, r"triangles: must have shape \(M, 3\)"),
        ({"normals": [(0, 0, 1)] * 2}, r"normals: has 2 rows for 3 positions"),
        ({"normals": [(0, 0, math.nan)] * 3}, r"normals: row 0 holds NaN"),
        ({"colors": [(2, 0, 0)] * 3}, r"colors: row 0 has a component outside \[0, 1\]"),
        ({"colors": [(1, 0)] * 3}, r"colors: must have shape \(N, 3 or 4\)"),
        ({"uvs": [(0, 0, 0)] * 3}, r"uvs: must have shape \(N, 2\)"),
    ],
)
def test_bad_mesh_arrays(kwargs, match):
    arrays = {"positions": [(0, 0, 0), (1, 0, 0), (0, 1, 0)], "triangles": [(0, 1, 2)]}
    arrays.update(kwargs)
    raises(match, facet.Mesh, **arrays)


def test_bad_files(tmp_path):
    raises(r"/no/such\.ply: no such file", facet.load_mesh, "/no/such.ply")
    truncated = tmp_path / "truncated.ply"
    data = open(BUNNY, "rb").read()
    truncated.write_bytes(data[: len(data) // 2])
    raises(r"truncated\.ply", facet.load_mesh, str(truncated))
    empty = tmp_path / "empty.obj"
    empty.write_text("")
    raises(r"empty\.obj", facet.load_mesh, str(empty))
    raises(r"empty\.obj", facet.render, str(empty))
    raises(r"model: must be a path or a facet\.Mesh", facet.render, 42)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"bogus": 1}, r"bogus: is not a keyword of facet\.render \(it takes .*line_width"),
        ({"size": "10x10"}, r"size: is not a keyword"),
        ({"line-width": 2}, r"is not a keyword"),
        ({"line_width": 0}, r"line_width: '0' is outside \[0\.05, 64\]"),
        ({"line_width": "wide"}, r"line_width"),
        ({"line_width": True}, r"line_width: takes a value, not True or False"),
        ({"mode": "shiny"}, r"mode: shiny not in"),
        ({"samples": 3}, r"samples"),
        ({"material": "unobtainium"}, r"material: unknown material 'unobtainium'"),
        ({"cull": "yes"}, r"cull: is True or False, not \"yes\""),
        ({"light": (1, 2, 3, 7)}, r"light: w must be 1 \(point\) or 0 \(directional\)"),
        ({"light_diffuse": (1, 0, 0)}, r"light_diffuse: has 1 entries for 0 lights"),
        ({"azimuth": math.nan}, r"azimuth: nan is not a finite number"),
        ({"elevation": 95}, r"elevation"),
        ({"shadows": "maybe"}, r"shadows"),
        ({"shadows": "map", "samples": 4}, r"samples: does not combine with shadows"),
        ({"shadow_size": 512}, r"shadow_size: applies to shadows; give shadows too"),
        ({"mode": "wireframe", "hidden": "dashed"}, r"hidden"),
        ({"background": (2, 0, 0)}, r"background"),
        ({"eye": (0, 0, 0), "target": (0, 0, 0)}, r"eye"),
        ({"texture": "/no/such.png"}, r"texture: .*/no/such\.png"),
        ({"aovs": ["depth", "albedo"]}, r"aovs: 'albedo' is not a buffer"),
        ({"aovs": "depth"}, r"aovs: must be a list of names"),
    ],
)
def test_bad_render_keywords(kwargs, match):
    raises(match, facet.render, BUNNY, 64, 48, **kwargs)


@pytest.mark.parametrize("size", [(0, 10), (10, -1), (100000, 10)])
def test_absurd_sizes(size):
    raises(r"image size: .* is not a usable image size", facet.render, BUNNY, *size)
    scene = facet.Scene()
    scene.add(facet.Mesh(QUAD, TRIS))
    raises(r"image size", facet.Renderer().render, scene, *size)


def test_bad_scene_values():
    quad = facet.Mesh(QUAD, TRIS)
    scene = facet.Scene()
    raises(r"transform: must be a 4x4 array", scene.add, quad, np.eye(3))
    bad = np.eye(4)
    bad[0, 3] = math.nan
    raises(r"transform: holds a value that is not finite", scene.add, quad, bad)
    raises(r"material: unknown material 'nope'", scene.add, quad, None, "nope")
    raises(r"material: must be a material name or a facet\.Material", scene.add, quad, None, 3)
    scene.frame()
    raises(r"scene: has nothing to frame \(add a mesh first\)", facet.Renderer().render, scene)
    scene.add(quad)
    scene.lights.append("a lamp")
    raises(r"scene\.lights: holds 'a lamp', not a facet\.Light", facet.Renderer().render, scene)
    scene.lights = []
    raises(r"azimuth: is not a keyword of Renderer\.render", facet.Renderer().render, scene, azimuth=30)
    raises(r"threads: is not a keyword of Renderer\.render", facet.Renderer().render, scene, threads=2)
    raises(r"mode: phongg not in", facet.Renderer().render, scene, mode="phongg")
    raises(r"threads: must lie in \[0, 1024\]", facet.Renderer, -1)
    raises(r"elevation: must lie in \[-89\.9, 89\.9\]", scene.frame, 0, 90)
    raises(r"up: must hold 3 numbers, not 2", scene.frame, 0, 0, (0, 1))


def test_bad_lights_cameras_materials():
    raises(r"position: w must be 1", facet.Light, position=(0, 0, 1, 2))
    raises(r"position: a directional light needs a nonzero direction", facet.Light, position=(0, 0, 0, 0))
    raises(r"position: must hold 4 numbers, not 3", facet.Light, position=(0, 0, 1))
    raises(r"diffuse: components must lie in \[0, 1\]", facet.Light, diffuse=(0, 2, 0))
    raises(r"attenuation: needs non-negative factors", facet.Light, attenuation=(0, 0, 0))
    raises(r"spot: the cutoff must lie in \[0, 90\]", facet.Light, spot=(0, 0, -1, 120))
    raises(r"fov: must lie in \[0\.1, 179\]", facet.Camera, fov=0)
    raises(r"far: must be beyond the near plane", facet.Camera, near=5, far=1)
    raises(r"eye: holds nan, not a finite number", facet.Camera, eye=(0, math.nan, 1))
    raises(r"shininess: must lie in \[0, 128\]", facet.Material, shininess=200)
    raises(r"ambient: must hold 3 or 4 numbers, not 2", facet.Material, ambient=(1, 1))
    raises(r"name: unknown material 'tin'", facet.Material.named, "tin")
    scene = facet.Scene()
    raises(r"specular: 'cook-torrance' is not one of blinn or phong", setattr, scene, "specular", "cook-torrance")
    raises(r"camera: must be a facet\.Camera", setattr, scene, "camera", "eye")


def test_buffers_not_asked_for():
    frame = facet.render(BUNNY, 32, 24)
    raises(r"depth: is not in this frame: ask for it with aovs=\[\"depth\"\]", getattr, frame, "depth")
    raises(r"normals: is not in this frame: ask for it with aovs=\[\"normals\"\]", getattr, frame, "normals")
    raises(r"instance_id: is not in this frame: ask for it with aovs=\[\"ids\"\]", getattr, frame, "instance_id")
    raises(r"triangle_id: is not in this frame", getattr, frame, "triangle_id")


def test_render_warnings_are_python_warnings(tmp_path):
    with pytest.warns(UserWarning, match=r"light 2 has no color .*light_diffuse"):
        facet.render(BUNNY, 32, 24, light=[(1, 1, 1, 0), (0, 1, 0, 0)])
