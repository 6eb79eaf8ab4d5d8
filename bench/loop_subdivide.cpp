// Writes a mesh Loop-subdivided (bench/loop_subdivision.hpp) as binary PLY.
//
//   loop_subdivide IN OUT.ply [PASSES]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "loop_subdivision.hpp"

namespace {

using namespace facet;

void writePly(const Mesh& mesh, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment Loop-subdivided by facet's bench\n"
        << "element vertex " << mesh.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << mesh.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.write(reinterpret_cast<const char*>(mesh.positions.data()),
              std::streamsize(mesh.positions.size() * sizeof(glm::vec3)));
    for (const glm::uvec3& t : mesh.triangles) {
        const unsigned char three = 3;
        out.write(reinterpret_cast<const char*>(&three), 1);
        out.write(reinterpret_cast<const char*>(&t), sizeof t);
    }
    if (!out) throw Error(path, "cannot be written");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: loop_subdivide IN OUT.ply [PASSES]\n");
        return 2;
    }
    try {
        Mesh mesh = loadMesh(argv[1]);
        const int passes = argc > 3 ? std::atoi(argv[3]) : 4;
        for (int i = 0; i < passes; ++i) mesh = bench::loopSubdivide(mesh);
        writePly(mesh, argv[2]);
        std::printf("%s: %zu vertices, %zu triangles\n", argv[2], mesh.positions.size(),
                    mesh.triangles.size());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "loop_subdivide: %s\n", e.what());
        return 1;
    }
    return 0;
}
