// facet.run_job: one job as `facet batch` runs a line of its file, for Python and for Dask's
// workers (facet.distributed), with one mesh cache and renderer kept by the process.
#include <mutex>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "json_job.hpp"
#include "keywords.hpp"

namespace facet::python {
namespace {

// What a process's jobs share: a worker process renders its jobs one after another with them.
struct ProcessJobs {
    std::mutex busy;
    cli::MeshCache meshes;
    Renderer renderer;
};

ProcessJobs& processJobs() {
    static ProcessJobs* jobs = new ProcessJobs;  // never destroyed: its threads outlive main
    return *jobs;
}

}  // namespace

void bindJobs(py::module_& m) {
    m.def(
        "run_job",
        [](const py::dict& job, bool resume) {
            nlohmann::json options = nlohmann::json::object();
            for (const auto& [key, value] : job) {
                const std::string name = py::str(key).cast<std::string>();
                options[name] = jsonOf(value, name);
            }
            std::vector<std::string> warnings;
            cli::JobReport report;
            {
                py::gil_scoped_release unlocked;
                ProcessJobs& shared = processJobs();
                std::lock_guard<std::mutex> lock(shared.busy);
                cli::JobResources resources;
                resources.renderer = &shared.renderer;
                resources.meshes = &shared.meshes;
                resources.createFolders = true;
                resources.warn = [&](const std::string& w) { warnings.push_back(w); };
                cli::JsonJobOptions how;
                how.resume = resume;
                report = cli::runJsonJob(options, resources, how);
            }
            py::dict result;
            result["output"] = report.output;
            result["ok"] = report.ok;
            result["error"] =
                report.ok ? py::object(py::none()) : py::object(py::str(report.error));
            result["seconds"] = report.seconds;
            result["images"] = report.images;
            result["skipped"] = report.skipped;
            result["warnings"] = warnings;
            return result;
        },
        py::arg("job"), py::arg("resume") = false, R"doc(
Runs one job as `facet batch` runs a line of its file: job is a dict of `facet render`'s
options by their long names ("model", "output", "mode", "size", "line-width" or
"line_width", "turntable", "views", ...; values numbers, strings, lists, True for a flag).
Returns {"output", "ok", "error", "seconds", "images", "skipped", "warnings"}; a job's own
faults (a missing file, a bad option, a bad mesh) are its "error", never an exception. The
process keeps the meshes it read (the last few files) and one renderer for its next jobs;
resume skips a job whose outputs are all there.
)doc");
}

}  // namespace facet::python
