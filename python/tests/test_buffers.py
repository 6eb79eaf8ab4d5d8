"""Depth, normals and ids against analytic geometry: a sphere seen in perspective and
orthographically (the ray through each pixel center met in closed form), and overlapping
squares under multisampling."""

import math

import numpy as np
import pytest

import facet

R = 1.1
CENTER = np.array([0.2, -0.1, 0.3])


def uv_sphere(rings=96, segments=192):
    """A unit sphere with exact normals, its vertices on the sphere (so the mesh lies inside it)."""
    theta = np.linspace(0, math.pi, rings + 1)
    phi = np.linspace(0, 2 * math.pi, segments + 1)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    positions = np.stack([np.sin(t) * np.cos(p), np.cos(t), -np.sin(t) * np.sin(p)], -1).reshape(-1, 3)
    index = np.arange((rings + 1) * (segments + 1)).reshape(rings + 1, segments + 1)
    a, b = index[:-1, :-1].ravel(), index[1:, :-1].ravel()
    c, d = index[1:, 1:].ravel(), index[:-1, 1:].ravel()
    triangles = np.concatenate([np.stack([a, b, c], -1), np.stack([a, c, d], -1)])
    return facet.Mesh(positions, triangles, normals=positions)


def look_at(eye, target, up):
    """gluLookAt's matrix, from its manual page."""
    f = np.asarray(target, float) - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def sphere_scene(orthographic):
    # Turned about an oblique axis and scaled by R: the normals go through the transform's
    # inverse transpose, which a rotation and a uniform scale keep as the sphere's own.
    axis = np.array([1.0, 2.0, 0.5]) / np.linalg.norm([1.0, 2.0, 0.5])
    angle = 0.7
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    rotation = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
    transform = np.eye(4)
    transform[:3, :3] = R * rotation
    transform[:3, 3] = CENTER
    scene = facet.Scene()
    scene.add(uv_sphere(), transform)
    scene.camera = facet.Camera(eye=(0.8, 1.1, 4.5), target=(0.1, 0.0, 0.2), up=(0, 1, 0), fov=38,
                                near=1.5, far=9.0, orthographic=orthographic, ortho_height=3.0)
    return scene


def analytic(scene, width, height):
    """For each pixel center: whether its ray meets the sphere well inside or well outside its
    rim, and where it meets it: eye depth and world normal."""
    cam = scene.camera
    eye = np.array(cam.eye)
    view = look_at(eye, cam.target, np.array(cam.up))
    center_eye = view[:3, :3] @ CENTER + view[:3, 3]
    xs = (np.arange(width) + 0.5) / width * 2 - 1
    ys = 1 - (np.arange(height) + 0.5) / height * 2
    nx, ny = np.meshgrid(xs, ys)
    aspect = width / height
    if cam.orthographic:
        origin = np.stack([nx * cam.ortho_height / 2 * aspect, ny * cam.ortho_height / 2, np.zeros_like(nx)], -1)
        direction = np.broadcast_to([0.0, 0.0, -1.0], origin.shape)
    else:
        tan = math.tan(math.radians(cam.fov) / 2)
        origin = np.zeros(nx.shape + (3,))
        direction = np.stack([nx * tan * aspect, ny * tan, -np.ones_like(nx)], -1)
    # |o + t d − c|² = R²: the nearer root.
    oc = origin - center_eye
    a = np.sum(direction * direction, -1)
    b = np.sum(direction * oc, -1)
    c = np.sum(oc * oc, -1) - R * R
    disc = b * b - a * c
    t = (-b - np.sqrt(np.maximum(disc, 0))) / a
    hit = origin + t[..., None] * direction
    depth = -hit[..., 2]
    normal_eye = (hit - center_eye) / R
    normal_world = normal_eye @ view[:3, :3]  # the inverse of a rotation is its transpose
    # How far the ray passes from the center, in radii
    miss = np.sqrt(np.maximum(c + R * R - b * b / a, 0)) / R
    facing = -np.sum(normal_eye * direction, -1) / np.sqrt(a)
    return miss, depth, normal_world, facing


@pytest.mark.parametrize("orthographic", [False, True], ids=["perspective", "orthographic"])
@pytest.mark.parametrize("mode", ["gouraud", "phong", "flat"])
def test_sphere_depth_and_normals(orthographic, mode):
    width, height = 240, 180
    scene = sphere_scene(orthographic)
    frame = facet.Renderer().render(scene, width, height, mode=mode, aovs=["depth", "normals", "ids"])
    miss, depth, normal, facing = analytic(scene, width, height)

    # Coverage: the mesh's vertices lie on the sphere and its widest gap from it (a face's
    # center between rings 1.9e-2 rad apart) is under 3e-4 of the radius.
    inside, outside = miss < 0.998, miss > 1.0001
    assert np.all(frame.instance_id[inside] == 0)
    assert np.all(frame.instance_id[outside] == -1)
    assert np.all(frame.triangle_id[outside] == -1)
    assert np.all(frame.depth[outside] == 0) and np.all(frame.normals[outside] == 0)
    assert np.all((frame.window_depth < 1) == (frame.instance_id >= 0))
    assert inside.sum() > 0.2 * width * height

    # Depth: the faces lie inside the sphere by at most 3e-4 R (their deepest points), which a
    # ray meeting the sphere at incidence cos θ sees as 3e-4 R / cos θ farther.
    seen = inside & (facing > 0.3)
    error = frame.depth[seen] - depth[seen]
    assert np.all(error >= -1e-5)
    assert np.all(error <= 3.3e-4 * R / facing[seen] + 1e-5), error.max()

    lengths = np.linalg.norm(frame.normals[inside], axis=-1)
    assert np.allclose(lengths, 1, atol=1e-5)
    angle = np.degrees(np.arccos(np.clip(np.sum(frame.normals[seen] * normal[seen], -1), -1, 1)))
    if mode == "flat":
        # A face's normal is the sphere's at some point of the face: within its angular size
        # (the longest edge spans 2.3e-2 rad ~ 1.3 degrees; 1.32 measured).
        assert angle.max() < 1.4, angle.max()
    else:
        # Exact vertex normals interpolated: off by the second order of the spacing (0.050
        # degrees at most, measured).
        assert angle.max() < 0.06, angle.max()


