// The views of an image sequence: a turntable's (azimuths 360·k/N about the up axis) or a
// dataset's (N cameras evenly on the sphere around the model, a Fibonacci lattice), their
// files' names from a pattern (frames/frame_%03d.png), and cameras.json, the views'
// intrinsics and extrinsics in the layout of NeRF's transforms.json.
#pragma once

#include <string>
#include <vector>

#include <facet/facet.hpp>

namespace facet::cli {

struct View {
    float azimuthDeg = 0.0f, elevationDeg = 0.0f;
};

// N views turning about the up axis from `azimuth`, at `elevation`: azimuth + 360·k/N.
std::vector<View> turntableViews(int count, float azimuthDeg, float elevationDeg);

// N views spread evenly over the band of the sphere between two elevations (a Fibonacci
// lattice: even steps in the sine of the elevation, the golden angle apart in azimuth).
std::vector<View> sphereViews(int count, float minElevationDeg, float maxElevationDeg);

// `pattern` with its one printf integer conversion (%d, %03d, ...) made k; a pattern without
// exactly one is a UsageError naming `flag`.
std::string numberedPath(const std::string& pattern, int k, const std::string& flag);
void checkNumberedPattern(const std::string& pattern, const std::string& flag);

// One entry of cameras.json: the file it describes and the camera that saw it.
struct ViewFile {
    std::string image, depth, normals, ids;  // paths as written (relative or absolute)
    Camera camera;
};

// cameras.json for views seen in width × height images: camera_angle_x (and _y), fl_x, fl_y,
// cx, cy, w, h; per frame its file_path (relative to the directory `json` is in), its
// transform_matrix (camera to world, OpenGL's axes as NeRF takes them: the camera looks down
// its −z, +y up), its near and far, and the paths of its buffers.
std::string camerasJson(const std::vector<ViewFile>& views, int width, int height,
                        const std::string& json);

}  // namespace facet::cli
