"""facet: a fast CPU renderer for triangle meshes, with numpy in and out.

No GPU and no display: meshes from files (load_mesh) or numpy arrays (Mesh), placed in a Scene
with lights and a camera, rendered by a Renderer into a Frame whose color, depth, normals and
ids are numpy arrays. facet.render(path, ...) is the one-call form, taking every option of
`facet render` as a keyword.

    import facet
    frame = facet.render("bunny.ply", 640, 480, mode="phong", material="gold", aovs=["depth"])
    frame.color        # (480, 640, 4) uint8
    frame.depth        # (480, 640) float32, distance along the view axis, 0 where empty
"""

from ._facet import (
    Camera,
    Error,
    Frame,
    Light,
    Material,
    Mesh,
    Renderer,
    Scene,
    __version__,
    load_mesh,
    materials,
    render,
    run_job,
)

__all__ = [
    "Camera",
    "Error",
    "Frame",
    "Light",
    "Material",
    "Mesh",
    "Renderer",
    "Scene",
    "__version__",
    "load_mesh",
    "materials",
    "render",
    "run_job",
]
