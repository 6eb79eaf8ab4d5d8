#include "json_job.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "errors.hpp"

namespace facet::cli {

JobReport runJsonJob(const nlohmann::json& job, const JobResources& resources,
                     const JsonJobOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    JobReport report;
    auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    try {
        if (!job.is_object())
            throw Error("", "a job is a JSON object of options, not " + job.dump().substr(0, 60));
        if (job.contains("output") && job["output"].is_string())
            report.output = job["output"].get<std::string>();
        CLI::App app("job");
        app.set_help_flag();
        RenderJob flags;
        addRenderJobFlags(app, flags);
        nlohmann::json named = job;
        std::vector<std::string> args;
        if (named.contains("model")) {
            if (!named["model"].is_string()) throw Error("model", "must be a file name");
            args.push_back(named["model"].get<std::string>());
            named.erase("model");
        }
        OptionNames names;
        names.style = options.style;
        names.what = "an option of a job";
        names.left = {"--repeat", "--stats", "--help"};
        for (std::string& flag : flagsOfOptions(named, app, names)) args.push_back(std::move(flag));
        try {
            std::reverse(args.begin(), args.end());  // CLI11 takes a vector last argument first
            app.parse(args);
        } catch (const CLI::ParseError& e) {
            throw Error("", e.what());
        }
        if (!app.count("--threads") && options.threads > 0)
            flags.render.image.threads = options.threads;
        if (options.resume) {
            const std::vector<std::string> outputs = jobOutputs(flags);
            if (std::all_of(outputs.begin(), outputs.end(),
                            [](const std::string& f) { return std::filesystem::exists(f); })) {
                report.ok = report.skipped = true;
                report.seconds = seconds();
                return report;
            }
        }
        report.images = runRenderJob(app, flags, resources).images;
        report.ok = true;
    } catch (const UsageError& e) {
        report.error = inFrontEndTerms(e.what(), options.style);
    } catch (const Error& e) {
        report.error = inFrontEndTerms(describe(e), options.style);
    } catch (const std::bad_alloc&) {
        report.error = "out of memory";
    } catch (const std::exception& e) {
        report.error = e.what();
    }
    report.seconds = seconds();
    return report;
}

}  // namespace facet::cli
