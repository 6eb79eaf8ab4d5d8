// An image drawn band by band (RenderOptions::rows) shows what the whole frame shows. Truth: the
// same scene drawn as one frame. A band's projection is the whole image's followed by a scale
// and shift in y, so the snapped corners may differ from the whole frame's by a rounding; the
// tolerances below are near what such roundings do (measured: see each test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include <facet/facet.hpp>

#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kWidth = 203, kHeight = 157;

struct Difference {
    std::size_t pixels = 0;  // pixels whose color differs by more than one step
    int largest = 0;         // the largest difference of a channel
};

Difference differenceOf(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b) {
    Difference d;
    for (std::size_t i = 0; i < a.size(); i += 4) {
        int most = 0;
        for (int k = 0; k < 4; ++k) most = std::max(most, std::abs(int(a[i + k]) - int(b[i + k])));
        d.pixels += most > 1;
        d.largest = std::max(d.largest, most);
    }
    return d;
}

// The image put together from bands of `bandRows` rows (the last one shorter), and the bands'
// polylines one after another.
Frame inBands(const Scene& scene, RenderOptions options, int bandRows) {
    Frame whole;
    whole.width = options.width;
    whole.height = options.height;
    Renderer renderer;
    for (int first = 0; first < options.height; first += bandRows) {
        options.rows = {first, std::min(bandRows, options.height - first)};
        const Frame& band = renderer.render(scene, options);
        EXPECT_EQ(band.firstRow, first);
        EXPECT_EQ(band.height, options.rows.count);
        whole.rgba.insert(whole.rgba.end(), band.rgba.begin(), band.rgba.end());
        whole.depth.insert(whole.depth.end(), band.depth.begin(), band.depth.end());
        for (std::size_t i = 0; i < band.visibleLines.count(); ++i) {
            if (whole.visibleLines.offsets.empty()) whole.visibleLines.offsets.push_back(0);
            for (std::uint32_t j = band.visibleLines.offsets[i];
                 j < band.visibleLines.offsets[i + 1]; ++j) {
                const glm::vec2 p = band.visibleLines.points[j];
                EXPECT_GE(p.y, float(first) - 1e-3f);
                EXPECT_LE(p.y, float(first + options.rows.count) + 1e-3f);
                whole.visibleLines.points.push_back(p);
            }
            whole.visibleLines.offsets.push_back(std::uint32_t(whole.visibleLines.points.size()));
        }
    }
    return whole;
}

double lengthOf(const Polylines& lines) {
    double length = 0;
    for (std::size_t i = 0; i < lines.count(); ++i)
        for (std::uint32_t j = lines.offsets[i]; j + 1 < lines.offsets[i + 1]; ++j)
            length += glm::length(lines.points[j + 1] - lines.points[j]);
    return length;
}

Scene bunnyScene() {
    static const auto mesh = [] {
        Mesh m = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
        prepareNormals(m, {});
        return std::make_shared<const Mesh>(std::move(m));
    }();
    return testing::framedScene(mesh, 30, 20, float(kWidth) / kHeight);
}

struct Case {
    const char* name;
    RenderMode mode;
    HiddenStyle hidden = HiddenStyle::off;
    float lineWidth = 1.0f;
    EdgeSet shadedEdges = EdgeSet::none;  // edges over a shaded mode
    const char* material = nullptr;       // over the bunny's own
};

class Bands : public ::testing::TestWithParam<Case> {};

// The ink of a line drawing on white: the sum over pixels of how far each is from white.
double inkOf(std::span<const std::uint8_t> rgba) {
    double ink = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4) ink += 255 - rgba[i];
    return ink;
}

