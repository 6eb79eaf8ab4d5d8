#include "io/igzip_deflate.hpp"

#include <facet/error.hpp>

#include <isa-l/igzip_lib.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace facet::io {
namespace {

// The room igzip's level needs for its hash tables and tokens (not cleared: igzip sets it up).
std::size_t levelBufferBytes(int level) {
    return level == 1 ? ISAL_DEF_LVL1_DEFAULT : ISAL_DEF_LVL2_DEFAULT;
}
constexpr std::size_t kLevelBufferBytes = std::max(ISAL_DEF_LVL1_DEFAULT, ISAL_DEF_LVL2_DEFAULT);

void checkLevel(int level) {
    if (level < kIgzipFastest || level > kIgzipLevels)
        throw Error("PNG", "igzip has no level " + std::to_string(level));
}

void check(int rc) {
    if (rc != COMP_OK)
        throw Error("PNG", "compression failed (igzip error " + std::to_string(rc) + ")");
}

}  // namespace

std::size_t igzipStripeBound(std::size_t size) {
    return size + 5 * (size / 65535 + 2) + ISAL_DEF_MAX_HDR_SIZE;
}

std::size_t igzipStripe(const std::uint8_t* bytes, std::size_t size, int level, bool last,
                        std::uint8_t* out, std::size_t capacity) {
    checkLevel(level);
    // The level's hash tables, a thread's own and kept (igzip sets them up each stream), so that
    // their pages are not faulted in again for every stripe.
    thread_local const std::unique_ptr<std::uint8_t[]> levelBuffer(
        new std::uint8_t[kLevelBufferBytes]);
    isal_zstream stream;
    isal_deflate_stateless_init(&stream);
    stream.level = std::uint32_t(level);
    stream.level_buf = levelBuffer.get();
    stream.level_buf_size = std::uint32_t(levelBufferBytes(level));
    stream.gzip_flag = IGZIP_DEFLATE;
    stream.flush = last ? NO_FLUSH : FULL_FLUSH;
    stream.end_of_stream = last ? 1 : 0;
    stream.next_in = const_cast<std::uint8_t*>(bytes);
    stream.avail_in = std::uint32_t(size);  // a stripe is a part of a band: under 4 GiB
    stream.next_out = out;
    stream.avail_out = std::uint32_t(std::min<std::size_t>(capacity, UINT32_MAX));
    check(isal_deflate_stateless(&stream));
    return stream.total_out;
}

struct IgzipStream::State {
    isal_zstream stream;
    std::unique_ptr<std::uint8_t[]> levelBuffer;
    std::vector<std::uint8_t> piece;
    Sink sink;

    void emitPiece() {
        const std::size_t filled = piece.size() - stream.avail_out;
        if (filled > 0) sink(piece.data(), filled);
        stream.next_out = piece.data();
        stream.avail_out = std::uint32_t(piece.size());
    }
};

IgzipStream::IgzipStream(int level, std::size_t pieceBytes, Sink sink)
    : state_(std::make_unique<State>()) {
    checkLevel(level);
    State& s = *state_;
    s.levelBuffer.reset(new std::uint8_t[levelBufferBytes(level)]);
    s.piece.resize(pieceBytes);
    s.sink = std::move(sink);
    isal_deflate_init(&s.stream);
    s.stream.level = std::uint32_t(level);
    s.stream.level_buf = s.levelBuffer.get();
    s.stream.level_buf_size = std::uint32_t(levelBufferBytes(level));
    s.stream.gzip_flag = IGZIP_ZLIB;
    s.stream.next_out = s.piece.data();
    s.stream.avail_out = std::uint32_t(s.piece.size());
}

IgzipStream::~IgzipStream() = default;

void IgzipStream::compress(const std::uint8_t* bytes, std::size_t size, bool finish) {
    State& s = *state_;
    s.stream.next_in = const_cast<std::uint8_t*>(bytes);
    s.stream.avail_in = std::uint32_t(size);  // a band's rows: bands hold 16.8 megapixels
    s.stream.end_of_stream = finish ? 1 : 0;
    // igzip takes what input it can each call; it is done with the input when none is left
    // (and, finishing, when the stream has ended).
    while (true) {
        check(isal_deflate(&s.stream));
        const bool inputTaken = s.stream.avail_in == 0;
        const bool ended = s.stream.internal_state.state == ZSTATE_END;
        if (s.stream.avail_out == 0 || (finish && ended)) s.emitPiece();
        if (inputTaken && (!finish || ended)) return;
    }
}

}  // namespace facet::io
