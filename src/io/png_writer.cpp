// PNG written around three compressors, by level: ISA-L's igzip at the fast levels 1 and 2 (the
// default; io/igzip_deflate.hpp, whole or band by band); at 0 (stored) and 3 to 9, libdeflate for
// a whole frame (encodePng, and PngStream when the image comes in one band), which for the same
// size takes a third of zlib's time, and zlib's streaming deflate for an image too large to hold,
// band by band.
// Each row's filter is chosen by the least sum of magnitudes (io/png_rows.hpp), the rows of a
// band filtered in parallel. The chunks (PNG specification §5) are written here: the signature,
// IHDR, the compressed rows as IDAT, IEND, each with its CRC-32.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <algorithm>
#include <cstring>
#include <memory>

#include <libdeflate.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <zlib.h>

#include "io/deflate_join.hpp"
#include "io/igzip_deflate.hpp"
#include "io/png_rows.hpp"

namespace facet {
namespace {

using Bytes = std::vector<std::uint8_t>;

// IDAT chunks of at most this many bytes (any size up to 2^31 − 1 is valid; decoders that read
// a chunk at once are spared a huge one).
constexpr std::size_t kIdatBytes = std::size_t(1) << 20;

void validateLevel(int level) {
    if (level < 0 || level > 9)
        throw Error("PNG compression level", "the compression level must lie in 0 to 9");
}

// Levels 1 and 2 are igzip's.
bool isIgzipLevel(int level) {
    return level >= io::kIgzipFastest && level <= io::kIgzipLevels;
}

void appendBigEndian(Bytes& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}

// A chunk: its length, type, data and the CRC-32 of type and data.
void appendChunk(Bytes& out, const char (&type)[5], const std::uint8_t* data, std::size_t size) {
    appendBigEndian(out, std::uint32_t(size));
    const std::size_t typeAt = out.size();
    out.insert(out.end(), type, type + 4);
    if (size > 0) out.insert(out.end(), data, data + size);
    appendBigEndian(out, std::uint32_t(libdeflate_crc32(0, &out[typeAt], size + 4)));
}

// The signature and the header: 8-bit RGB or RGBA, deflate, the five filters, no interlace.
Bytes signatureAndHeader(int width, int height, bool withAlpha) {
    Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes header;
    appendBigEndian(header, std::uint32_t(width));
    appendBigEndian(header, std::uint32_t(height));
    header.insert(header.end(), {8, std::uint8_t(withAlpha ? 6 : 2), 0, 0, 0});
    appendChunk(out, "IHDR", header.data(), header.size());
    return out;
}

void appendIdat(Bytes& out, const std::uint8_t* compressed, std::size_t size) {
    for (std::size_t at = 0; at < size; at += kIdatBytes)
        appendChunk(out, "IDAT", compressed + at, std::min(kIdatBytes, size - at));
}

void appendEnd(Bytes& out) {
    appendChunk(out, "IEND", nullptr, 0);
}

// A row of the frame as the PNG holds it: RGBA as it is, or RGB.
const std::uint8_t* packRow(const Frame& frame, int y, bool withAlpha, std::uint8_t* rgb) {
    const std::uint8_t* rgba = frame.pixel(0, y);
    if (withAlpha) return rgba;
    io::packRgb(rgba, std::size_t(frame.width), rgb);
    return rgb;
}

// Each thread's room for packing rows.
struct RowRoom {
    Bytes packed[2];  // a row and the one above it, RGB
};

// Bytes not cleared when made: a frame's rows and their compressed form are written over
// whole, and clearing them first cost a pass over fresh pages.
struct RawBytes {
    std::unique_ptr<std::uint8_t[]> data;
    std::size_t size = 0;
    RawBytes() = default;
    explicit RawBytes(std::size_t n) : data(new std::uint8_t[n]), size(n) {}
};

// Rows [begin, end) of the band filtered into `filtered` (the band's rows, each after its
// filter's type byte). `above`: the row before the band, packed (null for the image's first).
void filterRows(const Frame& band, bool withAlpha, const std::uint8_t* above, int begin, int end,
                std::uint8_t* filtered, RowRoom& room) {
    const std::size_t bytes = std::size_t(band.width) * (withAlpha ? 4 : 3);
    for (Bytes& b : room.packed) b.resize(bytes);
    // Rows packed into the two buffers in turn, the one above always in the other.
    const std::uint8_t* previous = above;
    if (begin > 0) previous = packRow(band, begin - 1, withAlpha, room.packed[1].data());
    int next = 0;
    for (int y = begin; y < end; ++y, next ^= 1) {
        const std::uint8_t* row = packRow(band, y, withAlpha, room.packed[next].data());
        io::filterRow(row, previous, bytes, withAlpha ? 4 : 3,
                      &filtered[std::size_t(y) * (bytes + 1)]);
        previous = row;
    }
}

// The band's rows filtered, in parallel.
RawBytes filterBand(const Frame& band, bool withAlpha, const Bytes& above) {
    const std::size_t bytes = std::size_t(band.width) * (withAlpha ? 4 : 3);
    RawBytes filtered((bytes + 1) * std::size_t(band.height));
    tbb::enumerable_thread_specific<RowRoom> rooms;
    tbb::parallel_for(tbb::blocked_range<int>(0, band.height, 16), [&](const auto& range) {
        filterRows(band, withAlpha, above.empty() ? nullptr : above.data(), range.begin(),
                   range.end(), filtered.data.get(), rooms.local());
    });
    return filtered;
}

// A whole image's filtered rows are compressed in stripes, in parallel, each on its own, and the
// streams joined into one: igzip ends each stripe but the last with a full flush, after which
// the next stream follows as it is; libdeflate's final blocks are unmarked and padded to a byte
// (io/deflate_join.hpp). A stripe has at least this many bytes, and their number does not depend
// on the threads, so that the bytes do not either. Each stripe begins without the others' bytes
// to refer to: a 1080p frame (6.2 MB) in 8 stripes is 0.2% larger than in one, and libdeflate's
// time grows with its input alone (18.0 ms at level 6 whole, 18.3 in 8 stripes, one thread).
constexpr std::size_t kStripeBytes = std::size_t(1) << 19;

// libdeflate's compressor at a level, freed with it.
struct Compressor {
    libdeflate_compressor* c;
    explicit Compressor(int level) : c(libdeflate_alloc_compressor(level)) {
        if (!c) throw Error("PNG", "cannot create a compressor");
    }
    Compressor(const Compressor&) = delete;
    Compressor& operator=(const Compressor&) = delete;
    ~Compressor() { libdeflate_free_compressor(c); }
};

// The zlib stream's two header bytes (RFC 1950 §2.2): deflate with a 32 KiB window, and the
// level told as zlib tells it.
void appendZlibHeader(Bytes& out, int level) {
    const unsigned flevel = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
    unsigned header = 0x78u << 8 | flevel << 6;
    header += 31 - header % 31;
    out.push_back(std::uint8_t(header >> 8));
    out.push_back(std::uint8_t(header));
}

// What a thread that encodes whole images keeps from one to the next: room for the filtered rows
// and for each stripe's stream, written over each time. Fresh pages cost more to fault in than
// igzip takes to compress them (a quarter of a turntable frame's time went to page faults before
// the room was kept); a room grown past kKeptRoomBytes is let go after its image.
struct EncodeRoom {
    RawBytes filtered;
    std::vector<RawBytes> streams;
    bool inUse = false;
    std::size_t bytes() const {
        std::size_t total = filtered.size;
        for (const RawBytes& s : streams) total += s.size;
        return total;
    }
};
constexpr std::size_t kKeptRoomBytes = std::size_t(64) << 20;

void ensureRoom(RawBytes& room, std::size_t size) {
    if (room.size < size) room = RawBytes(size);
}

// A stripe of the image's rows and its raw DEFLATE stream.
struct Stripe {
    std::size_t size = 0;     // its filtered rows' bytes
    std::size_t written = 0;  // its stream's bytes
    std::uint32_t adler = 1;
    bool joinable = true;  // the next stream can follow it as it is (else at `ends`)
    io::DeflateEnds ends;
};

// A stripe's rows compressed into `stream` by the level's compressor, so that the next stripe's
// stream can follow (`last`: the image's end).
void deflateStripe(const std::uint8_t* rows, int level, bool last, RawBytes& stream, Stripe& part) {
    if (isIgzipLevel(level)) {
        ensureRoom(stream, io::igzipStripeBound(part.size));
        part.written =
            io::igzipStripe(rows, part.size, level, last, stream.data.get(), stream.size);
        return;
    }
    Compressor compressor(level);
    ensureRoom(stream, libdeflate_deflate_compress_bound(compressor.c, part.size));
    part.written =
        libdeflate_deflate_compress(compressor.c, rows, part.size, stream.data.get(), stream.size);
    if (part.written == 0) throw Error("PNG", "compression failed");
    if (!last) {
        part.ends = io::findDeflateEnds(stream.data.get(), part.written);
        part.joinable = false;
    }
}

// The whole image's rows filtered and compressed as one zlib stream, a stripe of rows a task.
Bytes compressInStripes(const Frame& frame, bool withAlpha, int level) {
    const std::size_t rowBytes = std::size_t(frame.width) * (withAlpha ? 4 : 3) + 1;
    const std::size_t size = rowBytes * std::size_t(frame.height);
    const std::size_t stripes =
        std::clamp<std::size_t>(size / kStripeBytes, 1, std::size_t(frame.height));
    // The thread's room, named by reference: in the tasks (run on any thread) a thread_local
    // would name the running thread's own. A thread that encodes within an encoding (its wait
    // running another image's task that encodes) takes a room of its own.
    thread_local EncodeRoom kept;
    EncodeRoom fresh;
    EncodeRoom& room = kept.inUse ? fresh : kept;
    room.inUse = true;
    struct Release {  // the room free again however this ends, and let go if grown too large
        EncodeRoom& room;
        ~Release() {
            if (room.bytes() > kKeptRoomBytes) room = EncodeRoom();
            room.inUse = false;
        }
    } release{room};
    ensureRoom(room.filtered, size);
    if (room.streams.size() < stripes) room.streams.resize(stripes);
    std::vector<Stripe> parts(stripes);
    tbb::enumerable_thread_specific<RowRoom> rowRooms;
    tbb::parallel_for(std::size_t(0), stripes, [&](std::size_t i) {
        Stripe& part = parts[i];
        const int begin = int(std::size_t(frame.height) * i / stripes);
        const int end = int(std::size_t(frame.height) * (i + 1) / stripes);
        std::uint8_t* filtered = room.filtered.data.get();
        filterRows(frame, withAlpha, nullptr, begin, end, filtered, rowRooms.local());
        const std::uint8_t* rows = filtered + std::size_t(begin) * rowBytes;
        part.size = std::size_t(end - begin) * rowBytes;
        deflateStripe(rows, level, i + 1 == stripes, room.streams[i], part);
        part.adler = std::uint32_t(libdeflate_adler32(1, rows, part.size));
    });
    std::size_t total = 2 + 4;
    for (const Stripe& part : parts) total += part.written + 5;
    Bytes out;
    out.reserve(total);
    appendZlibHeader(out, level);
    std::uint32_t adler = 1;
    for (std::size_t i = 0; i < stripes; ++i) {
        const Stripe& part = parts[i];
        const std::uint8_t* stream = room.streams[i].data.get();
        if (part.joinable)
            out.insert(out.end(), stream, stream + part.written);
        else
            io::appendJoinable(out, stream, part.ends);
        adler = std::uint32_t(adler32_combine(adler, part.adler, z_off_t(part.size)));
    }
    appendBigEndian(out, adler);
    return out;
}

// Appends the whole image after its header: its rows filtered and compressed (libdeflate's level
// 0 stores, as zlib's does) as IDAT chunks, and IEND.
void appendWholeImage(Bytes& out, const Frame& frame, bool withAlpha, int level) {
    const Bytes compressed = compressInStripes(frame, withAlpha, level);
    out.reserve(out.size() + compressed.size() + (compressed.size() / kIdatBytes + 2) * 12);
    appendIdat(out, compressed.data(), compressed.size());
    appendEnd(out);
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Frame& frame, bool withAlpha, int compressionLevel) {
    validateLevel(compressionLevel);
    validateImageSize(frame.width, frame.height);
    Bytes out = signatureAndHeader(frame.width, frame.height, withAlpha);
    appendWholeImage(out, frame, withAlpha, compressionLevel);
    return out;
}

// The image's rows as zlib's or igzip's streaming deflate compresses them, band after band, and
// the chunks written as they fill.
struct PngStream::Encoder {
    OutputFile* out = nullptr;
    int level = 6;
    bool streaming = false;  // zlib's deflate begun: the image comes in more than one band
    z_stream zlib{};
    std::unique_ptr<io::IgzipStream> igzip;  // at igzip's levels, once begun
    Bytes compressed = Bytes(kIdatBytes);

