// facet batch JOBS.jsonl: a job a line, run K at a time with meshes read once per file and
// renderers kept, each failure reported with its line and none stopping the others;
// --shard I/N for any scheduler, --resume for a batch run again.
#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "commands.hpp"
#include "json_job.hpp"
#include "progress.hpp"
#include "scene_flags.hpp"

namespace facet::cli {
namespace {

struct BatchFlags {
    std::string jobs;
    int parallel = 1;
    bool resume = false;
    std::string shard;
    std::string progress = "auto";
    bool quiet = false;
};

struct Line {
    int number;  // from 1
    std::string text;
};

// "I/N" with 0 <= I < N.
std::pair<int, int> parseShard(const std::string& text) {
    int index = -1, count = 0;
    char slash = 0, extra = 0;
    std::stringstream in(text);
    if (!(in >> index >> slash >> count) || slash != '/' || (in >> extra) || count < 1 ||
        index < 0 || index >= count)
        throw UsageError("--shard", "expects I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
    return {index, count};
}

int runBatch(const BatchFlags& f) {
    std::ifstream in(f.jobs);
    if (!in) throw Error(f.jobs, "cannot be read (no such file, or not allowed)");
    auto [shardIndex, shardCount] = f.shard.empty() ? std::pair{0, 1} : parseShard(f.shard);
    // A job a line; blank lines are none. Line k (from 0) belongs to shard k mod N.
    std::vector<Line> lines;
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
        if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
        if ((number - 1) % shardCount == shardIndex) lines.push_back({number, text});
    }
    if (in.bad()) throw Error(f.jobs, "could not be read to the end");

    const ProgressStyle style = f.quiet                      ? ProgressStyle::quiet
                                : f.progress == "plain"      ? ProgressStyle::plain
                                : f.progress == "bar"        ? ProgressStyle::bar
                                : f.progress == "none"       ? ProgressStyle::quiet
                                : isatty(STDERR_FILENO) != 0 ? ProgressStyle::bar
                                                             : ProgressStyle::plain;
    Progress progress(style, int(lines.size()));
    MeshCache meshes;
    const int workers = std::max(1, std::min<int>(f.parallel, int(lines.size())));
    std::atomic<std::size_t> next{0};
    std::atomic<int> failed{0};
    auto work = [&] {
        Renderer renderer;
        for (std::size_t i; (i = next++) < lines.size();) {
            const Line& line = lines[i];
            const std::string where = f.jobs + ":" + std::to_string(line.number);
            JobResources resources;
            resources.renderer = &renderer;
            resources.meshes = &meshes;
            resources.createFolders = true;
            if (!f.quiet)
                resources.warn = [&](const std::string& w) {
                    progress.say("facet: warning: " + where + ": " + w);
                };
            JsonJobOptions options;
            options.resume = f.resume;
            // The cores shared among the jobs running at once, unless a job says.
            options.threads = std::max(1, renderThreads(0) / workers);
            JobReport report;
            nlohmann::json job;
            try {
                job = nlohmann::json::parse(line.text);
                report = runJsonJob(job, resources, options);
            } catch (const nlohmann::json::parse_error& e) {
                const std::string why = e.what();
                report.error = "not a JSON object: " + why.substr(why.find(':') + 2);
            }
            failed += !report.ok;
            progress.done(line.number, report.ok, report.skipped,
                          report.ok ? report.output : report.error, report.images, report.seconds);
        }
    };
    std::vector<std::thread> threads;
    for (int k = 1; k < workers; ++k) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    progress.finish();
    if (failed > 0) {
        if (!f.quiet || style == ProgressStyle::quiet)
            std::fprintf(stderr, "facet: %d of %zu jobs failed\n", failed.load(), lines.size());
        return 1;
    }
    return 0;
}

}  // namespace

Run addBatchCommand(CLI::App& app) {
    auto flags = std::make_shared<BatchFlags>();
    CLI::App* command = app.add_subcommand(
        "batch",
        "Render the jobs of a JSON Lines file (an object a line, keys as render's options)");
    command
        ->add_option("jobs", flags->jobs,
                     "The jobs: one JSON object a line, {\"model\": ..., \"output\": ..., and "
                     "any option of facet render by its long name}")
        ->required();
    command->add_option("-j,--jobs", flags->parallel, "Run K jobs at a time (default 1)")
        ->check(CLI::Range(1, 256));
    command->add_flag("--resume", flags->resume,
                      "Skip the jobs whose outputs are all there already");
    command->add_option("--shard", flags->shard,
                        "Only the jobs of lines I, I+N, I+2N, ... (from 0): shard I of N, for "
                        "a Slurm array job or GNU parallel");
    command
        ->add_option("--progress", flags->progress,
                     "bar (redrawn in place), plain (a line a job) or none; default: a bar "
                     "on a terminal, else plain")
        ->check(CLI::IsMember({"auto", "bar", "plain", "none"}));
    command->add_flag("-q,--quiet", flags->quiet, "Say nothing but failures");
    return [flags] { return runBatch(*flags); };
}

}  // namespace facet::cli
