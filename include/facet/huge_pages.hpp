// Large arrays on transparent huge pages: the renderer's per-frame arrays, and any program's
// large blocks (the command line routes its operator new here). Visibility and setup read the
// item buffer, the setup records and the window positions at random (a line or a triangle's
// corners land anywhere on screen), and with 4 KiB pages every such read also misses the TLB:
// a 940k-triangle hidden-line frame at 1920x1080 spends ~5 ms on it (72 -> 67 ms). The arrays
// are kept between frames, so the huge pages are faulted in once.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace facet {

// Blocks of a huge page or more are aligned to one and advised (MADV_HUGEPAGE; where the kernel
// has none to give, nothing changes); smaller ones come from malloc. Freed with std::free.
void* allocateLarge(std::size_t bytes);
void freeLarge(void* block) noexcept;

template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
    static_assert(alignof(T) <= alignof(std::max_align_t));
    T* allocate(std::size_t n) { return static_cast<T*>(allocateLarge(n * sizeof(T))); }
    void deallocate(T* p, std::size_t) noexcept { freeLarge(p); }
    // resize(n) leaves what it adds default-initialized, not zeroed: the arrays are written
    // whole before they are read (by parallel loops), and a first frame's fresh pages are
    // then first touched on every thread at once, not by one thread zeroing them all first.
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void*>(p)) U;
        else
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace facet
