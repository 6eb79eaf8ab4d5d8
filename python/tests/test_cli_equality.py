"""facet.render and `facet render` draw the same bytes for the same options."""

import numpy as np
import pytest

import facet
from conftest import BUNNY, cli_render

# (keywords, the same as flags)
CASES = [
    ({}, []),
    (
        {"mode": "phong", "material": "gold", "azimuth": 30, "elevation": 15, "light": (1, 2, 3, 0)},
        ["--mode", "phong", "--material", "gold", "--azimuth", "30", "--elevation", "15", "--light", "1,2,3,0"],
    ),
    ({"mode": "flat", "flat_at": "centroid", "cull": True}, ["--mode", "flat", "--flat-at", "centroid", "--cull"]),
    (
        {"mode": "outline", "hidden": "dashed", "line_width": 2.5, "line_color": (0.2, 0.1, 0.6)},
        ["--mode", "outline", "--hidden", "dashed", "--line-width", "2.5", "--line-color", "0.2,0.1,0.6"],
    ),
    ({"mode": "hidden-line", "azimuth": -40}, ["--mode", "hidden-line", "--azimuth", "-40"]),
    ({"mode": "wireframe", "background": (0.1, 0.2, 0.3)}, ["--mode", "wireframe", "--background", "0.1,0.2,0.3"]),
    ({"mode": "gouraud", "samples": 4, "material": "chrome"}, ["--samples", "4", "--material", "chrome"]),
    ({"mode": "phong", "shadows": "map", "floor": True, "elevation": 30}, ["--mode", "phong", "--shadows", "map", "--floor", "--elevation", "30"]),
    ({"shadows": True, "floor": True}, ["--shadows", "--floor"]),
    (
        {"light": [(1, 1, 1, 0), (-1, 0, 1, 1)], "light_diffuse": [None, (0.9, 0.2, 0.2)], "light_specular": [None, (1, 1, 1)]},
        ["--light", "1,1,1,0", "--light", "-1,0,1,1", "--light-diffuse", "0.9,0.2,0.2", "--light-specular", "1,1,1"],
    ),
    ({"mode": "phong", "edges": "feature", "kd": (0.3, 0.5, 0.8), "ks": (1, 1, 1), "shininess": 60},
     ["--mode", "phong", "--edges", "feature", "--kd", "0.3,0.5,0.8", "--ks", "1,1,1", "--shininess", "60"]),
    ({"alpha": 0.5, "background": (1, 1, 1, 0)}, ["--alpha", "0.5", "--background", "1,1,1,0"]),
    ({"ortho": True, "up": (0, 0, 1), "smooth_angle": 40}, ["--ortho", "--up", "0,0,1", "--smooth-angle", "40"]),
]


@pytest.mark.parametrize("keywords,flags", CASES, ids=[" ".join(f) or "defaults" for _, f in CASES])
def test_render_equals_cli(tmp_path, keywords, flags):
    frame = facet.render(BUNNY, 160, 120, **keywords)
    alpha = "background" in keywords and len(keywords["background"]) == 4
    expected = cli_render(tmp_path, [BUNNY, "--size", "160x120", *flags])
    got = frame.color if alpha else frame.color[..., :3]
    assert expected.shape == got.shape
    assert np.array_equal(expected, got), f"{np.count_nonzero(expected != got)} bytes differ"
    assert np.count_nonzero(got != got[0, 0]) > 100  # something is drawn


def test_render_of_a_loaded_mesh_equals_cli(tmp_path, bunny):
    frame = facet.render(bunny, 160, 120, mode="phong", azimuth=60)
    expected = cli_render(tmp_path, [BUNNY, "--size", "160x120", "--mode", "phong", "--azimuth", "60"])
    assert np.array_equal(expected, frame.color[..., :3])


def test_numpy_values_as_keywords(tmp_path):
    frame = facet.render(BUNNY, 160, 120, azimuth=np.float32(25.5), light=np.array([1.0, 2, 3, 0]))
    expected = cli_render(tmp_path, [BUNNY, "--size", "160x120", "--azimuth", "25.5", "--light", "1,2,3,0"])
    assert np.array_equal(expected, frame.color[..., :3])


def test_buffers_equal_cli_npy(tmp_path):
    frame = facet.render(BUNNY, 160, 120, mode="phong", samples=4, aovs=["depth", "normals", "ids"])
    depth, normals, ids = tmp_path / "d.npy", tmp_path / "n.npy", tmp_path / "i.npy"
    cli_render(tmp_path, [BUNNY, "--size", "160x120", "--mode", "phong", "--samples", "4",
                          "--depth-out", str(depth), "--normals-out", str(normals), "--ids-out", str(ids)])
    assert np.array_equal(np.load(depth), frame.depth)
    assert np.load(depth).dtype == np.float32
    assert np.array_equal(np.load(normals), frame.normals)
    both = np.load(ids)
    assert both.dtype == np.int32 and both.shape == (120, 160, 2)
    assert np.array_equal(both[..., 0], frame.instance_id)
    assert np.array_equal(both[..., 1], frame.triangle_id)


def test_ids_png_is_instance_plus_one(tmp_path):
    from conftest import read_png

    frame = facet.render(BUNNY, 160, 120, floor=True, elevation=20, aovs=["ids"])
    png = tmp_path / "ids.png"
    cli_render(tmp_path, [BUNNY, "--size", "160x120", "--floor", "--elevation", "20", "--ids-out", str(png)])
    mask = read_png(png)
    assert mask.dtype == np.uint16
    assert np.array_equal(mask.astype(np.int32) - 1, frame.instance_id)
    assert set(np.unique(mask)) == {0, 1, 2}  # nothing, the bunny, the floor


def test_renderer_arguments_are_its_flags(bunny):
    """Renderer.render's own arguments are made the same flags as keywords are: a background
    with alpha, the mode's default background, and the samples."""
    scene = facet.Scene()
    scene.add(bunny)
    scene.frame()
    renderer = facet.Renderer()
    clear = renderer.render(scene, 64, 48, background=(0.2, 0.4, 0.6, 0.5)).color
    # 0.2·255 = 51, 0.4·255 = 102, 0.6·255 = 153, 0.5·255 = 127.5 → 128 (half to even, as GL)
    assert clear[0, 0].tolist() == [51, 102, 153, 128]
    assert renderer.render(scene, 64, 48, mode="outline").color[0, 0].tolist() == [255, 255, 255, 255]
    one = renderer.render(scene, 64, 48, mode="flat", samples=1).color.copy()
    four = renderer.render(scene, 64, 48, mode="flat", samples=4).color
    assert np.count_nonzero(one != four) > 20  # the edges smoothed
