"""Turntables and views: frame k of a turntable is the single render at its azimuth, byte for
byte; GIFs and WebPs hold every frame; cameras.json's intrinsics and extrinsics put the mesh
where the image shows it."""

import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import facet
from conftest import BUNNY, CLI, read_png


def run(*args, check=True):
    return subprocess.run([CLI, "render", *map(str, args), "--quiet"], check=check,
                          capture_output=True, text=True)


@pytest.mark.parametrize(
    "flags",
    [["--mode", "phong", "--material", "gold"],
     ["--mode", "outline", "--hidden", "dashed", "--elevation", "20"],
     ["--floor", "--shadows", "--elevation", "25", "--azimuth", "10"]],
    ids=["phong", "outline", "floor-shadows"],
)
def test_turntable_frames_are_single_renders(tmp_path, flags):
    n = 7
    run(BUNNY, "--turntable", n, "-o", tmp_path / "t" / "frame_%03d.png", "--size", "120x90", *flags)
    start = float(flags[flags.index("--azimuth") + 1]) if "--azimuth" in flags else 0.0
    rest = [f for i, f in enumerate(flags) if f != "--azimuth" and (i == 0 or flags[i - 1] != "--azimuth")]
    frames = sorted((tmp_path / "t").iterdir())
    assert [f.name for f in frames] == [f"frame_{k:03d}.png" for k in range(n)]
    for k in (0, 1, 3, 6):
        azimuth = repr(np.float32(start + 360.0 * k / n).item())
        run(BUNNY, "--azimuth", azimuth, "-o", tmp_path / "single.png", "--size", "120x90", *rest)
        assert (tmp_path / "single.png").read_bytes() == frames[k].read_bytes(), f"frame {k}"
    first, later = read_png(frames[0]), read_png(frames[2])
    assert np.count_nonzero(first != later) > 100  # it turns


def test_turntable_gif(tmp_path):
    out = tmp_path / "turn.gif"
    run(BUNNY, "--turntable", 12, "--fps", 20, "-o", out, "--size", "96x72", "--material", "brass")
    gif = Image.open(out)
    assert gif.format == "GIF" and gif.size == (96, 72)
    assert gif.n_frames == 12
    assert gif.info.get("loop") == 0  # forever
    assert gif.info.get("duration") == 50  # 1/20 s
    # Each frame is the PNG frame of the same turntable, within its palette's steps.
    run(BUNNY, "--turntable", 12, "-o", tmp_path / "p" / "f_%02d.png", "--size", "96x72", "--material", "brass")
    for k in (0, 5, 11):
        gif.seek(k)
        got = np.asarray(gif.convert("RGB"), dtype=np.int16)
        png = read_png(tmp_path / "p" / f"f_{k:02d}.png").astype(np.int16)
        assert np.abs(got - png).mean() < 2.0, np.abs(got - png).mean()
        assert np.abs(got - png).max() < 48


def peak_memory_mb(*args):
    """The peak resident memory of `facet render ARGS`, in MB: a Python process of its own runs
    it, so that the peak is of that one child."""
    code = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True); "
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", code, CLI, "render", *map(str, args), "--quiet"],
                         check=True, capture_output=True, text=True)
    return int(out.stdout) / 1024


def test_a_gif_holds_no_more_than_a_frame(tmp_path):
    # 96 frames of 640x480 are 118 MB of RGBA: a GIF turntable samples the frames for its
    # palette (at most 2^23 pixels; measured 22 MB over a single render's peak) and draws them
    # again to write them, holding none (when it held them all: 138 MB over).
    single = peak_memory_mb(BUNNY, "--size", "640x480", "-o", tmp_path / "one.png")
    gif = peak_memory_mb(BUNNY, "--turntable", 96, "--size", "640x480", "-o", tmp_path / "t.gif")
    assert gif < single + 45, (single, gif)
    assert Image.open(tmp_path / "t.gif").n_frames == 96


def webp_frames(path):
    """The frames of an animated WebP as Pillow (libwebp's decoder) reads them: RGBA arrays and
    each frame's duration in milliseconds."""
    webp = Image.open(path)
    assert webp.format == "WEBP"
    frames, durations = [], []
    for k in range(webp.n_frames):
        webp.seek(k)
        webp.load()
        frames.append(np.asarray(webp.convert("RGBA"), dtype=np.int16))
        durations.append(webp.info["duration"])
    return webp, frames, durations


