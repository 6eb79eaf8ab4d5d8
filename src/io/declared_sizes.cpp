#include "io/declared_sizes.hpp"

#include <facet/error.hpp>

#include <cstring>
#include <fstream>

namespace facet::io {
namespace {

void fail(const std::string& path, const std::string& what, std::uintmax_t count,
          std::uintmax_t fileSize) {
    throw Error(path, "declares " + std::to_string(count) + " " + what + ", more than its " +
                          std::to_string(fileSize) +
                          " bytes can hold (the file is truncated or corrupt)");
}

std::uint32_t littleEndian32(const unsigned char* b) {
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
           std::uint32_t(b[3]) << 24;
}

// Binary glTF (by its magic, whatever the name): the total length in the header and every
// chunk's length must lie within the file. (Assimp allocated and zeroed a chunk's declared
// length before reading it: 4 GB for a 1,924-byte file.)
void checkGlb(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path, std::ios::binary);
    unsigned char header[12];
    if (!in.read(reinterpret_cast<char*>(header), 12) || std::memcmp(header, "glTF", 4) != 0)
        return;
    const std::uint32_t length = littleEndian32(header + 8);
    if (length > fileSize)
        throw Error(path, "declares " + std::to_string(length) + " bytes of binary glTF, more " +
                              "than its " + std::to_string(fileSize) +
                              " bytes (the file is truncated or corrupt)");
    if (littleEndian32(header + 4) != 2) return;  // glTF 1.0's binary layout has no chunks
    std::uintmax_t at = 12;
    while (at + 8 <= length) {
        unsigned char chunkHeader[8];
        in.seekg(std::streamoff(at));
        if (!in.read(reinterpret_cast<char*>(chunkHeader), 8)) return;
        const std::uintmax_t chunkLength = littleEndian32(chunkHeader);
        if (at + 8 + chunkLength > length)
            throw Error(path, "declares a chunk of " + std::to_string(chunkLength) +
                                  " bytes at byte " + std::to_string(at) +
                                  ", past the end of its " + std::to_string(length) +
                                  " bytes (the file is truncated or corrupt)");
        at += 8 + chunkLength;
    }
}

// Binary STL: 80 bytes of header, a triangle count, 50 bytes a triangle. A file starting with
// "solid" may be ASCII, and is left to Assimp.
void checkBinaryStl(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path, std::ios::binary);
    unsigned char header[84];
    if (!in.read(reinterpret_cast<char*>(header), 84)) return;
    if (std::memcmp(header, "solid", 5) == 0) return;
    const std::uintmax_t triangles = littleEndian32(header + 80);
    if (84 + 50 * triangles > fileSize) fail(path, "triangles", triangles, fileSize);
}

}  // namespace

void checkDeclaredSizes(const std::string& path, const std::string& extension,
                        std::uintmax_t fileSize) {
    if (extension == "stl") checkBinaryStl(path, fileSize);
    checkGlb(path, fileSize);
}

}  // namespace facet::io
