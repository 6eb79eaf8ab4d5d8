// OFF (Geomview's Object File Format), read natively: Assimp's OFF reader accepted faces whose
// indices lie beyond the vertices or are negative (drawing something else), and dropped faces of
// more than 9 corners without a word. Here every index is checked and every polygon kept (as a
// fan, as the PLY reader does).
//
// The format: a keyword [ST][C][N][4]OFF, then the vertex, face and edge counts, then a vertex
// a line (x y z, w with 4, a normal with N, a color with C, texture coordinates with ST), then
// a face a line (n, n vertex indices, an optional color). '#' starts a comment.
#include <facet/error.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/importers.hpp"
#include "io/polygon_fans.hpp"

namespace facet::io {
namespace {

// What the keyword says each vertex line holds.
struct Layout {
    bool homogeneous = false;  // 4OFF: x y z w
    bool normals = false;      // NOFF: then nx ny nz
};

// The keyword, if `word` is one: [ST][C][N][4]OFF.
std::optional<Layout> layoutOf(std::string_view word) {
    if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return std::nullopt;
    word.remove_suffix(3);
    Layout layout;
    if (word.rfind("ST", 0) == 0) word.remove_prefix(2);
    if (!word.empty() && word.front() == 'C') word.remove_prefix(1);
    if (!word.empty() && word.front() == 'N') word.remove_prefix(1), layout.normals = true;
    if (!word.empty() && word.front() == '4') word.remove_prefix(1), layout.homogeneous = true;
    if (!word.empty()) return std::nullopt;
    return layout;
}

// The file's lines, comments and blank lines skipped, its words one at a time.
class Lines {
  public:
    Lines(const std::string& path, std::string_view text) : path_(path), text_(text) {}

    // Moves to the next line with a word on it; false at the end of the file.
    bool next() {
        while (at_ < text_.size()) {
            const std::size_t end = std::min(text_.find('\n', at_), text_.size());
            line_ = text_.substr(at_, end - at_);
            at_ = end + 1;
            ++number_;
            if (const std::size_t hash = line_.find('#'); hash != std::string_view::npos)
                line_ = line_.substr(0, hash);
            skipSpace();
            if (!line_.empty()) return true;
        }
        return false;
    }
    bool atEnd() {
        skipSpace();
        return line_.empty();
    }
    std::string_view peek() {
        const std::string_view rest = line_;
        const std::string_view w = word();
        line_ = rest;
        return w;
    }
    std::string_view word() {
        skipSpace();
        std::size_t n = 0;
        while (n < line_.size() && !std::isspace(static_cast<unsigned char>(line_[n]))) ++n;
        const std::string_view w = line_.substr(0, n);
        line_.remove_prefix(n);
        return w;
    }
    template <typename T>
    T number(const char* what) {
        const std::string_view w = word();
        if (w.empty()) fail(std::string("the line ends before its ") + what);
        T value{};
        const auto r = std::from_chars(w.data(), w.data() + w.size(), value);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size())
            fail("'" + std::string(w.substr(0, 32)) + "' is not " +
                 (std::is_integral_v<T> ? "an integer" : "a number") + " (" + what + ")");
        return value;
    }
    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(path_, "line " + std::to_string(number_) + ": " + problem);
    }

  private:
    void skipSpace() {
        while (!line_.empty() && std::isspace(static_cast<unsigned char>(line_.front())))
            line_.remove_prefix(1);
    }
    const std::string& path_;
    std::string_view text_, line_;
    std::size_t at_ = 0, number_ = 0;
};

}  // namespace

bool startsWithOff(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string word;
    return (in >> word) && layoutOf(word).has_value();
}

Mesh readOff(const std::string& path, std::uintmax_t fileSize, LoadReport& report) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(std::size_t(fileSize), '\0');
    if (!in.read(bytes.data(), std::streamsize(bytes.size()))) throw Error(path, "cannot be read");
    Lines lines(path, bytes);
    if (!lines.next()) throw Error(path, "has no OFF header");
    const std::string_view keyword = lines.word();
    const std::optional<Layout> layout = layoutOf(keyword);
    if (!layout) lines.fail("'" + std::string(keyword.substr(0, 32)) + "' is not an OFF keyword");
    if (lines.peek() == "BINARY") lines.fail("binary OFF is a layout facet cannot read");
    // The counts follow the keyword, on its line or the next.
    if (lines.atEnd() && !lines.next()) lines.fail("the file ends before its counts");
    const auto vertexCount = lines.number<std::uint64_t>("the vertex count");
    const auto faceCount = lines.number<std::uint64_t>("the face count");
    // "0 0 0\n" is the shortest vertex line, "3 0 1 2\n" the shortest face worth reading.
    if (vertexCount > fileSize / 6 || faceCount > fileSize / 8) {
        const bool vertices = vertexCount > fileSize / 6;
        throw Error(path, "declares " + std::to_string(vertices ? vertexCount : faceCount) +
                              (vertices ? " vertices" : " faces") + ", more than its " +
                              std::to_string(fileSize) +
                              " bytes can hold (the file is truncated or corrupt)");
    }

    Mesh mesh;
    mesh.materials = {Material{}};
    mesh.positions.reserve(vertexCount);
    if (layout->normals) mesh.normals.reserve(vertexCount);
    for (std::uint64_t v = 0; v < vertexCount; ++v) {
        if (!lines.next())
            throw Error(path, "ends after " + std::to_string(v) + " of its " +
                                  std::to_string(vertexCount) + " vertices (truncated)");
        // (one value after another: the order of a call's arguments is unspecified)
        glm::vec4 p(0.0f, 0.0f, 0.0f, 1.0f);
        p.x = lines.number<float>("x");
        p.y = lines.number<float>("y");
        p.z = lines.number<float>("z");
        if (layout->homogeneous) p.w = lines.number<float>("w");
        mesh.positions.emplace_back(p.w != 0.0f ? glm::vec3(p) / p.w : glm::vec3(NAN));
        if (layout->normals) {
            glm::vec3& n = mesh.normals.emplace_back();
            n.x = lines.number<float>("nx");
            n.y = lines.number<float>("ny");
            n.z = lines.number<float>("nz");
        }
    }
    PolygonFans fans;
    std::vector<std::uint32_t> polygon;
    for (std::uint64_t f = 0; f < faceCount; ++f) {
        if (!lines.next())
            throw Error(path, "ends after " + std::to_string(f) + " of its " +
                                  std::to_string(faceCount) + " faces (truncated)");
        const auto corners = lines.number<std::uint64_t>("the face's corner count");
        polygon.clear();
        for (std::uint64_t k = 0; k < corners; ++k) {
            const std::string_view w = lines.peek();
            if (w.empty())
                lines.fail("face " + std::to_string(f) + " has " + std::to_string(k) + " of the " +
                           std::to_string(corners) + " corners it declares");
            const auto index = lines.number<std::int64_t>("a vertex index");
            if (index < 0 || std::uint64_t(index) >= vertexCount)
                lines.fail("face " + std::to_string(f) + " refers to vertex " +
                           std::to_string(index) + " of " + std::to_string(vertexCount));
            polygon.push_back(std::uint32_t(index));
        }
        // (the rest of the line: the face's color, not read)
        fans.add(polygon, mesh.triangles);
    }
    fans.reportTo(report);
    mesh.triangleMaterials.assign(mesh.triangles.size(), 0);
    return mesh;
}

}  // namespace facet::io
