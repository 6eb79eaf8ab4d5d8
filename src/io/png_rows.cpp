#include "io/png_rows.hpp"

#include <cstdlib>
#include <cstring>

namespace facet::io {
namespace {

enum Filter : std::uint8_t { kNone = 0, kSub = 1, kUp = 2, kAverage = 3, kPaeth = 4 };

// The sum of the bytes' magnitudes as signed numbers: the heuristic's cost of a filtered row.
std::uint32_t costOf(const std::uint8_t* bytes, std::size_t n) {
    std::uint32_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::int8_t v = std::int8_t(bytes[i]);
        sum += std::uint8_t(v < 0 ? -v : v);  // (−128 is 128: a byte's magnitude fits a byte)
    }
    return sum;
}

// Each loop over a whole row, the first pixel (nothing to its left) apart, so that the compiler
// can vectorize the rest.
void sub(const std::uint8_t* row, std::size_t n, int px, std::uint8_t* out) {
    for (std::size_t x = 0; x < std::size_t(px) && x < n; ++x) out[x] = row[x];
    for (std::size_t x = std::size_t(px); x < n; ++x) out[x] = std::uint8_t(row[x] - row[x - px]);
}

void up(const std::uint8_t* row, const std::uint8_t* above, std::size_t n, std::uint8_t* out) {
    for (std::size_t x = 0; x < n; ++x) out[x] = std::uint8_t(row[x] - above[x]);
}

void average(const std::uint8_t* row, const std::uint8_t* above, std::size_t n, int px,
             std::uint8_t* out) {
    for (std::size_t x = 0; x < std::size_t(px) && x < n; ++x)
        out[x] = std::uint8_t(row[x] - (above[x] >> 1));
    for (std::size_t x = std::size_t(px); x < n; ++x)
        out[x] = std::uint8_t(row[x] - ((int(row[x - px]) + int(above[x])) >> 1));
}

// Paeth's predictor (the specification's §9.4, its ties broken in the order a, b, c) from the
// bytes to the left (a), above (b) and above-left (c), without branches so that it vectorizes
// (8.5 → 4.8 ms to filter a 1080p frame, one thread):
// pa = |b − c|, pb = |a − c|, pc = |a + b − 2c|.
void paethRow(const std::uint8_t* row, const std::uint8_t* above, std::size_t n, int px,
              std::uint8_t* out) {
    for (std::size_t x = 0; x < std::size_t(px) && x < n; ++x)
        out[x] = std::uint8_t(row[x] - above[x]);  // a = c = 0: the predictor is b
    for (std::size_t x = std::size_t(px); x < n; ++x) {
        const std::int16_t a = row[x - px], b = above[x], c = above[x - px];
        const std::int16_t toA = b - c, toB = a - c;
        const std::int16_t pa = toA < 0 ? -toA : toA, pb = toB < 0 ? -toB : toB;
        const std::int16_t sum = toA + toB;
        const std::int16_t pc = sum < 0 ? -sum : sum;
        const std::int16_t bOrC = pb <= pc ? b : c;
        // (each step named and left to int's conversions: written into one expression, or
        // with the conversions spelled, GCC 12 vectorized it 3× slower)
        const std::int16_t predictor = pa <= pb && pa <= pc ? a : bOrC;
        out[x] = std::uint8_t(row[x] - predictor);
    }
}

}  // namespace

void filterRow(const std::uint8_t* row, const std::uint8_t* above, std::size_t bytes, int pixel,
               std::uint8_t* out, RowFilterScratch& scratch) {
    if (!above) {
        // Above the first row is a row of zeros: Up is None, Average halves the left byte, and
        // Paeth is Sub; None and Sub are enough.
        std::uint8_t* subbed = out + 1;
        sub(row, bytes, pixel, subbed);
        if (costOf(row, bytes) <= costOf(subbed, bytes)) {
            out[0] = kNone;
            std::memcpy(out + 1, row, bytes);
        } else {
            out[0] = kSub;
        }
        return;
    }
    scratch.tried.resize(4 * bytes);
    std::uint8_t* tried[5] = {nullptr, &scratch.tried[0], &scratch.tried[bytes],
                              &scratch.tried[2 * bytes], &scratch.tried[3 * bytes]};
    sub(row, bytes, pixel, tried[kSub]);
    up(row, above, bytes, tried[kUp]);
    average(row, above, bytes, pixel, tried[kAverage]);
    paethRow(row, above, bytes, pixel, tried[kPaeth]);
    // The first of the least cost, in the filters' order (as libpng breaks ties).
    std::uint8_t best = kNone;
    std::uint32_t least = costOf(row, bytes);
    for (std::uint8_t f = kSub; f <= kPaeth; ++f) {
        const std::uint32_t cost = costOf(tried[f], bytes);
        if (cost < least) least = cost, best = f;
    }
    out[0] = best;
    std::memcpy(out + 1, best == kNone ? row : tried[best], bytes);
}

}  // namespace facet::io
