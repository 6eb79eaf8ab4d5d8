#include "gl_reference.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace facet::testing {
namespace {

// The lighting equation of GL 2.1 §2.14.1 per fragment, read from GL's own built-in state.
const char* kVertexShader = R"(#version 120
varying vec3 eyePosition;
varying vec3 eyeNormal;
varying vec4 vertexColor;
void main() {
    vec4 p = gl_ModelViewMatrix * gl_Vertex;
    eyePosition = p.xyz / p.w;
    eyeNormal = normalize(gl_NormalMatrix * gl_Normal);
    vertexColor = gl_Color;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
)";

const char* kFragmentShader = R"(#version 120
varying vec3 eyePosition;
varying vec3 eyeNormal;
varying vec4 vertexColor;
uniform bool colorMaterial;  // GL_COLOR_MATERIAL's GL_AMBIENT_AND_DIFFUSE, per fragment
uniform int lightCount;
uniform bool localViewer;
uniform bool twoSided;
uniform bool phongSpecular;  // the lecture's (V.R)^s instead of Blinn's (N.H)^s
uniform bool peel;           // depth peeling: only what lies behind the layer peeled before
uniform sampler2D previous;  // that layer's depth
uniform vec2 size;           // the framebuffer's, in pixels
uniform bool textured;       // GL_MODULATE by image's texel
uniform sampler2D image;
void main() {
    if (peel && gl_FragCoord.z <= texture2D(previous, gl_FragCoord.xy / size).r + 1.0 / 16777215.0)
        discard;
    vec3 n = normalize(eyeNormal);
    if (twoSided && !gl_FrontFacing) n = -n;
    vec3 v = localViewer ? normalize(-eyePosition) : vec3(0.0, 0.0, 1.0);
    vec3 ambient = colorMaterial ? vertexColor.rgb : gl_FrontMaterial.ambient.rgb;
    vec3 diffuse = colorMaterial ? vertexColor.rgb : gl_FrontMaterial.diffuse.rgb;
    vec3 c = gl_FrontMaterial.emission.rgb + ambient * gl_LightModel.ambient.rgb;
    for (int i = 0; i < 8; ++i) {
        if (i >= lightCount) break;
        vec3 l;
        float att = 1.0;
        if (gl_LightSource[i].position.w != 0.0) {
            vec3 d = gl_LightSource[i].position.xyz / gl_LightSource[i].position.w - eyePosition;
            float dist = length(d);
            l = d / dist;
            att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * dist +
                         gl_LightSource[i].quadraticAttenuation * dist * dist);
        } else {
            l = normalize(gl_LightSource[i].position.xyz);
        }
        if (gl_LightSource[i].spotCutoff != 180.0) {
            float cosAngle = dot(-l, normalize(gl_LightSource[i].spotDirection));
            if (cosAngle < gl_LightSource[i].spotCosCutoff) continue;
            att *= pow(max(cosAngle, 0.0), gl_LightSource[i].spotExponent);
        }
        vec3 term = ambient * gl_LightSource[i].ambient.rgb;
        float nl = dot(n, l);
        if (nl > 0.0) {
            term += nl * diffuse * gl_LightSource[i].diffuse.rgb;
            float s = max(phongSpecular ? dot(v, 2.0 * nl * n - l) : dot(n, normalize(l + v)), 0.0);
            // GLSL leaves pow(0, 0) undefined; fixed-function GL takes it as 1.
            float highlight = gl_FrontMaterial.shininess == 0.0 ? 1.0
                              : (s > 0.0 ? pow(s, gl_FrontMaterial.shininess) : 0.0);
            term += highlight * gl_FrontMaterial.specular.rgb * gl_LightSource[i].specular.rgb;
        }
        c += att * term;
    }
    // Alpha as fixed-function lighting gives it: the diffuse material's.
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), clamp(gl_FrontMaterial.diffuse.a, 0.0, 1.0));
    if (textured) gl_FragColor *= texture2D(image, gl_TexCoord[0].st);
}
)";

