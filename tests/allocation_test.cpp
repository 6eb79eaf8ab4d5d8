// A renderer drawing the same scene again allocates nothing: every buffer of a frame (vertex
// arrays, set-up records and bins, lines, shadow maps, the A-buffer, the image) is kept from the
// frame before. Counted by replacing the global operator new of this binary, through which every
// std container facet keeps allocates. (Memory TBB's scheduler takes for itself goes through its
// own allocator and is not counted; it is kept across frames too.)
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <string>

#include <facet/facet.hpp>

#include "test_scenes.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    return operator new(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    const std::size_t a = std::size_t(align);
    if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) {
    return operator new(size, align);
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
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}

namespace facet {
namespace {

struct Case {
    std::string name;
    RenderMode mode;
    bool shadows = false, translucent = false, edges = false;
};

class SteadyFrames : public ::testing::TestWithParam<Case> {};

TEST_P(SteadyFrames, AllocateNothing) {
    const Case& c = GetParam();
    auto mesh = std::make_shared<Mesh>(makeSphere(4));
    Scene scene = testing::framedScene(mesh, 30, 20, 4.0f / 3.0f);
    if (c.translucent) {
        Material glass = *findMaterial("gold");
        glass.diffuse.a = 0.5f;
        scene.instances.front().material = glass;
    }
    RenderOptions options = testing::lineDrawingOptions(c.mode, 320, 240);
    if (!isLineMode(c.mode)) options.background = {0, 0, 0, 1};
    if (c.shadows) options.shadows.method = ShadowMethod::map;
    if (c.edges) options.lines.edges = EdgeSet::feature;
    Renderer renderer;
    for (int i = 0; i < 3; ++i) renderer.render(scene, options);  // buffers grow to their size
    const long before = allocations.load();
    for (int i = 0; i < 5; ++i) renderer.render(scene, options);
    EXPECT_EQ(allocations.load() - before, 0) << "allocations in 5 frames";
}

INSTANTIATE_TEST_SUITE_P(
    Modes, SteadyFrames,
    ::testing::Values(Case{"flat", RenderMode::flat}, Case{"gouraud", RenderMode::gouraud},
                      Case{"phong", RenderMode::phong}, Case{"wireframe", RenderMode::wireframe},
                      Case{"hidden_line", RenderMode::hiddenLine},
                      Case{"outline", RenderMode::outline},
                      Case{"gouraud_edges", RenderMode::gouraud, false, false, true},
                      Case{"phong_shadows", RenderMode::phong, true},
                      Case{"phong_translucent", RenderMode::phong, false, true}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace facet
