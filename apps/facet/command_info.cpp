// facet info MODEL: what facet reads from a mesh file.
#include <iomanip>
#include <iostream>
#include <memory>
#include <vector>

#include <facet/edges.hpp>

#include "commands.hpp"
#include "scene_flags.hpp"

namespace facet::cli {
namespace {

std::ostream& operator<<(std::ostream& out, const glm::vec4& c) {
    return out << c.r << "," << c.g << "," << c.b << "," << c.a;
}

int runInfo(const std::string& path) {
    LoadReport report;
    Mesh mesh = loadMesh(path, &report);
    for (const std::string& w : report.warnings)
        std::cerr << "facet: warning: " << path << ": " << w << "\n";
    const bool fileNormals = !mesh.normals.empty();
    const Bounds b = computeBounds(mesh);
    // What line drawings will find: edges by kind (at the default crease angle) and whether the
    // surface is closed.
    const MeshEdges edges = buildEdges(mesh);
    const std::vector<std::uint8_t> classes =
        classifyEdges(mesh, edges, LineOptions{}.creaseAngleDeg);
    std::size_t borders = 0, creases = 0, nonManifold = 0, closedPieces = 0;
    for (std::uint8_t c : classes) {
        borders += (c & kEdgeBorder) != 0;
        creases += (c & kEdgeCrease) != 0;
        nonManifold += (c & kEdgeNonManifold) != 0;
    }
    for (std::uint8_t closed : edges.closedPiece) closedPieces += closed;
    std::cout << "file:       " << path << "\n"
              << "format:     " << report.format << "\n"
              << "vertices:   " << mesh.positions.size() << "\n"
              << "triangles:  " << mesh.triangleCount() << "\n"
              << "normals:    " << (fileNormals ? "from the file" : "none (computed when rendered)")
              << "\n"
              << "colors:     "
              << (mesh.colors.empty() ? "none"
                                      : "a color at each vertex (its ambient and diffuse; "
                                        "--no-vertex-colors leaves them out)")
              << "\n"
              << "texturing:  "
              << (report.textureCoordinates ? "texture coordinates" : "no texture coordinates")
              << ", " << report.textures.size()
              << (report.textures.size() == 1 ? " image" : " images") << "\n";
    for (const TextureFile& t : report.textures)
        std::cout << "  " << t.name << ": "
                  << (t.embedded ? "embedded in the file"
                      : t.found  ? "found beside the model"
                                 : "not found beside the model")
                  << "\n";
    std::cout << "bounds:     min " << b.min.x << "," << b.min.y << "," << b.min.z << "  max "
              << b.max.x << "," << b.max.y << "," << b.max.z << "\n"
              << "edges:      " << edges.edges.size() << " (" << borders << " borders, " << creases
              << " creases over " << LineOptions{}.creaseAngleDeg << " degrees, " << nonManifold
              << " non-manifold)\n"
              << "surface:    " << edges.closedPiece.size()
              << (edges.closedPiece.size() == 1 ? " connected piece, " : " connected pieces, ")
              << closedPieces << " closed\n"
              << "materials:  "
              << (mesh.materialsFromFile ? std::to_string(mesh.materials.size())
                                         : "none (GL's default)")
              << "\n";
    if (mesh.materialsFromFile) {
        std::vector<std::size_t> uses(mesh.materials.size(), 0);
        for (std::uint32_t m : mesh.triangleMaterials) ++uses[m];
        for (std::size_t i = 0; i < mesh.materials.size(); ++i) {
            const Material& m = mesh.materials[i];
            std::cout << "  " << m.name << ": " << uses[i] << " triangles; ambient " << m.ambient
                      << " diffuse " << m.diffuse << " specular " << m.specular << " emission "
                      << m.emission << " shininess " << m.shininess << "\n";
        }
    }
    return 0;
}

}  // namespace

Run addInfoCommand(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    CLI::App* command = app.add_subcommand("info", "Print what facet reads from a mesh file");
    command->add_option("model", *path, "The mesh file")->required();
    return [path] { return runInfo(*path); };
}

}  // namespace facet::cli