// Depth peeling with fixed-function lighting: the lit, interpolated color of what lies behind
// the layer peeled before. That layer's depth was stored in 24 bits, rounded: a fragment within
// a step of it is the same surface (else it could be peeled again and again), so only what lies
// more than a step behind is kept (the phong shader's test is the same).
const char* kPeelFragmentShader = R"(#version 120
uniform sampler2D previous;
uniform vec2 size;
void main() {
    if (gl_FragCoord.z <= texture2D(previous, gl_FragCoord.xy / size).r + 1.0 / 16777215.0)
        discard;
    gl_FragColor = gl_Color;
}
)";

void fail(const std::string& what) {
    throw std::runtime_error("GL reference: " + what);
}

GLuint compile(GLenum type, const char* source) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        fail(std::string("shader does not compile: ") + log);
    }
    return shader;
}

// A mesh in GL buffers, its triangles grouped by material: indexed for smooth shading; for flat,
// unindexed with each face's own normal (computed here in double) at its three corners.
struct Uploaded {
    std::shared_ptr<const Mesh> mesh;  // held, so that its address is not reused while cached
    bool flat = false;
    GLuint positions = 0, normals = 0, indices = 0;
    GLuint colors = 0;  // the mesh's vertex colors, when it has them
    GLuint uvs = 0;     // its texture coordinates, when it has them
    GLuint edges = 0;   // unshaded meshes: every unique edge (by position) as GL_LINES indices
    std::size_t edgeIndexCount = 0, triangleIndexCount = 0;
    struct Range {
        std::size_t first, count;
        std::uint32_t material;
    };
    std::vector<Range> ranges;
};

Uploaded uploadMesh(const std::shared_ptr<const Mesh>& meshPointer, bool flat) {
    const Mesh& mesh = *meshPointer;
    Uploaded u;
    u.mesh = meshPointer;
    u.flat = flat;
    // Triangles by material, in their order within each.
    std::vector<std::vector<std::uint32_t>> byMaterial(
        std::max<std::size_t>(1, mesh.materials.size()));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        byMaterial[mesh.triangleMaterials.empty() ? 0 : mesh.triangleMaterials[t]].push_back(
            std::uint32_t(t));
    std::vector<float> positions, normals, colors, uvs;
    std::vector<GLuint> indices;
    for (std::uint32_t m = 0; m < byMaterial.size(); ++m) {
        const std::size_t first = flat ? positions.size() / 3 : indices.size();
        for (std::uint32_t t : byMaterial[m]) {
            const glm::uvec3 tri = mesh.triangles[t];
            if (!flat) {
                indices.insert(indices.end(), {tri.x, tri.y, tri.z});
                continue;
            }
            glm::dvec3 n =
                glm::cross(glm::dvec3(mesh.positions[tri.y]) - glm::dvec3(mesh.positions[tri.x]),
                           glm::dvec3(mesh.positions[tri.z]) - glm::dvec3(mesh.positions[tri.x]));
            const double length = glm::length(n);
            if (length > 0) n /= length;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3& p = mesh.positions[tri[k]];
                positions.insert(positions.end(), {p.x, p.y, p.z});
                normals.insert(normals.end(), {float(n.x), float(n.y), float(n.z)});
                if (!mesh.colors.empty()) {
                    const glm::vec4& c = mesh.colors[tri[k]];
                    colors.insert(colors.end(), {c.r, c.g, c.b, c.a});
                }
                if (!mesh.uvs.empty())
                    uvs.insert(uvs.end(), {mesh.uvs[tri[k]].x, mesh.uvs[tri[k]].y});
            }
        }
        const std::size_t end = flat ? positions.size() / 3 : indices.size();
        if (end > first) u.ranges.push_back({first, end - first, m});
    }
    if (!flat) {
        for (const glm::vec3& p : mesh.positions)
            positions.insert(positions.end(), {p.x, p.y, p.z});
        for (const glm::vec3& n : mesh.normals) normals.insert(normals.end(), {n.x, n.y, n.z});
        for (const glm::vec4& c : mesh.colors) colors.insert(colors.end(), {c.r, c.g, c.b, c.a});
        for (const glm::vec2& uv : mesh.uvs) uvs.insert(uvs.end(), {uv.x, uv.y});
    }
    if (!uvs.empty()) {
        glGenBuffers(1, &u.uvs);
        glBindBuffer(GL_ARRAY_BUFFER, u.uvs);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(uvs.size() * sizeof(float)), uvs.data(),
                     GL_STATIC_DRAW);
    }
    if (!colors.empty()) {
        glGenBuffers(1, &u.colors);
        glBindBuffer(GL_ARRAY_BUFFER, u.colors);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(colors.size() * sizeof(float)), colors.data(),
                     GL_STATIC_DRAW);
    }
    glGenBuffers(1, &u.positions);
    glBindBuffer(GL_ARRAY_BUFFER, u.positions);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(positions.size() * sizeof(float)), positions.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &u.normals);
    glBindBuffer(GL_ARRAY_BUFFER, u.normals);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(normals.size() * sizeof(float)), normals.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (!flat) {
        glGenBuffers(1, &u.indices);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.indices);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLuint)),
                     indices.data(), GL_STATIC_DRAW);
        u.triangleIndexCount = indices.size();
        // Unique edges between positions (a mesh split at seams still shares its edges).
        std::map<std::array<float, 3>, std::uint32_t> firstAt;
        std::vector<std::uint32_t> welded(mesh.positions.size());
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const glm::vec3& p = mesh.positions[i];
            welded[i] = firstAt.try_emplace({p.x, p.y, p.z}, std::uint32_t(i)).first->second;
        }
        std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
        for (const glm::uvec3& t : mesh.triangles)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = welded[t[k]], b = welded[t[(k + 1) % 3]];
                if (a != b) edges.insert({std::min(a, b), std::max(a, b)});
            }
        std::vector<GLuint> edgeIndices;
        for (const auto& [a, b] : edges) edgeIndices.push_back(a), edgeIndices.push_back(b);
        glGenBuffers(1, &u.edges);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, u.edges);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(edgeIndices.size() * sizeof(GLuint)),
                     edgeIndices.data(), GL_STATIC_DRAW);
        u.edgeIndexCount = edgeIndices.size();
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    }
    return u;
}