TEST_P(Bands, PutTogetherShowWhatTheWholeFrameShows) {
    const Case c = GetParam();
    Scene scene = bunnyScene();
    RenderOptions options = testing::lineDrawingOptions(c.mode, kWidth, kHeight);
    options.lines.hidden = c.hidden;
    options.lines.width = c.lineWidth;
    if (!isLineMode(c.mode)) options.lines.edges = c.shadedEdges;
    if (c.material) scene.instances[0].material = findMaterial(c.material);
    const Frame whole = render(scene, options);
    for (int bandRows : {1, 23, 64}) {
        SCOPED_TRACE("bands of " + std::to_string(bandRows) + " rows");
        const Frame banded = inBands(scene, options, bandRows);
        ASSERT_EQ(banded.rgba.size(), whole.rgba.size());
        const Difference d = differenceOf(whole.rgba, banded.rgba);
        std::size_t depthOff = 0;
        float depthMost = 0;
        for (std::size_t i = 0; i < whole.depth.size(); ++i) {
            const float off = std::abs(whole.depth[i] - banded.depth[i]);
            depthOff += off > 1e-6f;
            depthMost = std::max(depthMost, off);
        }
        // Measured over the 27 cases: at most 5 of the 31,871 pixels off in depth by more than
        // 10⁻⁶, all on slivers whose weights a rounding of a corner moves, by at most 1.04·10⁻⁵.
        EXPECT_LE(depthOff, 8u);
        EXPECT_LE(depthMost, 2e-5f);
        if (c.hidden == HiddenStyle::dashed) {
            // The dash pattern runs along each polyline from its start, and a band's polylines
            // start at its edges: the dashes differ, their ink does not (measured: within 0.4%).
            EXPECT_NEAR(inkOf(banded.rgba), inkOf(whole.rgba), 0.01 * inkOf(whole.rgba));
        } else {
            // Measured: no channel off by more than 1 (a rounding of a line's coverage).
            EXPECT_EQ(d.pixels, 0u);
            EXPECT_LE(d.largest, 1);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, Bands,
    ::testing::Values(Case{"flat", RenderMode::flat}, Case{"gouraud", RenderMode::gouraud},
                      Case{"phong", RenderMode::phong}, Case{"wireframe", RenderMode::wireframe},
                      Case{"hidden_line", RenderMode::hiddenLine},
                      Case{"outline", RenderMode::outline},
                      Case{"outline_wide", RenderMode::outline, HiddenStyle::off, 3.5f},
                      Case{"hidden_faint", RenderMode::hiddenLine, HiddenStyle::faint},
                      Case{"hidden_dashed", RenderMode::outline, HiddenStyle::dashed},
                      // Lines among translucent surfaces, composited by the blend pass.
                      Case{"translucent_edges", RenderMode::phong, HiddenStyle::off, 2.0f,
                           EdgeSet::all, "emerald"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Bands, PolylinesOfTheBandsHoldTheWholeDrawingOnce) {
    // SVG's vectors: each band's cut to its rows, in the image's coordinates (inBands checks
    // that every point lies in its band's rows); their length together is the whole frame's.
    const Scene scene = bunnyScene();
    RenderOptions options = testing::lineDrawingOptions(RenderMode::hiddenLine, kWidth, kHeight);
    options.lines.drawInImage = false;
    options.lines.polylines = true;
    const double whole = lengthOf(render(scene, options).visibleLines);
    ASSERT_GT(whole, 1000.0);
    for (int bandRows : {7, 40}) {
        const double banded = lengthOf(inBands(scene, options, bandRows).visibleLines);
        // Measured: equal to six digits.
        EXPECT_NEAR(banded, whole, 1e-3 * whole) << "bands of " << bandRows << " rows";
    }
}

TEST(Bands, SurfaceBuffersOfTheBandsAreTheWholeFrames) {
    // Depth, normals and ids: each band's own rows (a hidden-line band draws rows beyond its
    // edges for its lines, which it must not hand back), from the whole image's rays. Where a
    // band's projection rounds a triangle's corner the other way a pixel may name the triangle
    // beside it (as the colors differ there, see above), so a few pixels may differ.
    const Scene scene = bunnyScene();
    for (RenderMode mode : {RenderMode::phong, RenderMode::hiddenLine}) {
        RenderOptions options = testing::lineDrawingOptions(mode, kWidth, kHeight);
        options.buffers = {true, true, true};
        Frame whole = render(scene, options);
        Renderer renderer;
        std::size_t differ = 0, seen = 0, row = 0;
        for (int first = 0; first < kHeight; first += 37, row += 37) {
            options.rows = {first, std::min(37, kHeight - first)};
            const Frame& band = renderer.render(scene, options);
            const std::size_t pixels = std::size_t(kWidth) * options.rows.count;
            ASSERT_EQ(band.eyeDepth.size(), pixels);
            ASSERT_EQ(band.normals.size(), 3 * pixels);
            ASSERT_EQ(band.instanceId.size(), pixels);
            ASSERT_EQ(band.triangleId.size(), pixels);
            for (std::size_t i = 0; i < pixels; ++i) {
                const std::size_t j = row * kWidth + i;
                seen += whole.instanceId[j] >= 0;
                differ += band.triangleId[i] != whole.triangleId[j] ||
                          band.instanceId[i] != whole.instanceId[j] ||
                          band.eyeDepth[i] != whole.eyeDepth[j] ||
                          band.normals[3 * i] != whole.normals[3 * j];
            }
        }
        EXPECT_GT(seen, std::size_t(kWidth) * kHeight / 10);
        EXPECT_LE(differ, 2u) << "of " << seen << " pixels";  // measured: none
    }
}

TEST(Bands, RowsOutsideTheImageAreRefused) {
    const Scene scene = bunnyScene();
    RenderOptions options = testing::lineDrawingOptions(RenderMode::flat, kWidth, kHeight);
    for (RenderOptions::Rows rows : {RenderOptions::Rows{-1, 10}, RenderOptions::Rows{150, 8},
                                     RenderOptions::Rows{3, 0}, RenderOptions::Rows{0, -2}}) {
        options.rows = rows;
        try {
            render(scene, options);
            ADD_FAILURE() << "rows " << rows.first << "+" << rows.count << " accepted";
        } catch (const Error& e) {
            EXPECT_STREQ(e.subject().c_str(), "image rows");
        }
    }
}

}  // namespace
}  // namespace facet