def test_turntable_webp(tmp_path):
    flags = ["--size", "96x72", "--material", "brass"]
    run(BUNNY, "--turntable", 12, "-o", tmp_path / "p" / "f_%02d.png", *flags)
    pngs = [read_png(tmp_path / "p" / f"f_{k:02d}.png").astype(np.int16) for k in range(12)]
    # Lossy (quality 90), 12 frames a second: each frame 1000/12 ms, rounded so that the
    # durations add up to one second; near the PNG frames (measured at this size: means 1.0 to
    # 1.4, 99th percentiles 14 to 18, chroma halved at the edges).
    run(BUNNY, "--turntable", 12, "-o", tmp_path / "turn.webp", *flags)
    webp, frames, durations = webp_frames(tmp_path / "turn.webp")
    assert webp.size == (96, 72) and len(frames) == 12
    assert webp.info.get("loop") == 0  # forever
    assert sum(durations) == 1000 and set(durations) <= {83, 84}, durations
    for k, (got, png) in enumerate(zip(frames, pngs)):
        assert (got[..., 3] == 255).all()
        diff = np.abs(got[..., :3] - png)
        assert diff.mean() < 1.6 and np.percentile(diff, 99) < 24, (k, diff.mean())
    # Lossless, 20 frames a second: the frames exactly.
    run(BUNNY, "--turntable", 12, "--webp-lossless", "--fps", 20, "-o", tmp_path / "exact.webp", *flags)
    _, frames, durations = webp_frames(tmp_path / "exact.webp")
    assert durations == [50] * 12
    for k, (got, png) in enumerate(zip(frames, pngs)):
        assert (got[..., :3] == png).all(), k
    # Over a transparent background, the alpha channel too.
    clear = flags + ["--background", "0,0,0,0"]
    run(BUNNY, "--turntable", 3, "-o", tmp_path / "c" / "f_%d.png", *clear)
    run(BUNNY, "--turntable", 3, "--webp-lossless", "-o", tmp_path / "clear.webp", *clear)
    _, frames, _ = webp_frames(tmp_path / "clear.webp")
    for k, got in enumerate(frames):
        png = read_png(tmp_path / "c" / f"f_{k}.png").astype(np.int16)
        assert png.shape[2] == 4 and (got[..., 3] == png[..., 3]).all(), k
        assert (got[..., 3] == 0).mean() > 0.5  # mostly background
        drawn = png[..., 3] > 0
        assert (got[..., :3][drawn] == png[..., :3][drawn]).all(), k


def test_sequence_usage_errors(tmp_path):
    bad = run(BUNNY, "--turntable", 4, "-o", tmp_path / "no_number.png", check=False)
    assert bad.returncode == 2 and "must hold the frame number" in bad.stderr
    both = run(BUNNY, "--turntable", 4, "--views", 4, "-o", tmp_path / "f_%d.png", check=False)
    assert both.returncode == 2 and "give one of them" in both.stderr
    fps = run(BUNNY, "--fps", 4, "-o", tmp_path / "f.png", check=False)
    assert fps.returncode == 2 and "--fps: applies to a --turntable or --views sequence" in fps.stderr
    depth = run(BUNNY, "--turntable", 2, "-o", tmp_path / "f_%d.png", "--depth-out", tmp_path / "d.npy", check=False)
    assert depth.returncode == 2 and "--depth-out" in depth.stderr
    missing = run("/no/such.ply", "--turntable", 3, "-o", tmp_path / "m" / "f_%d.png", check=False)
    assert missing.returncode == 1 and not list(tmp_path.glob("m/*"))
    quality = run(BUNNY, "--turntable", 2, "--webp-quality", 50, "-o", tmp_path / "q.gif", check=False)
    assert quality.returncode == 2 and "--webp-quality: applies to an animated WebP" in quality.stderr
    lossless = run(BUNNY, "--webp-lossless", "-o", tmp_path / "one.png", check=False)
    assert lossless.returncode == 2 and "--webp-lossless: applies to an animated WebP" in lossless.stderr
    high = run(BUNNY, "--turntable", 2, "--webp-quality", 101, "-o", tmp_path / "h.webp", check=False)
    assert high.returncode == 2 and "--webp-quality" in high.stderr
    wide = run(BUNNY, "--turntable", 2, "--size", "16384x64", "-o", tmp_path / "w.webp", check=False)
    assert wide.returncode == 2 and "an animated WebP holds up to 16383 pixels a side" in wide.stderr
    views = run(BUNNY, "--views", 2, "-o", tmp_path / "v.webp", check=False)
    assert views.returncode == 2 and "views are numbered images, not an animation" in views.stderr
    assert not list(tmp_path.glob("*.webp")) and not list(tmp_path.glob("*.gif"))


