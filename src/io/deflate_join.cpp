#include "io/deflate_join.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include <facet/error.hpp>

namespace facet::io {
namespace {

[[noreturn]] void malformed(const char* why) {
    throw Error("DEFLATE stream", why);
}

// The stream's bits, least significant first; bits past its end read as zeros, and consuming
// one of them is an error.
class BitReader {
  public:
    BitReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    // The next n ≤ 25 bits, not consumed.
    std::uint32_t peek(int n) const {
        const std::size_t byte = bit_ >> 3;
        std::uint32_t word = 0;
        if (byte + 4 <= size_) {
            std::uint8_t b[4];
            std::memcpy(b, data_ + byte, 4);
            word = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                   std::uint32_t(b[3]) << 24;
        } else {
            for (std::size_t k = 0; byte + k < size_; ++k)
                word |= std::uint32_t(data_[byte + k]) << (8 * k);
        }
        return (word >> (bit_ & 7)) & ((std::uint32_t(1) << n) - 1);
    }

    void skip(std::size_t n) {
        bit_ += n;
        if (bit_ > 8 * size_) malformed("the stream ends inside a block");
    }

    std::uint32_t read(int n) {
        const std::uint32_t v = peek(n);
        skip(std::size_t(n));
        return v;
    }

    void alignToByte() { skip((8 - (bit_ & 7)) & 7); }

    std::size_t bit() const { return bit_; }

  private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t bit_ = 0;
};

// A canonical Huffman code (RFC 1951 §3.2.2). Codes of up to kTableBits bits are decoded by one
// look-up of that many bits (each entry the symbol and its code's length, 0 where no short code
// leads); the rare longer ones bit by bit, in canonical order, as zlib's puff.c decodes. (A
// table of the longest code's 15 bits took longer to fill, twice a block, than the block's
// symbols to walk.)
class Huffman {
  public:
    void build(const std::uint8_t* lengths, int count) {
        perLength_.fill(0);
        for (int s = 0; s < count; ++s) ++perLength_[lengths[s]];
        perLength_[0] = 0;
        // Over-subscribed lengths name no prefix code; incomplete ones (a single distance
        // code, say, or none at all for a block of literals) are allowed, their unused codes
        // decoding to nothing.
        int left = 1;
        for (int len = 1; len <= 15; ++len) {
            left = 2 * left - perLength_[len];
            if (left < 0) malformed("a Huffman code is over-subscribed");
        }
        // The symbols in canonical order: by code length, then by value.
        std::array<int, 16> at{};
        for (int len = 1; len < 15; ++len) at[len + 1] = at[len] + perLength_[len];
        for (int s = 0; s < count; ++s)
            if (lengths[s]) symbols_[std::size_t(at[lengths[s]]++)] = std::uint16_t(s);
        // The short codes into the table. Codes are packed from their first bit: the table is
        // indexed by the code reversed.
        table_.fill(0);
        std::uint32_t code = 0;
        for (int len = 1, index = 0; len <= kTableBits; ++len) {
            for (int k = 0; k < perLength_[len]; ++k, ++code, ++index) {
                std::uint32_t reversed = 0;
                for (int b = 0; b < len; ++b) reversed |= ((code >> b) & 1) << (len - 1 - b);
                for (std::size_t i = reversed; i < table_.size(); i += std::size_t(1) << len)
                    table_[i] = std::uint16_t(symbols_[std::size_t(index)] << 4 | len);
            }
            code <<= 1;
        }
    }

    int decode(BitReader& in) const {
        const std::uint16_t entry = table_[in.peek(kTableBits)];
        if (entry & 15) {
            in.skip(entry & 15);
            return entry >> 4;
        }
        // A longer code: its bits one at a time, against the first code of each length.
        const std::uint32_t bits = in.peek(15);
        int code = 0, first = 0, index = 0;
        for (int len = 1; len <= 15; ++len) {
            code |= int((bits >> (len - 1)) & 1);
            const int count = perLength_[len];
            if (code - first < count) {
                in.skip(std::size_t(len));
                return symbols_[std::size_t(index + code - first)];
            }
            index += count;
            first = (first + count) << 1;
            code <<= 1;
        }
        malformed("a code that the block's Huffman code does not have");
    }

