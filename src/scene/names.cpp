#include <facet/names.hpp>

namespace facet {

template <>
std::span<const NamedValue<RenderMode>> namedValues() {
    static constexpr NamedValue<RenderMode> kValues[] = {
        {RenderMode::wireframe, "wireframe"}, {RenderMode::hiddenLine, "hidden-line"},
        {RenderMode::outline, "outline"},     {RenderMode::flat, "flat"},
        {RenderMode::gouraud, "gouraud"},     {RenderMode::phong, "phong"}};
    return kValues;
}

template <>
std::span<const NamedValue<Shading>> namedValues() {
    static constexpr NamedValue<Shading> kValues[] = {{Shading::none, "none"},
                                                      {Shading::flat, "flat"},
                                                      {Shading::gouraud, "gouraud"},
                                                      {Shading::phong, "phong"}};
    return kValues;
}

template <>
std::span<const NamedValue<TextureFilter>> namedValues() {
    static constexpr NamedValue<TextureFilter> kValues[] = {
        {TextureFilter::nearest, "nearest"},
        {TextureFilter::linear, "linear"},
        {TextureFilter::trilinear, "trilinear"}};
    return kValues;
}

template <>
std::span<const NamedValue<FlatLighting>> namedValues() {
    static constexpr NamedValue<FlatLighting> kValues[] = {
        {FlatLighting::provokingVertex, "vertex"}, {FlatLighting::centroid, "centroid"}};
    return kValues;
}

template <>
std::span<const NamedValue<EdgeSet>> namedValues() {
    static constexpr NamedValue<EdgeSet> kValues[] = {
        {EdgeSet::all, "all"}, {EdgeSet::feature, "feature"}, {EdgeSet::none, "none"}};
    return kValues;
}

template <>
std::span<const NamedValue<HiddenStyle>> namedValues() {
    static constexpr NamedValue<HiddenStyle> kValues[] = {
        {HiddenStyle::off, "off"}, {HiddenStyle::dashed, "dashed"}, {HiddenStyle::faint, "faint"}};
    return kValues;
}

template <>
std::span<const NamedValue<ShadowMethod>> namedValues() {
    static constexpr NamedValue<ShadowMethod> kValues[] = {
        {ShadowMethod::off, "off"}, {ShadowMethod::map, "map"}, {ShadowMethod::exact, "exact"}};
    return kValues;
}

template <>
std::span<const NamedValue<SpecularModel>> namedValues() {
    static constexpr NamedValue<SpecularModel> kValues[] = {{SpecularModel::blinn, "blinn"},
                                                            {SpecularModel::phong, "phong"}};
    return kValues;
}

template <>
std::span<const NamedValue<Projection>> namedValues() {
    static constexpr NamedValue<Projection> kValues[] = {
        {Projection::perspective, "perspective"}, {Projection::orthographic, "orthographic"}};
    return kValues;
}

template <>
std::span<const NamedValue<AlphaChannel>> namedValues() {
    static constexpr NamedValue<AlphaChannel> kValues[] = {
        {AlphaChannel::compositing, "compositing"}, {AlphaChannel::gl, "gl"}};
    return kValues;
}

}  // namespace facet
