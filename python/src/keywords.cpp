#include "keywords.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <regex>

#include <facet/error.hpp>

namespace py = pybind11;

namespace facet::python {
namespace {

// The flags that describe the --light before them: given as a list with one entry per light.
const char* const kPerLight[] = {"light_ambient", "light_diffuse", "light_specular", "attenuation",
                                 "spot"};

std::string flagOf(const std::string& keyword) {
    std::string flag = "--" + keyword;
    std::replace(flag.begin(), flag.end(), '_', '-');
    return flag;
}

bool isSequence(const py::handle& value) {
    return !py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) &&
           py::isinstance<py::sequence>(value);
}

// A value as the flag's text: numbers as Python writes them (the shortest text that reads back
// as the same double), sequences of numbers joined by commas ("1,2,3"), numpy's values as
// Python's.
std::string textOf(const py::handle& value, const std::string& keyword) {
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    if (py::isinstance<py::bool_>(value)) throw Error(keyword, "takes a value, not True or False");
    if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
    if (py::isinstance<py::float_>(value)) {
        if (!std::isfinite(value.cast<double>()))
            throw Error(keyword, py::repr(value).cast<std::string>() + " is not a finite number");
        return py::repr(value).cast<std::string>();
    }
    if (py::hasattr(value, "tolist")) return textOf(value.attr("tolist")(), keyword);
    if (isSequence(value)) {
        std::string joined;
        for (const py::handle& item : py::reinterpret_borrow<py::sequence>(value)) {
            if (isSequence(item))
                throw Error(keyword, "takes one value here, not a list of them: " +
                                         py::repr(value).cast<std::string>());
            joined += (joined.empty() ? "" : ",") + textOf(item, keyword);
        }
        return joined;
    }
    throw Error(keyword, "does not take " + py::repr(value).cast<std::string>() + " (of type " +
                             py::str(value.get_type().attr("__name__")).cast<std::string>() + ")");
}

// The values of a flag that may be given several times: a list of values (each a number,
// string or list of numbers), or one value.
std::vector<std::string> repeatedTextsOf(const py::handle& value, const std::string& keyword) {
    py::object v = py::reinterpret_borrow<py::object>(value);
    if (py::hasattr(v, "tolist")) v = v.attr("tolist")();  // numpy: as Python lists and numbers
    if (!isSequence(v)) return {textOf(v, keyword)};
    const py::sequence items = py::reinterpret_borrow<py::sequence>(v);
    const bool listOfValues = std::any_of(items.begin(), items.end(), [](const py::handle& item) {
        return isSequence(item) || py::isinstance<py::str>(item) || py::hasattr(item, "tolist");
    });
    if (!listOfValues) return {textOf(v, keyword)};  // one value, a list of numbers
    std::vector<std::string> texts;
    for (const py::handle& item : items)
        texts.push_back(item.is_none() ? "" : textOf(item, keyword));
    return texts;
}

// Whether `flag` is one of the flags `texts` give ("--size=640x480" gives --size).
bool among(const std::vector<std::string>& texts, const std::string& flag) {
    return std::any_of(texts.begin(), texts.end(), [&](const std::string& t) {
        return t == flag || t.rfind(flag + "=", 0) == 0;
    });
}

// The keywords a function takes: its flags' long names, but for those it sets or refuses.
std::string keywordList(const CLI::App& app, const std::vector<std::string>& excluded) {
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options()) {
        std::string flag = option->get_name(false, true);  // "--line-width", "-o,--output"
        const std::size_t dashes = flag.find("--");
        if (dashes == std::string::npos) continue;
        flag = flag.substr(dashes);
        flag = flag.substr(0, flag.find(','));
        if (flag == "--help" || among(excluded, flag)) continue;
        std::string name = flag.substr(2);
        std::replace(name.begin(), name.end(), '-', '_');
        names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return list;
}

}  // namespace

std::string inKeywordTerms(const std::string& message) {
    static const std::regex flag("--([a-z][a-z0-9-]*)");
    std::string out;
    auto last = message.cbegin();
    for (std::sregex_iterator it(message.begin(), message.end(), flag), end; it != end; ++it) {
        out.append(last, message.cbegin() + it->position());
        std::string keyword = (*it)[1].str();
        std::replace(keyword.begin(), keyword.end(), '-', '_');
        out += keyword;
        last = message.cbegin() + it->position() + it->length();
    }
    out.append(last, message.cend());
    return out;
}

ParsedKeywords parseKeywords(const std::vector<std::string>& fixed, const py::kwargs& keywords,
                             cli::FlagGroups groups, const std::vector<std::string>& refused,
                             const char* function) {
    ParsedKeywords parsed{std::make_unique<CLI::App>(function),
                          std::make_unique<cli::RenderFlags>()};
    CLI::App& app = *parsed.app;
    app.set_help_flag();
    cli::addRenderFlags(app, *parsed.flags, groups);

    std::vector<std::string> args = fixed;
    std::map<std::string, std::vector<std::string>> perLight;
    std::vector<std::string> lights;
    for (const auto& [key, value] : keywords) {
        const std::string keyword = key.cast<std::string>();
        const std::string flag = flagOf(keyword);
        const CLI::Option* option = app.get_option_no_throw(flag);
        std::vector<std::string> excluded = fixed;
        excluded.insert(excluded.end(), refused.begin(), refused.end());
        if (!option || among(excluded, flag) || keyword.find('-') != std::string::npos)
            throw Error(keyword, std::string("is not a keyword of ") + function + " (it takes " +
                                     keywordList(app, excluded) + ")");
        if (value.is_none()) continue;  // as if not given
        if (std::find(std::begin(kPerLight), std::end(kPerLight), keyword) != std::end(kPerLight)) {
            perLight[flag] = repeatedTextsOf(value, keyword);
            continue;
        }
        if (keyword == "light") {
            lights = repeatedTextsOf(value, keyword);
            continue;
        }
        if (option->get_items_expected_max() == 0 || option->get_items_expected_min() == 0) {
            // A flag (cull=True), or one whose value may be left out (shadows=True: "map").
            if (py::isinstance<py::bool_>(value)) {
                if (value.cast<bool>()) args.push_back(flag);
                continue;
            }
            if (option->get_items_expected_max() == 0)
                throw Error(keyword,
                            "is True or False, not " + py::repr(value).cast<std::string>());
        }
        if (option->get_items_expected_max() >= CLI::detail::expected_max_vector_size) {
            for (const std::string& text : repeatedTextsOf(value, keyword))
                args.push_back(flag + "=" + text);
            continue;
        }
        args.push_back(flag + "=" + textOf(value, keyword));
    }
    // Each light followed by what describes it, as the command line takes them.
    for (const auto& [flag, texts] : perLight)
        if (texts.size() > std::max<std::size_t>(lights.size(), 1) || lights.empty())
            throw Error(inKeywordTerms(flag),
                        "has " + std::to_string(texts.size()) + " entries for " +
                            std::to_string(lights.size()) +
                            " lights (one entry per light of light=, None to leave one as it is)");
    for (std::size_t i = 0; i < lights.size(); ++i) {
        args.push_back("--light=" + lights[i]);
        for (const auto& [flag, texts] : perLight)
            if (i < texts.size() && !texts[i].empty()) args.push_back(flag + "=" + texts[i]);
    }

    try {
        std::reverse(args.begin(), args.end());  // CLI11 takes a vector last argument first
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        throw Error("", inKeywordTerms(e.what()));
    }
    return parsed;
}

}  // namespace facet::python
