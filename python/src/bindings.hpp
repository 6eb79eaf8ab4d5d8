// What the binding's files share: Python values as facet's, and the scene as Python holds it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include <facet/facet.hpp>

namespace facet::python {

namespace py = pybind11;

// A scene as Python builds it: the lights a list the user may append to, the camera a
// facet.Camera the user may change in place, and a framing asked for by scene.frame(), made
// for each render's aspect.
struct PyScene {
    std::vector<Instance> instances;
    py::list lights;
    py::object camera;
    LightModel lightModel;
    std::optional<ViewRequest> framing;
};

// The facet::Scene a render draws, framed for `aspect` if scene.frame() asked for it (and the
// Python camera then says where it looked from).
Scene sceneOf(PyScene& scene, float aspect);

// Values from Python: `count` finite numbers; a color of 3 or 4 components (alpha 1), each in
// [0, 1]; a material, by library name or facet.Material. `field` names it in errors.
std::vector<float> numbersOf(const py::handle& value, std::size_t minCount, std::size_t maxCount,
                             const std::string& field);
glm::vec3 vec3Of(const py::handle& value, const std::string& field);
glm::vec4 colorOf(const py::handle& value, const std::string& field);
Material materialOf(const py::handle& value, const std::string& field);

py::tuple tupleOf(const glm::vec3& v);
py::tuple tupleOf(const glm::vec4& v);

void bindMesh(py::module_& m);
void bindScene(py::module_& m);
void bindRender(py::module_& m);
void bindJobs(py::module_& m);

}  // namespace facet::python
