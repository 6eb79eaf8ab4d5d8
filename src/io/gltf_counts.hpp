// What a glTF file says it holds, read from its JSON before trusting what Assimp made of it:
// Assimp's glTF reader drops triangles whose indices lie beyond their vertices without a word
// (glTF2/IndexOutOfRange of the test models: 11 of 12 drawn).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace facet::io {

// The triangles the file's meshes declare (each mesh once, however many nodes place it):
// indexed or not, lists, strips and fans. None when the JSON cannot be read (Assimp then says
// why).
std::optional<std::uint64_t> declaredGltfTriangles(const std::string& path);

}  // namespace facet::io
