// PLY (Turk's polygon file format): a text header declaring elements and their properties,
// then the elements in ASCII or binary (either byte order). Vertices give x, y, z and, when all
// three are there, nx, ny, nz, and red, green, blue (and alpha), or diffuse_red …, as vertex
// colors; faces give a list of vertex indices (fan-triangulated); other
// elements and properties are read past. Every count is checked against the bytes left, so a
// truncated or corrupt file is refused before anything large is allocated.
#include <facet/error.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "io/importers.hpp"
#include "io/mapped_file.hpp"
#include "io/polygon_fans.hpp"
#include "io/texture_files.hpp"

namespace facet::io {
namespace {

enum class Encoding { ascii, littleEndian, bigEndian };
enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

struct Property {
    std::string name;
    bool isList = false;
    Scalar countType = Scalar::u8;
    Scalar type = Scalar::f32;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

// A value read from the file, for a message: whole numbers as such, others (NaN, 1e30, 2.5)
// as printf's %g does, never a cast that the value could overflow.
std::string numberText(double v) {
    if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(std::int64_t(v));
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::optional<Scalar> scalarNamed(const std::string& name) {
    static const std::pair<const char*, Scalar> names[] = {
        {"char", Scalar::i8},    {"int8", Scalar::i8},     {"uchar", Scalar::u8},
        {"uint8", Scalar::u8},   {"short", Scalar::i16},   {"int16", Scalar::i16},
        {"ushort", Scalar::u16}, {"uint16", Scalar::u16},  {"int", Scalar::i32},
        {"int32", Scalar::i32},  {"uint", Scalar::u32},    {"uint32", Scalar::u32},
        {"float", Scalar::f32},  {"float32", Scalar::f32}, {"double", Scalar::f64},
        {"float64", Scalar::f64}};
    for (const auto& [n, s] : names)
        if (name == n) return s;
    return std::nullopt;
}

std::size_t sizeOf(Scalar s) {
    switch (s) {
        case Scalar::i8:
        case Scalar::u8:
            return 1;
        case Scalar::i16:
        case Scalar::u16:
            return 2;
        case Scalar::f64:
            return 8;
        default:
            return 4;
    }
}

bool isInteger(Scalar s) {
    return s != Scalar::f32 && s != Scalar::f64;
}

// Reads the element data after the header, value by value.
class Body {
  public:
    Body(const std::string& path, std::string_view bytes, Encoding encoding,
         std::size_t headerLines)
        : path_(path), bytes_(bytes), encoding_(encoding), line_(headerLines + 1) {}

    std::size_t remaining() const { return bytes_.size() - at_; }
    // The bytes from where reading stands (binary readers that walk them themselves), and
    // moving past n of them (at most remaining()).
    const char* here() const { return bytes_.data() + at_; }
    void skip(std::size_t n) { at_ += n; }

    double read(Scalar type, const char* what) {
        return encoding_ == Encoding::ascii ? readText(type, what) : readBinary(type, what);
    }

    [[noreturn]] void fail(const std::string& problem) const {
        if (encoding_ == Encoding::ascii)
            throw Error(path_, "line " + std::to_string(line_) + ": " + problem);
        throw Error(path_, problem);
    }

  private:
    double readText(Scalar type, const char* what) {
        while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
            if (bytes_[at_] == '\n') ++line_;
            ++at_;
        }
        if (at_ == bytes_.size())
            fail(std::string("the file ends in the middle of ") + what + " (truncated)");
        const char* begin = bytes_.data() + at_;
        const char* end = bytes_.data() + bytes_.size();
        double value = 0;
        std::from_chars_result r;
        if (isInteger(type)) {
            std::int64_t i = 0;
            r = std::from_chars(begin, end, i);
            value = double(i);
        } else {
            // Read at the declared precision, so that a float is rounded once, correctly. "nan"
            // and "inf" are read as what they say: loadMesh skips their triangles.
            if (type == Scalar::f32) {
                float f = 0;
                r = std::from_chars(begin, end, f);
                value = f;
            } else {
                r = std::from_chars(begin, end, value);
            }
        }
        if (r.ec != std::errc() ||
            (r.ptr < end && !std::isspace(static_cast<unsigned char>(*r.ptr)))) {
            const char* stop = begin;
            while (stop < end && !std::isspace(static_cast<unsigned char>(*stop)) &&
                   stop - begin < 32)
                ++stop;
            fail("'" + std::string(begin, stop) + "' is not " +
                 (isInteger(type) ? "an integer" : "a number") + " (in " + what + ")");
        }
        at_ = std::size_t(r.ptr - bytes_.data());
        return value;
    }

    double readBinary(Scalar type, const char* what) {
        const std::size_t size = sizeOf(type);
        if (remaining() < size)
            fail(std::string("the file ends in the middle of ") + what + " (truncated)");
        unsigned char raw[8];
        std::memcpy(raw, bytes_.data() + at_, size);
        at_ += size;
        const bool swap =
            (encoding_ == Encoding::bigEndian) == (std::endian::native == std::endian::little);
        if (swap)
            for (std::size_t i = 0; i < size / 2; ++i) std::swap(raw[i], raw[size - 1 - i]);
        switch (type) {
            case Scalar::i8:
                return double(std::int8_t(raw[0]));
            case Scalar::u8:
                return double(raw[0]);
            case Scalar::i16:
                return double(load<std::int16_t>(raw));
            case Scalar::u16:
                return double(load<std::uint16_t>(raw));
            case Scalar::i32:
                return double(load<std::int32_t>(raw));
            case Scalar::u32:
                return double(load<std::uint32_t>(raw));
            case Scalar::f32:
                return double(load<float>(raw));
            case Scalar::f64:
                return load<double>(raw);
        }
        return 0;
    }

    template <class T>
    static T load(const unsigned char* raw) {
        T v;
        std::memcpy(&v, raw, sizeof v);
        return v;
    }

    const std::string& path_;
    std::string_view bytes_;
    Encoding encoding_;
    std::size_t at_ = 0;
    std::size_t line_;
};

struct Header {
    Encoding encoding = Encoding::ascii;
    std::vector<Element> elements;
    std::size_t bodyOffset = 0;
    std::size_t lines = 0;
    std::vector<std::string> warnings;
    std::vector<std::string> textureFiles;  // `comment TextureFile NAME` (MeshLab's, Blender's)
};

Header parseHeader(const std::string& path, std::string_view bytes) {
    Header h;
    std::size_t at = 0;
    bool sawFormat = false;
    for (;;) {
        const std::size_t newline = bytes.find('\n', at);
        if (newline == std::string_view::npos)
            throw Error(path, "the PLY header has no end_header line (truncated?)");
        std::string line(bytes.substr(at, newline - at));
        at = newline + 1;
        ++h.lines;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        auto bad = [&](const std::string& problem) {
            throw Error(path, "line " + std::to_string(h.lines) + " of the PLY header: " + problem);
        };
        if (h.lines == 1) {
            if (keyword != "ply")
                throw Error(path, "is not a PLY file (it does not start with 'ply')");
            continue;
        }
        if (keyword == "format") {
            std::string kind, version;
            words >> kind >> version;
            if (kind == "ascii")
                h.encoding = Encoding::ascii;
            else if (kind == "binary_little_endian")
                h.encoding = Encoding::littleEndian;
            else if (kind == "binary_big_endian")
                h.encoding = Encoding::bigEndian;
            else
                bad("unknown format '" + kind + "'");
            sawFormat = true;
        } else if (keyword == "comment") {
            std::string what, name;
            words >> what;
            std::getline(words >> std::ws, name);
            if (what == "TextureFile" && !name.empty()) h.textureFiles.push_back(name);
        } else if (keyword == "obj_info" || keyword.empty()) {
        } else if (keyword == "element") {
            Element e;
            std::string count;
            words >> e.name >> count;
            const auto r = std::from_chars(count.data(), count.data() + count.size(), e.count);
            if (e.name.empty() || count.empty() || r.ec != std::errc() ||
                r.ptr != count.data() + count.size())
                bad("expected 'element NAME COUNT'");
            h.elements.push_back(e);
        } else if (keyword == "property") {
            if (h.elements.empty()) bad("a property before any element");
            Property p;
            std::string type;
            words >> type;
            if (type == "list") {
                std::string countType, itemType;
                words >> countType >> itemType >> p.name;
                const auto c = scalarNamed(countType), t = scalarNamed(itemType);
                if (!c || !t || !isInteger(*c) || p.name.empty())
                    bad("expected 'property list COUNTTYPE TYPE NAME'");
                p.isList = true;
                p.countType = *c;
                p.type = *t;
            } else {
                const auto t = scalarNamed(type);
                words >> p.name;
                if (!t || p.name.empty())
                    bad("expected 'property TYPE NAME' with a PLY type, got '" + line + "'");
                p.type = *t;
            }
            h.elements.back().properties.push_back(p);
        } else if (keyword == "end_header") {
            break;
        } else {
            // Some writers put free text in the header (Blender 2.4's "Created by …").
            h.warnings.push_back("ignored line " + std::to_string(h.lines) +
                                 " of the PLY header: '" + line.substr(0, 60) + "'");
        }
    }
    if (!sawFormat) throw Error(path, "the PLY header has no format line");
    h.bodyOffset = at;
    return h;
}

// The fewest bytes one instance of the element can take: what a count is checked against.
std::uint64_t minimumBytes(const Element& e, Encoding encoding) {
    std::uint64_t bytes = 0;
    for (const Property& p : e.properties)
        bytes += encoding == Encoding::ascii ? 2 : sizeOf(p.isList ? p.countType : p.type);
    return bytes;
}

int indexOf(const Element& e, const char* name) {
    for (std::size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].name == name && !e.properties[i].isList) return int(i);
    return -1;
}

// What a vertex record holds that facet reads: its position, normal, color and texture
// coordinates, in this order.
constexpr int kVertexValues = 12;

// A color channel's value in [0, 1]: an integer type's as a fraction of its largest (uchar
// 255, ushort 65535, as the writers of colored scans store them), a float's as it is.
float colorValue(double v, Scalar type) {
    const double largest = type == Scalar::u8 || type == Scalar::i8     ? 255.0
                           : type == Scalar::u16 || type == Scalar::i16 ? 65535.0
                           : type == Scalar::u32 || type == Scalar::i32 ? 4294967295.0
                                                                        : 1.0;
    const double c = v / largest;
    return std::isfinite(c) ? float(std::clamp(c, 0.0, 1.0)) : 0.0f;
}

// A binary value of type T at `at`, in the file's byte order.
template <class T>
inline T valueAt(const char* at, bool swap) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, at, sizeof raw);
    if (swap)
        for (std::size_t i = 0; i < sizeof raw / 2; ++i) std::swap(raw[i], raw[sizeof raw - 1 - i]);
    T v;
    std::memcpy(&v, raw, sizeof v);
    return v;
}

