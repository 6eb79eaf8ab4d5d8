// A look at the header of formats that announce their sizes (binary STL, GLB) before Assimp
// reads them: a file that claims more triangles or bytes than it holds is truncated or
// corrupt, and handing it on would make the importer reserve gigabytes first and fail later.
#pragma once

#include <cstdint>
#include <string>

namespace facet::io {

// Throws facet::Error naming `path` when its header's counts cannot fit in `fileSize` bytes.
// Formats without such a header, and headers it does not understand, pass (Assimp judges them).
// PLY and OFF have their own readers, which check their counts as they go.
void checkDeclaredSizes(const std::string& path, const std::string& extension,
                        std::uintmax_t fileSize);

}  // namespace facet::io