void release(Uploaded& u) {
    glDeleteBuffers(1, &u.positions);
    glDeleteBuffers(1, &u.normals);
    if (u.colors) glDeleteBuffers(1, &u.colors);
    if (u.uvs) glDeleteBuffers(1, &u.uvs);
    if (u.indices) glDeleteBuffers(1, &u.indices);
    if (u.edges) glDeleteBuffers(1, &u.edges);
}

}  // namespace

struct GlReference::State {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    GLuint framebuffer = 0, colorBuffer = 0, depthBuffer = 0;
    int width = 0, height = 0, samples = 0;
    // Multisampled: the single-sample framebuffer glBlitFramebuffer resolves the samples into.
    GLuint resolveFramebuffer = 0, resolveColor = 0;
    GLuint program = 0;
    std::vector<Uploaded> uploaded;  // meshes already in GL buffers
    // Depth peeling: a framebuffer, two depth textures (this layer's, the one before), a float
    // color texture per layer, and the fixed-function lighting's peel shader.
    GLuint peelFramebuffer = 0, peelDepth[2] = {0, 0}, peelProgram = 0;
    std::vector<GLuint> layers;
    int peelWidth = 0, peelHeight = 0;

    const Uploaded& upload(const std::shared_ptr<const Mesh>& mesh, bool flat) {
        for (const Uploaded& u : uploaded)
            if (u.mesh == mesh && u.flat == flat) return u;
        if (uploaded.size() >= 8) {
            for (Uploaded& u : uploaded) release(u);
            uploaded.clear();
        }
        uploaded.push_back(uploadMesh(mesh, flat));
        return uploaded.back();
    }
};

