// facet.Material, facet.Light, facet.Camera and facet.Scene.
#include <cmath>
#include <memory>
#include <string_view>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"

namespace facet::python {

std::vector<float> numbersOf(const py::handle& value, std::size_t minCount, std::size_t maxCount,
                             const std::string& field) {
    const std::string count = minCount == maxCount
                                  ? std::to_string(minCount)
                                  : std::to_string(minCount) + " or " + std::to_string(maxCount);
    if (py::isinstance<py::str>(value) || !py::hasattr(value, "__iter__"))
        throw Error(field, "must be a sequence of " + count + " numbers, not " +
                               py::repr(value).cast<std::string>());
    std::vector<float> numbers;
    for (const py::handle& item : value) {
        if (!py::isinstance<py::float_>(item) && !py::isinstance<py::int_>(item) &&
            !py::hasattr(item, "__float__"))
            throw Error(
                field, "must be a sequence of numbers, not " + py::repr(value).cast<std::string>());
        const double v = py::float_(py::reinterpret_borrow<py::object>(item)).cast<double>();
        if (!std::isfinite(v))
            throw Error(field,
                        "holds " + py::repr(item).cast<std::string>() + ", not a finite number");
        numbers.push_back(float(v));
    }
    if (numbers.size() < minCount || numbers.size() > maxCount)
        throw Error(field,
                    "must hold " + count + " numbers, not " + std::to_string(numbers.size()));
    return numbers;
}

glm::vec3 vec3Of(const py::handle& value, const std::string& field) {
    const std::vector<float> v = numbersOf(value, 3, 3, field);
    return {v[0], v[1], v[2]};
}

glm::vec4 colorOf(const py::handle& value, const std::string& field) {
    const std::vector<float> v = numbersOf(value, 3, 4, field);
    const glm::vec4 color{v[0], v[1], v[2], v.size() > 3 ? v[3] : 1.0f};
    for (int k = 0; k < 4; ++k)
        if (color[k] < 0.0f || color[k] > 1.0f) throw Error(field, "components must lie in [0, 1]");
    return color;
}

py::tuple tupleOf(const glm::vec3& v) {
    return py::make_tuple(v.x, v.y, v.z);
}
py::tuple tupleOf(const glm::vec4& v) {
    return py::make_tuple(v.x, v.y, v.z, v.w);
}

Material materialOf(const py::handle& value, const std::string& field) {
    if (py::isinstance<Material>(value)) return value.cast<Material>();
    if (py::isinstance<py::str>(value)) {
        const std::string name = value.cast<std::string>();
        if (std::optional<Material> m = findMaterial(name)) return *m;
        throw Error(field, "unknown material '" + name + "' (facet.materials() lists them)");
    }
    throw Error(field, "must be a material name or a facet.Material, not " +
                           py::repr(value).cast<std::string>());
}

Scene sceneOf(PyScene& py, float aspect) {
    Scene scene;
    scene.instances = py.instances;
    for (const py::handle& light : py.lights) {
        if (!py::isinstance<Light>(light))
            throw Error("scene.lights",
                        "holds " + py::repr(light).cast<std::string>() + ", not a facet.Light");
        scene.lights.push_back(light.cast<Light>());
    }
    scene.lightModel = py.lightModel;
    Camera& camera = py.camera.cast<Camera&>();
    if (py.framing) {
        if (scene.instances.empty())
            throw Error("scene", "has nothing to frame (add a mesh first)");
        ViewRequest request = *py.framing;
        const Bounds bounds = scene.bounds();
        if (request.azimuthDeg == 0.0f && request.elevationDeg == 0.0f)
            avoidEdgeOnView(request, bounds);
        aimCamera(camera, scene.boundingSphere(bounds.center()), request, aspect);
    }
    scene.camera = camera;
    return scene;
}

namespace {

// Runs the library's check of a light or camera, its errors named as the constructor's keywords
// name the fields ("light.position" is position, "camera.fovY" fov).
template <class Check>
void inKeywordNames(Check&& check) {
    try {
        check();
    } catch (const Error& e) {
        static const std::pair<std::string_view, const char*> kKeywords[] = {
            {"camera.fovY", "fov"}, {"camera.orthoHeight", "ortho_height"}};
        std::string keyword = e.subject().substr(e.subject().find('.') + 1);
        for (const auto& [field, name] : kKeywords)
            if (e.subject() == field) keyword = name;
        throw Error(keyword, e.problem());
    }
}

// A property of a struct as a tuple, set from any sequence of numbers (checked).
template <class T, class V>
auto vectorProperty(V T::*member, const char* field) {
    return std::make_pair([member](const T& t) { return tupleOf(t.*member); },
                          [member, field](T& t, const py::handle& value) {
                              if constexpr (std::is_same_v<V, glm::vec3>)
                                  t.*member = vec3Of(value, field);
                              else
                                  t.*member = colorOf(value, field);
                          });
}

#define FACET_VECTOR_PROPERTY(cls, T, name, member, doc)    \
    {                                                       \
        auto [get, set] = vectorProperty(&T::member, name); \
        cls.def_property(name, get, set, doc);              \
    }

}  // namespace

void bindScene(py::module_& m) {
    py::class_<Material> material(m, "Material", R"doc(
An OpenGL material (glMaterialfv): RGBA ambient, diffuse, specular and emission, and the
shininess exponent on GL's 0-128 scale. Colors take 3 or 4 components in [0, 1] (alpha 1);
the diffuse alpha below 1 makes the surface translucent. The defaults are GL's.
facet.Material.named("gold") is one of the classic library's (facet.materials() lists them).
)doc");
    material
        .def(py::init([](const py::object& ambient, const py::object& diffuse,
                         const py::object& specular, const py::object& emission, float shininess,
                         const std::string& name) {
                 Material m;
                 m.name = name;
                 if (!ambient.is_none()) m.ambient = colorOf(ambient, "ambient");
                 if (!diffuse.is_none()) m.diffuse = colorOf(diffuse, "diffuse");
                 if (!specular.is_none()) m.specular = colorOf(specular, "specular");
                 if (!emission.is_none()) m.emission = colorOf(emission, "emission");
                 if (!(shininess >= 0.0f && shininess <= 128.0f))
                     throw Error("shininess", "must lie in [0, 128]");
                 m.shininess = shininess;
                 return m;
             }),
             py::kw_only(), py::arg("ambient") = py::none(), py::arg("diffuse") = py::none(),
             py::arg("specular") = py::none(), py::arg("emission") = py::none(),
             py::arg("shininess") = 0.0f, py::arg("name") = "custom")
        .def_static(
            "named", [](const std::string& name) { return materialOf(py::str(name), "name"); },
            py::arg("name"),
            "A material of the library, by name (\"black plastic\", \"gold\", ...)")
        .def_readonly("name", &Material::name)
        .def_property(
            "shininess", [](const Material& m) { return m.shininess; },
            [](Material& m, float s) {
                if (!(s >= 0.0f && s <= 128.0f)) throw Error("shininess", "must lie in [0, 128]");
                m.shininess = s;
            })
        .def("__repr__", [](const Material& m) { return "<facet.Material '" + m.name + "'>"; });
    FACET_VECTOR_PROPERTY(material, Material, "ambient", ambient, "RGBA")
    FACET_VECTOR_PROPERTY(material, Material, "diffuse", diffuse,
                          "RGBA; alpha below 1 is translucent")
    FACET_VECTOR_PROPERTY(material, Material, "specular", specular, "RGBA")
    FACET_VECTOR_PROPERTY(material, Material, "emission", emission, "RGBA")

    m.def(
        "materials",
        [] {
            std::vector<std::string> names;
            for (const LibraryMaterial& m : materialLibrary()) names.push_back(m.material.name);
            return names;
        },
        "The names of the material library, in its order");

    py::class_<Light> light(m, "Light", R"doc(
An OpenGL light (glLightfv), placed in world space: position (x, y, z, w) with w = 1 a point
light, w = 0 a directional one shining from (x, y, z); ambient, diffuse and specular RGB(A);
attenuation (constant, linear, quadratic); spot (dx, dy, dz, cutoff[, exponent]) a cone of
`cutoff` degrees (at most 90, or 180 for none) about the direction. The defaults are GL's
LIGHT0's: white diffuse and specular, no ambient. casts_shadows: whether it casts the shadows a
render asks for.
)doc");
    light
        .def(py::init([](const py::object& position, const py::object& ambient,
                         const py::object& diffuse, const py::object& specular,
                         const py::object& attenuation, const py::object& spot, bool castsShadows) {
                 Light l;
                 const std::vector<float> p = numbersOf(position, 4, 4, "position");
                 l.position = {p[0], p[1], p[2], p[3]};
                 if (!ambient.is_none()) l.ambient = colorOf(ambient, "ambient");
                 if (!diffuse.is_none()) l.diffuse = colorOf(diffuse, "diffuse");
                 if (!specular.is_none()) l.specular = colorOf(specular, "specular");
                 if (!attenuation.is_none()) {
                     const std::vector<float> k = numbersOf(attenuation, 3, 3, "attenuation");
                     l.constantAttenuation = k[0], l.linearAttenuation = k[1],
                     l.quadraticAttenuation = k[2];
                 }
                 if (!spot.is_none()) {
                     const std::vector<float> s = numbersOf(spot, 4, 5, "spot");
                     l.spotDirection = {s[0], s[1], s[2]};
                     l.spotCutoff = s[3];
                     l.spotExponent = s.size() > 4 ? s[4] : 0.0f;
                 }
                 l.castsShadows = castsShadows;
                 inKeywordNames([&] { validateLight(l); });
                 return l;
             }),
             py::kw_only(), py::arg("position") = py::make_tuple(0, 0, 1, 0),
             py::arg("ambient") = py::none(), py::arg("diffuse") = py::none(),
             py::arg("specular") = py::none(), py::arg("attenuation") = py::none(),
             py::arg("spot") = py::none(), py::arg("casts_shadows") = true)
        .def_property_readonly("position", [](const Light& l) { return tupleOf(l.position); })
        .def_readwrite("casts_shadows", &Light::castsShadows)
        .def("__repr__", [](const Light& l) {
            return "<facet.Light at " + py::repr(tupleOf(l.position)).cast<std::string>() + ">";
        });
    FACET_VECTOR_PROPERTY(light, Light, "ambient", ambient, "RGBA")
    FACET_VECTOR_PROPERTY(light, Light, "diffuse", diffuse, "RGBA")
    FACET_VECTOR_PROPERTY(light, Light, "specular", specular, "RGBA")

    py::class_<Camera> camera(m, "Camera", R"doc(
The camera, in gluLookAt and gluPerspective (or glOrtho) terms: eye, target and up in world
space, fov the vertical field of view in degrees, near and far the clipping planes' distances,
orthographic with ortho_height the view's height in world units.
)doc");
    camera
        .def(py::init([](const py::object& eye, const py::object& target, const py::object& up,
                         float fov, float near, float far, bool orthographic, float orthoHeight) {
                 Camera c;
                 c.eye = vec3Of(eye, "eye");
                 c.target = vec3Of(target, "target");
                 c.up = vec3Of(up, "up");
                 c.fovY = fov, c.near = near, c.far = far, c.orthoHeight = orthoHeight;
                 c.projection = orthographic ? Projection::orthographic : Projection::perspective;
                 inKeywordNames([&] { validateCamera(c); });
                 return c;
             }),
             py::kw_only(), py::arg("eye") = py::make_tuple(0, 0, 5),
             py::arg("target") = py::make_tuple(0, 0, 0), py::arg("up") = py::make_tuple(0, 1, 0),
             py::arg("fov") = 30.0f, py::arg("near") = 0.1f, py::arg("far") = 100.0f,
             py::arg("orthographic") = false, py::arg("ortho_height") = 2.0f)
        .def_readwrite("fov", &Camera::fovY)
        .def_readwrite("near", &Camera::near)
        .def_readwrite("far", &Camera::far)
        .def_readwrite("ortho_height", &Camera::orthoHeight)
        .def_property(
            "orthographic",
            [](const Camera& c) { return c.projection == Projection::orthographic; },
            [](Camera& c, bool ortho) {
                c.projection = ortho ? Projection::orthographic : Projection::perspective;
            })
        .def(
            "view_matrix",
            [](const Camera& c) {
                const glm::mat4 v = c.viewMatrix();
                py::array_t<double> out({4, 4});
                for (int r = 0; r < 4; ++r)
                    for (int k = 0; k < 4; ++k) out.mutable_at(r, k) = v[k][r];
                return out;
            },
            "The world-to-eye matrix (gluLookAt's), 4x4 with the translation in M[:3, 3]")
        .def("__repr__", [](const Camera& c) {
            return "<facet.Camera eye=" + py::repr(tupleOf(c.eye)).cast<std::string>() +
                   " target=" + py::repr(tupleOf(c.target)).cast<std::string>() + ">";
        });
    FACET_VECTOR_PROPERTY(camera, Camera, "eye", eye, "(x, y, z), world space")
    FACET_VECTOR_PROPERTY(camera, Camera, "target", target, "(x, y, z), world space")
    FACET_VECTOR_PROPERTY(camera, Camera, "up", up, "(x, y, z)")

    py::class_<PyScene>(m, "Scene", R"doc(
Meshes placed by instances, lights and a camera. scene.add(mesh, transform, material) returns
the instance's id (0, 1, ... in order), the value Frame.instance_id holds where it is seen.
scene.lights is a list of facet.Light (empty: GL's default, a white headlight); scene.camera a
facet.Camera; scene.frame(azimuth, elevation) aims the camera as `facet render` frames a model.
)doc")
        .def(py::init([] {
            PyScene s;
            s.camera = py::cast(Camera{});
            return s;
        }))
        .def(
            "add",
            [](PyScene& s, std::shared_ptr<Mesh> mesh, const py::object& transform,
               const py::object& material) {
                if (!mesh) throw Error("mesh", "must be a facet.Mesh, not None");
                Instance instance;
                instance.mesh = mesh;
                if (!transform.is_none()) {
                    const auto m =
                        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
                            transform);
                    if (!m || m.ndim() != 2 || m.shape(0) != 4 || m.shape(1) != 4)
                        throw Error("transform", "must be a 4x4 array (translation in M[:3, 3])");
                    for (int r = 0; r < 4; ++r)
                        for (int c = 0; c < 4; ++c) {
                            if (!std::isfinite(m.at(r, c)))
                                throw Error("transform", "holds a value that is not finite");
                            instance.model[c][r] = float(m.at(r, c));
                        }
                }
                if (!material.is_none()) instance.material = materialOf(material, "material");
                s.instances.push_back(std::move(instance));
                return s.instances.size() - 1;
            },
            py::arg("mesh"), py::arg("transform") = py::none(), py::arg("material") = py::none(),
            "Places a mesh (transform: 4x4, the usual math layout; material: a library name or a "
            "facet.Material for every triangle, else the mesh's own) and returns its instance id")
        .def_readwrite("lights", &PyScene::lights)
        .def_property(
            "camera", [](PyScene& s) { return s.camera; },
            [](PyScene& s, const py::object& camera) {
                if (!py::isinstance<Camera>(camera))
                    throw Error("camera", "must be a facet.Camera");
                s.camera = camera;
                s.framing.reset();
            },
            "The facet.Camera; setting one undoes scene.frame()")
        .def(
            "frame",
            [](PyScene& s, float azimuth, float elevation, const py::object& up) {
                if (!std::isfinite(azimuth))
                    throw Error("azimuth", "must be a finite number of degrees");
                if (!(elevation >= -89.9f && elevation <= 89.9f))
                    throw Error("elevation", "must lie in [-89.9, 89.9] degrees");
                ViewRequest request;
                request.azimuthDeg = azimuth;
                request.elevationDeg = elevation;
                request.up = up.is_none() ? s.camera.cast<Camera&>().up : vec3Of(up, "up");
                s.framing = request;
            },
            py::arg("azimuth") = 0.0f, py::arg("elevation") = 0.0f, py::arg("up") = py::none(),
            "Frames the scene as `facet render` frames a model: looking at the center of its "
            "bounds from the front (+Z) orbited by azimuth about up and raised by elevation "
            "(degrees), backed off until it fits, near and far hugging it. Made for each render's "
            "aspect (the camera's fov and projection kept); setting scene.camera undoes it.")
        .def_property(
            "ambient", [](const PyScene& s) { return tupleOf(s.lightModel.ambient); },
            [](PyScene& s, const py::handle& c) { s.lightModel.ambient = colorOf(c, "ambient"); },
            "The scene's ambient light (GL_LIGHT_MODEL_AMBIENT), default 0.2 gray")
        .def_property(
            "specular", [](const PyScene& s) { return std::string(nameOf(s.lightModel.specular)); },
            [](PyScene& s, const std::string& name) {
                const std::optional<SpecularModel> model = parseName<SpecularModel>(name);
                if (!model)
                    throw Error("specular",
                                "'" + name + "' is not one of " + nameList<SpecularModel>());
                s.lightModel.specular = *model;
            },
            "The highlight: \"blinn\" (OpenGL's N.H, the default) or \"phong\" (the lecture's V.R)")
        .def_property(
            "local_viewer", [](const PyScene& s) { return s.lightModel.localViewer; },
            [](PyScene& s, bool on) { s.lightModel.localViewer = on; },
            "GL_LIGHT_MODEL_LOCAL_VIEWER (off: V = (0, 0, 1))")
        .def_property(
            "two_sided", [](const PyScene& s) { return s.lightModel.twoSided; },
            [](PyScene& s, bool on) { s.lightModel.twoSided = on; },
            "GL_LIGHT_MODEL_TWO_SIDE: back faces lit with reversed normals")
        .def_property_readonly("instance_count",
                               [](const PyScene& s) { return s.instances.size(); });
}

}  // namespace facet::python
