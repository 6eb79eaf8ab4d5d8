#include "band_output.hpp"

#include <algorithm>
#include <cstring>

namespace facet::cli {
namespace {

void append(Polylines& to, const Polylines& from) {
    if (from.count() == 0) return;
    if (to.offsets.empty()) to.offsets.push_back(0);
    const auto base = std::uint32_t(to.points.size());
    to.points.insert(to.points.end(), from.points.begin(), from.points.end());
    for (std::size_t i = 1; i < from.offsets.size(); ++i)
        to.offsets.push_back(base + from.offsets[i]);
}

}  // namespace

int rowsPerBand(int width, int height, int samples) {
    // A multisampled pixel holds its samples too: as many samples a band as pixels otherwise.
    const std::size_t pixels = kBandPixels / std::size_t(std::max(1, samples));
    if (std::size_t(width) * std::size_t(height) <= pixels) return height;
    return int(std::max<std::size_t>(1, pixels / std::size_t(width)));
}

BandOutput::BandOutput(const std::string& path, OutputFormat format, const RenderOptions& options,
                       int pngLevel)
    : format_(format), options_(options), file_(path) {
    if (format_ == OutputFormat::png)
        png_.emplace(file_, options.width, options.height, options.background.a < 1.0f, pngLevel);
    lines_.width = options.width;
    lines_.height = options.height;
}

void BandOutput::add(const Frame& band) {
    if (format_ == OutputFormat::svg) {
        append(lines_.visibleLines, band.visibleLines);
        append(lines_.hiddenLines, band.hiddenLines);
        return;
    }
    png_->addRows(band);
    const std::size_t pixels = std::size_t(band.width) * band.height;
    const std::uint8_t* first = band.rgba.data();
    if (!drawn_ && pixels > 0) {
        // Against the image's first pixel, as a frame of one color is all background.
        if (band.firstRow == 0) std::memcpy(corner_, first, 4);
        for (std::size_t i = 0; i < pixels && !drawn_; ++i)
            drawn_ = std::memcmp(first + 4 * i, corner_, 4) != 0;
    }
    if (!deep_)
        deep_ = std::any_of(band.depth.begin(), band.depth.end(), [](float z) { return z < 1.0f; });
}

void BandOutput::commit() {
    if (format_ == OutputFormat::svg) {
        const std::vector<std::uint8_t> svg =
            encodeSvg(lines_, options_.lines, options_.background);
        file_.write(svg.data(), svg.size());
    } else {
        png_->finish();
    }
    file_.commit();
}

std::string BandOutput::whyNothingShows() const {
    // (23 of the test models once gave a blank image with exit 0 and no word.)
    if (format_ == OutputFormat::svg)
        return lines_.visibleLines.points.empty() && lines_.hiddenLines.points.empty()
                   ? "no line of the model is in view"
                   : "";
    if (drawn_) return "";
    if (options_.isLineDrawing()) return "no line of the model is in view";
    if (deep_)
        return "the model is drawn in the background's color (try --material, --kd or "
               "--background)";
    return "the model covers no pixel: outside the view, seen exactly edge-on, or without area "
           "(try --azimuth and --elevation)";
}

}  // namespace facet::cli
