// Raw DEFLATE streams (RFC 1951) made into one, so that the stripes of an image compressed apart,
// in parallel, decode as a single stream, as PNG's IDAT requires. libdeflate compresses a buffer
// whole, ending it with a final block; a stream that another is to follow gets that block marked
// not final and an empty stored block after it, which ends on a byte boundary (how zlib's gzjoin
// and pigz join streams). Where the final block begins is found by walking the stream's blocks
// as a decoder would, reading their symbols and writing nothing: a fraction of a millisecond for
// a frame's compressed stripe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace facet::io {

// Bit positions in a raw DEFLATE stream, counted from bit 0 of its first byte, least
// significant bit first (RFC 1951 §3.1.1).
struct DeflateEnds {
    std::size_t finalBlockBit = 0;  // the final block's BFINAL bit
    std::size_t endBit = 0;         // just past the final block's last bit
};

// Walks the complete raw DEFLATE stream `data`. Throws Error on a malformed or truncated one.
DeflateEnds findDeflateEnds(const std::uint8_t* data, std::size_t size);

// Appends the complete raw DEFLATE stream `data`, whose ends findDeflateEnds found, to `out` so
// that another stream can follow it: its final block made not final and an empty stored block
// after it (its padding bits cleared).
void appendJoinable(std::vector<std::uint8_t>& out, const std::uint8_t* data,
                    const DeflateEnds& ends);

}  // namespace facet::io
