// The reference-against-oracle comparison of one pixel (oracle_check.h).
#include "oracle_check.h"

#include "oit/tolerance.h"

#include <algorithm>
#include <sstream>
#include <tuple>

namespace oitref::test {

namespace {

// The reference's window depth is the depth plane evaluated in float (l = E * (1 / area),
// z0 + l1 dz1 + l2 dz2): within 16 unit roundoffs of the exact value for a sample inside the
// triangle, where l1, l2 and the depths lie in [0, 1].
constexpr double kDepthBound = 16.0 * tolerance::kUnitRoundoff;
// Lit materials shade inputs that the reference interpolates in float and the oracle in double
// (perspective-correct attributes, normalised normals, light distances): their colours differ
// by that rounding carried through the lighting, measured below 1e-6 relative on these scenes.
constexpr double kLitRelative = 1e-5;
// Textured materials sample at coordinates the reference interpolates in float and the oracle
// in double: up to ~2^-21 relative of |uv| <= 4 (the families' range), 2e-6, which on the
// families' textures of at most 32 texels a side is 6e-5 texel; times a texel contrast <= 1,
// plus the LOD's rounding in a trilinear weight (under 1e-5), the colour and alpha differ by
// less than 1e-4.
constexpr double kTexturedRelative = 1e-4;

std::string describe(const ReferenceSurface& s) {
    std::ostringstream o;
    o << "(draw " << s.key.drawIndex << ", primitive " << s.key.primitiveIndex << ", depth "
      << s.key.depth << ")";
    return o.str();
}

}  // namespace

std::optional<std::string> comparePixel(const ReferenceResult& ref, const OracleResult& o,
                                        std::size_t i, const glm::dvec4& background,
                                        Shading shading, double& worstRelative) {
    const bool lit = shading != Shading::Constant;
    const double relative = shading == Shading::Textured ? kTexturedRelative : kLitRelative;
    const std::vector<ReferenceSurface>& rs = ref.surfaces[i];
    const std::vector<OracleSurface>& os = o.surfaces[i];
    std::ostringstream why;
    if (rs.size() != os.size()) {
        why << "reference has " << rs.size() << " surfaces, oracle " << os.size() << ":";
        for (const ReferenceSurface& s : rs) why << " ref" << describe(s);
        for (const OracleSurface& s : os)
            why << " oracle(draw " << s.draw << ", primitive " << s.primitive << ", depth "
                << s.depth << ")";
        return why.str();
    }
    // Match each reference surface to an oracle one of the same draw and primitive (the
    // closest in depth, for a primitive whose clipped fan covers the centre twice).
    std::vector<const OracleSurface*> matched;
    std::vector<bool> used(os.size(), false);
    for (const ReferenceSurface& s : rs) {
        int best = -1;
        for (std::size_t k = 0; k < os.size(); ++k)
            if (!used[k] && os[k].draw == s.key.drawIndex &&
                os[k].primitive == s.key.primitiveIndex &&
                (best < 0 || std::abs(os[k].depth - s.key.depth) <
                                 std::abs(os[std::size_t(best)].depth - s.key.depth)))
                best = int(k);
        if (best < 0) return "the oracle has no surface " + describe(s);
        used[std::size_t(best)] = true;
        const OracleSurface& m = os[std::size_t(best)];
        matched.push_back(&m);
        if (std::abs(m.depth - s.key.depth) > kDepthBound) {
            why << describe(s) << " lies at exact depth " << m.depth;
            return why.str();
        }
        if (m.opaque != s.opaque) return describe(s) + " differs in opacity";
        const double colourBound = lit ? relative : 1e-6;
        for (int c = 0; c < 4; ++c)
            if (std::abs(double(s.premultiplied[c]) - m.premultiplied[c]) >
                colourBound * std::max(1.0, std::abs(m.premultiplied[c]))) {
                why << describe(s) << " colour channel " << c << ": " << s.premultiplied[c]
                    << ", oracle " << m.premultiplied[c];
                return why.str();
            }
    }
    for (std::size_t k = 0; k + 1 < rs.size(); ++k) {
        const bool tiedKeys = rs[k].key.depth == rs[k + 1].key.depth;
        if (matched[k]->depth > matched[k + 1]->depth + 2 * kDepthBound ||
            (tiedKeys && std::tie(rs[k].key.drawIndex, rs[k].key.primitiveIndex) >
                             std::tie(rs[k + 1].key.drawIndex, rs[k + 1].key.primitiveIndex))) {
            why << "out of order: " << describe(rs[k]) << " before " << describe(rs[k + 1])
                << " (exact depths " << matched[k]->depth << ", " << matched[k + 1]->depth << ")";
            return why.str();
        }
    }
    // The oracle's composite in the reference's order (the same as its own unless two depths
    // lie within the float rounding of each other), and its own where the orders agree.
    const glm::dvec4 inReferenceOrder = compositeFrontToBack(matched, background);
    std::vector<const OracleSurface*> own;
    for (const OracleSurface& s : os) own.push_back(&s);
    const bool sameOrder = own == matched;
    // The AOVs in the reference's order (the oracle's own where no depths nearly tie).
    glm::dvec4 sums = glm::abs(background);  // the magnitudes that enter each channel
    double transmittance = 1.0, opaqueDepth = 1.0;
    double brightest =
        std::max({std::abs(background.r), std::abs(background.g), std::abs(background.b)});
    std::uint32_t transparent = 0;
    for (const OracleSurface* s : matched) {
        sums += glm::abs(transmittance * s->premultiplied);
        brightest = std::max(brightest, s->brightest);
        if (s->opaque) {
            opaqueDepth = s->depth;
            break;
        }
        transmittance *= 1.0 - s->premultiplied.a;
        ++transparent;
    }
    const double magnitude = std::max({sums.r, sums.g, sums.b, sums.a});
    // A textured surface's channels differ from the oracle's by an absolute e_k <= relative *
    // max(1, m_k) per texture its material samples (m_k its largest premultiplied channel:
    // checked above), however small the value: a texel contrast times a coordinate's rounding,
    // for each texture whose factor (at most 1 in the families) it multiplies. Through the
    // composite, sum_k T_k v_k with T_k the product of (1 - alpha) in front, they move it by at
    // most sum_k e_k (1 + what lies behind k: the later surfaces' m_j and the background).
    double texturedSlack = 0.0;
    if (shading == Shading::Textured) {
        const double backdrop = std::max({std::abs(background.r), std::abs(background.g),
                                          std::abs(background.b), std::abs(background.a)});
        const auto largest = [](const glm::dvec4& v) {
            return std::max({std::abs(v.r), std::abs(v.g), std::abs(v.b), std::abs(v.a)});
        };
        double behind = backdrop;
        for (std::size_t k = matched.size(); k-- > 0;) {
            const double m = largest(matched[k]->premultiplied);
            texturedSlack += relative * matched[k]->textures * std::max(1.0, m) * (1.0 + behind);
            behind = matched[k]->opaque ? m : behind + m;
        }
    }
    // n: the transparent surfaces and the opaque one or the background (verdict.cpp's count).
    const double bound = tolerance::exact(transparent + 1, magnitude) +
                         (lit ? relative * magnitude : 0.0) + texturedSlack;
    for (int c = 0; c < 4; ++c) {
        const double got = ref.image.color[i][c];
        const double err = std::max(std::abs(got - inReferenceOrder[c]),
                                    sameOrder ? std::abs(got - o.color[i][c]) : 0.0);
        worstRelative = std::max(worstRelative, magnitude > 0 ? err / magnitude : err);
        if (err > bound) {
            why << "composite channel " << c << ": reference " << got << ", oracle "
                << inReferenceOrder[c] << " (bound " << bound << ", " << rs.size() << " surfaces)";
            return why.str();
        }
    }
    if (ref.edgeAmbiguous[i] != o.edgeAmbiguous[i])
        return std::string("edge-ambiguous mask: reference ") +
               (ref.edgeAmbiguous[i] ? "marks" : "does not mark") + " it, the definition " +
               (o.edgeAmbiguous[i] ? "does" : "does not");
    // The AOVs validate's bounds are built from, against their definitions.
    const double aovBound = lit ? relative : 1e-6;
    const auto close = [&](double got, double want) {
        return std::abs(got - want) <= aovBound * std::max(1.0, std::abs(want));
    };
    if (ref.image.transparentCount[i] != transparent)
        why << "transparentCount " << ref.image.transparentCount[i] << ", oracle " << transparent;
    else if (std::abs(double(ref.image.depth[i]) - opaqueDepth) > kDepthBound)
        why << "Z " << ref.image.depth[i] << ", oracle " << opaqueDepth;
    else if (!close(ref.magnitude[i], magnitude))
        why << "magnitude " << ref.magnitude[i] << ", oracle " << magnitude;
    else if (!close(ref.brightest[i], brightest))
        why << "brightest " << ref.brightest[i] << ", oracle " << brightest;
    else if (sameOrder && (o.transparentCount[i] != transparent ||
                           !close(o.magnitude[i], magnitude) || !close(o.brightest[i], brightest)))
        why << "the oracle's AOVs in its own order differ from the same order's";
    else
        return std::nullopt;
    return why.str();
}

Shading shadingOf(const Scene& scene) {
    Shading s = Shading::Constant;
    for (const Material& m : scene.materials) {
        if (textured(m)) return Shading::Textured;
        if (!std::holds_alternative<UnlitMaterial>(m)) s = Shading::Lit;
    }
    return s;
}

}  // namespace oitref::test
