// Assimp reads an OBJ's MTL files itself. Assimp 5.2 dereferences a null material on a texture
// statement (map_Kd, bump, disp, …) that comes before the file's first newmtl: a crash
// (SIGSEGV) on a file any editor could write, as in its issue #4771. This file system serves
// MTL files with those statements left out (they belong to no material) and every other file as
// it is; it remembers what it left out, for a warning.
#pragma once

#include <string>
#include <vector>

#include <assimp/DefaultIOSystem.h>

namespace facet::io {

class MtlGuard : public Assimp::DefaultIOSystem {
  public:
    Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;

    // One line per MTL file it changed: "NAME: left out K texture statements before the first
    // newmtl (they belong to no material)".
    std::vector<std::string> notes;
};

// The MTL text with the texture statements before its first newmtl left out; `dropped` counts
// them.
std::string withoutOrphanTextures(const std::string& mtl, std::size_t& dropped);

}  // namespace facet::io
