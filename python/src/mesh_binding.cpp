// facet.Mesh and facet.load_mesh: numpy arrays in, checked; numpy arrays out.
#include <cmath>
#include <memory>
#include <string>

#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "keywords.hpp"

namespace facet::python {
namespace {

using Floats = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (N, columns) array of finite numbers from anything numpy takes as one ((N, 3) float32 or
// float64, nested lists), or an error naming the field.
Floats rowsOf(const py::handle& value, py::ssize_t columnsMin, py::ssize_t columnsMax,
              const char* field) {
    const py::array any = py::array::ensure(value);
    if (!any) throw Error(field, "is not an array of numbers");
    if (any.dtype().kind() != 'f' && any.dtype().kind() != 'i' && any.dtype().kind() != 'u')
        throw Error(field, "holds " + py::str(any.dtype()).cast<std::string>() + ", not numbers");
    Floats rows = Floats::ensure(any);
    const std::string columns =
        columnsMin == columnsMax ? std::to_string(columnsMin)
                                 : std::to_string(columnsMin) + " or " + std::to_string(columnsMax);
    if (rows.ndim() != 2 || rows.shape(1) < columnsMin || rows.shape(1) > columnsMax)
        throw Error(field, "must have shape (N, " + columns + "), not " +
                               py::str(py::tuple(any.attr("shape"))).cast<std::string>());
    const double* v = rows.data();
    for (py::ssize_t i = 0; i < rows.size(); ++i)
        if (!std::isfinite(v[i]))
            throw Error(field, "row " + std::to_string(i / rows.shape(1)) + " holds " +
                                   (std::isnan(v[i]) ? "NaN" : "an infinity"));
    return rows;
}

// Arrays the mesh owns, as numpy arrays of their own (a copy: the mesh may be drawn meanwhile).
template <class Vec>
py::array_t<float> arrayOf(const std::vector<Vec>& values) {
    constexpr py::ssize_t n = Vec::length();
    py::array_t<float> out({py::ssize_t(values.size()), n});
    float* dst = out.mutable_data();
    for (std::size_t i = 0; i < values.size(); ++i)
        for (py::ssize_t k = 0; k < n; ++k) dst[i * n + k] = values[i][int(k)];
    return out;
}

std::shared_ptr<Mesh> makeMesh(const py::handle& positionsIn, const py::handle& trianglesIn,
                               const py::handle& normalsIn, const py::handle& colorsIn,
                               const py::handle& uvsIn) {
    auto mesh = std::make_shared<Mesh>();
    const Floats positions = rowsOf(positionsIn, 3, 3, "positions");
    const std::size_t n = std::size_t(positions.shape(0));
    const auto p = positions.unchecked<2>();  // (the shapes are checked)
    mesh->positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh->positions[i] = {p(i, 0), p(i, 1), p(i, 2)};

    const py::array triangles = py::array::ensure(trianglesIn);
    if (!triangles || (triangles.dtype().kind() != 'i' && triangles.dtype().kind() != 'u'))
        throw Error("triangles", "must be an integer array of shape (M, 3)");
    if (triangles.ndim() != 2 || triangles.shape(1) != 3)
        throw Error("triangles",
                    "must have shape (M, 3), not " +
                        py::str(py::tuple(triangles.attr("shape"))).cast<std::string>());
    const auto indices =
        py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(triangles);
    const auto index3 = indices.unchecked<2>();
    mesh->triangles.resize(std::size_t(indices.shape(0)));
    for (std::size_t t = 0; t < mesh->triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::int64_t index = index3(t, k);
            if (index < 0 || std::uint64_t(index) >= n)
                throw Error("triangles", "row " + std::to_string(t) + " names vertex " +
                                             std::to_string(index) + " of a mesh of " +
                                             std::to_string(n) + " vertices");
            mesh->triangles[t][k] = std::uint32_t(index);
        }

    auto perVertex = [&](const py::handle& value, py::ssize_t columnsMin, py::ssize_t columnsMax,
                         const char* field) {
        Floats rows = rowsOf(value, columnsMin, columnsMax, field);
        if (std::size_t(rows.shape(0)) != n)
            throw Error(field, "has " + std::to_string(rows.shape(0)) + " rows for " +
                                   std::to_string(n) + " positions");
        return rows;
    };
    if (!colorsIn.is_none()) {
        const Floats colors = perVertex(colorsIn, 3, 4, "colors");
        const auto c4 = colors.unchecked<2>();
        mesh->colors.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < 4; ++k) {
                const double c = k < colors.shape(1) ? c4(i, k) : 1.0;
                if (c < 0.0 || c > 1.0)
                    throw Error("colors",
                                "row " + std::to_string(i) + " has a component outside [0, 1]");
                mesh->colors[i][k] = float(c);
            }
        }
    }
    if (!uvsIn.is_none()) {
        const auto uvs = perVertex(uvsIn, 2, 2, "uvs").unchecked<2>();
        mesh->uvs.resize(n);
        for (std::size_t i = 0; i < n; ++i) mesh->uvs[i] = {uvs(i, 0), uvs(i, 1)};
    }
    if (!normalsIn.is_none()) {
        const auto normals = perVertex(normalsIn, 3, 3, "normals").unchecked<2>();
        mesh->normals.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            mesh->normals[i] = {normals(i, 0), normals(i, 1), normals(i, 2)};
    }
    mesh->materials = {Material{}};
    mesh->triangleMaterials.assign(mesh->triangles.size(), 0);
    validateMesh(*mesh);
    if (mesh->normals.empty() && !mesh->triangles.empty()) prepareNormals(*mesh, {});
    return mesh;
}

}  // namespace

