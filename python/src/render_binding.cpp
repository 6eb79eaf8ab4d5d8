// facet.Renderer, facet.render and facet.Frame: a render's options as keywords, the frame's
// buffers as numpy views of the frame the renderer keeps for them.
#include <memory>
#include <mutex>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "keywords.hpp"

namespace facet::python {
namespace {

// A rendered frame, shared with the renderer that drew it: while Python holds it (or any array
// viewing it) the renderer draws its next frames into buffers of its own.
struct PyFrame {
    std::shared_ptr<const Frame> frame;
};

// A numpy view of one of the frame's buffers, keeping the Python frame (and so the buffer) alive.
template <class T>
py::array view(const py::object& owner, const T* data, std::vector<py::ssize_t> shape) {
    std::vector<py::ssize_t> strides(shape.size());
    py::ssize_t stride = sizeof(T);
    for (std::size_t i = shape.size(); i-- > 0;) strides[i] = stride, stride *= shape[i];
    return py::array_t<T>(shape, strides, data, owner);
}

// The property that views one of the frame's buffers, `channels` values a pixel; `aov`: the
// name render(aovs=) asks for it by, when it is not always there.
template <class T>
auto bufferView(HugePageVector<T> Frame::*buffer, py::ssize_t channels, const char* name,
                const char* aov) {
    return [=](const py::object& self) {
        const Frame& f = *self.cast<const PyFrame&>().frame;
        const HugePageVector<T>& values = f.*buffer;
        if (values.empty())
            throw Error(
                name, std::string("is not in this frame: ask for it with aovs=[\"") + aov + "\"]");
        std::vector<py::ssize_t> shape = {f.height, f.width};
        if (channels > 1) shape.push_back(channels);
        return view(self, values.data(), shape);
    };
}

const char* const kBufferNames = "\"depth\", \"normals\" and \"ids\"";

SurfaceBuffers buffersOf(const py::object& aovs) {
    SurfaceBuffers buffers;
    if (aovs.is_none()) return buffers;
    if (py::isinstance<py::str>(aovs))
        throw Error("aovs",
                    std::string("must be a list of names (") + kBufferNames + "), not one string");
    for (const py::handle& item : aovs) {
        const std::string name = py::isinstance<py::str>(item) ? item.cast<std::string>() : "";
        if (name == "depth")
            buffers.eyeDepth = true;
        else if (name == "normals")
            buffers.normals = true;
        else if (name == "ids")
            buffers.ids = true;
        else
            throw Error("aovs", py::repr(item).cast<std::string>() + " is not a buffer (" +
                                    kBufferNames + ")");
    }
    return buffers;
}

// The image's size as --size takes it.
std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// The options a render's own arguments stand for.
nlohmann::json fixedOptions(int width, int height, const std::string& mode, int samples,
                            const py::object& background) {
    nlohmann::json options = {
        {"size", sizeText(width, height)}, {"mode", mode}, {"samples", samples}};
    if (!background.is_none()) {
        const glm::vec4 c = colorOf(background, "background");
        options["background"] = {c.r, c.g, c.b, c.a};
    }
    return options;
}

// A renderer Python threads may share: one render at a time, outside the GIL.
struct PyRenderer {
    int threads = 0;
    Renderer renderer;
    std::mutex busy;

