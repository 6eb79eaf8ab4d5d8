// Python keywords as `facet render`'s flags: line_width=2 is --line-width=2, cull=True is
// --cull, light=[(1, 2, 3, 0), (0, 0, 1, 0)] is two --light flags (by cli::flagsOfOptions, as
// a job's options), parsed by the same definition the command line uses
// (apps/facet/render_flags.hpp), so that facet.render and facet render take the same options
// with the same defaults and draw the same bytes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "render_flags.hpp"

namespace facet::python {

// A render's flags parsed from keywords: the app that knows which were given, and their values.
struct ParsedKeywords {
    std::unique_ptr<CLI::App> app;
    std::unique_ptr<cli::RenderFlags> flags;
};

// `fixed` are the options the caller sets from its own arguments ({"size": "640x480"}, named as
// flags), made flags by the same rules as `keywords`, the user's, each an option of `groups`
// but for the fixed ones and `refused` (others are a facet::Error naming the keyword and what
// the function takes). Errors of the flags' values are facet::Error too, in the keywords' names.
ParsedKeywords parseKeywords(const nlohmann::json& fixed, const pybind11::kwargs& keywords,
                             cli::FlagGroups groups, const std::vector<std::string>& refused,
                             const char* function);

// A Python value as JSON (numpy's as Python's, a path as its text), as cli::flagsOfOptions
// takes option values; `keyword` names it in errors.
nlohmann::json jsonOf(const pybind11::handle& value, const std::string& keyword);

// A message of the flags in keyword terms: "--line-width: ..." becomes "line_width: ...".
std::string inKeywordTerms(const std::string& message);

// Runs `body`, turning the flags' usage errors into facet::Error in keyword terms.
template <class Body>
auto inKeywords(Body&& body) {
    try {
        return body();
    } catch (const cli::UsageError& e) {
        throw Error("", inKeywordTerms(e.what()));
    }
}

}  // namespace facet::python
