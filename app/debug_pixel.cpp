// The --debug-pixel printouts (debug_pixel.h): one table of the pipeline's fragments at the
// pixel, one of the reference's candidates, and the values that end each render's row.
#include "debug_pixel.h"

#include "printf.h"

#include <algorithm>
#include <string>

namespace oitref {

void printProbe(const PixelProbe& p, int x, int y, int frame, std::ostream& out) {
    out << strprintf("pixel %d,%d frame %d: %zu fragments (%llu discarded); ", x, y, frame,
                     p.fragments.size(), (unsigned long long)p.discarded);
    if (p.nearestOpaque.depth <= 1.0f)
        out << strprintf("nearest opaque: draw %u primitive %u at depth %.8f, %d transparent "
                         "in front\n",
                         p.nearestOpaque.drawIndex, p.nearestOpaque.primitiveIndex,
                         double(p.nearestOpaque.depth), p.transparentInFront);
    else
        out << strprintf("no opaque surface, %d transparent over the background\n",
                         p.transparentInFront);
    out << strprintf("  %3s %11s %6s %8s %7s %5s %6s  %s\n", "#", "depth", "draw", "prim", "object",
                     "face", "alpha", "colour (straight, linear)");
    for (std::size_t i = 0; i < p.fragments.size(); ++i) {
        const ProbedFragment& f = p.fragments[i];
        out << strprintf("  %3zu %11.8f %6u %8u %7u %5s %6.3f  (%.6f, %.6f, %.6f)\n", i,
                         double(f.key.depth), f.key.drawIndex, f.key.primitiveIndex, f.objectId,
                         f.frontFacing ? "front" : "back", double(f.alpha), double(f.color.r),
                         double(f.color.g), double(f.color.b));
    }
    out << "  front to back (premultiplied accumulation):\n";
    for (const PixelProbe::Step& s : p.steps)
        out << strprintf("    %-10s -> (%.6f, %.6f, %.6f, %.6f)\n",
                         s.fragment < 0 ? "background" : strprintf("#%d", s.fragment).c_str(),
                         double(s.accumulated.r), double(s.accumulated.g), double(s.accumulated.b),
                         double(s.accumulated.a));
    out << strprintf("  exact composite (premultiplied): (%.6f, %.6f, %.6f, %.6f)\n",
                     double(p.exact.r), double(p.exact.g), double(p.exact.b), double(p.exact.a));
}

void printDebugCandidates(const std::vector<DebugCandidate>& candidates, std::ostream& out) {
    out << strprintf("  reference candidates (set-up triangles whose cover contains the centre): "
                     "%zu\n  %9s %6s %8s  %-44s  %-10s  %s\n",
                     candidates.size(), "triangle", "draw", "prim",
                     "edge values E0 E1 E2 ([-1]: bias, not top/left)", "depth", "fate");
    for (const DebugCandidate& c : candidates) {
        std::string edges, why;
        for (std::size_t k = 0; k < 3; ++k) {
            edges += strprintf(" %lld%s", (long long)c.edge[k], c.bias[k] ? "[-1]" : "");
            if (why.empty() && c.edge[k] + c.bias[k] < 0)
                why = c.edge[k] == 0 ? strprintf(": centre on edge %zu, not a top or left edge", k)
                                     : strprintf(": outside edge %zu", k);
        }
        static const char* const kFate[] = {"owned", "not owned", "discarded by the material",
                                            "duplicate"};
        out << strprintf("  %9u %6u %8u  %-44s  %-10s  %s%s\n", c.triangle, c.drawIndex,
                         c.primitiveIndex, edges.c_str(),
                         c.fate == DebugCandidate::Fate::NotOwned
                             ? "-"
                             : strprintf("%.8f", double(c.depth)).c_str(),
                         kFate[int(c.fate)], why.c_str());
    }
}

void printPixelValues(const FrameChannels& channels, int x, int y, const PixelProbe& probe,
                      std::ostream& out) {
    const Image& image = channels.image;
    const glm::vec4 c = image.at(x, y);
    const glm::vec4 d = glm::abs(c - probe.exact);
    out << strprintf("   pixel (%.6f, %.6f, %.6f, %.6f), max error %.2e", double(c.r), double(c.g),
                     double(c.b), double(c.a), double(std::max({d.r, d.g, d.b, d.a})));
    const std::size_t i = image.index(x, y);
    const std::vector<const OutputChannel*> present = channelsOf(channels);
    for (std::size_t k = 4; k < present.size(); ++k)  // the AOVs after R, G, B, A
        out << strprintf(", %s %g", std::string(present[k]->name).c_str(),
                         double(present[k]->value(channels, i)));
}

}  // namespace oitref