    PyFrame render(const Scene& scene, const RenderOptions& options) {
        py::gil_scoped_release unlocked;
        std::lock_guard<std::mutex> lock(busy);
        renderer.render(scene, options);
        return {renderer.keepFrame()};
    }
};

void warn(const std::string& text) {
    PyErr_WarnEx(PyExc_UserWarning, inKeywordTerms(text).c_str(), 2);
}

}  // namespace

void bindRender(py::module_& m) {
    py::class_<PyFrame>(m, "Frame", R"doc(
A rendered frame. Its arrays are numpy views of the frame itself (no copy), valid as long as
you hold them: the renderer draws later frames into other buffers meanwhile.
  color         (H, W, 4) uint8 RGBA, rows top to bottom
  window_depth  (H, W) float32 window depth in [0, 1], 1 where nothing was drawn
and, when the render asked for them in aovs=:
  depth         (H, W) float32 distance in front of the eye along the view axis, in scene
                units (orthographic views too), 0 where nothing was drawn       ("depth")
  normals       (H, W, 3) float32 unit world-space normals, 0 where nothing      ("normals")
  instance_id   (H, W) int32 scene instance, -1 where nothing                    ("ids")
  triangle_id   (H, W) int32 triangle of that instance's mesh, -1 where nothing  ("ids")
Depth, normals and ids are those of the nearest opaque surface at each pixel center, whatever
the samples, never blended.
)doc")
        .def_property_readonly("width", [](const PyFrame& f) { return f.frame->width; })
        .def_property_readonly("height", [](const PyFrame& f) { return f.frame->height; })
        .def_property_readonly("color", bufferView(&Frame::rgba, 4, "color", nullptr))
        .def_property_readonly("window_depth",
                               bufferView(&Frame::depth, 1, "window_depth", nullptr))
        .def_property_readonly("depth", bufferView(&Frame::eyeDepth, 1, "depth", "depth"))
        .def_property_readonly("normals", bufferView(&Frame::normals, 3, "normals", "normals"))
        .def_property_readonly("instance_id",
                               bufferView(&Frame::instanceId, 1, "instance_id", "ids"))
        .def_property_readonly("triangle_id",
                               bufferView(&Frame::triangleId, 1, "triangle_id", "ids"))
        .def(
            "save",
            [](const PyFrame& f, const std::string& path, bool alpha) {
                py::gil_scoped_release unlocked;
                writeFileAtomically(path, encodePng(*f.frame, alpha));
            },
            py::arg("path"), py::arg("alpha") = false,
            "Writes the color as PNG (RGB, or RGBA with alpha=True), whole or not at all")
        .def("__repr__", [](const PyFrame& f) {
            return "<facet.Frame " + std::to_string(f.frame->width) + "x" +
                   std::to_string(f.frame->height) + ">";
        });

    py::class_<PyRenderer>(m, "Renderer", R"doc(
Keeps its buffers and work areas between frames: rendering many frames allocates once (a frame
you still hold keeps its own). Renders release the GIL; separate renderers render at once from
separate Python threads, and one renderer shared by threads renders one frame at a time.
threads: render threads (0: every core).
)doc")
        .def(py::init([](int threads) {
                 if (threads < 0 || threads > 1024) throw Error("threads", "must lie in [0, 1024]");
                 auto r = std::make_unique<PyRenderer>();
                 r->threads = threads;
                 return r;
             }),
             py::arg("threads") = 0)
        .def(
            "render",
            [](PyRenderer& r, PyScene& pyScene, int width, int height, const std::string& mode,
               int samples, const py::object& background, const py::object& aovs,
               const py::kwargs& keywords) {
                validateImageSize(width, height);
                ParsedKeywords parsed = parseKeywords(
                    fixedOptions(width, height, mode, samples, background), keywords,
                    cli::FlagGroups::frame, {"--threads", "--png-level"}, "Renderer.render");
                Scene scene = sceneOf(pyScene, float(width) / float(height));
                RenderOptions options = inKeywords(
                    [&] { return cli::renderOptionsOf(*parsed.app, *parsed.flags, scene.lights); });
                options.threads = r.threads;
                options.buffers = buffersOf(aovs);
                return r.render(scene, options);
            },
            py::arg("scene"), py::arg("width") = 800, py::arg("height") = 600,
            py::arg("mode") = "gouraud", py::arg("samples") = 1, py::arg("background") = py::none(),
            py::arg("aovs") = py::tuple(),
            R"doc(
Renders the scene as `facet render` would with the same options: mode "wireframe",
"hidden-line", "outline", "flat", "gouraud" or "phong"; samples 1, 2, 4, 8 or 16 a pixel;
background RGB(A) in [0, 1] (default black, white for line drawings); aovs, any of "depth",
"normals", "ids". Every other option of `facet render` that concerns the frame is a keyword,
underscores for dashes: line_width=2, hidden="dashed", edges="feature", shadows="map",
cull=True, flat_at="centroid", texture_filter="nearest", ... The scene brings its own camera,
lights and materials. Returns a facet.Frame.
)doc");

    m.def(
        "render",
        [](const py::object& model, int width, int height, const py::object& aovs,
           const py::kwargs& keywords) {
            validateImageSize(width, height);
            ParsedKeywords parsed =
                parseKeywords({{"size", sizeText(width, height)}}, keywords, cli::FlagGroups::all,
                              {"--png-level"}, "facet.render");
            cli::RenderFlags& flags = *parsed.flags;
            const SurfaceBuffers buffers = buffersOf(aovs);
            std::shared_ptr<const Mesh> given;
            std::string path;
            if (py::isinstance<Mesh>(model))
                given = model.cast<std::shared_ptr<Mesh>>();
            else if (py::isinstance<py::str>(model) || py::hasattr(model, "__fspath__"))
                path =
                    py::str(py::module_::import("os").attr("fsdecode")(model)).cast<std::string>();
            else
                throw Error("model", "must be a path or a facet.Mesh, not " +
                                         py::repr(model).cast<std::string>());
            cli::PreparedRender prepared =
                inKeywords([&] { return cli::prepareOptions(*parsed.app, flags); });
            LoadReport report;
            std::shared_ptr<const Frame> frame;
            {
                py::gil_scoped_release unlocked;
                Mesh mesh = given ? Mesh(*given) : cli::loadModel(path, flags, report);
                inKeywords(
                    [&] { cli::prepareScene(*parsed.app, flags, std::move(mesh), prepared); });
                prepared.options.buffers = buffers;
                Renderer renderer;
                renderer.render(prepared.scene, prepared.options);
                frame = renderer.keepFrame();
            }
            const std::string name = given ? "mesh" : path;
            for (const std::string& w : report.warnings) warn(name + ": " + w);
            for (const std::string& w : prepared.warnings) warn(name + ": " + w);
            for (const std::string& w : prepared.advice) warn(w);
            return PyFrame{frame};
        },
        py::arg("model"), py::arg("width") = 800, py::arg("height") = 600,
        py::arg("aovs") = py::tuple(),
        R"doc(
Renders a mesh file (or a facet.Mesh) in one call, as `facet render MODEL` does: the same
defaults, the same framing, the same bytes. Every option of `facet render` is a keyword,
underscores for dashes: mode="phong", material="gold", azimuth=30, elevation=15,
light=(1, 2, 3, 0) (or a list of lights, with light_diffuse=[...] one entry per light),
line_width=2, samples=4, shadows="map", floor=True, ... aovs: any of "depth", "normals", "ids".
Returns a facet.Frame.
)doc");
}

}  // namespace facet::python
