// The images a model's materials name, found and decoded for the loaders, each once.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <facet/io.hpp>
#include <facet/texture.hpp>

namespace facet::io {

// Texture files by the name their model gives them, loaded once each: a file that is missing or
// unreadable is a warning in the report that names it (the surfaces that use it are drawn
// untextured), never an error of the model.
class ModelTextures {
  public:
    ModelTextures(const std::string& modelPath, LoadReport& report)
        : modelPath_(modelPath), report_(report) {}

    // The image `name` names beside the model (a relative path, \ read as /), or null.
    std::shared_ptr<const Texture> beside(const std::string& name);
    // An image decoded from bytes the model holds, or null; `name` names it in warnings.
    std::shared_ptr<const Texture> embedded(const std::string& name,
                                            std::span<const std::uint8_t> bytes);
    // An image the model holds as width × height RGBA8 texels, top row first, or null.
    std::shared_ptr<const Texture> texels(const std::string& name, int width, int height,
                                          std::span<const std::uint8_t> rgba);

  private:
    std::shared_ptr<const Texture> warned(const Error& error);

    std::string modelPath_;
    LoadReport& report_;
    std::map<std::string, std::shared_ptr<const Texture>> loaded_;  // null: could not be
};

}  // namespace facet::io
