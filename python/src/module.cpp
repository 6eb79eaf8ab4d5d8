// The facet Python module: meshes, scenes and renders, numpy in and out.
#include <facet/facet.hpp>

#include "bindings.hpp"

PYBIND11_MODULE(_facet, m) {
    m.doc() = "facet: a fast CPU renderer for triangle meshes (no GPU, no display)";
    m.attr("__version__") = facet::kVersion;
    // The library's one exception for bad input, as facet.Error (a ValueError): its message
    // names the file, field or keyword at fault and the problem.
    auto error = pybind11::register_exception<facet::Error>(m, "Error", PyExc_ValueError);
    error.attr("__module__") = "facet";
    error.attr("__doc__") =
        "Bad input: a file, an array, a value or a keyword, named in the message with the problem";
    facet::python::bindMesh(m);
    facet::python::bindScene(m);
    facet::python::bindRender(m);
    facet::python::bindJobs(m);
}
