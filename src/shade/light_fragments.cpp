#include "shade/light_fragments.hpp"

// Compiled once per SIMD target; lightFragments() dispatches to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shade/light_fragments.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
// (after highway.h, re-included for each target: clang-format must not sort it first)
// clang-format off
#include <hwy/contrib/math/math-inl.h>
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace facet::shade::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// A vector of three components, one lane per fragment.
template <class V>
struct Vec3 {
    V x, y, z;
};

// glm's dot: (x·x' + y·y') + z·z'.
template <class V>
V Dot(const Vec3<V>& a, const Vec3<V>& b) {
    return hn::Add(hn::Add(hn::Mul(a.x, b.x), hn::Mul(a.y, b.y)), hn::Mul(a.z, b.z));
}

template <class V>
Vec3<V> Scaled(const Vec3<V>& a, V s) {
    return {hn::Mul(a.x, s), hn::Mul(a.y, s), hn::Mul(a.z, s)};
}

template <class D>
Vec3<hn::Vec<D>> Broadcast(D d, glm::vec3 v) {
    return {hn::Set(d, v.x), hn::Set(d, v.y), hn::Set(d, v.z)};
}

// std::pow(x, s) for x ≥ 0, with GL's 0^0 = 1: exp(s·ln x). Below 2^−100 x counts as 0 (its
// power is below 2^−100 for s ≥ 1; ln is not defined for subnormal lanes).
template <class D, class V>
V Power(D d, V x, float s) {
    if (s == 0.0f) return hn::Set(d, 1.0f);
    const V tiny = hn::Set(d, 7.8886091e-31f);  // 2^−100
    const auto positive = hn::Gt(x, tiny);
    const V safe = hn::IfThenElse(positive, x, hn::Set(d, 1.0f));
    return hn::IfThenElseZero(positive, hn::Exp(d, hn::Mul(hn::Set(d, s), hn::Log(d, safe))));
}

