// The display encoding the perceptual metrics see, and SSIM and FLIP with their heat maps
// (perceptual.h).
#include "perceptual.h"

#include "flip.h"
#include "heat_map.h"
#include "image_io.h"
#include "ssim.h"

#include <algorithm>

namespace oitref {

DisplayImage displayImage(std::span<const glm::vec4> color, int width, int height) {
    DisplayImage d{width, height, {}, {}};
    const std::size_t n = std::size_t(width) * std::size_t(height);
    d.rgb.resize(3 * n);
    d.luminance.resize(n);
    // NaN is clamped to 0 here; the error figures, not these, report it.
    const auto clamp01 = [](float v) { return v > 0.0f ? std::min(v, 1.0f) : 0.0f; };
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 c(clamp01(color[i].r), clamp01(color[i].g), clamp01(color[i].b));
        for (int k = 0; k < 3; ++k) d.rgb[std::size_t(k) * n + i] = linearToSrgb(c[k]);
        d.luminance[i] = linearToSrgb(0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b);
    }
    return d;
}

PerceptualReference preparePerceptualReference(DisplayImage display, const Executor* executor) {
    PerceptualReference r{std::move(display), {}};
    r.flip = prepareFlip(r.display.rgb, r.display.width, r.display.height,
                         flipDefaultPixelsPerDegree(), executor);
    return r;
}

PerceptualScores perceptualScores(const DisplayImage& test, const PerceptualReference& reference,
                                  const PerceptualMaps& maps, const Executor* executor) {
    const int w = test.width, h = test.height;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    const DisplayImage& truth = reference.display;
    PerceptualScores s;
    if (const std::optional<SsimResult> l =
            ssim(test.luminance, truth.luminance, w, h, 1.0, executor)) {
        s.ssimLuminance = l->mean;
        const std::span<const float> a(test.rgb), b(truth.rgb);
        s.ssimR = ssim(a.subspan(0, n), b.subspan(0, n), w, h, 1.0, executor)->mean;
        s.ssimG = ssim(a.subspan(n, n), b.subspan(n, n), w, h, 1.0, executor)->mean;
        s.ssimB = ssim(a.subspan(2 * n, n), b.subspan(2 * n, n), w, h, 1.0, executor)->mean;
        if (maps.ssim) {
            std::vector<float> dissimilarity(n);
            for (std::size_t i = 0; i < n; ++i) dissimilarity[i] = 1.0f - l->map[i];
            const float most = *std::max_element(dissimilarity.begin(), dissimilarity.end());
            writeHeatMapPng(*maps.ssim, w, h, dissimilarity, std::max(most, 0.0f));
        }
    }
    const FlipResult f =
        flip(prepareFlip(test.rgb, w, h, flipDefaultPixelsPerDegree(), executor), reference.flip);
    s.flip = f.mean;
    if (maps.flip) writeHeatMapPng(*maps.flip, w, h, f.map, 1.0f);
    return s;
}

}  // namespace oitref