// A binary scalar at `at`, in the file's byte order, as a double (every PLY type converts exactly).
inline double scalarAt(const char* at, Scalar type, bool swap) {
    switch (type) {
        case Scalar::i8:
            return valueAt<std::int8_t>(at, swap);
        case Scalar::u8:
            return valueAt<std::uint8_t>(at, swap);
        case Scalar::i16:
            return valueAt<std::int16_t>(at, swap);
        case Scalar::u16:
            return valueAt<std::uint16_t>(at, swap);
        case Scalar::i32:
            return valueAt<std::int32_t>(at, swap);
        case Scalar::u32:
            return valueAt<std::uint32_t>(at, swap);
        case Scalar::f32:
            return valueAt<float>(at, swap);
        case Scalar::f64:
            return valueAt<double>(at, swap);
    }
    return 0;
}

[[noreturn, gnu::cold, gnu::noinline]] void badCorner(const std::string& path, double v,
                                                      std::uint64_t face) {
    throw Error(path, "face " + std::to_string(face) + " refers to vertex " + numberText(v));
}

// A corner's index, read as a double: whole, and within uint32 (tested before the cast, which
// NaN or 1e30 would make undefined).
inline std::uint32_t cornerIndex(const std::string& path, double v, std::uint64_t face) {
    if (!(v >= 0 && v <= double(UINT32_MAX) && v == std::floor(v))) badCorner(path, v, face);
    return std::uint32_t(v);
}

