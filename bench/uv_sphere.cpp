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
    std::vector<glm::vec3> positions;
    positions.reserve(std::size_t(columns * rows));
    for (long i = 0; i < rows; ++i) {
        const double theta = M_PI * double(i) / double(rows - 1);
        for (long j = 0; j < columns; ++j) {
            const double phi = 2.0 * M_PI * double(j) / double(columns);
            positions.push_back(glm::vec3(glm::dvec3(std::sin(theta) * std::cos(phi),
                                                     std::cos(theta),
                                                     std::sin(theta) * std::sin(phi))));
        }
    }
    std::ofstream out(argv[1], std::ios::binary);
    const long triangles = 2 * columns * (rows - 1);
    out << "ply\nformat binary_little_endian 1.0\ncomment UV sphere by facet's bench\n"
        << "element vertex " << positions.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << triangles << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.write(reinterpret_cast<const char*>(positions.data()),
              std::streamsize(positions.size() * sizeof(glm::vec3)));
    auto at = [&](long i, long j) { return std::int32_t(i * columns + j % columns); };
    auto face = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
        const unsigned char three = 3;
        const std::int32_t v[3] = {a, b, c};
        out.write(reinterpret_cast<const char*>(&three), 1);
        out.write(reinterpret_cast<const char*>(v), sizeof v);
    };
    for (long i = 0; i + 1 < rows; ++i)
        for (long j = 0; j < columns; ++j) {  // counter-clockwise seen from outside
            face(at(i, j), at(i, j + 1), at(i + 1, j));
            face(at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
        }
    if (!out) {
        std::fprintf(stderr, "uv_sphere: %s cannot be written\n", argv[1]);
        return 1;
    }
    return 0;
}
