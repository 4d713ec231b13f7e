// The light evaluation of the lit models (material.h), written once for one fragment and for a
// vector of them: templates over an arithmetic M (lighting.h's ScalarMath, float, or the Highway
// lanes of raster/lit_rows.cpp, which includes this file inside each SIMD target's
// namespace). The operations and their order are glm's (dot, normalize, min, max, clamp, mix),
// so that the scalar instantiation gives the bits the glm code gave and every target gives the
// scalar bits. No include guard, on purpose: it is included once per target; include lighting.h
// anywhere else.
//
// M provides V (float or a vector of floats), k(c) (the constant c), less(a, b) (a < b),
// select(m, a, b) (m ? a : b), neg (flipping the sign bit, as glm's unary minus), sqrt, and
// pow(x, e) (std::pow per lane, for Blinn-Phong), and V has + - * /.
// NOLINT(llvm-header-guard)

// A glm::vec3 of lanes. Its operations are free templates, not members or hidden friends: GCC
// compiles those without the SIMD target's attributes.
template <class M> struct V3 { typename M::V x, y, z; };

template <class M> V3<M> constant(const glm::vec3& c) {
    return {M::k(c.x), M::k(c.y), M::k(c.z)};
}
template <class M> V3<M> operator+(const V3<M>& a, const V3<M>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class M> V3<M> operator-(const V3<M>& a, const V3<M>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class M> V3<M> operator*(const V3<M>& a, const V3<M>& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
template <class M> V3<M> operator*(const V3<M>& a, typename M::V s) {
    return {a.x * s, a.y * s, a.z * s};
}
template <class M> V3<M> operator-(const V3<M>& a) {
    return {M::neg(a.x), M::neg(a.y), M::neg(a.z)};
}

// glm's max and min: (x < y) ? y : x and (y < x) ? y : x, which decide NaNs as glm does.
template <class M> typename M::V maxOf(typename M::V x, typename M::V y) {
    return M::select(M::less(x, y), y, x);
}
template <class M> typename M::V minOf(typename M::V x, typename M::V y) {
    return M::select(M::less(y, x), y, x);
}
template <class M> typename M::V clampOf(typename M::V x, float lo, float hi) {
    return minOf<M>(maxOf<M>(x, M::k(lo)), M::k(hi));
}
// glm::dot: the products, then (x + y) + z.
template <class M> typename M::V dot(const V3<M>& a, const V3<M>& b) {
    const V3<M> p = a * b;
    return p.x + p.y + p.z;
}
// glm::normalize: v * (1 / sqrt(dot(v, v))).
template <class M> V3<M> normalize(const V3<M>& v) {
    return v * (M::k(1.0f) / M::sqrt(dot<M>(v, v)));
}

template <class M> struct Sample {
    V3<M> toLight;   // unit
    V3<M> radiance;  // incident
};

// Point lights fall off with inverse square distance, windowed by Karis 2013's smooth window
// (1 - (d/r)^4)^2, exactly zero from d = r on (lights.h).
template <class M> Sample<M> sample(const PointLight& light, const V3<M>& p) {
    using V = typename M::V;
    const V3<M> d = constant<M>(light.position) - p;
    const V dist2 = maxOf<M>(dot<M>(d, d), M::k(1e-8f));
    V window = M::k(1.0f);
    if (light.range > 0.0f) {
        const V r = dist2 / M::k(light.range * light.range);
        const V w = clampOf<M>(M::k(1.0f) - r * r, 0.0f, 1.0f);
        window = w * w;
    }
    return {d * (M::k(1.0f) / M::sqrt(dist2)),
            constant<M>(light.color) * (M::k(light.intensity) * window / dist2)};
}

// Full intensity inside the inner cone, falling to zero at the outer one as
// ((cos - cos outer) / (cos inner - cos outer))^2.
template <class M> Sample<M> sample(const SpotLight& light, const V3<M>& p) {
    using V = typename M::V;
    Sample<M> s =
        sample<M>(PointLight{light.position, light.color, light.intensity, light.range}, p);
    const V t =
        clampOf<M>((dot<M>(-s.toLight, constant<M>(light.direction)) - M::k(light.cosOuter)) /
                       M::k(light.cosInner - light.cosOuter),
                   0.0f, 1.0f);
    s.radiance = s.radiance * (t * t);
    return s;
}

template <class M> Sample<M> sample(const DirectionalLight& light, const V3<M>&) {
    return {-normalize<M>(constant<M>(light.direction)),
            constant<M>(light.color) * M::k(light.intensity)};
}

// Sums brdf(toLight, cos) * incident radiance * cos over the lights (Lights::forEachLight, in
// its order) that face the surface, cos > 0.
template <class M, class Lights, class Brdf>
V3<M> accumulateLights(const Lights& lights, const V3<M>& p, const V3<M>& n, Brdf&& brdf) {
    using V = typename M::V;
    V3<M> sum{M::k(0.0f), M::k(0.0f), M::k(0.0f)};
    lights.forEachLight([&](const auto& light) {
        const Sample<M> s = sample<M>(light, p);
        const V cosTheta = dot<M>(n, s.toLight);
        const auto faces = M::less(M::k(0.0f), cosTheta);
        const V3<M> next = sum + brdf(s.toLight, cosTheta) * s.radiance * cosTheta;
        sum = {M::select(faces, next.x, sum.x), M::select(faces, next.y, sum.y),
               M::select(faces, next.z, sum.z)};
    });
    return sum;
}

// What light evaluation reads of a Surface (fragment.h).
template <class M> struct SurfaceOf {
    V3<M> baseColor, emissive, normal;
    typename M::V roughness, metallic;
};

// Diffuse base / pi.
template <class M, class Lights>
V3<M> lambert(const SurfaceOf<M>& s, const V3<M>& position, const Lights& lights,
              const glm::vec3& ambient) {
    const V3<M> diffuse = s.baseColor * M::k(kInvPi);
    const V3<M> lit = accumulateLights<M>(lights, position, s.normal,
                                          [&](const V3<M>&, typename M::V) { return diffuse; });
    return s.emissive + s.baseColor * constant<M>(ambient) + lit;
}

// Energy-normalised Blinn-Phong: diffuse base / pi plus specular (n+8) / (8 pi) cos(n, h)^n.
template <class M, class Lights>
V3<M> blinnPhong(const BlinnPhongMaterial& m, const SurfaceOf<M>& s, const V3<M>& position,
                 const Lights& lights, const glm::vec3& ambient, const glm::vec3& eye) {
    const V3<M> v = normalize<M>(constant<M>(eye) - position);
    const V3<M> diffuse = s.baseColor * M::k(kInvPi);
    const float norm = (m.shininess + 8.0f) * (kInvPi / 8.0f);
    const V3<M> specular = constant<M>(m.specular);
    const V3<M> lit =
        accumulateLights<M>(lights, position, s.normal, [&](const V3<M>& l, typename M::V) {
            const V3<M> h = normalize<M>(l + v);
            const typename M::V nh = maxOf<M>(dot<M>(s.normal, h), M::k(0.0f));
            return diffuse + specular * (M::k(norm) * M::pow(nh, m.shininess));
        });
    return s.emissive + s.baseColor * constant<M>(ambient) + lit;
}

// Karis 2013: Lambert diffuse and GGX specular with Schlick's Fresnel and the Smith-Schlick-GGX
// geometry term; the terms that do not depend on the light (F0, alpha, k, n.v and its geometry
// factor) once per fragment, as seed 000 §4.4 factors them out of the light loop.
template <class M, class Lights>
V3<M> pbr(const SurfaceOf<M>& s, const V3<M>& position, const Lights& lights,
          const glm::vec3& ambient, const glm::vec3& eye) {
    using V = typename M::V;
    const V one = M::k(1.0f);
    const V3<M> v = normalize<M>(constant<M>(eye) - position);
    const V3<M>& n = s.normal;
    const V nv = maxOf<M>(dot<M>(n, v), M::k(1e-4f));
    const V alpha = maxOf<M>(s.roughness * s.roughness, M::k(1e-3f));
    const V a2 = alpha * alpha;
    const V k = (s.roughness + one) * (s.roughness + one) / M::k(8.0f);
    const V gv = nv / (nv * (one - k) + k);
    // glm::mix(vec3(0.04), base, metallic): x (1 - a) + y a.
    const V3<M> f0 = constant<M>(glm::vec3(0.04f)) * (one - s.metallic) + s.baseColor * s.metallic;
    const V3<M> diffuse = s.baseColor * ((one - s.metallic) * M::k(kInvPi));
    const V3<M> lit = accumulateLights<M>(lights, position, n, [&](const V3<M>& l, V nl) {
        const V3<M> h = normalize<M>(l + v);
        const V nh = maxOf<M>(dot<M>(n, h), M::k(0.0f));
        const V vh = maxOf<M>(dot<M>(v, h), M::k(0.0f));
        const V q = nh * nh * (a2 - one) + one;
        const V d = a2 / (M::k(glm::pi<float>()) * q * q);
        const V g = gv * (nl / (nl * (one - k) + k));
        const V c = one - vh, c2 = c * c;
        const V3<M> f = f0 + (constant<M>(glm::vec3(1.0f)) - f0) * (c2 * c2 * c);
        return diffuse + f * (d * g / (M::k(4.0f) * nl * nv));
    });
    return s.emissive + s.baseColor * constant<M>(ambient) + lit;
}
