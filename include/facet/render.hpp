// render(scene, options) → Frame: the whole pipeline behind one call.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <facet/huge_pages.hpp>
#include <facet/scene.hpp>
#include <facet/texture.hpp>

namespace facet {

// How surfaces are shaded. With none they are not drawn, but lines are still judged against them.
enum class Shading {
    none,
    flat,     // one color per face, lit with the face normal
    gouraud,  // GL_SMOOTH: lit at the vertices, colors interpolated
    phong,    // normals interpolated and renormalized, lit at every pixel
};

enum class FlatLighting {
    provokingVertex,  // as GL_FLAT: the lighting at the triangle's last vertex
    centroid,         // the lighting at the triangle's centroid
};

// Which edges are drawn.
enum class EdgeSet {
    none,
    feature,  // silhouettes, creases, borders, material boundaries (as outline)
    all,      // every edge (as hidden-line and wireframe)
};

// How the hidden parts of edges are drawn where visibility is decided.
enum class HiddenStyle { off, dashed, faint };

struct LineOptions {
    EdgeSet edges = EdgeSet::none;
    // Decide which parts of the edges the surfaces hide (false: a wire frame, every part drawn).
    bool removeHidden = true;
    HiddenStyle hidden = HiddenStyle::off;  // with removeHidden
    float width = 1.0f;                     // pixels, fractional; antialiased by coverage
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
    float creaseAngleDeg = 30.0f;  // an edge sharper than this is a crease
    bool intersections = false;    // also draw where surfaces pass through each other
    bool drawInImage = true;       // draw the lines into the frame's pixels
    bool polylines = false;        // also hand the drawing back as Frame's polylines (for SVG)
};

// How shaded surfaces find what lies between them and each light that casts shadows
// (Light::castsShadows). In a light's shadow, its diffuse and specular terms drop out and its
// ambient term stays; emission and the scene's ambient are unaffected.
enum class ShadowMethod {
    off,
    map,    // a depth map seen from the light, rasterized (directional: orthographic; point:
            // a cube; spot: a perspective map of its cone), its bias chosen from its resolution
    exact,  // a ray from every pixel to every light, through the scene's triangles (Embree)
};

struct ShadowOptions {
    ShadowMethod method = ShadowMethod::off;
    int mapSize = 0;        // texels on a side of each map; 0: chosen for the image size
    float softness = 0.0f;  // percentage-closer filtering radius in texels (0: hard)
};

// What a translucent surface's pixel writes in the alpha channel (its color is always the
// lecture's C = Cs·As + Cd·(1 − As), composited back to front).
enum class AlphaChannel {
    compositing,  // As + Ad·(1 − As): straight alpha of the surface over what lies behind it
    gl,           // As·As + Ad·(1 − As): glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
};

// Surfaces whose material's alpha (GL's diffuse alpha) is below 1 are translucent: each pixel
// keeps their fragments in front of the opaque surface it shows, sorted by depth (equal depths
// by submission order), and composites them back to front. Exact for any triangle order and
// for surfaces that pass through each other; a pixel with more than kBlendLayers of them
// keeps the nearest kBlendLayers exactly and merges the ones behind (Frame::blendMerged).
// Translucent surfaces cast no shadow and receive none.
struct BlendOptions {
    bool enabled = true;  // false: every surface opaque, as GL draws without GL_BLEND
    AlphaChannel alphaChannel = AlphaChannel::compositing;
};
inline constexpr int kBlendLayers = 16;

// The largest shadow map side, and the widest filter.
inline constexpr int kMaxShadowMapSize = 16384;
inline constexpr float kMaxShadowSoftness = 16.0f;

// The largest image side facet renders; bigger requests are refused before anything is allocated.
inline constexpr int kMaxImageSide = 16384;

// Buffers of the surface seen at each pixel center, besides the image (what a dataset of
// renders needs: metric depth, normals, instance masks). They come from the nearest opaque
// surface the frame rasterizes (where Frame::depth is below 1), at the pixel center whatever
// RenderOptions::samples says, and are never blended: translucent surfaces do not change them,
// and a wire frame, which rasterizes none, has none.
struct SurfaceBuffers {
    bool eyeDepth = false;  // Frame::eyeDepth
    bool normals = false;   // Frame::normals
    bool ids = false;       // Frame::instanceId and Frame::triangleId
    bool any() const { return eyeDepth || normals || ids; }
};

struct RenderOptions {
    int width = 800;
    int height = 600;
    Shading shading = Shading::gouraud;
    FlatLighting flatLighting = FlatLighting::provokingVertex;
    bool cullBackFaces = false;  // GL_CULL_FACE with GL_BACK, counter-clockwise front
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    LineOptions lines;
    ShadowOptions shadows;  // with a shading mode
    BlendOptions blending;  // with a shading mode
    // Samples a pixel (1, 2, 4, 8 or 16): with more than one, shaded surfaces are multisampled
    // as GL_MULTISAMPLE draws them (coverage and depth per sample, the color shaded once a pixel
    // at its center) and resolved by the samples' average. Frame::depth, the item buffer and
    // the lines stay those of the pixel centers; translucent surfaces are blended over the
    // resolved image at the pixel centers (their own edges are not antialiased). Not with
    // shadows.
    int samples = 1;
    // Meshes' vertex colors (Mesh::colors) as their ambient and diffuse, as
    // glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) lights them; false: the
    // materials alone.
    bool vertexColors = true;
    // Materials' textures (Material::texture) on meshes with texture coordinates, each texel
    // multiplying the lit color and alpha (GL_MODULATE); false: none.
    bool textures = true;
    // How texels are filtered: as each texture's own sampler says (a glTF file's), trilinear
    // where it says nothing; or this filter for every texture.
    std::optional<TextureFilter> textureFilter;
    SurfaceBuffers buffers;  // none by default
    int threads = 0;         // 0: every core this process may use; more than that are not started
    // Only these rows of the width × height image (count 0: every row). The frame then holds
    // just them, and its polylines, still in the whole image's coordinates, are cut to them:
    // an image drawn band by band needs the memory of one band (as `facet render` draws a
    // large image), and its bands put together show what the whole frame would.
    struct Rows {
        int first = 0;
        int count = 0;
    } rows;

