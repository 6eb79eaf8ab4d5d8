#include "io/gltf_counts.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

namespace facet::io {
namespace {

std::uint32_t littleEndian32(const unsigned char* b) {
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
           std::uint32_t(b[3]) << 24;
}

// The JSON text: the whole of a .gltf, or the first chunk of a GLB.
std::optional<std::string> jsonOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
        const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
        if (littleEndian32(b + 4) != 2) return std::nullopt;
        const std::uint32_t length = littleEndian32(b + 12);
        if (std::memcmp(b + 16, "JSON", 4) != 0 || 20 + std::uint64_t(length) > bytes.size())
            return std::nullopt;
        return bytes.substr(20, length);
    }
    return bytes;
}

}  // namespace

std::optional<std::uint64_t> declaredGltfTriangles(const std::string& path) {
    const std::optional<std::string> text = jsonOf(path);
    if (!text) return std::nullopt;
    const nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object() || !doc.contains("meshes")) return std::nullopt;
    const nlohmann::json& accessors = doc.value("accessors", nlohmann::json::array());
    // An accessor's element count, or none.
    auto countOf = [&](const nlohmann::json& index) -> std::optional<std::uint64_t> {
        if (!index.is_number_unsigned() || index.get<std::uint64_t>() >= accessors.size())
            return std::nullopt;
        const nlohmann::json& a = accessors[index.get<std::size_t>()];
        if (!a.is_object() || !a.contains("count") || !a["count"].is_number_unsigned())
            return std::nullopt;
        return a["count"].get<std::uint64_t>();
    };
    std::uint64_t triangles = 0;
    for (const nlohmann::json& mesh : doc["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array())
            return std::nullopt;
        for (const nlohmann::json& p : mesh["primitives"]) {
            if (!p.is_object()) return std::nullopt;
            const int mode = p.value("mode", 4);
            if (mode < 4 || mode > 6) continue;  // points and lines
            std::optional<std::uint64_t> corners;
            if (p.contains("indices"))
                corners = countOf(p["indices"]);
            else if (p.contains("attributes") && p["attributes"].is_object() &&
                     p["attributes"].contains("POSITION"))
                corners = countOf(p["attributes"]["POSITION"]);
            if (!corners) return std::nullopt;
            triangles += mode == 4 ? *corners / 3 : (*corners >= 3 ? *corners - 2 : 0);
        }
    }
    return triangles;
}

}  // namespace facet::io