// Binary elements whose properties are all scalars are records of one size: the wanted
// properties are read at their offsets and the rest skipped whole, with none of the
// value-by-value reader's work per property.
bool isRecord(const Element& e) {
    for (const Property& p : e.properties)
        if (p.isList) return false;
    return true;
}

// Reads e.count records of e from `bytes` (as many as there are, checked by the caller): for
// each, the properties `wanted` names (indices into e.properties, −1 for none) into values[k],
// then emit(values). Returns the bytes read.
template <class Emit>
std::size_t readRecords(const Element& e, const char* bytes, bool swap,
                        const int (&wanted)[kVertexValues], Emit&& emit) {
    std::size_t stride = 0, offsets[kVertexValues] = {};
    Scalar types[kVertexValues] = {};
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
        for (int k = 0; k < kVertexValues; ++k)
            if (wanted[k] == int(i)) offsets[k] = stride, types[k] = e.properties[i].type;
        stride += sizeOf(e.properties[i].type);
    }
    bool floats = true;  // every wanted property a float, as nearly every file has them
    for (int k = 0; k < kVertexValues; ++k) floats &= wanted[k] < 0 || types[k] == Scalar::f32;
    for (std::uint64_t n = 0; n < e.count; ++n) {
        const char* record = bytes + n * stride;
        double values[kVertexValues] = {};
        for (int k = 0; k < kVertexValues; ++k)
            if (wanted[k] >= 0)
                values[k] = floats ? valueAt<float>(record + offsets[k], swap)
                                   : scalarAt(record + offsets[k], types[k], swap);
        emit(values);
    }
    return std::size_t(e.count) * stride;
}

}  // namespace