GlReference::GlReference() : state_(std::make_unique<State>()) {
    State& s = *state_;
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) fail("no eglGetPlatformDisplayEXT");
    s.display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (s.display == EGL_NO_DISPLAY || !eglInitialize(s.display, nullptr, nullptr))
        fail("cannot open the surfaceless EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("no desktop OpenGL");
    // A compatibility context: the fixed-function pipeline is the point.
    s.context = eglCreateContext(s.display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
    if (s.context == EGL_NO_CONTEXT) fail("cannot create a context");
    if (!eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context))
        fail("cannot make current");
    s.program = glCreateProgram();
    glAttachShader(s.program, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(s.program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(s.program);
    GLint ok = 0;
    glGetProgramiv(s.program, GL_LINK_STATUS, &ok);
    if (!ok) fail("program does not link");
}

GlReference::~GlReference() {
    State& s = *state_;
    if (s.context != EGL_NO_CONTEXT) {
        eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context);
        if (s.framebuffer) glDeleteFramebuffers(1, &s.framebuffer);
        if (s.colorBuffer) glDeleteRenderbuffers(1, &s.colorBuffer);
        if (s.depthBuffer) glDeleteRenderbuffers(1, &s.depthBuffer);
        if (s.resolveFramebuffer) glDeleteFramebuffers(1, &s.resolveFramebuffer);
        if (s.resolveColor) glDeleteRenderbuffers(1, &s.resolveColor);
        for (Uploaded& u : s.uploaded) release(u);
        glDeleteProgram(s.program);
        if (s.peelFramebuffer) {
            glDeleteFramebuffers(1, &s.peelFramebuffer);
            glDeleteTextures(2, s.peelDepth);
            glDeleteTextures(GLsizei(s.layers.size()), s.layers.data());
            glDeleteProgram(s.peelProgram);
        }
        eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(s.display, s.context);
    }
    if (s.display != EGL_NO_DISPLAY) eglTerminate(s.display);
}

std::string GlReference::renderer() const {
    return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

namespace {

// Makes the context current on a framebuffer of the options' size and samples (options.samples
// above 1: GL_MULTISAMPLE), cleared to the background.
void beginFrame(GlReference::State& s, const RenderOptions& options) {
    eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context);
    const int samples = options.samples > 1 ? options.samples : 0;
    if (s.width != options.width || s.height != options.height || s.samples != samples) {
        if (!s.framebuffer) {
            glGenFramebuffers(1, &s.framebuffer);
            glGenRenderbuffers(1, &s.colorBuffer);
            glGenRenderbuffers(1, &s.depthBuffer);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, s.colorBuffer);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, options.width,
                                         options.height);
        glBindRenderbuffer(GL_RENDERBUFFER, s.depthBuffer);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24,
                                         options.width, options.height);
        if (samples > 0) {
            GLint got = 0;
            glBindRenderbuffer(GL_RENDERBUFFER, s.colorBuffer);
            glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
            if (got != samples) fail("no framebuffer of " + std::to_string(samples) + " samples");
            if (!s.resolveFramebuffer) {
                glGenFramebuffers(1, &s.resolveFramebuffer);
                glGenRenderbuffers(1, &s.resolveColor);
            }
            glBindRenderbuffer(GL_RENDERBUFFER, s.resolveColor);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, options.width, options.height);
            glBindFramebuffer(GL_FRAMEBUFFER, s.resolveFramebuffer);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                      s.resolveColor);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  s.colorBuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                  s.depthBuffer);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            fail("framebuffer incomplete");
        s.width = options.width;
        s.height = options.height;
        s.samples = samples;
    }
    if (samples > 0)
        glEnable(GL_MULTISAMPLE);
    else
        glDisable(GL_MULTISAMPLE);
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glViewport(0, 0, options.width, options.height);
    const glm::vec4& bg = options.background;
    glClearColor(bg.r, bg.g, bg.b, bg.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void loadProjection(const Scene& scene, const RenderOptions& options) {
    const Camera& cam = scene.camera;
    const double aspect = double(options.width) / double(options.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (cam.projection == Projection::perspective) {
        gluPerspective(cam.fovY, aspect, cam.near, cam.far);
    } else {
        const double h = 0.5 * cam.orthoHeight, w = h * aspect;
        glOrtho(-w, w, -h, h, cam.near, cam.far);
    }
    glMatrixMode(GL_MODELVIEW);
}

void loadModelView(const Camera& cam, const Instance& instance) {
    glLoadIdentity();
    gluLookAt(cam.eye.x, cam.eye.y, cam.eye.z, cam.target.x, cam.target.y, cam.target.z, cam.up.x,
              cam.up.y, cam.up.z);
    glMultMatrixf(&instance.model[0][0]);
}

Frame readFrame(GlReference::State& s, const RenderOptions& options) {
    if (s.samples > 0) {
        // The samples resolved as GL resolves them: a blit into a single-sample buffer.
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s.framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolveFramebuffer);
        glBlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, s.resolveFramebuffer);
    }
    Frame frame;
    frame.width = options.width;
    frame.height = options.height;
    frame.rgba.resize(std::size_t(options.width) * options.height * 4);
    std::vector<std::uint8_t> bottomUp(frame.rgba.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    if (glGetError() != GL_NO_ERROR) fail("GL reported an error");
    const std::size_t row = std::size_t(options.width) * 4;
    for (int y = 0; y < options.height; ++y)
        std::copy_n(&bottomUp[std::size_t(options.height - 1 - y) * row], row,
                    &frame.rgba[std::size_t(y) * row]);
    return frame;
}

}  // namespace

