"""The README's Python example runs, and writes PNGs that read back as the frames it drew."""

import pathlib
import subprocess
import sys

import numpy as np

import facet
from conftest import BUNNY, read_png

EXAMPLE = pathlib.Path(__file__).parents[2] / "examples" / "render_numpy.py"


def test_readme_example(tmp_path):
    result = subprocess.run([sys.executable, str(EXAMPLE), BUNNY, str(tmp_path)], check=True,
                            capture_output=True, text=True)
    assert "of the pixels show the bunny" in result.stdout
    assert result.stdout.count("view ") == 4
    frame = facet.render(BUNNY, 640, 480, mode="phong", material="gold", azimuth=30, elevation=15)
    assert np.array_equal(read_png(tmp_path / "bunny.png"), frame.color[..., :3])
    assert np.load(tmp_path / "depth.npy").shape == (480, 640)
    assert read_png(tmp_path / "pair_3.png").shape == (240, 320, 3)