Mesh readPly(const std::string& path, std::uintmax_t fileSize, LoadReport& report) {
    const MappedFile file(path, fileSize);
    const std::string_view bytes = file.bytes();
    const Header header = parseHeader(path, bytes);
    report.warnings.insert(report.warnings.end(), header.warnings.begin(), header.warnings.end());
    Body body(path, bytes.substr(header.bodyOffset), header.encoding, header.lines);
    const bool swap =
        (header.encoding == Encoding::bigEndian) == (std::endian::native == std::endian::little);

    for (const std::string& name : header.textureFiles)
        report.textures.push_back(
            {name, false,
             std::filesystem::is_regular_file(std::filesystem::path(path).parent_path() / name)});
    Mesh mesh;
    mesh.materials = {Material{}};
    bool sawVertices = false;
    PolygonFans fans;
    for (const Element& e : header.elements) {
        const std::uint64_t least = minimumBytes(e, header.encoding);
        if (least > 0 && e.count > body.remaining() / least)
            throw Error(path, "declares " + std::to_string(e.count) + " " + e.name +
                                  " elements, more than the " + std::to_string(body.remaining()) +
                                  " bytes after its header can hold (truncated or corrupt)");
        const bool isVertex = e.name == "vertex" && !sawVertices;
        const bool isFace = e.name == "face";
        // The vertex properties read, in kVertexValues' order (−1: none).
        int wanted[kVertexValues] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
        int indices = -1;
        if (isVertex) {
            sawVertices = true;
            const char* names[10] = {"x",  "y",   "z",     "nx",   "ny",
                                     "nz", "red", "green", "blue", "alpha"};
            for (int k = 0; k < 10; ++k) wanted[k] = indexOf(e, names[k]);
            if (wanted[6] < 0) {  // (as MeshLab and some scanners name them)
                wanted[6] = indexOf(e, "diffuse_red"), wanted[7] = indexOf(e, "diffuse_green");
                wanted[8] = indexOf(e, "diffuse_blue"), wanted[9] = indexOf(e, "diffuse_alpha");
            }
            if (wanted[0] < 0 || wanted[1] < 0 || wanted[2] < 0)
                throw Error(path, "its vertex element has no x, y and z");
            for (const auto& [u, v] : {std::pair{"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}})
                if (wanted[10] < 0 && indexOf(e, u) >= 0 && indexOf(e, v) >= 0)
                    wanted[10] = indexOf(e, u), wanted[11] = indexOf(e, v);
            report.textureCoordinates = wanted[10] >= 0;
            if (wanted[3] < 0 || wanted[4] < 0 || wanted[5] < 0)
                wanted[3] = wanted[4] = wanted[5] = -1;
            if (wanted[6] < 0 || wanted[7] < 0 || wanted[8] < 0)
                wanted[6] = wanted[7] = wanted[8] = wanted[9] = -1;
            mesh.positions.reserve(e.count);
            if (wanted[3] >= 0) mesh.normals.reserve(e.count);
            if (wanted[6] >= 0) mesh.colors.reserve(e.count);
            if (wanted[10] >= 0) mesh.uvs.reserve(e.count);
        }
        const bool normals = wanted[3] >= 0, colors = wanted[6] >= 0, uvs = wanted[10] >= 0;
        // A color channel's value in [0, 1], as its own type scales it (value k: wanted[k]).
        auto channel = [&](const double(&v)[kVertexValues], int k) {
            return colorValue(v[k], e.properties[std::size_t(wanted[k])].type);
        };
        // A vertex from its values.
        auto addVertex = [&](const double(&v)[kVertexValues]) {
            mesh.positions.emplace_back(v[0], v[1], v[2]);
            if (normals) mesh.normals.emplace_back(v[3], v[4], v[5]);
            if (colors)
                mesh.colors.emplace_back(channel(v, 6), channel(v, 7), channel(v, 8),
                                         wanted[9] >= 0 ? channel(v, 9) : 1.0f);
            if (uvs) mesh.uvs.emplace_back(v[10], v[11]);
        };
        if (isFace) {
            for (std::size_t i = 0; i < e.properties.size(); ++i)
                if (e.properties[i].isList && (e.properties[i].name == "vertex_indices" ||
                                               e.properties[i].name == "vertex_index"))
                    indices = int(i);
            if (indices < 0) throw Error(path, "its face element has no vertex_indices list");
            mesh.triangles.reserve(e.count);
        }
        // Instances of no properties take no bytes: any count of them reads nothing (and a
        // loop over 2^64 of them would never end).
        if (e.properties.empty()) continue;
        const std::string what = e.name + " element";
        std::vector<std::uint32_t> polygon;
        if (header.encoding != Encoding::ascii && isRecord(e)) {
            // Records of one size (the count was checked against the bytes left above).
            body.skip(
                readRecords(e, body.here(), swap, wanted, [&](const double(&v)[kVertexValues]) {
                    if (isVertex) addVertex(v);
                }));
            continue;
        }
        if (header.encoding != Encoding::ascii && isFace && e.properties.size() == 1) {
            // Faces that are only their corner list: a count, then the indices.
            const Property& list = e.properties[0];
            const std::size_t countBytes = sizeOf(list.countType), itemBytes = sizeOf(list.type);
            for (std::uint64_t n = 0; n < e.count; ++n) {
                if (body.remaining() < countBytes)
                    body.fail("the file ends in the middle of " + what + " (truncated)");
                const double count = scalarAt(body.here(), list.countType, swap);
                body.skip(countBytes);
                if (!(count >= 0 && count <= double(body.remaining() / itemBytes)))
                    body.fail(count >= 0 && count <= double(body.remaining() / itemBytes + 1)
                                  ? "the file ends in the middle of " + what + " (truncated)"
                                  : e.name + " " + std::to_string(n) + " has a list of " +
                                        numberText(count) + " entries, more than the file holds");
                const char* items = body.here();
                const std::size_t corners = std::size_t(count);
                body.skip(corners * itemBytes);
                if (corners == 3 && (list.type == Scalar::i32 || list.type == Scalar::u32)) {
                    // The common face: three 32-bit indices, checked without a double.
                    std::uint32_t c[3];
                    for (int k = 0; k < 3; ++k) c[k] = valueAt<std::uint32_t>(items + 4 * k, swap);
                    if (list.type == Scalar::i32)
                        for (int k = 0; k < 3; ++k)
                            if (c[k] >> 31) cornerIndex(path, double(std::int32_t(c[k])), n);
                    mesh.triangles.push_back({c[0], c[1], c[2]});
                    continue;
                }
                polygon.clear();
                for (std::size_t k = 0; k < corners; ++k)
                    polygon.push_back(
                        cornerIndex(path, scalarAt(items + k * itemBytes, list.type, swap), n));
                fans.add(polygon, mesh.triangles);
            }
            continue;
        }
        for (std::uint64_t n = 0; n < e.count; ++n) {
            double values[kVertexValues] = {};
            for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
                const Property& p = e.properties[pi];
                if (!p.isList) {
                    const double v = body.read(p.type, what.c_str());
                    for (int k = 0; k < kVertexValues; ++k)
                        if (wanted[k] == int(pi)) values[k] = v;
                    continue;
                }
                const double count = body.read(p.countType, what.c_str());
                const std::uint64_t itemBytes =
                    header.encoding == Encoding::ascii ? 2 : sizeOf(p.type);
                if (!(count >= 0 && count <= double(body.remaining() / itemBytes + 1)))
                    body.fail(e.name + " " + std::to_string(n) + " has a list of " +
                              numberText(count) + " entries, more than the file holds");
                const bool keep = isFace && int(pi) == indices;
                polygon.clear();
                for (std::uint64_t k = 0; k < std::uint64_t(count); ++k) {
                    const double v = body.read(p.type, what.c_str());
                    if (keep) polygon.push_back(cornerIndex(path, v, n));
                }
                if (keep) fans.add(polygon, mesh.triangles);
            }
            if (isVertex) addVertex(values);
        }
    }
    if (!sawVertices) throw Error(path, "has no vertex element");
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (mesh.triangles[t][k] >= mesh.positions.size())
                throw Error(path, "a face refers to vertex " +
                                      std::to_string(mesh.triangles[t][k]) + " of " +
                                      std::to_string(mesh.positions.size()));
    fans.reportTo(report);
    mesh.triangleMaterials.assign(mesh.triangles.size(), 0);
    bool nonFinite = false;
    for (glm::vec2& uv : mesh.uvs)
        for (int k = 0; k < 2; ++k)
            if (!std::isfinite(uv[k])) uv[k] = 0.0f, nonFinite = true;
    if (nonFinite) report.warnings.push_back("texture coordinates that are not numbers read as 0");
    // The image its first `comment TextureFile` names, beside it (MeshLab's way).
    if (!mesh.uvs.empty() && !header.textureFiles.empty())
        mesh.materials[0].texture = ModelTextures(path, report).beside(header.textureFiles[0]);
    return mesh;
}

}  // namespace facet::io
