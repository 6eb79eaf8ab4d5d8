#include "errors.hpp"

#include <string_view>

namespace facet::cli {
namespace {

struct FieldFlag {
    std::string_view field, flag;
};

// The option fields the library may name in an error, and the flags that set them.
constexpr FieldFlag kFieldFlags[] = {
    {"image size", "--size"},
    {"lines.width", "--line-width"},
    {"lines.color", "--line-color"},
    {"lines.creaseAngleDeg", "--crease-angle"},
    {"lines.intersections", "--intersections"},
    {"PNG compression level", "--png-level"},
    {"camera.up", "--up"},
    {"camera.eye", "--eye"},
    {"camera.elevation", "--elevation"},
    {"camera.target", "--target"},
    {"camera.fovY", "--fov"},
    {"camera.near", "--near"},
    {"camera.far", "--far"},
    {"light.position", "--light"},
    {"light.ambient", "--light-ambient"},
    {"light.diffuse", "--light-diffuse"},
    {"light.specular", "--light-specular"},
    {"light.attenuation", "--attenuation"},
    {"light.spot", "--spot"},
};

}  // namespace

std::string describe(const Error& error) {
    for (const FieldFlag& f : kFieldFlags)
        if (error.subject() == f.field) return std::string(f.flag) + ": " + error.problem();
    return error.what();
}

}  // namespace facet::cli
