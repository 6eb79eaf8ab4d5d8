#include "keywords.hpp"

#include <algorithm>
#include <cmath>

#include <facet/error.hpp>

#include "option_flags.hpp"

namespace py = pybind11;

namespace facet::python {

nlohmann::json jsonOf(const py::handle& value, const std::string& keyword) {
    if (value.is_none()) return nullptr;
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
    if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
    if (py::isinstance<py::float_>(value)) {
        const double v = value.cast<double>();
        if (!std::isfinite(v))
            throw Error(keyword, py::repr(value).cast<std::string>() + " is not a finite number");
        return v;
    }
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    if (py::hasattr(value, "__fspath__"))  // a path, as os.fsdecode gives it
        return py::module_::import("os").attr("fsdecode")(value).cast<std::string>();
    if (py::hasattr(value, "tolist")) return jsonOf(value.attr("tolist")(), keyword);  // numpy
    if (!py::isinstance<py::bytes>(value) && py::isinstance<py::sequence>(value)) {
        nlohmann::json array = nlohmann::json::array();
        for (const py::handle& item : value) array.push_back(jsonOf(item, keyword));
        return array;
    }
    throw Error(keyword, "does not take " + py::repr(value).cast<std::string>() + " (of type " +
                             py::str(value.get_type().attr("__name__")).cast<std::string>() + ")");
}

std::string inKeywordTerms(const std::string& message) {
    return cli::inFrontEndTerms(message, cli::NameStyle::underscores);
}

ParsedKeywords parseKeywords(const nlohmann::json& fixed, const py::kwargs& keywords,
                             cli::FlagGroups groups, const std::vector<std::string>& refused,
                             const char* function) {
    ParsedKeywords parsed{std::make_unique<CLI::App>(function),
                          std::make_unique<cli::RenderFlags>()};
    CLI::App& app = *parsed.app;
    app.set_help_flag();
    cli::addRenderFlags(app, *parsed.flags, groups);

    nlohmann::json options = nlohmann::json::object();
    for (const auto& [key, value] : keywords) {
        const std::string keyword = key.cast<std::string>();
        options[keyword] = jsonOf(value, keyword);
    }
    cli::OptionNames own;
    own.what = std::string("an argument of ") + function;
    std::vector<std::string> args = cli::flagsOfOptions(fixed, app, own);
    cli::OptionNames names;
    names.style = cli::NameStyle::underscores;
    names.what = std::string("a keyword of ") + function;
    names.left = refused;
    for (const auto& [name, value] : fixed.items()) names.left.push_back("--" + name);
    for (std::string& flag : cli::flagsOfOptions(options, app, names))
        args.push_back(std::move(flag));
    try {
        std::reverse(args.begin(), args.end());  // CLI11 takes a vector last argument first
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        throw Error("", inKeywordTerms(e.what()));
    }
    return parsed;
}

}  // namespace facet::python
