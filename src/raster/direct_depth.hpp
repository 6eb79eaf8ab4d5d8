// A depth-only pass's small triangles drawn at setup, straight into the depth buffer. With
// GL_LESS and depth writes, and nothing else written, a pixel ends with the least depth of its
// fragments (or what it held) whatever order they came in, so drawing them from the setup
// threads with an atomic minimum gives the buffer binning them would: the same bits, for any
// thread count. A shadow map of a dense mesh then writes no records to read back.
#pragma once

#include <atomic>
#include <cstddef>

#include "raster/coverage.hpp"
#include "raster/setup.hpp"

namespace facet::raster {

// Triangles whose pixel box is narrower and lower than this go straight to the buffer.
inline constexpr int kDirectBelow = 8;

inline bool drawnDirectly(const SetupTriangle& t, const DirectDepth& direct) {
    return direct.depth && t.maxX - t.minX < kDirectBelow && t.maxY - t.minY < kDirectBelow;
}

// Every covered pixel of `t` (within its box, inside the viewport) keeps the lesser of its depth
// and t's there, computed as the tile rasterizer computes it.
inline void drawDepthDirectly(const SetupTriangle& t, const DirectDepth& direct) {
    forEachSpan(t, t.minX, t.minY, t.maxX, t.maxY, [&](const Span& s) {
        float* row = direct.depth + std::size_t(s.y) * std::size_t(direct.width) + s.x;
        const float dy = float(s.y) + 0.5f - t.originY;
        for (std::int64_t i = s.first; i <= s.last; ++i) {
            const float dx = float(s.x + i) + 0.5f - t.originX;
            float l1, l2;
            screenWeights(t, dx, dy, l1, l2);
            const float z = t.z0 + l1 * t.dz1 + l2 * t.dz2;
            std::atomic_ref<float> stored(row[i]);
            float old = stored.load(std::memory_order_relaxed);
            while (z < old && !stored.compare_exchange_weak(old, z, std::memory_order_relaxed)) {
            }
        }
    });
}

}  // namespace facet::raster