def project(frame, intrinsics, points):
    """Pixel coordinates (x right, y down, from the top-left corner) and depth of world points,
    by the NeRF convention: the camera looks down its -z with +y up."""
    c2w = np.array(frame["transform_matrix"])
    w2c = np.linalg.inv(c2w)
    p = points @ w2c[:3, :3].T + w2c[:3, 3]
    depth = -p[:, 2]
    x = intrinsics["cx"] + intrinsics["fl_x"] * p[:, 0] / depth
    y = intrinsics["cy"] - intrinsics["fl_y"] * p[:, 1] / depth
    return x, y, depth


def test_views_cameras_reproject_the_mesh(tmp_path, bunny):
    n, w, h = 10, 160, 120
    run(BUNNY, "--views", n, "-o", tmp_path / "v" / "view_%02d.png", "--size", f"{w}x{h}",
        "--ids-out", tmp_path / "v" / "ids_%02d.npy", "--depth-out", tmp_path / "v" / "depth_%02d.npy")
    cameras = json.loads((tmp_path / "v" / "cameras.json").read_text())
    assert len(cameras["frames"]) == n and cameras["w"] == w and cameras["h"] == h
    assert cameras["camera_angle_x"] == pytest.approx(2 * np.arctan(np.tan(np.radians(15)) * w / h))
    positions, triangles = bunny.positions.astype(np.float64), bunny.triangles
    eyes = []
    for k, frame in enumerate(cameras["frames"]):
        assert frame["file_path"] == f"view_{k:02d}.png"
        assert frame["ids_file_path"] == f"ids_{k:02d}.npy"
        rotation = np.array(frame["transform_matrix"])[:3, :3]
        assert np.allclose(rotation.T @ rotation, np.eye(3), atol=1e-6)
        eyes.append(np.array(frame["transform_matrix"])[:3, 3])
        ids = np.load(tmp_path / "v" / frame["ids_file_path"])
        depth = np.load(tmp_path / "v" / frame["depth_file_path"])
        ys, xs = np.nonzero(ids[..., 0] == 0)
        assert len(xs) > 300
        # Every drawn pixel's center lies in the projection of the triangle drawn there, at its
        # depth: the intrinsics and extrinsics are the render's own.
        pick = np.linspace(0, len(xs) - 1, 60).astype(int)
        for px, py in zip(xs[pick], ys[pick]):
            corners = positions[triangles[ids[py, px, 1]]]
            x, y, z = project(frame, cameras, corners)
            centre = np.array([px + 0.5, py + 0.5])
            a, b, c = np.stack([x, y], 1)
            m = np.array([b - a, c - a]).T
            u, v = np.linalg.solve(m, centre - a)
            assert u > -1e-3 and v > -1e-3 and u + v < 1 + 1e-3, (k, px, py, u, v)
            # depth, interpolated as the perspective projection does (1/z linear on screen)
            inv = (1 - u - v) / z[0] + u / z[1] + v / z[2]
            assert 1 / inv == pytest.approx(depth[py, px], rel=1e-4)
    # The views spread over the sphere: all sides of the model seen.
    directions = np.array(eyes) - np.mean(eyes, axis=0)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    assert np.all(np.abs(directions.mean(axis=0)) < 0.25)
    assert directions[:, 1].min() < -0.5 and directions[:, 1].max() > 0.5


def test_views_elevation_band(tmp_path):
    run(BUNNY, "--views", 16, "--views-elevation", "10,40", "-o", tmp_path / "v_%02d.png", "--size", "32x24")
    cameras = json.loads((tmp_path / "cameras.json").read_text())
    eyes = np.array([np.array(f["transform_matrix"])[:3, 3] for f in cameras["frames"]])
    # Elevation from the center of the model's bounds, which every view looks at.
    (x0, y0, z0), (x1, y1, z1) = facet.load_mesh(BUNNY).bounds
    d = eyes - np.array([(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2])
    elevation = np.degrees(np.arcsin(d[:, 1] / np.linalg.norm(d, axis=1)))
    assert elevation.min() > 10 - 1e-3 and elevation.max() < 40 + 1e-3
    assert elevation.max() - elevation.min() > 25