// The lit color of lanes at eye-space points p with unit normals n, clamped to [0, 1]:
// evaluateLighting's arithmetic in its order. With `color`, each lane's vertex color is its
// ambient and diffuse (withColor).
template <class D, class V = hn::Vec<D>>
Vec3<V> LitColor(D d, const Lighting& lighting, const SurfaceMaterial& m, const Vec3<V>& p,
                 const Vec3<V>& n, const Vec3<V>* color = nullptr) {
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    Vec3<V> c = Broadcast(d, m.emissionAndAmbient);
    if (color) {  // e_cm + c·a_cs
        const Vec3<V> e = Broadcast(d, m.emission), a = Broadcast(d, lighting.sceneAmbient);
        c = {hn::Add(e.x, hn::Mul(color->x, a.x)), hn::Add(e.y, hn::Mul(color->y, a.y)),
             hn::Add(e.z, hn::Mul(color->z, a.z))};
    }
    Vec3<V> toEye{zero, zero, one};
    if (lighting.localViewer) {
        const Vec3<V> back{hn::Neg(p.x), hn::Neg(p.y), hn::Neg(p.z)};
        toEye = Scaled(back, hn::Div(one, hn::Sqrt(Dot(back, back))));  // glm::normalize
    }
    for (const EyeLight& light : lighting.lights) {
        Vec3<V> toLight = Broadcast(d, light.position);
        V attenuation = one;
        if (light.positional) {
            toLight = {hn::Sub(toLight.x, p.x), hn::Sub(toLight.y, p.y), hn::Sub(toLight.z, p.z)};
            const V distance = hn::Sqrt(Dot(toLight, toLight));
            toLight = {hn::Div(toLight.x, distance), hn::Div(toLight.y, distance),
                       hn::Div(toLight.z, distance)};
            attenuation = hn::Div(
                one, hn::Add(hn::Set(d, light.k0),
                             hn::Mul(distance, hn::Add(hn::Set(d, light.k1),
                                                       hn::Mul(distance, hn::Set(d, light.k2))))));
        }
        auto inCone = hn::Eq(zero, zero);
        if (light.spot) {
            const Vec3<V> from{hn::Neg(toLight.x), hn::Neg(toLight.y), hn::Neg(toLight.z)};
            const V cosAngle = Dot(from, Broadcast(d, light.spotDirection));
            inCone = hn::Ge(cosAngle, hn::Set(d, light.spotCosCutoff));
            attenuation =
                hn::Mul(attenuation, Power(d, hn::Max(cosAngle, zero), light.spotExponent));
        }
        const glm::vec3 ambient = m.ambient * light.ambient;
        Vec3<V> term = Broadcast(d, ambient);
        if (color)
            term = {hn::Mul(color->x, hn::Set(d, light.ambient.x)),
                    hn::Mul(color->y, hn::Set(d, light.ambient.y)),
                    hn::Mul(color->z, hn::Set(d, light.ambient.z))};
        const V nDotL = Dot(n, toLight);
        const auto lit = hn::Gt(nDotL, zero);
        V highlight;
        if (lighting.specularModel == SpecularModel::blinn) {
            const Vec3<V> half{hn::Add(toLight.x, toEye.x), hn::Add(toLight.y, toEye.y),
                               hn::Add(toLight.z, toEye.z)};
            highlight = Dot(n, Scaled(half, hn::Div(one, hn::Sqrt(Dot(half, half)))));
        } else {
            const V twice = hn::Mul(hn::Set(d, 2.0f), nDotL);
            const Vec3<V> reflected{hn::Sub(hn::Mul(twice, n.x), toLight.x),
                                    hn::Sub(hn::Mul(twice, n.y), toLight.y),
                                    hn::Sub(hn::Mul(twice, n.z), toLight.z)};
            highlight = Dot(toEye, reflected);
        }
        const V power = Power(d, hn::Max(highlight, zero), m.shininess);
        // term += (n·L)·d_cm·d_cli, then += power·s_cm·s_cli, where n·L > 0
        auto add = [&](V& t, V scale, V material, float lightColor) {
            const V product = hn::Mul(hn::Mul(scale, material), hn::Set(d, lightColor));
            t = hn::IfThenElse(lit, hn::Add(t, product), t);
        };
        const Vec3<V> diffuse = color ? *color : Broadcast(d, m.diffuse);
        const Vec3<V> specular = Broadcast(d, m.specular);
        add(term.x, nDotL, diffuse.x, light.diffuse.x);
        add(term.y, nDotL, diffuse.y, light.diffuse.y);
        add(term.z, nDotL, diffuse.z, light.diffuse.z);
        add(term.x, power, specular.x, light.specular.x);
        add(term.y, power, specular.y, light.specular.y);
        add(term.z, power, specular.z, light.specular.z);
        c = {hn::IfThenElse(inCone, hn::Add(c.x, hn::Mul(attenuation, term.x)), c.x),
             hn::IfThenElse(inCone, hn::Add(c.y, hn::Mul(attenuation, term.y)), c.y),
             hn::IfThenElse(inCone, hn::Add(c.z, hn::Mul(attenuation, term.z)), c.z)};
    }
    return {hn::Min(hn::Max(c.x, zero), one), hn::Min(hn::Max(c.y, zero), one),
            hn::Min(hn::Max(c.z, zero), one)};
}

