"""Shared helpers of the Python tests: the CLI to compare with, the bundled model, and a PNG
reader of the tests' own (the standard library's zlib and numpy, nothing of facet's)."""

import os
import pathlib
import struct
import subprocess
import zlib

import numpy as np
import pytest

import facet

CLI = os.environ.get("FACET_CLI", "facet")
DATA = pathlib.Path(os.environ.get("FACET_DATA", pathlib.Path(__file__).parents[2] / "data"))
BUNNY = str(DATA / "bunny.ply")


def read_png(path):
    """The pixels of an 8-bit RGB/RGBA or 16-bit gray PNG, as PNG's specification decodes them."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, color, _, _, interlace = header
    assert interlace == 0
    channels = {0: 1, 2: 3, 6: 4}[color]
    bpp = channels * depth // 8  # bytes a pixel
    stride = width * bpp
    raw = zlib.decompress(idat)
    out = np.zeros((height, stride), np.uint8)
    previous = np.zeros(stride, np.int32)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        if kind == 0:
            row = line
        elif kind == 2:
            row = (line + previous) & 0xFF
        else:  # Sub, Average, Paeth: each byte depends on the one bpp before it
            row = np.zeros(stride, np.int32)
            for x in range(stride):
                a = row[x - bpp] if x >= bpp else 0
                b = previous[x]
                c = previous[x - bpp] if x >= bpp else 0
                if kind == 1:
                    predicted = a
                elif kind == 3:
                    predicted = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    predicted = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[x] = (line[x] + predicted) & 0xFF
        out[y] = row
        previous = row
    if depth == 16:
        return out.view(">u2").reshape(height, width).astype(np.uint16)
    return out.reshape(height, width, channels)


def cli_render(tmp_path, args, name="cli.png"):
    """`facet render` with these arguments, and the pixels it wrote."""
    out = tmp_path / name
    subprocess.run([CLI, "render", *args, "-o", str(out), "--quiet"], check=True)
    return read_png(out)


@pytest.fixture(scope="session")
def bunny():
    return facet.load_mesh(BUNNY)
