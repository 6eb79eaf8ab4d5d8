# Type stubs of the facet module (its C++ binding, facet._facet).
import os
from typing import Any, Iterable, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Vec3 = Sequence[float]
Color = Sequence[float]  # RGB or RGBA in [0, 1]
Mode = Literal["wireframe", "hidden-line", "outline", "flat", "gouraud", "phong"]
Buffer = Literal["depth", "normals", "ids"]

class Error(ValueError):
    """Bad input: a file, an array, a value or a keyword, named with the problem."""

class Mesh:
    def __init__(
        self,
        positions: npt.ArrayLike,
        triangles: npt.ArrayLike,
        normals: Optional[npt.ArrayLike] = None,
        colors: Optional[npt.ArrayLike] = None,
        uvs: Optional[npt.ArrayLike] = None,
    ) -> None: ...
    @property
    def positions(self) -> npt.NDArray[np.float32]: ...
    @property
    def normals(self) -> npt.NDArray[np.float32]: ...
    @property
    def colors(self) -> npt.NDArray[np.float32]: ...
    @property
    def uvs(self) -> npt.NDArray[np.float32]: ...
    @property
    def triangles(self) -> npt.NDArray[np.int32]: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def triangle_count(self) -> int: ...
    @property
    def bounds(self) -> Tuple[Tuple[float, float, float], Tuple[float, float, float]]: ...

def load_mesh(path: Union[str, os.PathLike[str]], keep_winding: bool = False) -> Mesh: ...

class Material:
    def __init__(
        self,
        *,
        ambient: Optional[Color] = None,
        diffuse: Optional[Color] = None,
        specular: Optional[Color] = None,
        emission: Optional[Color] = None,
        shininess: float = 0.0,
        name: str = "custom",
    ) -> None: ...
    @staticmethod
    def named(name: str) -> Material: ...
    @property
    def name(self) -> str: ...
    ambient: Tuple[float, float, float, float]
    diffuse: Tuple[float, float, float, float]
    specular: Tuple[float, float, float, float]
    emission: Tuple[float, float, float, float]
    shininess: float

def materials() -> list[str]: ...

class Light:
    def __init__(
        self,
        *,
        position: Sequence[float] = (0, 0, 1, 0),
        ambient: Optional[Color] = None,
        diffuse: Optional[Color] = None,
        specular: Optional[Color] = None,
        attenuation: Optional[Vec3] = None,
        spot: Optional[Sequence[float]] = None,
        casts_shadows: bool = True,
    ) -> None: ...
    @property
    def position(self) -> Tuple[float, float, float, float]: ...
    ambient: Tuple[float, float, float, float]
    diffuse: Tuple[float, float, float, float]
    specular: Tuple[float, float, float, float]
    casts_shadows: bool

class Camera:
    def __init__(
        self,
        *,
        eye: Vec3 = (0, 0, 5),
        target: Vec3 = (0, 0, 0),
        up: Vec3 = (0, 1, 0),
        fov: float = 30.0,
        near: float = 0.1,
        far: float = 100.0,
        orthographic: bool = False,
        ortho_height: float = 2.0,
    ) -> None: ...
    eye: Tuple[float, float, float]
    target: Tuple[float, float, float]
    up: Tuple[float, float, float]
    fov: float
    near: float
    far: float
    orthographic: bool
    ortho_height: float
    def view_matrix(self) -> npt.NDArray[np.float64]: ...

class Scene:
    def __init__(self) -> None: ...
    def add(
        self,
        mesh: Mesh,
        transform: Optional[npt.ArrayLike] = None,
        material: Union[str, Material, None] = None,
    ) -> int: ...
    lights: list[Light]
    camera: Camera
    def frame(self, azimuth: float = 0.0, elevation: float = 0.0, up: Optional[Vec3] = None) -> None: ...
    ambient: Tuple[float, float, float, float]
    specular: Literal["blinn", "phong"]
    local_viewer: bool
    two_sided: bool
    @property
    def instance_count(self) -> int: ...

class Frame:
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def color(self) -> npt.NDArray[np.uint8]: ...
    @property
    def window_depth(self) -> npt.NDArray[np.float32]: ...
    @property
    def depth(self) -> npt.NDArray[np.float32]: ...
    @property
    def normals(self) -> npt.NDArray[np.float32]: ...
    @property
    def instance_id(self) -> npt.NDArray[np.int32]: ...
    @property
    def triangle_id(self) -> npt.NDArray[np.int32]: ...
    def save(self, path: str, alpha: bool = False) -> None: ...

class Renderer:
    def __init__(self, threads: int = 0) -> None: ...
    def render(
        self,
        scene: Scene,
        width: int = 800,
        height: int = 600,
        mode: Mode = "gouraud",
        samples: int = 1,
        background: Optional[Color] = None,
        aovs: Iterable[Buffer] = (),
        **options: Any,
    ) -> Frame: ...

def render(
    model: Union[str, os.PathLike[str], Mesh],
    width: int = 800,
    height: int = 600,
    aovs: Iterable[Buffer] = (),
    **options: Any,
) -> Frame: ...

def run_job(job: dict[str, Any], resume: bool = False) -> dict[str, Any]: ...
