// An image written as it is drawn, band by band: a large image is drawn in bands of rows
// (RenderOptions::rows), each encoded into the PNG as it comes, so that facet holds one band
// and never the whole image; an SVG gathers the bands' polylines.
#pragma once

#include <optional>
#include <string>

#include <facet/io.hpp>
#include <facet/render.hpp>

#include "scene_flags.hpp"

namespace facet::cli {

// Pixels facet draws at once: an image up to this size is drawn as one frame, a larger one in
// bands of about this many pixels (16384×16384: 16 bands of 1,024 rows).
inline constexpr std::size_t kBandPixels = std::size_t(1) << 24;

// The rows of each band of an image `width` wide: every row of an image up to kBandPixels
// (a multisampled image's pixels counted once per sample).
int rowsPerBand(int width, int height, int samples);

class BandOutput {
  public:
    // Opens the output (refusing one that cannot be written, before anything is drawn).
    BandOutput(const std::string& path, OutputFormat format, const RenderOptions& options,
               int pngLevel);

    // The next band, rows top to bottom.
    void add(const Frame& band);
    // After the last band: writes what is gathered and puts the file in place.
    void commit();

    // Why the image shows nothing but its background, or "" when it shows something.
    std::string whyNothingShows() const;

  private:
    OutputFormat format_;
    const RenderOptions& options_;
    OutputFile file_;
    std::optional<PngStream> png_;
    Frame lines_;                  // an SVG's polylines, gathered over the bands
    std::uint8_t corner_[4] = {};  // the image's first pixel
    bool drawn_ = false;           // a pixel differs from it
    bool deep_ = false;            // a pixel has depth (a surface was drawn)
};

}  // namespace facet::cli