    bool drawsLines() const { return lines.edges != EdgeSet::none; }
    // Whether lines are judged against the surfaces (which are then rasterized, seen or not).
    bool decidesVisibility() const { return drawsLines() && lines.removeHidden; }
    // A line drawing: lines and no shaded surface (what SVG can hold).
    bool isLineDrawing() const { return shading == Shading::none && drawsLines(); }
    bool drawsShadows() const {
        return shadows.method != ShadowMethod::off && shading != Shading::none;
    }
};

// The classic ways of drawing a mesh, each a choice of shading and of lines.
enum class RenderMode {
    wireframe,   // every edge, hidden ones too
    hiddenLine,  // every edge, only its visible parts
    outline,     // silhouettes, creases, borders and material boundaries, only visible parts
    flat,
    gouraud,
    phong,
};

inline bool isLineMode(RenderMode mode) {
    return mode == RenderMode::wireframe || mode == RenderMode::hiddenLine ||
           mode == RenderMode::outline;
}

// Sets options.shading and which edges options.lines draws (and whether it removes hidden
// parts) as `mode` draws them; the line style is left as it is.
void applyMode(RenderOptions& options, RenderMode mode);

// Polylines in image coordinates (pixels, origin at the top-left corner, y down): polyline i
// runs through points[offsets[i]] … points[offsets[i + 1] − 1].
struct Polylines {
    std::vector<glm::vec2> points;
    std::vector<std::uint32_t> offsets;
    std::size_t count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    void clear() { points.clear(), offsets.clear(); }
};

// A rendered image: RGBA8, rows top to bottom, and window-space depth in [0, 1]. With
// LineOptions::polylines, also the line drawing as vectors: each edge piece once, chained where
// pieces meet. Of a band (RenderOptions::rows), the frame holds the band's rows, and firstRow
// says which row of the image its first row is.
struct Frame {
    int width = 0;
    int height = 0;    // rows in the frame
    int firstRow = 0;  // of the image
    // On huge pages, and resized without zeroing (facet/huge_pages.hpp): the renderer writes
    // every pixel, each thread its own tiles, and a first frame's fresh pages are faulted in
    // by all of them at once.
    HugePageVector<std::uint8_t> rgba;  // width * height * 4
    HugePageVector<float> depth;        // width * height, 1 where nothing was drawn
    // As RenderOptions::buffers asks for them (else empty), width * height each, from the
    // surface at each pixel center:
    // its distance in front of the eye along the view axis (−z in eye space), in scene units,
    // for orthographic views too; 0 where nothing was drawn.
    HugePageVector<float> eyeDepth;
    // Its unit world-space normal, 3 floats a pixel: the vertex normals interpolated at the
    // center (perspective-correct, as phong interpolates them) for gouraud and phong, the face
    // normal otherwise; as the mesh has it, not turned toward the eye; 0 where nothing was drawn.
    HugePageVector<float> normals;
    // Its instance (index into Scene::instances) and triangle (index into that instance's
    // Mesh::triangles); −1 where nothing was drawn.
    HugePageVector<std::int32_t> instanceId, triangleId;
    Polylines visibleLines;
    Polylines hiddenLines;  // only with a hidden style
    // Pixels with more translucent fragments than kBlendLayers, whose farthest were merged.
    std::size_t blendMerged = 0;

    const std::uint8_t* pixel(int x, int y) const {
        return &rgba[(std::size_t(y) * width + x) * 4];
    }
};

// Throws facet::Error (subject "image size") for a size facet does not render.
void validateImageSize(int width, int height);

// Throws facet::Error (subject "shadows") for shadow options facet cannot draw: shadows without
// shaded surfaces, a map size outside [0, kMaxShadowMapSize], a softness outside
// [0, kMaxShadowSoftness].
void validateShadowOptions(const RenderOptions& options);

// The threads a render asked for `requested` (RenderOptions::threads) runs on: every core this
// process may use for 0, and never more.
int renderThreads(int requested);

// The rows options.rows asks for, as a range [first, first + count) of the image (every row
// for count 0); throws facet::Error (subject "image rows") for rows outside the image.
RenderOptions::Rows rowsToRender(const RenderOptions& options);

// Keeps the buffers and per-frame work areas between frames, so rendering N frames of a scene
// allocates once.
class Renderer {
  public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws a frame into the renderer's buffers and returns it; it stays valid until the next
    // call, unless kept.
    const Frame& render(const Scene& scene, const RenderOptions& options);

    // The frame the last render drew, to keep as long as you like: while anyone holds it the
    // next render draws into buffers of its own, and once every holder lets go the renderer's
    // buffers are reused again. (No copy: what Python hands out as numpy views.)
    std::shared_ptr<const Frame> keepFrame() const;
    // The frame the last render drew, moved out (copied only when someone keeps it).
    Frame takeFrame();

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// One frame, for callers that render once.
Frame render(const Scene& scene, const RenderOptions& options);

}  // namespace facet
