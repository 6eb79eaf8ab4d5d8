#include "io/obj_guard.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

#include <assimp/MemoryIOWrapper.h>
#include <assimp/IOStream.hpp>

namespace facet::io {
namespace {

// The file's extension, lower case, with its dot.
std::string extensionOf(const char* file) {
    const std::size_t n = std::strlen(file);
    std::string tail(file + (n < 4 ? 0 : n - 4));
    std::transform(tail.begin(), tail.end(), tail.begin(), ::tolower);
    return tail;
}

}  // namespace

std::string canonicalMtl(const std::string& mtl, std::size_t& dropped) {
    dropped = 0;
    std::string out;
    out.reserve(mtl.size() + 64);
    bool inMaterial = false;
    std::istringstream lines(mtl);
    std::string line;
    while (std::getline(lines, line)) {
        // A zero byte is no text; a comment is nothing.
        std::replace(line.begin(), line.end(), '\0', ' ');
        if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::string keyword;
        if (!(words >> keyword)) continue;
        if (keyword == "newmtl") {
            std::string name;
            std::getline(words >> std::ws, name);
            while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back())))
                name.pop_back();
            if (name.empty()) {
                ++dropped;
                continue;
            }
            out += "newmtl " + name + "\n";
            inMaterial = true;
            continue;
        }
        if (!inMaterial) {  // belongs to no material
            ++dropped;
            continue;
        }
        // The numbers after the keyword, all of them finite.
        std::vector<float> numbers;
        std::string rest;  // the words after the keyword, a space apart
        bool allNumbers = true;
        for (std::string word; words >> word;) {
            rest += (rest.empty() ? "" : " ") + word;
            float v = 0;
            const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
            allNumbers &=
                r.ec == std::errc() && r.ptr == word.data() + word.size() && std::isfinite(v);
            numbers.push_back(v);
        }
        auto number = [](float v) {
            char text[32];
            std::snprintf(text, sizeof text, " %.9g", v);
            return std::string(text);
        };
        const bool color = keyword == "Ka" || keyword == "Kd" || keyword == "Ks" ||
                           keyword == "Ke" || keyword == "Tf";
        const bool scalar = keyword == "Ns" || keyword == "d" || keyword == "Tr" ||
                            keyword == "Ni" || keyword == "illum";
        if (allNumbers && color && (numbers.size() == 1 || numbers.size() == 3)) {
            if (numbers.size() == 1) numbers.assign(3, numbers[0]);  // "Kd 0.5": a gray
            out += keyword + number(numbers[0]) + number(numbers[1]) + number(numbers[2]) + "\n";
        } else if (allNumbers && scalar && numbers.size() == 1) {
            out += keyword + number(numbers[0]) + "\n";
        } else if (color || scalar) {
            ++dropped;  // malformed
        } else if ((keyword == "map_Kd" || keyword == "map_d") && !rest.empty()) {
            out += keyword + " " + rest + "\n";  // the color's and the alpha's images
        }
        // (anything else is nothing facet reads: not handed on)
    }
    // Assimp refuses an MTL file of a few bytes ("File is too small") and with it the OBJ.
    if (out.size() < 64) out += "# an MTL file with no statement facet reads, or a few\n";
    return out;
}

Assimp::IOStream* ObjGuard::Open(const char* file, const char* mode) {
    Assimp::IOStream* stream = DefaultIOSystem::Open(file, mode);
    const std::string extension = extensionOf(file);
    if (!stream || (extension != ".mtl" && extension != ".obj")) return stream;
    std::string text(stream->FileSize(), '\0');
    const std::size_t read = text.empty() ? 0 : stream->Read(text.data(), 1, text.size());
    Close(stream);
    text.resize(read);
    if (extension == ".obj") {
        // A zero byte is no text; Assimp's OBJ reader ran past one into a crash.
        std::replace(text.begin(), text.end(), '\0', ' ');
        return served(text);
    }
    std::size_t dropped = 0;
    const std::string kept = canonicalMtl(text, dropped);
    if (dropped > 0)
        notes.push_back(std::string(file) + ": left out " + std::to_string(dropped) +
                        (dropped == 1 ? " statement" : " statements") +
                        " of no material (before the first newmtl) or without the numbers " +
                        (dropped == 1 ? "it needs" : "they need"));
    return served(kept);
}

Assimp::IOStream* ObjGuard::served(const std::string& text) {
    auto* bytes = new std::uint8_t[text.size() + 1];
    std::memcpy(bytes, text.data(), text.size());
    return new Assimp::MemoryIOStream(bytes, text.size(), true);
}

}  // namespace facet::io
