// Raw DEFLATE streams joined into one (io/deflate_join.hpp), checked by zlib's inflate, which
// shares no code with the joiner: streams of every block type (stored, fixed and dynamic Huffman
// codes) from two compressors, ending at every bit of a byte, decode joined to their inputs one
// after another; the final block is found where a stored stream's layout puts it; malformed
// streams are refused.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <libdeflate.h>
#include <zlib.h>

#include <facet/error.hpp>

#include "io/deflate_join.hpp"

namespace facet {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes libdeflateRaw(const Bytes& data, int level) {
    libdeflate_compressor* c = libdeflate_alloc_compressor(level);
    Bytes out(libdeflate_deflate_compress_bound(c, data.size()));
    out.resize(libdeflate_deflate_compress(c, data.data(), data.size(), out.data(), out.size()));
    libdeflate_free_compressor(c);
    return out;
}

// zlib's raw deflate with a strategy: Z_FIXED gives fixed-code blocks, Z_HUFFMAN_ONLY dynamic
// blocks of literals alone (no distance code used).
Bytes zlibRaw(const Bytes& data, int strategy) {
    z_stream z{};
    EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, -15, 8, strategy), Z_OK);
    Bytes out(deflateBound(&z, uLong(data.size())));
    z.next_in = const_cast<Bytef*>(data.data());
    z.avail_in = uInt(data.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

Bytes rawInflate(const Bytes& stream, std::size_t expected) {
    z_stream z{};
    EXPECT_EQ(inflateInit2(&z, -15), Z_OK);
    Bytes out(expected + 1);
    z.next_in = const_cast<Bytef*>(stream.data());
    z.avail_in = uInt(stream.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    const int rc = inflate(&z, Z_FINISH);
    EXPECT_EQ(rc, Z_STREAM_END);
    EXPECT_EQ(z.avail_in, 0u) << "bytes left after the stream's end";
    out.resize(z.total_out);
    inflateEnd(&z);
    return out;
}

// Text-like bytes (words repeated, so matches far and near), and noise that no code shortens
// (which libdeflate stores).
Bytes wordsOf(std::size_t n, unsigned seed) {
    static const char* kWords[] = {"facet ", "renders ", "triangle ", "meshes ", "in ", "tiles "};
    std::mt19937 rng(seed);
    Bytes out;
    while (out.size() < n) {
        const std::string w = kWords[rng() % 6];
        out.insert(out.end(), w.begin(), w.end());
    }
    out.resize(n);
    return out;
}

Bytes noiseOf(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    Bytes out(n);
    for (auto& b : out) b = std::uint8_t(rng());
    return out;
}

TEST(DeflateJoin, StreamsOfEveryKindJoinedDecodeToTheirInputsInOrder) {
    // Pieces of every kind, and sizes that end the streams at every bit position of a byte.
    std::vector<Bytes> pieces;
    for (unsigned i = 0; i < 64; ++i) pieces.push_back(wordsOf(1000 + 37 * i, i));
    pieces.push_back(noiseOf(70000, 1));   // stored blocks, two of them (65535 at most each)
    pieces.push_back(Bytes{42});           // one literal
    pieces.push_back(Bytes{});             // nothing at all
    pieces.push_back(wordsOf(300000, 7));  // several dynamic blocks
    std::vector<std::pair<std::string, Bytes (*)(const Bytes&)>> compressors = {
        {"libdeflate 0", [](const Bytes& d) { return libdeflateRaw(d, 0); }},
        {"libdeflate 1", [](const Bytes& d) { return libdeflateRaw(d, 1); }},
        {"libdeflate 6", [](const Bytes& d) { return libdeflateRaw(d, 6); }},
        {"libdeflate 12", [](const Bytes& d) { return libdeflateRaw(d, 12); }},
        {"zlib fixed codes", [](const Bytes& d) { return zlibRaw(d, Z_FIXED); }},
        {"zlib literals only", [](const Bytes& d) { return zlibRaw(d, Z_HUFFMAN_ONLY); }},
    };
    for (const auto& [name, compress] : compressors) {
        Bytes joined, expected;
        std::vector<int> endsAt(8, 0);
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            const Bytes stream = compress(pieces[i]);
            if (i + 1 < pieces.size()) {
                const io::DeflateEnds ends = io::findDeflateEnds(stream.data(), stream.size());
                ++endsAt[ends.endBit % 8];
                io::appendJoinable(joined, stream.data(), ends);
            } else {
                joined.insert(joined.end(), stream.begin(), stream.end());
            }
            expected.insert(expected.end(), pieces[i].begin(), pieces[i].end());
        }
        EXPECT_EQ(rawInflate(joined, expected.size()), expected) << name;
        if (name != "libdeflate 0")  // stored streams end on a byte boundary
            for (int bit = 0; bit < 8; ++bit)
                EXPECT_GT(endsAt[bit], 0) << name << ": no stream ends at bit " << bit;
    }
}

TEST(DeflateJoin, FindsAStoredStreamsFinalBlockWhereItsLayoutPutsIt) {
    // A stored block: 3 header bits padded to a byte, 2 bytes of length, 2 of its complement,
    // then the bytes. 70000 bytes take a block of 65535 and one of 4465.
    const Bytes stream = libdeflateRaw(noiseOf(70000, 3), 0);
    ASSERT_EQ(stream.size(), 5u + 65535 + 5 + 4465);
    const io::DeflateEnds ends = io::findDeflateEnds(stream.data(), stream.size());
    EXPECT_EQ(ends.finalBlockBit, 8u * (5 + 65535));
    EXPECT_EQ(ends.endBit, 8u * stream.size());
}

TEST(DeflateJoin, RefusesTruncatedAndMalformedStreams) {
    const Bytes stream = libdeflateRaw(wordsOf(20000, 5), 6);
    for (std::size_t cut : {std::size_t(0), std::size_t(1), stream.size() / 2, stream.size() - 1})
        EXPECT_THROW(io::findDeflateEnds(stream.data(), cut), Error) << "cut to " << cut;
    const Bytes reserved = {0x07};  // final, block type 3
    EXPECT_THROW(io::findDeflateEnds(reserved.data(), reserved.size()), Error);
    Bytes damaged = libdeflateRaw(noiseOf(100, 4), 0);  // a stored block's complement spoiled
    damaged[3] ^= 1;
    EXPECT_THROW(io::findDeflateEnds(damaged.data(), damaged.size()), Error);
    for (unsigned seed = 0; seed < 200; ++seed) {  // noise: refused or walked, never a crash
        const Bytes noise = noiseOf(64, seed);
        try {
            io::findDeflateEnds(noise.data(), noise.size());
        } catch (const Error&) {
        }
    }
}

}  // namespace
}  // namespace facet
