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
    ~Embree() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

Occluders::Occluders() : embree_(std::make_unique<Embree>()) {
    embree_->device = rtcNewDevice(nullptr);
    if (!embree_->device)
        throw Error("shadows", std::string("Embree could not start: error ") +
                                   std::to_string(int(rtcGetDeviceError(nullptr))));
}

Occluders::~Occluders() = default;
Occluders::Occluders(Occluders&&) noexcept = default;
Occluders& Occluders::operator=(Occluders&&) noexcept = default;

void Occluders::build(const glm::vec3* positions, std::size_t positionCount,
                      const glm::uvec3* triangles, std::size_t triangleCount) {
    if (embree_->scene) rtcReleaseScene(embree_->scene), embree_->scene = nullptr;
    RTCScene scene = rtcNewScene(embree_->device);
    // Robust: no optimization that loses accuracy, so that no ray slips between two triangles
    // sharing an edge.
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    auto finite = [&](std::uint32_t v) {
        return v < positionCount && std::isfinite(positions[v].x + positions[v].y + positions[v].z);
    };
    std::vector<glm::uvec3> kept;
    kept.reserve(triangleCount);
    for (std::size_t t = 0; t < triangleCount; ++t)
        if (finite(triangles[t].x) && finite(triangles[t].y) && finite(triangles[t].z))
            kept.push_back(triangles[t]);
    if (!kept.empty()) {
        RTCGeometry mesh = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), positionCount));
        for (std::size_t v = 0; v < positionCount; ++v)
            for (int k = 0; k < 3; ++k)
                vertices[3 * v + k] = std::isfinite(positions[v][k]) ? positions[v][k] : 0.0f;
        auto* indices = static_cast<std::uint32_t*>(
            rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(std::uint32_t), kept.size()));
        for (std::size_t t = 0; t < kept.size(); ++t)
            for (int k = 0; k < 3; ++k) indices[3 * t + k] = kept[t][k];
        rtcCommitGeometry(mesh);
        rtcAttachGeometry(scene, mesh);
        rtcReleaseGeometry(mesh);
    }
    rtcCommitScene(scene);
    embree_->scene = scene;
}

bool Occluders::occluded(glm::vec3 origin, glm::vec3 toLight, bool positional) const {
    if (!embree_->scene) return false;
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
