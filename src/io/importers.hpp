// The readers behind loadMesh. Each returns the file's triangles as they are (indices checked,
// coordinates not yet); loadMesh then drops triangles with non-finite corners and unused
// vertices, the same for every format.
#pragma once

#include <cstdint>
#include <string>

#include <facet/io.hpp>
#include <facet/mesh.hpp>

namespace facet::io {

inline constexpr const char* kNoTriangles = "has no triangles (only points, lines or nothing)";

// Every format Assimp reads (an OBJ's MTL files through ObjGuard); what it changed on the
// way goes to the report's warnings.
Mesh importWithAssimp(const std::string& path, const std::string& extension, LoadReport& report);

// PLY, ASCII and binary, read natively: Assimp's PLY importer crashes or hangs on malformed
// files (seen with mutated copies of its own test models), and PLY is the classic format of
// scanned meshes.
Mesh readPly(const std::string& path, std::uintmax_t fileSize, LoadReport& report);

// OFF, read natively: Assimp's reader let indices beyond the vertices through and dropped
// polygons of more than 9 corners.
Mesh readOff(const std::string& path, std::uintmax_t fileSize, LoadReport& report);
// Whether the file's first word is an OFF keyword ([ST][C][N][4]OFF).
bool startsWithOff(const std::string& path);

}  // namespace facet::io