void LightFragments(const Lighting& lighting, const SurfaceMaterial& m, const PhongCorners& corners,
                    FragmentBlock& block, std::size_t count) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    const V zero = hn::Zero(d);
    const Vec3<V> p0 = Broadcast(d, corners.position[0]), p1 = Broadcast(d, corners.position[1]),
                  p2 = Broadcast(d, corners.position[2]);
    const Vec3<V> n0 = Broadcast(d, corners.normal[0]), n1 = Broadcast(d, corners.normal[1]),
                  n2 = Broadcast(d, corners.normal[2]);
    // w0·a + w1·b + w2·c, summed in glm's order
    auto interpolate = [&](V w0, V w1, V w2, const Vec3<V>& a, const Vec3<V>& b,
                           const Vec3<V>& c) -> Vec3<V> {
        auto sum = [&](V ka, V kb, V kc) {
            return hn::Add(hn::Add(hn::Mul(w0, ka), hn::Mul(w1, kb)), hn::Mul(w2, kc));
        };
        return {sum(a.x, b.x, c.x), sum(a.y, b.y, c.y), sum(a.z, b.z, c.z)};
    };
    const std::size_t lanes = hn::Lanes(d);
    for (std::size_t i = 0; i < count; i += lanes) {
        const V w0 = hn::Load(d, block.w0 + i), w1 = hn::Load(d, block.w1 + i),
                w2 = hn::Load(d, block.w2 + i);
        const Vec3<V> p = interpolate(w0, w1, w2, p0, p1, p2);
        Vec3<V> n = interpolate(w0, w1, w2, n0, n1, n2);
        const V len = hn::Sqrt(Dot(n, n));
        const auto nonzero = hn::Gt(len, zero);
        n = {hn::IfThenElse(nonzero, hn::Div(n.x, len), n.x),
             hn::IfThenElse(nonzero, hn::Div(n.y, len), n.y),
             hn::IfThenElse(nonzero, hn::Div(n.z, len), n.z)};
        if (corners.flip) n = {hn::Neg(n.x), hn::Neg(n.y), hn::Neg(n.z)};
        Vec3<V> color;
        if (corners.colored)
            color = interpolate(w0, w1, w2, Broadcast(d, corners.color[0]),
                                Broadcast(d, corners.color[1]), Broadcast(d, corners.color[2]));

        const Vec3<V> c = LitColor(d, lighting, m, p, n, corners.colored ? &color : nullptr);
        hn::Store(c.x, d, block.r + i);
        hn::Store(c.y, d, block.g + i);
        hn::Store(c.z, d, block.b + i);
    }
}

void LightPoints(const Lighting& lighting, const SurfaceMaterial& m, PointBlock& block,
                 std::size_t count, bool colored) {
    const hn::ScalableTag<float> d;
    using V = hn::Vec<decltype(d)>;
    for (std::size_t i = 0; i < count; i += hn::Lanes(d)) {
        const Vec3<V> p{hn::Load(d, block.px + i), hn::Load(d, block.py + i),
                        hn::Load(d, block.pz + i)};
        const Vec3<V> n{hn::Load(d, block.nx + i), hn::Load(d, block.ny + i),
                        hn::Load(d, block.nz + i)};
        Vec3<V> color;
        if (colored)
            color = {hn::Load(d, block.cr + i), hn::Load(d, block.cg + i),
                     hn::Load(d, block.cb + i)};
        const Vec3<V> c = LitColor(d, lighting, m, p, n, colored ? &color : nullptr);
        hn::Store(c.x, d, block.r + i);
        hn::Store(c.y, d, block.g + i);
        hn::Store(c.z, d, block.b + i);
    }
}

}  // namespace facet::shade::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::shade {

HWY_EXPORT(LightFragments);
HWY_EXPORT(LightPoints);

void lightFragments(const Lighting& lighting, const SurfaceMaterial& material,
                    const PhongCorners& corners, FragmentBlock& block, std::size_t count) {
    HWY_DYNAMIC_DISPATCH(LightFragments)(lighting, material, corners, block, count);
}

void lightPoints(const Lighting& lighting, const SurfaceMaterial& material, PointBlock& block,
                 std::size_t count, bool colored) {
    HWY_DYNAMIC_DISPATCH(LightPoints)(lighting, material, block, count, colored);
}

}  // namespace facet::shade
#endif
