// Assimp reads an OBJ's MTL files itself. Assimp 5.2 dereferences a null material on a texture
// statement (map_Kd, bump, disp, …) that comes before the file's first newmtl — a crash
// (SIGSEGV) on a file any editor could write, as in its issue #4771 — and the fuzz harness found
// more of the kind (zero bytes, statements before any material, "Kd g" after one). So Assimp is
// never given an MTL file as it is: this file system serves a canonical one, written anew from
// what facet reads of it (canonicalMtl); OBJ files with zero bytes blanked (the OBJ reader ran
// past one into a crash too); every other file as it is. It remembers what it left out, for a
// warning.
#pragma once

#include <string>
#include <vector>

#include <assimp/DefaultIOSystem.h>

namespace facet::io {

class ObjGuard : public Assimp::DefaultIOSystem {
  public:
    Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;

    // One line per MTL file it left statements out of.
    std::vector<std::string> notes;

  private:
    // A stream of `text` (Assimp closes it, and it frees the bytes).
    static Assimp::IOStream* served(const std::string& text);
};

// The MTL as Assimp is given it: a line for each material (newmtl) and each of its colors and
// numbers that facet reads (Ka, Kd, Ks, Ke, Tf, Ns, d, Tr, Ni, illum), written anew from the
// numbers read; nothing else (textures are not read yet). `dropped` counts the statements left
// out for belonging to no material or for holding what is not a finite number.
std::string canonicalMtl(const std::string& mtl, std::size_t& dropped);

}  // namespace facet::io