namespace {

const Material& materialOf(const Instance& instance, std::uint32_t material) {
    return instance.material ? *instance.material : instance.mesh->materials[material];
}

// The material's texture as GL's own: level 0's texels (row 0 at t = 0, as glTexImage2D takes
// them) with GL's glGenerateMipmap, GL_REPEAT, trilinear (GL_LINEAR_MIPMAP_LINEAR) or as the
// options say, GL_MODULATE (fixed function on unit 0; the phong program's `image`, on unit 2).
// Returns the texture object to delete, 0 for none.
GLuint bindTexture(const Material& m, const RenderOptions& options, GLuint program) {
    if (!m.texture || !options.textures) return 0;
    const TextureLevel& level = m.texture->levels.front();
    GLuint id = 0;
    if (program) glActiveTexture(GL_TEXTURE2);
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, level.width, level.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, level.rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    const TextureFilter filter = options.textureFilter.value_or(TextureFilter::trilinear);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    filter == TextureFilter::nearest  ? GL_NEAREST
                    : filter == TextureFilter::linear ? GL_LINEAR
                                                      : GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    filter == TextureFilter::nearest ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (program) {
        glUniform1i(glGetUniformLocation(program, "image"), 2);
        glUniform1i(glGetUniformLocation(program, "textured"), 1);
        glActiveTexture(GL_TEXTURE0);
        return id;
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    return id;
}

void setMaterial(const Material& m) {
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &m.ambient.x);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &m.diffuse.x);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &m.specular.x);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &m.emission.x);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

// A translucent triangle of the scene, and its centroid's eye-space depth (more negative:
// farther).
struct Piece {
    double depth;
    const Instance* instance;
    std::uint32_t triangle;
};

std::vector<Piece> translucentPieces(const Scene& scene) {
    const Camera& cam = scene.camera;
    const glm::dmat4 view =
        glm::lookAt(glm::dvec3(cam.eye), glm::dvec3(cam.target), glm::dvec3(cam.up));
    std::vector<Piece> pieces;
    for (const Instance& instance : scene.instances) {
        const Mesh& mesh = *instance.mesh;
        const glm::dmat4 modelView = view * glm::dmat4(instance.model);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const Material& m = materialOf(
                instance, mesh.triangleMaterials.empty() ? 0 : mesh.triangleMaterials[t]);
            if (!(m.diffuse.a < 1.0f)) continue;
            glm::dvec3 centroid(0.0);
            for (int k = 0; k < 3; ++k)
                centroid += glm::dvec3(mesh.positions[mesh.triangles[t][k]]);
            pieces.push_back({(modelView * glm::dvec4(centroid / 3.0, 1.0)).z, &instance, t});
        }
    }
    return pieces;
}

// Each piece in turn, immediate mode, lit by the current state (flat: its face's normal).
void drawPieces(const Scene& scene, const std::vector<Piece>& pieces, Shading shading) {
    for (const Piece& piece : pieces) {
        const Instance& instance = *piece.instance;
        const Mesh& mesh = *instance.mesh;
        loadModelView(scene.camera, instance);
        setMaterial(materialOf(
            instance, mesh.triangleMaterials.empty() ? 0 : mesh.triangleMaterials[piece.triangle]));
        const glm::uvec3 tri = mesh.triangles[piece.triangle];
        glm::dvec3 face = glm::cross(glm::dvec3(mesh.positions[tri.y] - mesh.positions[tri.x]),
                                     glm::dvec3(mesh.positions[tri.z] - mesh.positions[tri.x]));
        if (glm::length(face) > 0) face = glm::normalize(face);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; ++k) {
            if (shading == Shading::flat)
                glNormal3d(face.x, face.y, face.z);
            else
                glNormal3fv(&mesh.normals[tri[k]].x);
            glVertex3fv(&mesh.positions[tri[k]].x);
        }
        glEnd();
    }
}

