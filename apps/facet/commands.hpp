// The subcommands of the facet CLI: each registers its flags and returns the function that runs
// it once the command line is parsed.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace facet::cli {

using Run = std::function<int()>;

Run addRenderCommand(CLI::App& app);
Run addBatchCommand(CLI::App& app);
Run addInfoCommand(CLI::App& app);
Run addMaterialsCommand(CLI::App& app);

}  // namespace facet::cli
