// What every harness does with an input: write it where the loader reads files (a private
// folder, under /dev/shm when there is one: a file a run, millions of runs), then load it. A
// facet::Error is the right answer to a bad file; anything else — a crash, a sanitizer report,
// a hang, memory beyond libFuzzer's limit — is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <facet/error.hpp>
#include <facet/io.hpp>

namespace facet::fuzz {

inline const std::filesystem::path& workFolder() {
    static const std::filesystem::path folder = [] {
        namespace fs = std::filesystem;
        const fs::path base = fs::is_directory("/dev/shm") ? "/dev/shm" : fs::temp_directory_path();
        const fs::path p = base / ("facet_fuzz_" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p;
    }();
    return folder;
}

inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path p = workFolder() / name;
    std::ofstream(p, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return p.string();
}

inline void loadExpectingAtMostAnError(const std::string& path) {
    try {
        const Mesh mesh = loadMesh(path);
        validateMesh(mesh);  // what it hands on must be consistent
    } catch (const Error&) {
    }
}

}  // namespace facet::fuzz
