// loadMesh: the checks every file gets, the reader for its format, and the same clean-up after
// every reader (triangles with non-finite corners skipped, unused vertices dropped).
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

#include "io/declared_sizes.hpp"
#include "io/importers.hpp"

namespace facet {
namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool startsWithPly(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in && std::string_view(magic, 3) == "ply" && (magic[3] == '\n' || magic[3] == '\r');
}

// Drops the triangles with a non-finite corner, in place; returns how many.
std::size_t dropNonFinite(Mesh& mesh) {
    if (mesh.triangleMaterials.size() != mesh.triangles.size())
        mesh.triangleMaterials.assign(mesh.triangles.size(), 0);
    if (std::all_of(mesh.positions.begin(), mesh.positions.end(), finite)) return 0;
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 tri = mesh.triangles[t];
        if (!finite(mesh.positions[tri.x]) || !finite(mesh.positions[tri.y]) ||
            !finite(mesh.positions[tri.z]))
            continue;
        mesh.triangles[kept] = tri;
        mesh.triangleMaterials[kept] = mesh.triangleMaterials[t];
        ++kept;
    }
    const std::size_t skipped = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    mesh.triangleMaterials.resize(kept);
    return skipped;
}

// Whether the triangles use every vertex and number them in the order they first use them (as
// most writers leave a mesh): then the renumbering below changes nothing.
bool inFirstUseOrder(const Mesh& mesh) {
    std::uint32_t next = 0;
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            if (t[k] > next) return false;
            if (t[k] == next) ++next;
        }
    return next == mesh.positions.size();
}

// Skips triangles with a non-finite corner and vertices no triangle uses.
void finish(const std::string& path, Mesh& mesh, const LoadOptions& options, LoadReport& report) {
    const std::size_t skipped = dropNonFinite(mesh);
    report.skippedTriangles = skipped;
    if (skipped > 0)
        report.warnings.push_back("skipped " + std::to_string(skipped) +
                                  " triangles with NaN or infinite coordinates");
    if (mesh.triangles.empty())
        throw Error(path,
                    skipped > 0 ? "has no triangle with finite coordinates" : io::kNoTriangles);
    if (!std::all_of(mesh.normals.begin(), mesh.normals.end(), finite)) {
        report.warnings.push_back(
            "the file's normals are not all finite; computing normals instead");
        mesh.normals.clear();
    }
    // A closed surface wound clockwise seen from outside is lit from within and culled from
    // without (OFF/Wuson.off of the test models): turned the right way round. Then normals
    // that point against the winding (into closed surfaces, as the file's own may) are turned.
    if (options.orient) {
        if (const std::size_t turned = orientClosedParts(mesh); turned > 0)
            report.warnings.push_back("turned " + std::to_string(turned) +
                                      " triangles the right way round: they close a surface "
                                      "and were wound inside out (clockwise seen from outside)");
        if (normalsPointAgainstWinding(mesh)) {
            for (glm::vec3& n : mesh.normals) n = -n;
            report.warnings.push_back(
                "the file's normals point against its faces' winding; turned them round");
        }
    }
    // Drop positions no triangle uses (they would only widen the bounds), numbering the rest in
    // the order the triangles first use them.
    if (inFirstUseOrder(mesh)) return;
    std::vector<std::uint32_t> remap(mesh.positions.size(), UINT32_MAX);
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> colors;
    std::vector<glm::vec2> uvs;
    for (glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& r = remap[t[k]];
            if (r == UINT32_MAX) {
                r = std::uint32_t(positions.size());
                positions.push_back(mesh.positions[t[k]]);
                if (!mesh.normals.empty()) normals.push_back(mesh.normals[t[k]]);
                if (!mesh.colors.empty()) colors.push_back(mesh.colors[t[k]]);
                if (!mesh.uvs.empty()) uvs.push_back(mesh.uvs[t[k]]);
            }
            t[k] = r;
        }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.colors = std::move(colors);
    mesh.uvs = std::move(uvs);
}

}  // namespace

Mesh loadMesh(const std::string& path, LoadReport* report, const LoadOptions& options) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(path, "no such file");
    if (fs::is_directory(path, ec)) throw Error(path, "is a directory, not a mesh file");
    if (!std::ifstream(path, std::ios::binary)) throw Error(path, "cannot be opened for reading");
    const std::uintmax_t fileSize = fs::file_size(path, ec);
    if (ec) throw Error(path, "cannot be read: " + ec.message());
    if (fileSize == 0) throw Error(path, "is empty");
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    if (!extension.empty()) extension.erase(0, 1);

    LoadReport local;
    LoadReport& out = report ? *report : local;
    out = LoadReport{};
    out.format = extension;
    Mesh mesh;
    if (extension == "ply" || startsWithPly(path)) {
        out.format = "ply";
        mesh = io::readPly(path, fileSize, out);
    } else if (extension == "off" || io::startsWithOff(path)) {
        out.format = "off";
        mesh = io::readOff(path, fileSize, out);
    } else {
        io::checkDeclaredSizes(path, extension, fileSize);
        mesh = io::importWithAssimp(path, extension, out);
    }
    finish(path, mesh, options, out);
    return mesh;
}

}  // namespace facet
