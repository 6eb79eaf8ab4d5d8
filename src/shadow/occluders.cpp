#include "shadow/occluders.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <embree3/rtcore.h>

#include <facet/error.hpp>

namespace facet::shadow {

struct Occluders::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    RTCGeometry mesh = nullptr;  // attached to the scene; its buffers kept from build to build
    std::size_t vertices = 0, triangles = 0;
    ~Embree() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

Occluders::Occluders() = default;

// The Embree device and scene, started by the first build: a renderer that draws no exact
// shadow never starts Embree.
Occluders::Embree& Occluders::started() {
    if (embree_) return *embree_;
    auto e = std::make_unique<Embree>();
    e->device = rtcNewDevice(nullptr);
    if (!e->device)
        throw Error("shadows", std::string("Embree could not start: error ") +
                                   std::to_string(int(rtcGetDeviceError(nullptr))));
    e->scene = rtcNewScene(e->device);
    // Robust: no optimization that loses accuracy, so that no ray slips between two triangles
    // sharing an edge. Dynamic, low quality: built every frame, by Embree's fast (Morton)
    // builder, into memory kept from the last build (a fresh BVH's pages cost as much again).
    rtcSetSceneFlags(e->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(e->scene, RTC_BUILD_QUALITY_LOW);
    embree_ = std::move(e);
    return *embree_;
}

Occluders::~Occluders() = default;
Occluders::Occluders(Occluders&&) noexcept = default;
Occluders& Occluders::operator=(Occluders&&) noexcept = default;

void Occluders::build(const glm::vec3* positions, std::size_t positionCount,
                      const glm::uvec3* triangles, std::size_t triangleCount) {
    Embree& e = started();
    auto finite = [&](std::uint32_t v) {
        return v < positionCount && std::isfinite(positions[v].x + positions[v].y + positions[v].z);
    };
    std::vector<glm::uvec3> kept;
    kept.reserve(triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t)
        if (finite(triangles[t].x) && finite(triangles[t].y) && finite(triangles[t].z))
            kept.push_back(triangles[t]);
    if (e.mesh && (kept.empty() || e.vertices != positionCount || e.triangles != kept.size())) {
        rtcDetachGeometry(e.scene, 0);
        e.mesh = nullptr;
    }
    if (!kept.empty()) {
        if (!e.mesh) {
            e.mesh = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
            rtcSetNewGeometryBuffer(e.mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), positionCount);
            rtcSetNewGeometryBuffer(e.mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(std::uint32_t), kept.size());
            rtcSetGeometryBuildQuality(e.mesh, RTC_BUILD_QUALITY_LOW);
            rtcAttachGeometryByID(e.scene, e.mesh, 0);
            rtcReleaseGeometry(e.mesh);  // the scene holds it
            e.vertices = positionCount;
            e.triangles = kept.size();
        }
        auto* vertices =
            static_cast<float*>(rtcGetGeometryBufferData(e.mesh, RTC_BUFFER_TYPE_VERTEX, 0));
        for (std::size_t v = 0; v < positionCount; ++v)
            for (int k = 0; k < 3; ++k)
                vertices[3 * v + k] = std::isfinite(positions[v][k]) ? positions[v][k] : 0.0f;
        auto* indices =
            static_cast<std::uint32_t*>(rtcGetGeometryBufferData(e.mesh, RTC_BUFFER_TYPE_INDEX, 0));
        for (std::size_t t = 0; t < kept.size(); ++t)
            for (int k = 0; k < 3; ++k) indices[3 * t + k] = kept[t][k];
        rtcUpdateGeometryBuffer(e.mesh, RTC_BUFFER_TYPE_VERTEX, 0);
        rtcUpdateGeometryBuffer(e.mesh, RTC_BUFFER_TYPE_INDEX, 0);
        rtcCommitGeometry(e.mesh);
    }
    rtcCommitScene(e.scene);
    built_ = true;
}

bool Occluders::occluded(glm::vec3 origin, glm::vec3 toLight, bool positional) const {
    if (!built_) return false;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
    // Toward a positional light the segment, unnormalized, up to just short of the light (Embree
    // promises nothing for hits at tfar exactly); toward a directional one, a ray to infinity.
    const glm::vec3 direction = positional ? toLight - origin : toLight;
    ray.dir_x = direction.x, ray.dir_y = direction.y, ray.dir_z = direction.z;
    ray.tnear = 0.0f;
    ray.tfar = positional ? 1.0f - 1e-5f : std::numeric_limits<float>::infinity();
    ray.mask = std::numeric_limits<unsigned>::max();
    ray.flags = 0;
    rtcOccluded1(embree_->scene, &context, &ray);
    return ray.tfar < 0.0f;  // −inf where something was hit
}

}  // namespace facet::shadow
