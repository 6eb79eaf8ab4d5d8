// Assimp's reasons for refusing a file, in facet's words. Assimp speaks of its internals
// ("aiScene::mNumMeshes is 0", "A node of the scene-graph is nullptr") or of the wrong reader
// ("BLEND: BLENDER magic bytes are missing" for a VRML file); a user needs to hear what is wrong
// with the file. Assimp's own text stays as the detail in parentheses where it adds something.
#pragma once

#include <string>

namespace facet::io {

// The problem to report for `path` (with `extension`, lower case, no dot), which Assimp refused
// with `assimpText`. Without the path: the caller's facet::Error names the file.
std::string refusalOf(const std::string& path, const std::string& extension,
                      const std::string& assimpText);

}  // namespace facet::io
