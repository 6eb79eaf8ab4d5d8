// What the benchmarks share: their flags (how many frames, at what size, which modes and
// scenes), and the median they report.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace facet::bench {

struct BenchArgs {
    int frames = 9, width = 1920, height = 1080;
    std::string modes = "all";
    std::string only;  // keep the scenes whose name contains it
    bool facetOnly = false;
    int threads = 0;  // 0: every core
    int samples = 1;  // a pixel's, in shaded modes (RenderOptions::samples)
    // Whether a scene of this name is asked for.
    bool wanted(const char* name) const { return std::strstr(name, only.c_str()) != nullptr; }
};

// --frames N, --size WxH, --modes M, --scene NAME and, where `facetOnlyFlag`, --facet-only,
// and, where `threadsFlag`, --threads N and --samples N; false (after printing `usage`) for
// anything else.
inline bool parseBenchArgs(int argc, char** argv, const char* usage, bool facetOnlyFlag,
                           BenchArgs& a, bool threadsFlag = false) {
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
            a.frames = std::max(1, std::atoi(argv[++i]));
        } else if (!std::strcmp(argv[i], "--modes") && i + 1 < argc) {
            a.modes = argv[++i];
        } else if (!std::strcmp(argv[i], "--scene") && i + 1 < argc) {
            a.only = argv[++i];
        } else if (facetOnlyFlag && !std::strcmp(argv[i], "--facet-only")) {
            a.facetOnly = true;
        } else if (threadsFlag && !std::strcmp(argv[i], "--threads") && i + 1 < argc) {
            a.threads = std::max(1, std::atoi(argv[++i]));
        } else if (threadsFlag && !std::strcmp(argv[i], "--samples") && i + 1 < argc) {
            a.samples = std::max(1, std::atoi(argv[++i]));
        } else if (!std::strcmp(argv[i], "--size") && i + 1 < argc &&
                   std::sscanf(argv[++i], "%dx%d", &a.width, &a.height) == 2) {
        } else {
            std::fprintf(stderr, "usage: %s\n", usage);
            return false;
        }
    }
    return true;
}

// The median of some frame times.
inline double median(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

}  // namespace facet::bench
