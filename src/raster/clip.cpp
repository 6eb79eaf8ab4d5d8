#include "raster/clip.hpp"

#include <array>

#include <glm/geometric.hpp>

namespace facet::raster {
namespace {

int clipAgainst(const glm::vec4& plane, const ClipVertex* in, int count, ClipVertex* out) {
    int n = 0;
    for (int i = 0; i < count; ++i) {
        const ClipVertex& p = in[i];
        const ClipVertex& q = in[(i + 1) % count];
        const float dp = glm::dot(plane, p.clip), dq = glm::dot(plane, q.clip);
        if (dp >= 0.0f) out[n++] = p;
        if ((dp >= 0.0f) != (dq >= 0.0f)) {
            // Interpolate from the inside vertex, so that the same edge gives the same point in
            // both triangles that share it.
            const bool fromP = dp >= 0.0f;
            const ClipVertex& from = fromP ? p : q;
            const ClipVertex& to = fromP ? q : p;
            const float df = fromP ? dp : dq, dt = fromP ? dq : dp;
            const float t = df / (df - dt);
            out[n++] = {from.clip + t * (to.clip - from.clip),
                        from.bary + t * (to.bary - from.bary)};
        }
    }
    return n;
}

// Planes in clip space, the inside being dot(plane, v) ≥ 0 (outcodeOf in clip.hpp has them
// written out): the six clipped against (a vertex past a side plane is past the guard band, so
// sides are only cut where fixed point would overflow), then the viewport's four sides.
std::array<glm::vec4, 10> planesOf(float guardX, float guardY) {
    return {{
        {0, 0, 1, 1},        // near:  z ≥ −w
        {0, 0, -1, 1},       // far:   z ≤ w
        {1, 0, 0, guardX},   // left:  x ≥ −guardX·w
        {-1, 0, 0, guardX},  // right
        {0, 1, 0, guardY},   // bottom
        {0, -1, 0, guardY},  // top
        {1, 0, 0, 1},        // the viewport: x ≥ −w
        {-1, 0, 0, 1},
        {0, 1, 0, 1},
        {0, -1, 0, 1},
    }};
}

}  // namespace

ClipResult clipTriangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, float guardX,
                        float guardY, ClipPolygon& polygon) {
    const std::uint32_t oa = outcodeOf(a, guardX, guardY), ob = outcodeOf(b, guardX, guardY),
                        oc = outcodeOf(c, guardX, guardY);
    if (oa & ob & oc & kOutsideMask) return ClipResult::outside;
    const std::uint32_t crossing = (oa | ob | oc) & kClipPlanes;
    if (crossing == 0) return ClipResult::inside;
    const std::array<glm::vec4, 10> planes = planesOf(guardX, guardY);

    ClipVertex buffers[2][9];
    buffers[0][0] = {a, {1, 0, 0}};
    buffers[0][1] = {b, {0, 1, 0}};
    buffers[0][2] = {c, {0, 0, 1}};
    int count = 3, current = 0;
    for (int i = 0; i < 6 && count >= 3; ++i) {
        if (!(crossing & (1u << i))) continue;
        count = clipAgainst(planes[i], buffers[current], count, buffers[1 - current]);
        current = 1 - current;
    }
    if (count < 3) return ClipResult::outside;
    polygon.count = count;
    for (int i = 0; i < count; ++i) polygon.vertices[i] = buffers[current][i];
    return ClipResult::clipped;
}

}  // namespace facet::raster
