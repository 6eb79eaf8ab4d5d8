#include <facet/huge_pages.hpp>

#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace facet {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}

void* allocateLarge(std::size_t bytes) {
    void* p = nullptr;
    if (bytes >= kHugePage) {
        if (posix_memalign(&p, kHugePage, bytes) != 0) throw std::bad_alloc();
        madvise(p, bytes & ~(kHugePage - 1), MADV_HUGEPAGE);
        return p;
    }
    p = std::malloc(bytes == 0 ? 1 : bytes);
    if (!p) throw std::bad_alloc();
    return p;
}

void freeLarge(void* block) noexcept {
    std::free(block);
}

}  // namespace facet