  private:
    static constexpr int kTableBits = 10;
    std::array<std::uint16_t, std::size_t(1) << kTableBits> table_{};
    std::array<std::uint16_t, 288> symbols_{};
    std::array<int, 16> perLength_{};
};

constexpr int kEndOfBlock = 256;

// Extra bits after length symbols 257…285 and distance symbols 0…29 (RFC 1951 §3.2.5).
constexpr std::array<std::uint8_t, 29> kLengthExtraBits = {
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<std::uint8_t, 30> kDistanceExtraBits = {0, 0, 0,  0,  1,  1,  2,  2,  3,  3,
                                                             4, 4, 5,  5,  6,  6,  7,  7,  8,  8,
                                                             9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

// Reads a compressed block's symbols through its end-of-block code.
void skipSymbols(BitReader& in, const Huffman& literals, const Huffman& distances) {
    for (;;) {
        const int symbol = literals.decode(in);
        if (symbol < kEndOfBlock) continue;
        if (symbol == kEndOfBlock) return;
        if (symbol > 285) malformed("a length symbol above 285");
        in.skip(kLengthExtraBits[std::size_t(symbol - 257)]);
        const int distance = distances.decode(in);
        if (distance > 29) malformed("a distance symbol above 29");
        in.skip(kDistanceExtraBits[std::size_t(distance)]);
    }
}

// The codes of a block with fixed Huffman codes (RFC 1951 §3.2.6).
void buildFixed(Huffman& literals, Huffman& distances) {
    std::array<std::uint8_t, 288> lengths{};
    std::fill(lengths.begin(), lengths.begin() + 144, 8);
    std::fill(lengths.begin() + 144, lengths.begin() + 256, 9);
    std::fill(lengths.begin() + 256, lengths.begin() + 280, 7);
    std::fill(lengths.begin() + 280, lengths.end(), 8);
    literals.build(lengths.data(), 288);
    std::fill(lengths.begin(), lengths.begin() + 30, 5);
    distances.build(lengths.data(), 30);
}

// The codes of a block with dynamic Huffman codes, read from its header (RFC 1951 §3.2.7).
void readDynamic(BitReader& in, Huffman& literals, Huffman& distances) {
    const int literalCount = int(in.read(5)) + 257, distanceCount = int(in.read(5)) + 1;
    const int lengthCodeCount = int(in.read(4)) + 4;
    if (literalCount > 286 || distanceCount > 30) malformed("too many codes in a block header");
    constexpr std::array<std::uint8_t, 19> kOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                     11, 4,  12, 3, 13, 2, 14, 1, 15};
    std::array<std::uint8_t, 19> lengthCodeLengths{};
    for (int i = 0; i < lengthCodeCount; ++i)
        lengthCodeLengths[kOrder[std::size_t(i)]] = std::uint8_t(in.read(3));
    Huffman lengthCode;
    lengthCode.build(lengthCodeLengths.data(), 19);
    std::array<std::uint8_t, 286 + 30> lengths{};
    const int total = literalCount + distanceCount;
    for (int i = 0; i < total;) {
        const int symbol = lengthCode.decode(in);
        if (symbol < 16) {
            lengths[std::size_t(i++)] = std::uint8_t(symbol);
            continue;
        }
        std::uint8_t repeated = 0;
        int times = 0;
        if (symbol == 16) {
            if (i == 0) malformed("a repeated code length with none before it");
            repeated = lengths[std::size_t(i - 1)];
            times = 3 + int(in.read(2));
        } else {
            times = symbol == 17 ? 3 + int(in.read(3)) : 11 + int(in.read(7));
        }
        if (i + times > total) malformed("code lengths run past the block header's count");
        std::fill_n(lengths.begin() + i, times, repeated);
        i += times;
    }
    if (lengths[kEndOfBlock] == 0) malformed("a block without an end-of-block code");
    literals.build(lengths.data(), literalCount);
    distances.build(lengths.data() + literalCount, distanceCount);
}

}  // namespace

DeflateEnds findDeflateEnds(const std::uint8_t* data, std::size_t size) {
    BitReader in(data, size);
    Huffman literals, distances;
    for (;;) {
        const std::size_t header = in.bit();
        const bool final = in.read(1) != 0;
        switch (in.read(2)) {
            case 0: {  // stored: its length, that length's complement, the bytes
                in.alignToByte();
                const std::uint32_t length = in.read(16), complement = in.read(16);
                if ((length ^ 0xFFFFu) != complement)
                    malformed("a stored block's length is damaged");
                in.skip(8 * std::size_t(length));
                break;
            }
            case 1:
                buildFixed(literals, distances);
                skipSymbols(in, literals, distances);
                break;
            case 2:
                readDynamic(in, literals, distances);
                skipSymbols(in, literals, distances);
                break;
            default:
                malformed("a block of the reserved type 3");
        }
        if (final) return {header, in.bit()};
    }
}

void appendJoinable(std::vector<std::uint8_t>& out, const std::uint8_t* data,
                    const DeflateEnds& ends) {
    const std::size_t at = out.size();
    out.insert(out.end(), data, data + (ends.endBit + 7) / 8);
    out[at + ends.finalBlockBit / 8] &= std::uint8_t(~(1u << (ends.finalBlockBit % 8)));
    const int usedInLast = int(ends.endBit % 8);  // 0: the stream ends on a byte boundary
    if (usedInLast) out.back() &= std::uint8_t((1u << usedInLast) - 1);
    // The empty stored block: its 3 header bits (not final, type 0), zeros, where the last byte
    // has room for them or else spilling into a new byte; then, from the next byte boundary,
    // its length 0 and that length's complement.
    if (usedInLast == 0 || usedInLast > 5) out.push_back(0);
    out.insert(out.end(), {0x00, 0x00, 0xFF, 0xFF});
}

}  // namespace facet::io
