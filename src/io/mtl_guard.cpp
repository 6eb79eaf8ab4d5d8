#include "io/mtl_guard.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <memory>
#include <sstream>

#include <assimp/MemoryIOWrapper.h>
#include <assimp/IOStream.hpp>

namespace facet::io {
namespace {

bool endsWithMtl(const char* file) {
    const std::size_t n = std::strlen(file);
    if (n < 4) return false;
    std::string tail(file + n - 4);
    std::transform(tail.begin(), tail.end(), tail.begin(), ::tolower);
    return tail == ".mtl";
}

// A statement that names a texture map (MTL's map_*, bump, disp, decal, norm, refl).
bool namesTexture(std::string keyword) {
    std::transform(keyword.begin(), keyword.end(), keyword.begin(), ::tolower);
    return keyword.rfind("map_", 0) == 0 || keyword == "bump" || keyword == "disp" ||
           keyword == "decal" || keyword == "norm" || keyword == "refl";
}

}  // namespace

std::string withoutOrphanTextures(const std::string& mtl, std::size_t& dropped) {
    dropped = 0;
    std::string out;
    out.reserve(mtl.size());
    bool inMaterial = false;
    std::size_t at = 0;
    while (at < mtl.size()) {
        std::size_t end = mtl.find('\n', at);
        end = end == std::string::npos ? mtl.size() : end + 1;
        const std::string_view line(mtl.data() + at, end - at);
        if (!inMaterial) {
            std::istringstream words{std::string(line)};
            std::string keyword;
            words >> keyword;
            if (keyword == "newmtl") {
                inMaterial = true;
            } else if (namesTexture(keyword)) {
                ++dropped;
                at = end;
                continue;
            }
        }
        out.append(line);
        at = end;
    }
    return out;
}

Assimp::IOStream* MtlGuard::Open(const char* file, const char* mode) {
    Assimp::IOStream* stream = DefaultIOSystem::Open(file, mode);
    if (!stream || !endsWithMtl(file)) return stream;
    std::string text(stream->FileSize(), '\0');
    const std::size_t read = text.empty() ? 0 : stream->Read(text.data(), 1, text.size());
    Close(stream);
    text.resize(read);
    std::size_t dropped = 0;
    const std::string kept = withoutOrphanTextures(text, dropped);
    if (dropped > 0)
        notes.push_back(std::string(file) + ": left out " +
                        (dropped == 1 ? "a texture statement that comes before the first newmtl "
                                        "(it belongs to no material)"
                                      : std::to_string(dropped) +
                                            " texture statements that come before the first "
                                            "newmtl (they belong to no material)"));
    auto* bytes = new std::uint8_t[kept.size() + 1];
    std::memcpy(bytes, kept.data(), kept.size());
    return new Assimp::MemoryIOStream(bytes, kept.size(), true);
}

}  // namespace facet::io