void bindMesh(py::module_& m) {
    py::class_<Mesh, std::shared_ptr<Mesh>>(m, "Mesh", R"doc(
A triangle mesh: shared vertices (positions, normals, and optionally colors and texture
coordinates) and triangles indexing them, counter-clockwise seen from the front.

Mesh(positions, triangles, normals=None, colors=None, uvs=None) takes numpy arrays (or anything
numpy converts): positions (N, 3) float32 or float64, triangles (M, 3) integers in [0, N),
normals (N, 3), colors (N, 3) or (N, 4) RGBA in [0, 1] (lit as GL_COLOR_MATERIAL lights them),
uvs (N, 2) in GL's convention (t = 0 at the image's bottom row). Without normals they are
computed as `facet render` computes them: vertices at the same position welded, each normal the
area-weighted average of its faces'. NaN or infinite values and indices out of range raise
facet.Error naming the array and row. The mesh is not changed afterwards; its arrays are copies.
)doc")
        .def(py::init(&makeMesh), py::arg("positions"), py::arg("triangles"),
             py::arg("normals") = py::none(), py::arg("colors") = py::none(),
             py::arg("uvs") = py::none())
        .def_property_readonly(
            "positions", [](const Mesh& mesh) { return arrayOf(mesh.positions); }, "(N, 3) float32")
        .def_property_readonly(
            "normals", [](const Mesh& mesh) { return arrayOf(mesh.normals); },
            "(N, 3) float32, or (0, 3) for a mesh without them")
        .def_property_readonly(
            "colors", [](const Mesh& mesh) { return arrayOf(mesh.colors); },
            "(N, 4) float32 RGBA, or (0, 4)")
        .def_property_readonly(
            "uvs", [](const Mesh& mesh) { return arrayOf(mesh.uvs); }, "(N, 2) float32, or (0, 2)")
        .def_property_readonly(
            "triangles",
            [](const Mesh& mesh) {
                py::array_t<std::int32_t> out({py::ssize_t(mesh.triangles.size()), py::ssize_t(3)});
                std::int32_t* dst = out.mutable_data();
                for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
                    for (int k = 0; k < 3; ++k) dst[t * 3 + k] = std::int32_t(mesh.triangles[t][k]);
                return out;
            },
            "(M, 3) int32")
        .def_property_readonly("vertex_count",
                               [](const Mesh& mesh) { return mesh.positions.size(); })
        .def_property_readonly("triangle_count",
                               [](const Mesh& mesh) { return mesh.triangles.size(); })
        .def_property_readonly(
            "bounds",
            [](const Mesh& mesh) {
                const Bounds b = computeBounds(mesh);
                return py::make_tuple(tupleOf(b.min), tupleOf(b.max));
            },
            "((xmin, ymin, zmin), (xmax, ymax, zmax))")
        .def("__repr__", [](const Mesh& mesh) {
            return "<facet.Mesh " + std::to_string(mesh.positions.size()) + " vertices, " +
                   std::to_string(mesh.triangles.size()) + " triangles>";
        });

    m.def(
        "load_mesh",
        [](const std::string& path, bool keepWinding) {
            LoadReport report;
            std::shared_ptr<Mesh> mesh;
            {
                py::gil_scoped_release unlocked;
                LoadOptions options;
                options.orient = !keepWinding;
                mesh = std::make_shared<Mesh>(loadMesh(path, &report, options));
                prepareNormals(*mesh, {});
            }
            for (const std::string& w : report.warnings)
                PyErr_WarnEx(PyExc_UserWarning, (path + ": " + inKeywordTerms(w)).c_str(), 1);
            return mesh;
        },
        py::arg("path"), py::arg("keep_winding") = false, R"doc(
Reads a mesh file (OBJ with its MTL, PLY, STL, OFF, glTF/GLB, 3DS, FBX, ... anything Assimp
reads) with its node transforms applied, its materials and textures, and normals as
`facet render` makes them (the file's, else smooth). A closed surface wound inside out is turned
the right way round unless keep_winding. What the file needed mended is said as a UserWarning;
a missing, malformed or truncated file raises facet.Error naming it.
)doc");
}

}  // namespace facet::python