// The Red Book's recipe for translucent surfaces ("3D Blending with the Depth Buffer"): after the
// opaque ones, the depth buffer read-only, every translucent triangle of the scene drawn from
// the farthest to the nearest (by its centroid's eye-space depth), blended by
// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).
void drawTranslucentSorted(const Scene& scene, const RenderOptions& options) {
    std::vector<Piece> pieces = translucentPieces(scene);
    std::stable_sort(pieces.begin(), pieces.end(),
                     [](const Piece& a, const Piece& b) { return a.depth < b.depth; });
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    drawPieces(scene, pieces, options.shading);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

GLuint newTexture(GLint format, int width, int height, GLenum dataFormat, GLenum type) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, format, width, height, 0, dataFormat, type, nullptr);
    return t;
}

// Depth peeling (Everitt, "Interactive Order-Independent Transparency", NVIDIA 2001): pass k
// draws every translucent triangle, in any order, against the opaque surfaces' depth, keeping
// only what lies behind layer k − 1, so each pass leaves the k-th nearest surface of every
// pixel; the layers are then blended back to front over the opaque image with
// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA). Exact per pixel, for surfaces that pass
// through each other too. Up to `maxLayers`, fewer when a pass draws nothing.
void peelTranslucent(GlReference::State& s, const Scene& scene, const RenderOptions& options,
                     GLuint phongProgram, int maxLayers) {
    const std::vector<Piece> pieces = translucentPieces(scene);
    if (pieces.empty()) return;
    const int w = options.width, h = options.height;
    if (!s.peelFramebuffer) {
        glGenFramebuffers(1, &s.peelFramebuffer);
        s.peelProgram = glCreateProgram();
        glAttachShader(s.peelProgram, compile(GL_FRAGMENT_SHADER, kPeelFragmentShader));
        glLinkProgram(s.peelProgram);
        GLint ok = 0;
        glGetProgramiv(s.peelProgram, GL_LINK_STATUS, &ok);
        if (!ok) fail("the peel program does not link");
    }
    if (s.peelWidth != w || s.peelHeight != h || int(s.layers.size()) < maxLayers) {
        if (s.peelDepth[0]) glDeleteTextures(2, s.peelDepth);
        if (!s.layers.empty()) glDeleteTextures(GLsizei(s.layers.size()), s.layers.data());
        for (GLuint& d : s.peelDepth)
            d = newTexture(GL_DEPTH_COMPONENT24, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
        s.layers.assign(std::size_t(maxLayers), 0);
        for (GLuint& l : s.layers) l = newTexture(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT);
        s.peelWidth = w, s.peelHeight = h;
    }
    const bool phong = options.shading == Shading::phong;
    const GLuint program = phong ? phongProgram : s.peelProgram;
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "previous"), 0);
    glUniform2f(glGetUniformLocation(program, "size"), float(w), float(h));
    if (phong) glUniform1i(glGetUniformLocation(program, "peel"), 1);
    // "Before the first layer": a depth of 0, behind which everything lies.
    glBindFramebuffer(GL_FRAMEBUFFER, s.peelFramebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, s.peelDepth[1], 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.layers[0], 0);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    GLuint query = 0;
    glGenQueries(1, &query);
    int peeled = 0;
    for (int k = 0; k < maxLayers; ++k) {
        const GLuint depth = s.peelDepth[k % 2], before = s.peelDepth[(k + 1) % 2];
        glBindFramebuffer(GL_FRAMEBUFFER, s.peelFramebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.layers[k], 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            fail("the peel framebuffer is incomplete");
        // This layer's depth starts as the opaque surfaces'.
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s.framebuffer);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, s.peelFramebuffer);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, before);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glBeginQuery(GL_SAMPLES_PASSED, query);
        drawPieces(scene, pieces, options.shading);
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint samples = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &samples);
        glBindTexture(GL_TEXTURE_2D, 0);
        if (samples == 0) break;
        peeled = k + 1;
    }
    glDeleteQueries(1, &query);
    if (phong) glUniform1i(glGetUniformLocation(program, "peel"), 0);  // for the next frame
    if (peeled == maxLayers) fail("more translucent layers than the reference peels");
    // The layers over the opaque image, the farthest first.
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glUseProgram(0);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int k = peeled - 1; k >= 0; --k) {
        glBindTexture(GL_TEXTURE_2D, s.layers[std::size_t(k)]);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0), glVertex2f(-1, -1);
        glTexCoord2f(1, 0), glVertex2f(1, -1);
        glTexCoord2f(1, 1), glVertex2f(1, 1);
        glTexCoord2f(0, 1), glVertex2f(-1, 1);
        glEnd();
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace

