// A render job given as a JSON object, keys the long names of `facet render`'s options
// ({"model": "bunny.ply", "output": "bunny.png", "mode": "phong", "line-width": 2,
// "turntable": 36}): what one line of `facet batch`'s JSON Lines holds, and what Python's
// facet.run_job (and Dask's map) hands over.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "option_flags.hpp"
#include "render_job.hpp"

namespace facet::cli {

struct JobReport {
    std::string output;  // the job's "output" ("" when it has none)
    bool ok = false;
    bool skipped = false;  // --resume: its outputs were there
    std::string error;     // why it failed
    int images = 0;
    double seconds = 0.0;
};

struct JsonJobOptions {
    NameStyle style = NameStyle::dashes;  // how its keys are spelled
    bool resume = false;                  // skip a job whose outputs all exist
    int threads = 0;                      // render threads when the job gives none (0: all)
};

// Runs one job. Never throws for the job's own faults (a missing file, a bad option, a bad
// mesh): they are the report's error, in the job's terms ("line-width: ..."). A renderer and
// mesh cache in `resources` are shared with the caller's other jobs.
JobReport runJsonJob(const nlohmann::json& job, const JobResources& resources,
                     const JsonJobOptions& options);

}  // namespace facet::cli
