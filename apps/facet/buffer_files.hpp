// --depth-out, --normals-out, --ids-out: the surface buffers (Frame::eyeDepth, normals,
// instanceId and triangleId) written next to the image, gathered band by band and written
// whole, each file in place or not at all.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facet/io.hpp>
#include <facet/render.hpp>

namespace facet::cli {

struct BufferOutputs {
    std::string depth, normals, ids;  // empty: not written
    SurfaceBuffers asked() const;
};

void addBufferOutputFlags(CLI::App& app, BufferOutputs& flags);

class BufferFiles {
  public:
    // Opens each output asked for (refusing a name it cannot write, or an extension it does
    // not take, before anything is drawn).
    BufferFiles(const BufferOutputs& flags, const RenderOptions& options);
    // The next band, rows top to bottom.
    void add(const Frame& band);
    // After the last band: encodes each buffer and puts its file in place.
    void commit();

  private:
    struct Output {
        std::string path;
        std::unique_ptr<OutputFile> file;
    };
    Output depth_, normals_, ids_;
    int width_, height_;
    std::vector<float> depthValues_, normalValues_;
    std::vector<std::int32_t> idValues_;  // instance and triangle, a pixel
};

}  // namespace facet::cli
