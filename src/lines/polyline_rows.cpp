#include "lines/polyline_rows.hpp"

#include <algorithm>

namespace facet::lines {

void cutToRows(Polylines& lines, float shift, float top, float bottom) {
    Polylines kept;
    kept.offsets.push_back(0);
    auto close = [&] {
        const std::size_t begin = kept.offsets.back();
        if (kept.points.size() - begin >= 2)
            kept.offsets.push_back(std::uint32_t(kept.points.size()));
        else
            kept.points.resize(begin);  // a single point is no line
    };
    for (std::size_t i = 0; i < lines.count(); ++i) {
        bool open = false;  // the last point kept ends a piece still inside
        for (std::uint32_t j = lines.offsets[i]; j + 1 < lines.offsets[i + 1]; ++j) {
            const glm::vec2 a = lines.points[j] + glm::vec2(0.0f, shift);
            const glm::vec2 b = lines.points[j + 1] + glm::vec2(0.0f, shift);
            // The segment a + t·(b − a) inside the rows: t0 ≤ t ≤ t1.
            float t0 = 0.0f, t1 = 1.0f;
            const float dy = b.y - a.y;
            if (dy == 0.0f) {
                if (a.y < top || a.y > bottom) t0 = 2.0f;
            } else {
                const float ta = (top - a.y) / dy, tb = (bottom - a.y) / dy;
                t0 = std::max(t0, std::min(ta, tb));
                t1 = std::min(t1, std::max(ta, tb));
            }
            if (t0 > t1) {
                if (open) close(), open = false;
                continue;
            }
            if (!open || t0 > 0.0f) {
                if (open) close();
                kept.points.push_back(t0 > 0.0f ? a + t0 * (b - a) : a);
            }
            kept.points.push_back(t1 < 1.0f ? a + t1 * (b - a) : b);
            open = t1 == 1.0f;
            if (!open) close();
        }
        if (open) close();
    }
    if (kept.offsets.size() == 1) kept.offsets.clear();
    lines = std::move(kept);
}

}  // namespace facet::lines
