// Writes a UV sphere as binary PLY: COLUMNS meridians and ROWS parallels from pole to pole
// (each pole a row of COLUMNS vertices, as simple generators make it), two triangles per
// quad. The default, 1000 x 501, is issue 14's million-triangle sphere.
//
//   uv_sphere OUT.ply [COLUMNS ROWS]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "uv_sphere_mesh.hpp"

int main(int argc, char** argv) {
    if (argc != 2 && argc != 4) {
        std::fprintf(stderr, "usage: uv_sphere OUT.ply [COLUMNS ROWS]\n");
        return 2;
    }
    const long columns = argc == 4 ? std::atol(argv[2]) : 1000;
    const long rows = argc == 4 ? std::atol(argv[3]) : 501;
    if (columns < 3 || rows < 2 || columns * rows > 100'000'000) {
        std::fprintf(stderr, "uv_sphere: COLUMNS must be at least 3 and ROWS at least 2\n");
        return 2;
    }
    const facet::bench::UvSphere sphere = facet::bench::uvSphere(columns, rows);
    std::ofstream out(argv[1], std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment UV sphere by facet's bench\n"
        << "element vertex " << sphere.positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << sphere.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.write(reinterpret_cast<const char*>(sphere.positions.data()),
              std::streamsize(sphere.positions.size() * sizeof(glm::vec3)));
    for (const glm::uvec3& t : sphere.triangles) {
        const unsigned char three = 3;
        const std::int32_t v[3] = {std::int32_t(t.x), std::int32_t(t.y), std::int32_t(t.z)};
        out.write(reinterpret_cast<const char*>(&three), 1);
        out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
    if (!out) {
        std::fprintf(stderr, "uv_sphere: %s cannot be written\n", argv[1]);
        return 1;
    }
    return 0;
}
