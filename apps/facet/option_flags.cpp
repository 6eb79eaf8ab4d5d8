#include "option_flags.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include <facet/error.hpp>

namespace facet::cli {
namespace {

// The flags that describe the --light before them.
const char* const kPerLight[] = {"--light-ambient", "--light-diffuse", "--light-specular",
                                 "--attenuation", "--spot"};

bool isPerLight(const std::string& flag) {
    return std::find(std::begin(kPerLight), std::end(kPerLight), flag) != std::end(kPerLight);
}

// Whether `flag` is one of the flags `texts` give ("--size=640x480" gives --size).
bool among(const std::vector<std::string>& texts, const std::string& flag) {
    return std::any_of(texts.begin(), texts.end(), [&](const std::string& t) {
        return t == flag || t.rfind(flag + "=", 0) == 0;
    });
}

// How the front end writes true and false: Python's words, or JSON's.
std::string booleans(NameStyle style) {
    return style == NameStyle::underscores ? "True or False" : "true or false";
}

std::string shortText(const nlohmann::json& value) {
    std::string text = value.dump();
    return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

// A value as the flag's text: strings as they are, numbers as the shortest text that reads
// back as the same double, an array of numbers comma-separated.
std::string textOf(const nlohmann::json& value, const std::string& name, NameStyle style) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) throw Error(name, "takes a value, not " + booleans(style));
    if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
    if (value.is_number_float()) {
        if (!std::isfinite(value.get<double>()))
            throw Error(name, shortText(value) + " is not a finite number");
        return value.dump();  // (nlohmann writes the shortest text that reads back as it)
    }
    if (value.is_array()) {
        std::string joined;
        for (const nlohmann::json& item : value) {
            if (!item.is_number()) throw Error(name, "takes numbers here, not " + shortText(value));
            joined += (joined.empty() ? "" : ",") + textOf(item, name, style);
        }
        return joined;
    }
    throw Error(name, "does not take " + shortText(value));
}

// The values of a flag that may be given several times: an array of values (each a number,
// string or array of numbers; null: left out), or one value.
std::vector<std::string> textsOf(const nlohmann::json& value, const std::string& name,
                                 NameStyle style) {
    const bool listOfValues =
        value.is_array() && std::any_of(value.begin(), value.end(), [](const nlohmann::json& v) {
            return v.is_array() || v.is_string() || v.is_null();
        });
    if (!listOfValues) return {textOf(value, name, style)};
    std::vector<std::string> texts;
    for (const nlohmann::json& item : value)
        texts.push_back(item.is_null() ? "" : textOf(item, name, style));
    return texts;
}

// The names a front end may give: the flags' long names, but for those it leaves out.
std::string nameList(const CLI::App& app, const OptionNames& names) {
    std::vector<std::string> list;
    for (const CLI::Option* option : app.get_options()) {
        std::string flag = option->get_name(false, true);  // "--line-width", "-o,--output"
        const std::size_t dashes = flag.find("--");
        if (dashes == std::string::npos) continue;
        flag = flag.substr(dashes);
        flag = flag.substr(0, flag.find(','));
        if (flag == "--help" || among(names.left, flag)) continue;
        list.push_back(nameOfFlag(flag, names.style));
    }
    std::sort(list.begin(), list.end());
    std::string text;
    for (const std::string& n : list) text += (text.empty() ? "" : ", ") + n;
    return text;
}

}  // namespace

std::string nameOfFlag(const std::string& flag, NameStyle style) {
    std::string name = flag.substr(flag.find_first_not_of('-'));
    if (style == NameStyle::underscores) std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

std::string inFrontEndTerms(const std::string& message, NameStyle style) {
    static const std::regex flag("--([a-z][a-z0-9-]*)");
    std::string out;
    auto last = message.cbegin();
    for (std::sregex_iterator it(message.begin(), message.end(), flag), end; it != end; ++it) {
        out.append(last, message.cbegin() + it->position());
        out += nameOfFlag(it->str(), style);
        last = message.cbegin() + it->position() + it->length();
    }
    out.append(last, message.cend());
    return out;
}

std::vector<std::string> flagsOfOptions(const nlohmann::json& options, const CLI::App& app,
                                        const OptionNames& names) {
    if (!options.is_object())
        throw Error("",
                    "the options must be an object of names and values, not " + shortText(options));
    std::vector<std::string> flags;
    std::map<std::string, std::vector<std::string>> perLight;
    std::vector<std::string> lights;
    for (const auto& [key, value] : options.items()) {
        std::string flag = "--" + key;
        std::replace(flag.begin(), flag.end(), '_', '-');
        // A Python keyword has no dashes; a job's key may be either ("line-width", "line_width").
        const bool spelled = names.style == NameStyle::dashes || key.find('-') == std::string::npos;
        const CLI::Option* option = app.get_option_no_throw(flag);
        if (!option || !spelled || among(names.left, flag) || key.empty())
            throw Error(key, "is not " + names.what + " (it takes " + nameList(app, names) + ")");
        const std::string name = nameOfFlag(flag, names.style);
        if (value.is_null()) continue;  // as if not given
        if (isPerLight(flag)) {
            perLight[flag] = textsOf(value, name, names.style);
            continue;
        }
        if (flag == "--light") {
            lights = textsOf(value, name, names.style);
            continue;
        }
        if (option->get_items_expected_max() == 0 || option->get_items_expected_min() == 0) {
            // A flag (cull: true), or one whose value may be left out (shadows: true, "map").
            if (value.is_boolean()) {
                if (value.get<bool>()) flags.push_back(flag);
                continue;
            }
            if (option->get_items_expected_max() == 0)
                throw Error(name, "is " + booleans(names.style) + ", not " + shortText(value));
        }
        if (option->get_items_expected_max() >= CLI::detail::expected_max_vector_size) {
            for (const std::string& text : textsOf(value, name, names.style))
                flags.push_back(flag + "=" + text);
            continue;
        }
        flags.push_back(flag + "=" + textOf(value, name, names.style));
    }
    // Each light followed by what describes it, as the command line takes them.
    for (const auto& [flag, texts] : perLight)
        if (lights.empty() || texts.size() > lights.size())
            throw Error(nameOfFlag(flag, names.style),
                        "has " + std::to_string(texts.size()) + " entries for " +
                            std::to_string(lights.size()) + " lights (one entry per light of " +
                            nameOfFlag("--light", names.style) + ", null to leave one alone)");
    for (std::size_t i = 0; i < lights.size(); ++i) {
        flags.push_back("--light=" + lights[i]);
        for (const auto& [flag, texts] : perLight)
            if (i < texts.size() && !texts[i].empty()) flags.push_back(flag + "=" + texts[i]);
    }
    return flags;
}

}  // namespace facet::cli
