// DEFLATE (RFC 1951) by ISA-L's igzip (Intel's Intelligent Storage Acceleration Library), the
// fast PNG levels (1 and 2): on a rendered 800x600 frame five to nine times libdeflate's speed at
// its levels 1 to 6, for 10–25% more bytes. igzip's output is the same for the same input on any
// CPU with SSE4.2 (its SIMD kernels agree; below SSE4.2 it runs C code of its own).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

namespace facet::io {

// igzip's levels that facet uses.
constexpr int kIgzipFastest = 1, kIgzipLevels = 2;

// `size` bytes as raw DEFLATE at igzip's `level`, written into `out` (room for `capacity`, at
// least igzipStripeBound(size)); returns the bytes written. Unless `last`, the stream ends not
// with a final block but with an empty stored block on a byte boundary (a full flush), and its
// history is its own, so that the next stripe's stream follows it directly.
std::size_t igzipStripe(const std::uint8_t* bytes, std::size_t size, int level, bool last,
                        std::uint8_t* out, std::size_t capacity);

// The most bytes igzipStripe writes for `size` bytes: all of them stored, a 5-byte header for
// each 65535, and a block header.
std::size_t igzipStripeBound(std::size_t size);

// A zlib stream (RFC 1950: header, DEFLATE, Adler-32) compressed as its bytes come, for images
// written band by band.
class IgzipStream {
  public:
    using Sink = std::function<void(const std::uint8_t* bytes, std::size_t size)>;
    // `sink` receives the compressed bytes in pieces of at most `pieceBytes`.
    IgzipStream(int level, std::size_t pieceBytes, Sink sink);
    ~IgzipStream();
    IgzipStream(const IgzipStream&) = delete;
    IgzipStream& operator=(const IgzipStream&) = delete;

    // Compresses `size` more bytes; with `finish`, the stream's last ones.
    void compress(const std::uint8_t* bytes, std::size_t size, bool finish);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace facet::io
