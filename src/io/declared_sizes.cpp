#include "io/declared_sizes.hpp"

#include <facet/error.hpp>

#include <fstream>
#include <sstream>

namespace facet::io {
namespace {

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

}  // namespace

void checkDeclaredSizes(const std::string& path, const std::string& extension,
                        std::uintmax_t fileSize) {
    if (extension == "off") checkOff(path, fileSize);
}

}  // namespace facet::io