Frame GlReference::render(const Scene& scene, const RenderOptions& options, GlBlending blending) {
    State& s = *state_;
    beginFrame(s, options);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_DITHER);
    if (options.cullBackFaces) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }

    const Camera& cam = scene.camera;
    loadProjection(scene, options);

    // Lights: GL_POSITION and GL_SPOT_DIRECTION go through the modelview current at the call,
    // so world-space lights are given under the view matrix alone.
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &scene.lightModel.ambient.x);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, scene.lightModel.localViewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, scene.lightModel.twoSided);
    for (int i = 0; i < 8; ++i) glDisable(GLenum(GL_LIGHT0 + i));
    if (scene.lights.size() > 8) fail("more than 8 lights");
    const int lightCount = scene.lights.empty() ? 1 : int(scene.lights.size());
    if (scene.lights.empty()) {
        // GL's default LIGHT0 as its reference page gives it (earlier scenes changed it): white,
        // ambient 0, directional along +Z in eye space.
        const GLfloat position[] = {0, 0, 1, 0}, white[] = {1, 1, 1, 1}, black[] = {0, 0, 0, 1},
                      down[] = {0, 0, -1};
        glLoadIdentity();
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glLightfv(GL_LIGHT0, GL_AMBIENT, black);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
        glLightfv(GL_LIGHT0, GL_SPECULAR, white);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const GLenum id = GLenum(GL_LIGHT0 + i);
        glLoadIdentity();
        if (!l.eyeSpace)
            gluLookAt(cam.eye.x, cam.eye.y, cam.eye.z, cam.target.x, cam.target.y, cam.target.z,
                      cam.up.x, cam.up.y, cam.up.z);
        glEnable(id);
        glLightfv(id, GL_POSITION, &l.position.x);
        glLightfv(id, GL_AMBIENT, &l.ambient.x);
        glLightfv(id, GL_DIFFUSE, &l.diffuse.x);
        glLightfv(id, GL_SPECULAR, &l.specular.x);
        glLightfv(id, GL_SPOT_DIRECTION, &l.spotDirection.x);
        glLightf(id, GL_SPOT_EXPONENT, l.spotExponent);
        glLightf(id, GL_SPOT_CUTOFF, l.spotCutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.constantAttenuation);
        glLightf(id, GL_LINEAR_ATTENUATION, l.linearAttenuation);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadraticAttenuation);
    }

    const bool phong = options.shading == Shading::phong;
    if (phong) {
        glUseProgram(s.program);
        glUniform1i(glGetUniformLocation(s.program, "lightCount"), lightCount);
        glUniform1i(glGetUniformLocation(s.program, "localViewer"), scene.lightModel.localViewer);
        glUniform1i(glGetUniformLocation(s.program, "twoSided"), scene.lightModel.twoSided);
        glUniform1i(glGetUniformLocation(s.program, "phongSpecular"),
                    scene.lightModel.specular == SpecularModel::phong);
    } else {
        if (scene.lightModel.specular != SpecularModel::blinn)
            fail("fixed-function GL has only Blinn specular");
        glUseProgram(0);
        glShadeModel(options.shading == Shading::flat ? GL_FLAT : GL_SMOOTH);
    }

    const bool sorted = blending != GlBlending::off;  // the translucent drawn after
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    for (const Instance& instance : scene.instances) {
        loadModelView(cam, instance);
        const Uploaded& geometry = s.upload(instance.mesh, options.shading == Shading::flat);
        glBindBuffer(GL_ARRAY_BUFFER, geometry.positions);
        glVertexPointer(3, GL_FLOAT, 0, nullptr);
        glBindBuffer(GL_ARRAY_BUFFER, geometry.normals);
        glNormalPointer(GL_FLOAT, 0, nullptr);
        // Vertex colors as GL_COLOR_MATERIAL applies them to the ambient and diffuse.
        const bool colored = geometry.colors && options.vertexColors;
        if (colored) {
            glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            glEnableClientState(GL_COLOR_ARRAY);
            glBindBuffer(GL_ARRAY_BUFFER, geometry.colors);
            glColorPointer(4, GL_FLOAT, 0, nullptr);
        }
        if (phong) glUniform1i(glGetUniformLocation(s.program, "colorMaterial"), colored);
        if (geometry.uvs) {
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glBindBuffer(GL_ARRAY_BUFFER, geometry.uvs);
            glTexCoordPointer(2, GL_FLOAT, 0, nullptr);
        }
        if (geometry.indices) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, geometry.indices);
        for (const Uploaded::Range& range : geometry.ranges) {
            const Material& m = materialOf(instance, range.material);
            if (sorted && m.diffuse.a < 1.0f) continue;  // drawn after, sorted
            setMaterial(m);
            const GLuint texture =
                geometry.uvs ? bindTexture(m, options, phong ? s.program : 0) : 0;
            if (geometry.indices)
                glDrawElements(GL_TRIANGLES, GLsizei(range.count), GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(range.first * sizeof(GLuint)));
            else
                glDrawArrays(GL_TRIANGLES, GLint(range.first), GLsizei(range.count));
            if (texture) {
                if (phong) glUniform1i(glGetUniformLocation(s.program, "textured"), 0);
                glDisable(GL_TEXTURE_2D);
                glDeleteTextures(1, &texture);
            }
        }
        if (colored) {
            glDisableClientState(GL_COLOR_ARRAY);
            glDisable(GL_COLOR_MATERIAL);
        }
        if (geometry.uvs) glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    if (blending == GlBlending::sortedBackToFront) drawTranslucentSorted(scene, options);
    if (blending == GlBlending::depthPeeling) peelTranslucent(s, scene, options, s.program, 24);
    return readFrame(s, options);
}

