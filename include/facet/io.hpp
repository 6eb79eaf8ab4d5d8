// Files in and out: mesh import (through Assimp), PNG export and SVG export of line drawings.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <facet/mesh.hpp>
#include <facet/render.hpp>

namespace facet {

// An image a model's materials name (OBJ's map_Kd, glTF's base color texture, PLY's
// `comment TextureFile`), as the file names it.
struct TextureFile {
    std::string name;
    bool embedded = false;  // inside the file (a GLB buffer, a data URI)
    bool found = false;     // embedded, or a file at that path beside the model
};

struct LoadReport {
    std::string format;                 // the importer's file extension, e.g. "ply"
    std::size_t skippedTriangles = 0;   // dropped for non-finite coordinates
    std::vector<std::string> warnings;  // said once each, for the user
    // What the file holds for texturing (facet info tells it): the images its materials name,
    // each once, and whether its vertices have texture coordinates. The images that could be
    // read are the materials' textures (Material::texture); the others are warnings.
    std::vector<TextureFile> textures;
    bool textureCoordinates = false;
};

// What loadMesh may mend, each with a warning in the report.
struct LoadOptions {
    // Closed (or nearly closed) parts wound inside out are turned the right way round
    // (orientClosedParts), and normals that point against the winding are turned too. Off keeps
    // the file's winding and normals as they are, as GL would draw them (a model seen from
    // inside, a room or a sky box, is wound inward on purpose).
    bool orient = true;
};

// Reads a mesh, with every node transform of the file applied, its primitives triangulated and
// points and lines dropped. Throws facet::Error (naming the file) for a missing, unreadable,
// malformed, truncated or unsupported file, or one with no triangles.
Mesh loadMesh(const std::string& path, LoadReport* report = nullptr,
              const LoadOptions& options = {});

// PNG compression levels: 0 stores; 1 and 2 are ISA-L's igzip, several times faster than the
// rest for 10–25% more bytes (the default, so that writing a frame costs about what drawing it
// does); 3 to 9 are libdeflate's (zlib's for an image streamed in bands), 9 the smallest.
constexpr int kDefaultPngLevel = 2;

// Encodes a frame as PNG: RGB, or RGBA `withAlpha`, at a compression level of 0 to 9.
std::vector<std::uint8_t> encodePng(const Frame& frame, bool withAlpha,
                                    int compressionLevel = kDefaultPngLevel);

// Encodes the frame's lines (Frame::visibleLines, and hiddenLines in the hidden style; render
// with LineOptions::polylines) as SVG:
// one <polyline> per chained polyline, in image coordinates to 1/100 pixel, stroked with the
// options' width and color over a rectangle of the background color.
std::vector<std::uint8_t> encodeSvg(const Frame& frame, const LineOptions& options,
                                    const glm::vec4& background);

// Arrays as files, for the surface buffers (Frame::eyeDepth, normals, ids):
// NumPy's .npy (format 1.0), C order, little-endian float32 or int32, of the given shape;
std::vector<std::uint8_t> encodeNpy(const float* data, std::span<const std::size_t> shape);
std::vector<std::uint8_t> encodeNpy(const std::int32_t* data, std::span<const std::size_t> shape);
// OpenEXR, scanlines, ZIP-compressed, one 32-bit float channel for each name (the values
// interleaved, channel after channel for each pixel, rows top to bottom);
std::vector<std::uint8_t> encodeExr(const float* data, int width, int height,
                                    std::span<const std::string> channels);
// PNG, 16-bit grayscale, rows top to bottom.
std::vector<std::uint8_t> encodePng16(const std::uint16_t* data, int width, int height);

// An animated GIF of `frames` frames of one size, looping, `fps` frames a second (GIF counts
// delays in hundredths of a second), with one palette of up to 256 colors chosen for all the
// frames (median cut over an even sample of their pixels), each pixel its nearest color. Built
// in two passes, so that no more than one frame need be held: every frame is sampled, in order,
// then every frame is added, in the same order.
class AnimatedGif {
  public:
    AnimatedGif(int width, int height, int frames, double fps);
    ~AnimatedGif();
    AnimatedGif(const AnimatedGif&) = delete;
    AnimatedGif& operator=(const AnimatedGif&) = delete;

    // The next frame's pixels for the palette (first pass).
    void sample(const Frame& frame);
    // The next frame, written (second pass; the first call chooses the palette).
    void add(const Frame& frame);
    // The file's bytes, once every frame has been added.
    std::vector<std::uint8_t> finish();

  private:
    struct Encoder;
    std::unique_ptr<Encoder> encoder_;
};

// An animated WebP (libwebp's WebPAnimEncoder), built a frame at a time: full color (no palette),
// lossy at `quality` or lossless, with alpha where the frames have it, looping forever.
constexpr int kWebpMaxSide = 16383;  // WebP's largest width and height

struct WebpOptions {
    float quality = 90.0f;  // 0 (smallest) to 100; for lossless, the effort spent
    bool lossless = false;
    double fps = 12.0;  // frames a second
};

class AnimatedWebp {
  public:
    // Frames of width x height, with an alpha channel `withAlpha`; throws facet::Error for
    // options out of range.
    AnimatedWebp(int width, int height, bool withAlpha, const WebpOptions& options);
    ~AnimatedWebp();
    AnimatedWebp(const AnimatedWebp&) = delete;
    AnimatedWebp& operator=(const AnimatedWebp&) = delete;

    // The next frame (of the size given).
    void add(const Frame& frame);
    // The file's bytes, once every frame has been added.
    std::vector<std::uint8_t> finish();

  private:
    struct Encoder;
    std::unique_ptr<Encoder> encoder_;
};

// An output file written in pieces that appears whole or not at all: the pieces go to a
// temporary file beside `path`, renamed over it by commit(); a file never committed is removed.
// A symbolic link is written through, a file the user may not write is refused (when opened),
// a file replaced keeps its mode. "-" is standard output, and a device is written into, as the
// pieces come.
class OutputFile {
  public:
    explicit OutputFile(const std::string& path);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    void write(const void* data, std::size_t size);
    void commit();

  private:
    std::string path_;       // as the user named it
    std::string target_;     // the file written, at the end of any symbolic links
    std::string temporary_;  // until committed; empty for standard output and devices
    int fd_ = -1;
};

// Writes bytes whole or not at all (an OutputFile written once).
void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Encodes an image as PNG as its rows come, band after band, into an output file: for images
// too large to hold whole (RGB, or RGBA `withAlpha`; the level as encodePng's).
class PngStream {
  public:
    PngStream(OutputFile& out, int width, int height, bool withAlpha,
              int compressionLevel = kDefaultPngLevel);
    ~PngStream();
    PngStream(const PngStream&) = delete;
    PngStream& operator=(const PngStream&) = delete;

    // The band's rows, which must be the next rows of the image (band.firstRow says which).
    void addRows(const Frame& band);
    // After the last row.
    void finish();

  private:
    struct Encoder;
    std::unique_ptr<Encoder> encoder_;
    int width_, height_, rowsDone_ = 0;
    bool withAlpha_;
    std::vector<std::uint8_t> row_;
};

}  // namespace facet
