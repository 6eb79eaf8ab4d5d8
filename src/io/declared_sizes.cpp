#include "io/declared_sizes.hpp"

#include <facet/error.hpp>

#include <fstream>
#include <sstream>
#include <vector>

namespace facet::io {
namespace {

// The smallest number of bytes an element of a PLY file can take.
struct PlyElement {
    std::string name;
    std::uintmax_t count = 0;
    std::uintmax_t minimumBytes = 0;
};

std::uintmax_t plyScalarSize(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "double" || type == "float64") return 8;
    return 4;  // int, uint, float and their sized names
}

void fail(const std::string& path, const std::string& what, std::uintmax_t count,
          std::uintmax_t fileSize) {
    throw Error(path, "declares " + std::to_string(count) + " " + what + ", more than its " +
                          std::to_string(fileSize) +
                          " bytes can hold (the file is truncated or corrupt)");
}

void checkOff(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path);
    std::string word;
    if (!(in >> word) || word.find("OFF") == std::string::npos) return;
    // Counts follow the keyword, after any comment lines.
    std::string line;
    std::getline(in, line);
    std::uintmax_t vertices = 0, faces = 0;
    std::istringstream rest(line);
    if (!(rest >> vertices >> faces)) {
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream counts(line);
            if (!(counts >> vertices >> faces)) return;
            break;
        }
    }
    // "0 0 0\n" is the shortest vertex, "3 0 1 2\n" the shortest face worth reading.
    if (vertices > fileSize / 6) fail(path, "vertices", vertices, fileSize);
    if (faces > fileSize / 8) fail(path, "faces", faces, fileSize);
}

void checkPly(const std::string& path, std::uintmax_t fileSize) {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return;
    bool binary = false;
    std::vector<PlyElement> elements;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "format") {
            std::string kind;
            words >> kind;
            binary = kind != "ascii";
        } else if (keyword == "element") {
            PlyElement e;
            if (!(words >> e.name >> e.count)) return;
            elements.push_back(e);
        } else if (keyword == "property" && !elements.empty()) {
            std::string type, countType;
            words >> type;
            if (type == "list") {
                words >> countType;
                // A list takes its count and, in ASCII, at least "0 ".
                elements.back().minimumBytes += binary ? plyScalarSize(countType) : 2;
            } else {
                elements.back().minimumBytes += binary ? plyScalarSize(type) : 2;
            }
        } else if (keyword == "end_header") {
            break;
        }
    }
    for (const PlyElement& e : elements)
        if (e.minimumBytes > 0 && e.count > fileSize / e.minimumBytes)
            fail(path, e.name + " elements", e.count, fileSize);
}

}  // namespace

void checkDeclaredSizes(const std::string& path, const std::string& extension,
                        std::uintmax_t fileSize) {
    if (extension == "off") checkOff(path, fileSize);
    if (extension == "ply") checkPly(path, fileSize);
}

}  // namespace facet::io
