// Large allocations on transparent huge pages. A render from the command line touches a few
// hundred megabytes of fresh memory once (the mesh, its edges, the frame's vertex, setup and
// pixel arrays), and faulting it in 4 KiB at a time cost more than drawing it: 940k-triangle
// bunny at 1920x1080, first frame 595 -> 215 ms (hidden-line), 383 -> 280 ms (gouraud), load
// 236 -> 110 ms. Only the command line does this; the library allocates as the program it is
// linked into does.
#include <sys/mman.h>

#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kLarge = kHugePage;  // a smaller block cannot hold a huge page

void* allocate(std::size_t size) {
    if (size >= kLarge) {
        void* p = nullptr;
        if (posix_memalign(&p, kHugePage, size) == 0) {
            // Advice only: where the kernel has no huge pages to give, nothing changes.
            madvise(p, size & ~(kHugePage - 1), MADV_HUGEPAGE);
            return p;
        }
        throw std::bad_alloc();
    }
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
    return allocate(size);
}
void* operator new[](std::size_t size) {
    return allocate(size);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
