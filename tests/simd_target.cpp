// Linked into every test binary: with FACET_TEST_SIMD_TARGET naming one of Highway's targets
// (AVX3, AVX2, SSE4, SSSE3, SCALAR on x86), the binary runs with that target forced as the one
// every dynamic dispatch picks; ctest runs the parity, determinism and line tests so on each
// instruction set (tests/CMakeLists.txt). A target this CPU cannot run skips the binary (exit 77,
// ctest's SKIP_RETURN_CODE); a name this build has no code for fails it.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <hwy/targets.h>

namespace {

constexpr int kSkipped = 77;

const bool forced = [] {
    const char* name = std::getenv("FACET_TEST_SIMD_TARGET");
    if (!name) return false;
    for (std::int64_t target = 1; target != 0; target <<= 1) {
        if (!(target & HWY_TARGETS) || std::strcmp(hwy::TargetName(target), name) != 0) continue;
        if (!(target & hwy::SupportedTargets())) {
            std::fprintf(stderr, "FACET_TEST_SIMD_TARGET=%s: this CPU does not run it; skipped\n",
                         name);
            std::exit(kSkipped);
        }
        hwy::SetSupportedTargetsForTest(target);
        std::fprintf(stderr, "FACET_TEST_SIMD_TARGET=%s: forced\n", name);
        return true;
    }
    std::fprintf(stderr, "FACET_TEST_SIMD_TARGET=%s: not a target this build has code for\n", name);
    std::exit(2);
}();

}  // namespace