Frame GlReference::renderLines(const Scene& scene, const RenderOptions& options,
                               bool hiddenRemoved) {
    State& s = *state_;
    beginFrame(s, options);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LINE_SMOOTH);
    glLineWidth(1.0f);
    loadProjection(scene, options);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (int pass = hiddenRemoved ? 0 : 1; pass < 2; ++pass) {
        if (pass == 0) {  // the surfaces, into depth only, pushed back
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
        } else {  // the lines, tested against them
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDisable(GL_POLYGON_OFFSET_FILL);
            if (hiddenRemoved) {
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(GL_LEQUAL);
            } else {
                glDisable(GL_DEPTH_TEST);
            }
            glColor4fv(&options.lines.color.x);
        }
        for (const Instance& instance : scene.instances) {
            loadModelView(scene.camera, instance);
            const Uploaded& geometry = s.upload(instance.mesh, false);
            glBindBuffer(GL_ARRAY_BUFFER, geometry.positions);
            glVertexPointer(3, GL_FLOAT, 0, nullptr);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, pass == 0 ? geometry.indices : geometry.edges);
            glDrawElements(
                pass == 0 ? GL_TRIANGLES : GL_LINES,
                GLsizei(pass == 0 ? geometry.triangleIndexCount : geometry.edgeIndexCount),
                GL_UNSIGNED_INT, nullptr);
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    return readFrame(s, options);
}

ImageDifference compareRgb(const Frame& a, const Frame& b, const std::vector<bool>* mask) {
    ImageDifference d;
    std::size_t pixels = 0;
    double sum = 0;
    std::size_t within = 0, within1 = 0;
    for (std::size_t i = 0, n = std::size_t(a.width) * a.height; i < n; ++i) {
        if (mask && !(*mask)[i]) continue;
        ++pixels;
        int worst = 0;
        for (int k = 0; k < 3; ++k) {
            const int delta = std::abs(int(a.rgba[4 * i + k]) - int(b.rgba[4 * i + k]));
            sum += delta;
            worst = std::max(worst, delta);
        }
        within += worst <= 2;
        within1 += worst <= 1;
        d.maxAbs = std::max(d.maxAbs, worst);
    }
    d.meanAbs = pixels ? sum / double(pixels * 3) : 0.0;
    d.fractionWithin2 = pixels ? double(within) / double(pixels) : 1.0;
    d.fractionWithin1 = pixels ? double(within1) / double(pixels) : 1.0;
    d.over2 = pixels - within;
    return d;
}

}  // namespace facet::testing
