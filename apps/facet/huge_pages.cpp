// Large allocations on transparent huge pages, for the whole program. A render from the command
// line touches a few hundred megabytes of fresh memory once (the mesh, its edges, the frame's
// vertex, setup and pixel arrays), and faulting it in 4 KiB at a time cost more than drawing it:
// 940k-triangle bunny at 1920x1080, first frame 595 -> 215 ms (hidden-line), 383 -> 280 ms
// (gouraud), load 236 -> 110 ms. The library puts only its own per-frame arrays there; the
// command line does it for everything, with the library's allocator.
#include <new>

#include <facet/huge_pages.hpp>

using facet::allocateLarge;
using facet::freeLarge;

void* operator new(std::size_t size) {
    return allocateLarge(size);
}
void* operator new[](std::size_t size) {
    return allocateLarge(size);
}
void operator delete(void* p) noexcept {
    freeLarge(p);
}
void operator delete[](void* p) noexcept {
    freeLarge(p);
}
void operator delete(void* p, std::size_t) noexcept {
    freeLarge(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    freeLarge(p);
}