def test_depth_is_metric_not_window():
    """A plane at a known distance: depth is that distance, for any near and far planes."""
    positions = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    plane = facet.Mesh(positions, [(0, 1, 2), (0, 2, 3)])
    for near, far in [(0.5, 10.0), (2.0, 1000.0)]:
        scene = facet.Scene()
        scene.add(plane, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -1.25], [0, 0, 0, 1]])
        scene.camera = facet.Camera(eye=(0, 0, 3), target=(0, 0, 0), fov=20, near=near, far=far)
        frame = facet.Renderer().render(scene, 64, 48, aovs=["depth"])
        assert np.allclose(frame.depth, 4.25, rtol=1e-6)


def square(x0, y0, x1, y1, z):
    positions = [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]
    return facet.Mesh(positions, [(0, 1, 2), (0, 2, 3)])


@pytest.mark.parametrize("samples", [1, 4, 16])
def test_ids_under_multisampling(samples):
    """Two squares, one partly in front of the other, seen orthographically: every pixel's ids
    are those of the surface at its center (never a mix), whatever the samples."""
    scene = facet.Scene()
    scene.add(square(-1.03, -0.61, 0.07, 0.49, 0.0), material="gold")
    scene.add(square(-0.33, -0.27, 0.71, 0.77, 0.5), material="chrome")
    scene.camera = facet.Camera(eye=(0, 0, 5), target=(0, 0, 0), orthographic=True, ortho_height=2.0, near=1, far=10)
    width, height = 160, 120
    frame = facet.Renderer().render(scene, width, height, mode="flat", samples=samples, aovs=["ids", "depth"])

    x = ((np.arange(width) + 0.5) / width * 2 - 1) * (width / height)  # world units, the height 2
    y = 1 - (np.arange(height) + 0.5) / height * 2
    px, py = np.meshgrid(x, y)
    in_a = (px > -1.03) & (px < 0.07) & (py > -0.61) & (py < 0.49)
    in_b = (px > -0.33) & (px < 0.71) & (py > -0.27) & (py < 0.77)
    expected = np.where(in_b, 1, np.where(in_a, 0, -1))
    assert np.array_equal(frame.instance_id, expected)
    # Each square's triangles (0, 1, 2) and (0, 2, 3) meet on its diagonal from corner 0 to 2:
    # triangle 0 below it.
    below_a = (py - -0.61) * (0.07 - -1.03) < (px - -1.03) * (0.49 - -0.61)
    below_b = (py - -0.27) * (0.71 - -0.33) < (px - -0.33) * (0.77 - -0.27)
    expected_triangle = np.where(in_b, np.where(below_b, 0, 1), np.where(in_a, np.where(below_a, 0, 1), -1))
    assert np.array_equal(frame.triangle_id, expected_triangle)
    assert np.allclose(frame.depth[in_b], 4.5) and np.allclose(frame.depth[in_a & ~in_b], 5.0)
    if samples > 1:
        # The color is multisampled: edge pixels mix the two squares' colors (else this test
        # would not show the ids staying whole where the color does not).
        single = facet.Renderer().render(scene, width, height, mode="flat", samples=1).color
        assert np.count_nonzero(np.any(frame.color != single, axis=-1)) > 100


def test_translucent_surfaces_leave_buffers_alone():
    scene = facet.Scene()
    scene.add(square(-1, -1, 1, 1, 0.0))
    scene.add(square(-0.5, -0.5, 0.5, 0.5, 0.5), material=facet.Material(diffuse=(1, 0, 0, 0.5)))
    scene.camera = facet.Camera(eye=(0, 0, 5), orthographic=True, ortho_height=3.0, near=1, far=10)
    frame = facet.Renderer().render(scene, 60, 60, aovs=["ids", "depth"])
    assert set(np.unique(frame.instance_id)) == {-1, 0}
    assert np.allclose(frame.depth[frame.instance_id == 0], 5.0)
    red = frame.color[30, 30]
    assert red[0] > red[1] + 50  # the translucent square is drawn over the opaque one


def test_wireframe_has_no_surfaces():
    scene = facet.Scene()
    scene.add(square(-1, -1, 1, 1, 0.0))
    scene.camera = facet.Camera(eye=(0, 0, 5), orthographic=True, ortho_height=3.0, near=1, far=10)
    frame = facet.Renderer().render(scene, 60, 60, mode="wireframe", aovs=["ids", "depth"])
    assert np.all(frame.instance_id == -1) and np.all(frame.depth == 0)
    hidden = facet.Renderer().render(scene, 60, 60, mode="hidden-line", aovs=["ids"])
    assert hidden.instance_id[30, 30] == 0  # hidden lines are judged against the surfaces
