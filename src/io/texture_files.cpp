// Texture images from PNG files (libspng) and JPEG files (libjpeg-turbo), told apart by their
// first bytes.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include <spng.h>
#include <turbojpeg.h>

#include <facet/error.hpp>
#include <facet/texture.hpp>

#include "io/mapped_file.hpp"
#include "io/texture_files.hpp"

namespace facet {
namespace {

std::string sizeText(std::uint64_t width, std::uint64_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// Refuses a size before a decoder allocates it.
void checkSize(const std::string& name, std::uint64_t width, std::uint64_t height, int maxSide) {
    if (width == 0 || height == 0)
        throw Error(name, "the image is " + sizeText(width, height) + " pixels: nothing to draw");
    if (width > std::uint64_t(maxSide) || height > std::uint64_t(maxSide))
        throw Error(name, "the image is " + sizeText(width, height) + " pixels, more than the " +
                              std::to_string(maxSide) + " a side a texture may have");
}

std::shared_ptr<Texture> decodePng(std::span<const std::uint8_t> bytes, const std::string& name,
                                   int maxSide) {
    std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx(spng_ctx_new(0), spng_ctx_free);
    if (!ctx) throw Error(name, "out of memory for the PNG decoder");
    auto fail = [&](int code) {
        throw Error(name, std::string("not a readable PNG image (") + spng_strerror(code) + ")");
    };
    if (int e = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size())) fail(e);
    spng_ihdr header{};
    if (int e = spng_get_ihdr(ctx.get(), &header)) fail(e);
    checkSize(name, header.width, header.height, maxSide);
    std::size_t size = 0;
    if (int e = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size)) fail(e);
    std::vector<std::uint8_t> rgba(size);
    // (SPNG_DECODE_TRNS: a palette's or a gray image's transparent color as alpha 0)
    if (int e = spng_decode_image(ctx.get(), rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS))
        fail(e);
    return makeTexture(name, int(header.width), int(header.height), rgba);
}

std::shared_ptr<Texture> decodeJpeg(std::span<const std::uint8_t> bytes, const std::string& name,
                                    int maxSide) {
    std::unique_ptr<void, int (*)(tjhandle)> handle(tjInitDecompress(), tjDestroy);
    if (!handle) throw Error(name, "out of memory for the JPEG decoder");
    auto fail = [&] {
        throw Error(
            name, std::string("not a readable JPEG image (") + tjGetErrorStr2(handle.get()) + ")");
    };
    int width = 0, height = 0, subsampling = 0, colorspace = 0;
    // (turbojpeg's sizes are unsigned long; a model's embedded image is far below 4 GB)
    if (tjDecompressHeader3(handle.get(), bytes.data(), static_cast<unsigned long>(bytes.size()),
                            &width, &height, &subsampling, &colorspace) != 0)
        fail();
    checkSize(name, std::uint64_t(width), std::uint64_t(height), maxSide);
    std::vector<std::uint8_t> rgba(std::size_t(width) * std::size_t(height) * 4);
    // A warning (a truncated file's missing rows, a corrupt segment) refuses the image too: the
    // rest of it would be gray.
    if (tjDecompress2(handle.get(), bytes.data(), static_cast<unsigned long>(bytes.size()),
                      rgba.data(), width, 0, height, TJPF_RGBA, TJFLAG_STOPONWARNING) != 0)
        fail();
    return makeTexture(name, width, height, rgba);
}

}  // namespace

std::shared_ptr<Texture> decodeTexture(std::span<const std::uint8_t> bytes, const std::string& name,
                                       int maxSide) {
    static constexpr std::uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPng, 8) == 0)
        return decodePng(bytes, name, std::min(maxSide, kMaxTextureSize));
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
        return decodeJpeg(bytes, name, std::min(maxSide, kMaxTextureSize));
    if (bytes.empty()) throw Error(name, "the image is empty");
    throw Error(name, "not a PNG or JPEG image");
}

std::shared_ptr<Texture> loadTexture(const std::string& path) {
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status)) throw Error(path, "no such file");
    if (!std::filesystem::is_regular_file(status)) throw Error(path, "not a file");
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) throw Error(path, "cannot be read: " + error.message());
    const io::MappedFile file(path, size);
    const std::string_view bytes = file.bytes();
    return decodeTexture({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, path);
}

}  // namespace facet

namespace facet::io {

std::shared_ptr<const Texture> ModelTextures::warned(const Error& error) {
    report_.warnings.push_back("texture " + std::string(error.what()) + "; drawn untextured");
    return nullptr;
}

std::shared_ptr<const Texture> ModelTextures::beside(const std::string& name) {
    auto [it, added] = loaded_.try_emplace(name);
    if (!added) return it->second;
    std::string relative = name;  // (OBJ files from Windows write .\name.jpg)
    std::replace(relative.begin(), relative.end(), '\\', '/');
    const std::string path = (std::filesystem::path(modelPath_).parent_path() / relative).string();
    try {
        it->second = loadTexture(path);
    } catch (const Error& error) {
        it->second = warned(error);
    }
    return it->second;
}

std::shared_ptr<const Texture> ModelTextures::texels(const std::string& name, int width, int height,
                                                     std::span<const std::uint8_t> rgba) {
    auto [it, added] = loaded_.try_emplace(name);
    if (!added) return it->second;
    try {
        it->second = makeTexture(modelPath_ + " (" + name + ")", width, height, rgba);
    } catch (const Error& error) {
        it->second = warned(error);
    }
    return it->second;
}

std::shared_ptr<const Texture> ModelTextures::embedded(const std::string& name,
                                                       std::span<const std::uint8_t> bytes) {
    auto [it, added] = loaded_.try_emplace(name);
    if (!added) return it->second;
    try {
        it->second = decodeTexture(bytes, modelPath_ + " (" + name + ")");
    } catch (const Error& error) {
        it->second = warned(error);
    }
    return it->second;
}

}  // namespace facet::io