    ~Encoder() {
        if (streaming) deflateEnd(&zlib);
    }

    bool begun() const { return streaming || igzip; }

    void begin() {
        if (isIgzipLevel(level)) {
            igzip = std::make_unique<io::IgzipStream>(
                level, kIdatBytes,
                [this](const std::uint8_t* bytes, std::size_t size) { writeIdat(bytes, size); });
            return;
        }
        if (deflateInit(&zlib, level) != Z_OK) throw Error("PNG", "cannot create a compressor");
        streaming = true;
        zlib.next_out = compressed.data();
        zlib.avail_out = uInt(compressed.size());
    }

    // Compresses `size` bytes (and with `finish` ends the stream), each full buffer of output
    // written as an IDAT chunk.
    void deflate(const std::uint8_t* bytes, std::size_t size, bool finish) {
        if (igzip) {
            igzip->compress(bytes, size, finish);
            return;
        }
        zlib.next_in = const_cast<Bytef*>(bytes);
        zlib.avail_in = uInt(size);  // a band's rows: bands hold 16.8 megapixels, under 4 GiB
        int rc = Z_OK;
        do {
            if (zlib.avail_out == 0) writeZlibOutput(compressed.size());
            rc = ::deflate(&zlib, finish ? Z_FINISH : Z_NO_FLUSH);
            if (rc == Z_STREAM_ERROR) throw Error("PNG", "compression failed");
        } while (finish ? rc != Z_STREAM_END : zlib.avail_in > 0);
        if (finish) writeZlibOutput(compressed.size() - zlib.avail_out);
    }

