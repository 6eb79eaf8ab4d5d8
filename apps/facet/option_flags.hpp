// Options given by name, as a JSON object ({"line-width": 2, "cull": true, "light": [[1, 2, 3,
// 0]]}), turned into `facet render`'s flags (--line-width=2 --cull --light=1,2,3,0): the one
// place a front end's named options become flags, for the jobs of `facet batch` and for
// Python's keywords (which it hands over as JSON values), so that each takes the same options
// as the command line by the same rules and draws the same bytes.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace facet::cli {

// How a front end spells an option's name: as the flag's long name ("line-width", a job's
// key, which may also be written with underscores) or with underscores ("line_width", a
// Python keyword).
enum class NameStyle { dashes, underscores };

struct OptionNames {
    NameStyle style = NameStyle::dashes;
    std::string what;               // what a name is, for messages: "a keyword of facet.render"
    std::vector<std::string> left;  // flags the front end sets itself or does not take
};

// The name of a flag ("--line-width") in the front end's style.
std::string nameOfFlag(const std::string& flag, NameStyle style);

// The flags of `options` for the flags `app` defines: true is a flag given (false, null: not
// given); a number or string is the value (numbers written back as the shortest text that reads
// as the same double); an array of numbers is one value, comma-separated; an array of values
// (arrays, strings) is a flag given once for each, for flags given more than once. The flags
// that describe the --light before them (light-ambient, light-diffuse, light-specular,
// attenuation, spot) take an array with one entry per light of "light", null to leave one
// alone, and follow their light. Throws facet::Error naming the option (in the front end's
// style) for one `app` does not define or a value it cannot be.
std::vector<std::string> flagsOfOptions(const nlohmann::json& options, const CLI::App& app,
                                        const OptionNames& names);

// A message of the flags in the front end's terms: "--line-width: ..." becomes "line_width: ...".
std::string inFrontEndTerms(const std::string& message, NameStyle style);

}  // namespace facet::cli
