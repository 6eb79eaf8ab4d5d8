#include "buffer_files.hpp"

#include <algorithm>
#include <array>

#include "scene_flags.hpp"

namespace facet::cli {
namespace {

// Refuses an output whose extension is not one of `taken`.
void requireExtension(const std::string& path, const std::string& flag,
                      std::initializer_list<const char*> taken, const char* what) {
    const std::string extension = extensionOf(path);
    for (const char* t : taken)
        if (extension == t) return;
    throw UsageError(flag, "'" + path + "': writes " + what);
}

}  // namespace

SurfaceBuffers BufferOutputs::asked() const {
    SurfaceBuffers buffers;
    buffers.eyeDepth = !depth.empty();
    buffers.normals = !normals.empty();
    buffers.ids = !ids.empty();
    return buffers;
}

void addBufferOutputFlags(CLI::App& app, BufferOutputs& f) {
    app.add_option("--depth-out", f.depth,
                   "Also write each pixel's depth: its surface's distance in front of the eye "
                   "along the view axis, in the model's units, 0 where nothing is drawn (.npy "
                   "float32 HxW, or .exr with one channel Z)");
    app.add_option("--normals-out", f.normals,
                   "Also write each pixel's unit world-space normal, 0 where nothing is drawn "
                   "(.npy float32 HxWx3, or .exr with channels R, G, B as X, Y, Z)");
    app.add_option("--ids-out", f.ids,
                   "Also write which instance and triangle each pixel shows (.npy int32 HxWx2: "
                   "instance, triangle, -1 where nothing is drawn; or a 16-bit gray .png of the "
                   "instance + 1, 0 where nothing is drawn; --floor is instance 1)");
}

BufferFiles::BufferFiles(const BufferOutputs& f, const RenderOptions& options)
    : width_(options.width), height_(options.height) {
    const std::size_t pixels = std::size_t(width_) * height_;
    if (!f.depth.empty()) {
        requireExtension(f.depth, "--depth-out", {".npy", ".exr"}, ".npy or .exr");
        depth_ = {f.depth, std::make_unique<OutputFile>(f.depth)};
        depthValues_.reserve(pixels);
    }
    if (!f.normals.empty()) {
        requireExtension(f.normals, "--normals-out", {".npy", ".exr"}, ".npy or .exr");
        normals_ = {f.normals, std::make_unique<OutputFile>(f.normals)};
        normalValues_.reserve(pixels * 3);
    }
    if (!f.ids.empty()) {
        requireExtension(f.ids, "--ids-out", {".npy", ".png"}, ".npy or .png");
        ids_ = {f.ids, std::make_unique<OutputFile>(f.ids)};
        idValues_.reserve(pixels * 2);
    }
}

void BufferFiles::add(const Frame& band) {
    if (depth_.file)
        depthValues_.insert(depthValues_.end(), band.eyeDepth.begin(), band.eyeDepth.end());
    if (normals_.file)
        normalValues_.insert(normalValues_.end(), band.normals.begin(), band.normals.end());
    if (ids_.file)
        for (std::size_t i = 0; i < band.instanceId.size(); ++i)
            idValues_.push_back(band.instanceId[i]), idValues_.push_back(band.triangleId[i]);
}

void BufferFiles::commit() {
    const std::size_t h = std::size_t(height_), w = std::size_t(width_);
    auto write = [](Output& output, const std::vector<std::uint8_t>& bytes) {
        output.file->write(bytes.data(), bytes.size());
        output.file->commit();
    };
    if (depth_.file) {
        const std::array<std::size_t, 2> shape = {h, w};
        const std::string channels[] = {"Z"};
        write(depth_, extensionOf(depth_.path) == ".exr"
                          ? encodeExr(depthValues_.data(), width_, height_, channels)
                          : encodeNpy(depthValues_.data(), shape));
    }
    if (normals_.file) {
        const std::array<std::size_t, 3> shape = {h, w, 3};
        const std::string channels[] = {"R", "G", "B"};
        write(normals_, extensionOf(normals_.path) == ".exr"
                            ? encodeExr(normalValues_.data(), width_, height_, channels)
                            : encodeNpy(normalValues_.data(), shape));
    }
    if (ids_.file) {
        if (extensionOf(ids_.path) == ".png") {
            std::vector<std::uint16_t> mask(h * w);
            for (std::size_t i = 0; i < mask.size(); ++i) {
                const std::int32_t instance = idValues_[2 * i];
                if (instance >= 0xffff)
                    throw Error(ids_.path, "instance " + std::to_string(instance) +
                                               " does not fit a 16-bit PNG (write .npy)");
                mask[i] = std::uint16_t(instance + 1);
            }
            write(ids_, encodePng16(mask.data(), width_, height_));
        } else {
            const std::array<std::size_t, 3> shape = {h, w, 2};
            write(ids_, encodeNpy(idValues_.data(), shape));
        }
    }
}

}  // namespace facet::cli
