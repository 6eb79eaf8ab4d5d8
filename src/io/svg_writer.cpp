// SVG: the frame's polylines as <polyline> elements in image coordinates, visible lines above
// hidden ones, with round caps and joins so that a renderer of the SVG draws what the PNG shows.
#include <facet/io.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include "lines/line_raster.hpp"

namespace facet {
namespace {

using Bytes = std::vector<std::uint8_t>;

void append(Bytes& out, std::string_view text) {
    const std::size_t at = out.size();
    out.resize(at + text.size());
    std::memcpy(out.data() + at, text.data(), text.size());
}

void append(Bytes& out, char c) {
    out.push_back(std::uint8_t(c));
}

void append(Bytes& out, double value) {
    char buffer[32];
    // Hundredths of a pixel: far below what a 1-pixel line shows.
    auto [end, ec] =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 2);
    out.insert(out.end(), buffer, end);
}

std::string hexColor(const glm::vec4& c) {
    static const char* digits = "0123456789abcdef";
    std::string s = "#";
    for (int k = 0; k < 3; ++k) {
        const int v = int(std::lrint(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
        s += digits[v >> 4], s += digits[v & 15];
    }
    return s;
}

void appendGroup(Bytes& out, const Polylines& lines, const lines::Stroke& stroke) {
    if (lines.count() == 0) return;
    append(out, "<g fill=\"none\" stroke=\"" + hexColor(stroke.color) + "\" stroke-opacity=\"");
    append(out, std::clamp(stroke.color.a, 0.0f, 1.0f));
    append(out, "\" stroke-width=\"");
    append(out, stroke.width);
    append(out, "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"");
    if (stroke.dash > 0.0f) {
        append(out, " stroke-dasharray=\"");
        append(out, stroke.dash);
        append(out, ' ');
        append(out, stroke.gap);
        append(out, '"');
    }
    append(out, ">\n");
    for (std::size_t l = 0; l < lines.count(); ++l) {
        append(out, "<polyline points=\"");
        for (std::uint32_t i = lines.offsets[l]; i < lines.offsets[l + 1]; ++i) {
            if (i != lines.offsets[l]) append(out, ' ');
            append(out, lines.points[i].x);
            append(out, ',');
            append(out, lines.points[i].y);
        }
        append(out, "\"/>\n");
    }
    append(out, "</g>\n");
}

}  // namespace

std::vector<std::uint8_t> encodeSvg(const Frame& frame, const LineOptions& options,
                                    const glm::vec4& background) {
    Bytes out;
    // "1234.56,789.01 " per point, and a polyline's tags.
    out.reserve(512 + 16 * (frame.visibleLines.points.size() + frame.hiddenLines.points.size()) +
                24 * (frame.visibleLines.count() + frame.hiddenLines.count()));
    append(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    const std::string w = std::to_string(frame.width), h = std::to_string(frame.height);
    append(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w +
                    "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n");
    if (background.a > 0.0f) {
        append(out, "<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"" +
                        hexColor(background) + "\" fill-opacity=\"");
        append(out, std::clamp(background.a, 0.0f, 1.0f));
        append(out, "\"/>\n");
    }
    if (options.hidden == HiddenStyle::dashed)
        appendGroup(out, frame.hiddenLines, lines::dashedStroke(options));
    else if (options.hidden == HiddenStyle::faint)
        appendGroup(out, frame.hiddenLines, lines::faintStroke(options));
    appendGroup(out, frame.visibleLines, {options.width, options.color, 0.0f, 0.0f});
    append(out, "</svg>\n");
    return out;
}

}  // namespace facet
