// Arrays as files: NumPy's .npy written by hand (a header and the raw little-endian values),
// OpenEXR through its library, 16-bit PNG through libspng.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <bit>
#include <cstdlib>
#include <cstring>
#include <string>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>
#include <spng.h>

namespace facet {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy writer writes its own order");

// The .npy format, version 1.0: magic, version, a little-endian 16-bit header length, then a
// Python dict literal padded with spaces to a multiple of 64 bytes and ending in a newline.
std::vector<std::uint8_t> npy(const void* data, std::size_t valueBytes, const char* descr,
                              std::span<const std::size_t> shape) {
    std::string dict = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (";
    std::size_t count = 1;
    for (std::size_t i = 0; i < shape.size(); ++i) {
        dict += std::to_string(shape[i]) + (shape.size() == 1 || i + 1 < shape.size() ? "," : "");
        if (i + 1 < shape.size()) dict += " ";
        count *= shape[i];
    }
    dict += "), }";
    const std::size_t unpadded = 10 + dict.size() + 1;
    dict.append((64 - unpadded % 64) % 64, ' ');
    dict += '\n';
    std::vector<std::uint8_t> out = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
    out.push_back(std::uint8_t(dict.size() & 0xff));
    out.push_back(std::uint8_t(dict.size() >> 8));
    out.insert(out.end(), dict.begin(), dict.end());
    const std::size_t header = out.size();
    out.resize(header + count * valueBytes);
    if (count > 0) std::memcpy(out.data() + header, data, count * valueBytes);
    return out;
}

}  // namespace

std::vector<std::uint8_t> encodeNpy(const float* data, std::span<const std::size_t> shape) {
    return npy(data, sizeof(float), "<f4", shape);
}

std::vector<std::uint8_t> encodeNpy(const std::int32_t* data, std::span<const std::size_t> shape) {
    return npy(data, sizeof(std::int32_t), "<i4", shape);
}

std::vector<std::uint8_t> encodeExr(const float* data, int width, int height,
                                    std::span<const std::string> channels) {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer buffer;
    const std::size_t stride = channels.size() * sizeof(float);
    for (std::size_t c = 0; c < channels.size(); ++c) {
        header.channels().insert(channels[c], Imf::Channel(Imf::FLOAT));
        buffer.insert(channels[c], Imf::Slice(Imf::FLOAT, (char*)(data + c), stride,
                                              stride * std::size_t(width)));
    }
    Imf::StdOSStream stream;
    {
        Imf::OutputFile file(stream, header, 1);  // one thread: facet's threads are TBB's
        file.setFrameBuffer(buffer);
        file.writePixels(height);
    }
    const std::string bytes = stream.str();
    return {bytes.begin(), bytes.end()};
}

std::vector<std::uint8_t> encodePng16(const std::uint16_t* data, int width, int height) {
    spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    if (!ctx) throw std::bad_alloc();
    struct Free {
        spng_ctx* ctx;
        ~Free() { spng_ctx_free(ctx); }
    } free{ctx};
    spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
    spng_ihdr ihdr{};
    ihdr.width = std::uint32_t(width);
    ihdr.height = std::uint32_t(height);
    ihdr.bit_depth = 16;
    ihdr.color_type = SPNG_COLOR_TYPE_GRAYSCALE;
    spng_set_ihdr(ctx, &ihdr);
    // spng takes 16-bit samples in the machine's order and writes them big-endian, as PNG has them.
    const int error = spng_encode_image(ctx, data, std::size_t(width) * height * 2, SPNG_FMT_PNG,
                                        SPNG_ENCODE_FINALIZE);
    if (error) throw Error("PNG", std::string("cannot encode: ") + spng_strerror(error));
    std::size_t size = 0;
    int got = 0;
    void* png = spng_get_png_buffer(ctx, &size, &got);
    if (!png || got) throw Error("PNG", std::string("cannot encode: ") + spng_strerror(got));
    std::vector<std::uint8_t> out((std::uint8_t*)png, (std::uint8_t*)png + size);
    std::free(png);
    return out;
}

}  // namespace facet
