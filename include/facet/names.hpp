// The names of facet's choices, both ways: what the command line, a job file or Python writes
// ("hidden-line", "gouraud", "dashed") and the value it means. One table per kind of choice,
// so no front end spells a name of its own.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <facet/camera.hpp>
#include <facet/light.hpp>
#include <facet/render.hpp>

namespace facet {

template <class Enum>
struct NamedValue {
    Enum value;
    std::string_view name;
};

// Every value of the kind with its name, in the order the documentation lists them. Defined
// for RenderMode, Shading, FlatLighting, EdgeSet, HiddenStyle, ShadowMethod, AlphaChannel,
// SpecularModel, Projection and TextureFilter.
template <class Enum>
std::span<const NamedValue<Enum>> namedValues();

template <class Enum>
std::optional<Enum> parseName(std::string_view name) {
    for (const NamedValue<Enum>& v : namedValues<Enum>())
        if (v.name == name) return v.value;
    return std::nullopt;
}

template <class Enum>
std::string_view nameOf(Enum value) {
    for (const NamedValue<Enum>& v : namedValues<Enum>())
        if (v.value == value) return v.name;
    return {};
}

// "a, b or c": the names of a kind, for messages and help texts.
template <class Enum>
std::string nameList() {
    std::string list;
    const auto values = namedValues<Enum>();
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) list += i + 1 == values.size() ? " or " : ", ";
        list += values[i].name;
    }
    return list;
}

}  // namespace facet
