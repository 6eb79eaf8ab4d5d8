#include "views.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "scene_flags.hpp"

namespace facet::cli {
namespace {

// Where the pattern's one integer conversion is: [start, end) of "%03d"; throws otherwise.
std::pair<std::size_t, std::size_t> conversionIn(const std::string& pattern,
                                                 const std::string& flag) {
    std::size_t start = std::string::npos, end = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') continue;
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        if (j < pattern.size() && pattern[j] == '0') ++j;
        while (j < pattern.size() && std::isdigit((unsigned char)pattern[j])) ++j;
        if (j >= pattern.size() || pattern[j] != 'd' || start != std::string::npos || j - i > 4)
            throw UsageError(flag, "'" + pattern +
                                       "' must hold one frame number, as %d or %03d (and %% for "
                                       "a percent sign)");
        start = i, end = j + 1;
    }
    if (start == std::string::npos)
        throw UsageError(flag, "'" + pattern +
                                   "' must hold the frame number, as %d or %03d (frames/"
                                   "frame_%03d.png)");
    return {start, end};
}

}  // namespace

std::vector<View> turntableViews(int count, float azimuthDeg, float elevationDeg) {
    std::vector<View> views;
    for (int k = 0; k < count; ++k)
        views.push_back({float(double(azimuthDeg) + 360.0 * k / count), elevationDeg});
    return views;
}

std::vector<View> sphereViews(int count, float minElevationDeg, float maxElevationDeg) {
    const double golden = 180.0 * (3.0 - std::sqrt(5.0));  // degrees, the golden angle
    const double lo = std::sin(glm::radians(double(minElevationDeg)));
    const double hi = std::sin(glm::radians(double(maxElevationDeg)));
    std::vector<View> views;
    for (int k = 0; k < count; ++k) {
        const double height = lo + (hi - lo) * (k + 0.5) / count;  // even steps in area
        views.push_back(
            {float(std::fmod(golden * k, 360.0)), float(glm::degrees(std::asin(height)))});
    }
    return views;
}

void checkNumberedPattern(const std::string& pattern, const std::string& flag) {
    conversionIn(pattern, flag);
}

std::string numberedPath(const std::string& pattern, int k, const std::string& flag) {
    const auto [start, end] = conversionIn(pattern, flag);
    char number[32];
    std::snprintf(number, sizeof number, ("%" + pattern.substr(start + 1, end - start - 1)).c_str(),
                  k);
    std::string path;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (i == start) {
            path += number;
            i = end - 1;
        } else {
            path += pattern[i];
            if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] == '%') ++i;
        }
    }
    return path;
}

std::string camerasJson(const std::vector<ViewFile>& views, int width, int height,
                        const std::string& json) {
    namespace fs = std::filesystem;
    const fs::path base = fs::absolute(fs::path(json)).parent_path();
    auto relative = [&](const std::string& path) {
        return path.empty() ? std::string()
                            : fs::absolute(fs::path(path)).lexically_relative(base).string();
    };
    nlohmann::json out;
    const Camera& first = views.front().camera;
    const double aspect = double(width) / height;
    if (first.projection == Projection::perspective) {
        const double angleY = glm::radians(double(first.fovY));
        const double angleX = 2.0 * std::atan(std::tan(angleY / 2) * aspect);
        out["camera_angle_x"] = angleX;
        out["camera_angle_y"] = angleY;
        out["fl_x"] = width / (2.0 * std::tan(angleX / 2));
        out["fl_y"] = height / (2.0 * std::tan(angleY / 2));
    } else {
        out["orthographic"] = true;  // (NeRF's layout has no word for it)
    }
    out["cx"] = width / 2.0;
    out["cy"] = height / 2.0;
    out["w"] = width;
    out["h"] = height;
    out["frames"] = nlohmann::json::array();
    for (const ViewFile& v : views) {
        const glm::dmat4 cameraToWorld = glm::inverse(glm::dmat4(v.camera.viewMatrix()));
        nlohmann::json matrix = nlohmann::json::array();
        for (int r = 0; r < 4; ++r) {
            nlohmann::json row = nlohmann::json::array();
            for (int c = 0; c < 4; ++c) row.push_back(cameraToWorld[c][r]);
            matrix.push_back(row);
        }
        nlohmann::json frame = {{"file_path", relative(v.image)},
                                {"transform_matrix", matrix},
                                {"near", v.camera.near},
                                {"far", v.camera.far}};
        if (v.camera.projection == Projection::orthographic)
            frame["ortho_height"] = v.camera.orthoHeight;
        if (!v.depth.empty()) frame["depth_file_path"] = relative(v.depth);
        if (!v.normals.empty()) frame["normals_file_path"] = relative(v.normals);
        if (!v.ids.empty()) frame["ids_file_path"] = relative(v.ids);
        out["frames"].push_back(frame);
    }
    return out.dump(2) + "\n";
}

}  // namespace facet::cli