    // zlib's buffer's first `size` bytes as a chunk, and the buffer free again.
    void writeZlibOutput(std::size_t size) {
        writeIdat(compressed.data(), size);
        zlib.next_out = compressed.data();
        zlib.avail_out = uInt(compressed.size());
    }

    void writeIdat(const std::uint8_t* bytes, std::size_t size) {
        if (size == 0) return;
        Bytes chunk;
        appendChunk(chunk, "IDAT", bytes, size);
        out->write(chunk.data(), chunk.size());
    }
};

PngStream::PngStream(OutputFile& out, int width, int height, bool withAlpha, int compressionLevel)
    : encoder_(std::make_unique<Encoder>()), width_(width), height_(height), withAlpha_(withAlpha) {
    validateLevel(compressionLevel);
    validateImageSize(width, height);
    encoder_->out = &out;
    encoder_->level = compressionLevel;
    const Bytes head = signatureAndHeader(width, height, withAlpha);
    out.write(head.data(), head.size());
}

PngStream::~PngStream() = default;

void PngStream::addRows(const Frame& band) {
    if (band.width != width_ || band.firstRow != rowsDone_ || band.height > height_ - rowsDone_)
        throw Error("PNG", "rows " + std::to_string(band.firstRow) + " to " +
                               std::to_string(band.firstRow + band.height - 1) +
                               " do not follow row " + std::to_string(rowsDone_ - 1) + " of a " +
                               std::to_string(width_) + "x" + std::to_string(height_) + " image");
    if (band.height == 0) return;
    Encoder& e = *encoder_;
    if (rowsDone_ == 0 && band.height == height_) {
        // The image at once: as encodePng compresses it.
        Bytes body;
        appendWholeImage(body, band, withAlpha_, e.level);
        e.out->write(body.data(), body.size());
        rowsDone_ = height_;
        return;
    }
    if (!e.begun()) e.begin();
    const RawBytes filtered = filterBand(band, withAlpha_, row_);
    row_.resize(std::size_t(width_) * (withAlpha_ ? 4 : 3));
    const std::uint8_t* last = packRow(band, band.height - 1, withAlpha_, row_.data());
    if (last != row_.data()) std::memcpy(row_.data(), last, row_.size());
    rowsDone_ += band.height;
    e.deflate(filtered.data.get(), filtered.size, rowsDone_ == height_);
    if (rowsDone_ == height_) {
        Bytes end;
        appendEnd(end);
        e.out->write(end.data(), end.size());
    }
}

void PngStream::finish() {
    if (rowsDone_ != height_)
        throw Error("PNG", "the image ends at row " + std::to_string(rowsDone_ - 1) + " of " +
                               std::to_string(height_));
}

}  // namespace facet
