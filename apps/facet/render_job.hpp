// One `facet render` job: its flags, and running it with what several jobs share (meshes
// loaded once per file, a renderer kept between jobs). The render command runs one; `facet
// batch` runs a file of them; Python's facet.run_job runs one a call.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "buffer_files.hpp"
#include "render_flags.hpp"
#include "sequence_output.hpp"

namespace facet::cli {

struct RenderJob {
    std::string model, output;
    RenderFlags render;
    BufferOutputs buffers;
    SequenceFlags sequence;
    int repeat = 1;
    std::optional<int> bandRows;
    bool stats = false;
    bool quiet = false;
};

// The flags of `facet render`: MODEL, -o and every option.
void addRenderJobFlags(CLI::App& app, RenderJob& job);

// Meshes read once per file (and --keep-winding) and prepared once per way of preparing them
// (normals or not, the smoothing angle), for any number of jobs and threads: the jobs of one
// model draw one mesh, which the renderers that drew it know again (its edges, its closure, its
// shadow casters), so that a job after the first costs about a frame of a turntable. The
// `capacity` models used last are kept (jobs of one model come together in a batch; a
// dataset's hundred thousand models are not all held).
class MeshCache {
  public:
    explicit MeshCache(std::size_t capacity = 8) : capacity_(capacity) {}
    struct Prepared {
        std::shared_ptr<const Mesh> mesh;
        std::vector<std::string> warnings;  // of reading and preparing it, if this call did
    };
    // The mesh of `path` read as `flags` say and prepared as `preparation` says.
    Prepared get(const std::string& path, const RenderFlags& flags,
                 const MeshPreparation& preparation);

  private:
    // A value made once by the first to ask for it, or the error that made it fail.
    template <class Value>
    struct Once {
        std::once_flag once;
        Value value;
        std::exception_ptr error;
    };
    struct Entry {
        Once<Mesh> loaded;
        std::vector<std::string> loadWarnings;
        std::mutex mutex;  // guards `prepared`
        std::map<MeshPreparation, std::shared_ptr<Once<std::shared_ptr<const Mesh>>>> prepared;
        std::uint64_t lastUse = 0;
    };
    std::size_t capacity_;
    std::uint64_t uses_ = 0;
    std::mutex mutex_;
    std::map<std::pair<std::string, bool>, std::shared_ptr<Entry>> entries_;
};

struct JobResources {
    Renderer* renderer = nullptr;  // null: one of the job's own
    MeshCache* meshes = nullptr;   // null: read the model for this job alone
    // Where warnings go ("facet: warning: " is the caller's); null: standard error.
    std::function<void(const std::string&)> warn;
    // Make the folders the outputs go in (a batch's, a sequence's always).
    bool createFolders = false;
};

// What a job wrote.
struct JobOutcome {
    int images = 0;
};

// Runs the job whose flags `app` parsed: loads (or takes from the cache), prepares, renders
// and writes. Throws facet::Error (UsageError for the flags) for what fails; writes nothing
// then (each file whole or not at all).
JobOutcome runRenderJob(const CLI::App& app, RenderJob& job, const JobResources& resources);

// The files the job writes, for a batch's --resume.
std::vector<std::string> jobOutputs(const RenderJob& job);

}  // namespace facet::cli
