// `kbuffer`: the k-buffer (Bavoil, Callahan, Lefohn, Comba & Silva 2007, "Multi-fragment effects
// on the GPU using the k-buffer", I3D; the loops of NVIDIA's vk_order_independent_transparency
// sample). After the opaque pass, one transparent pass keeps, per pixel, the K nearest
// fragments in front of the opaque surface, sorted by depth; resolve composites them front to
// back over what the overflow policy left behind them.
//
// Overflow (--kbuffer-overflow), when a (K + 1)-th fragment arrives:
//   drop           the farthest of the K + 1 is discarded (the frame's report warns);
//   tail-blend     the farthest is blended over the framebuffer in arrival order (unsorted), as
//                  nvpro's tail blending and VTK do: everything but the K nearest, unsorted,
//                  behind the K nearest, sorted;
//   merge-nearest  the two neighbours closest in depth merge into one (the nearer over the
//                  farther, at the nearer's depth): every fragment contributes, in an
//                  approximate order.
// Whatever the policy, the K kept are the K nearest, so a pixel whose transparent surfaces in
// front of the nearest opaque one number at most K is exact (ToleranceClass::ExactWithinLayers).
//
// Memory per pixel: K x (depth key 12 B + RGBA 16 B) on a GPU; this CPU version keeps one slot
// more (K + 1: the arriving fragment is inserted, then the policy trims), plus 32 B of
// TileTargets. One geometry pass for the transparent surfaces. On a GPU the read-modify-write
// of a pixel's K entries needs fragment-shader interlock or a per-pixel spin lock (nvpro); here
// a tile runs on one thread, so fragments arrive in draw order and the result is deterministic.
#pragma once

#include "tile_targets.h"
#include "tolerance.h"

#include "raster/counters.h"

#include <array>
#include <memory>
#include <vector>

namespace oitref {

// The k-buffer's three policies (--kbuffer-overflow), and the two that make it MLAB and
// hybrid transparency (mlab.h, hybrid.h): the same sorted core with another overflow rule.
enum class KBufferOverflow {
    Drop,
    TailBlend,
    MergeNearest,
    MergeFarthest,  // mlab: the two farthest merge (Salvi & Vaidyanathan 2014)
    TailAverage,    // hybrid: the rest accumulate as a weighted average (Maule et al. 2013)
};

inline constexpr OptionSpec kKBufferKOption{
    "kbuffer-k",
    "Fragments the k-buffer keeps per pixel: the K nearest (1 ... 32)",
    OptionSpec::Kind::Integer,
    "8",
    1,
    32};
inline constexpr std::string_view kKBufferOverflowNames[] = {"drop", "tail-blend",
                                                             "merge-nearest"};  // enum order
inline constexpr OptionSpec kKBufferOverflowOption{
    "kbuffer-overflow",
    "What the k-buffer does with fragments beyond its K: drop them, blend them unsorted behind "
    "the K nearest (tail-blend), or merge the two nearest in depth (merge-nearest)",
    OptionSpec::Kind::Choice,
    "tail-blend",
    0,
    0,
    kKBufferOverflowNames};
inline constexpr const OptionSpec* kKBufferOptions[] = {&kKBufferKOption, &kKBufferOverflowOption};

// The kbuffer strategy of these options.
std::unique_ptr<Strategy> makeKBuffer(const StrategyOptions& options);

// One tile's K + 1 slots per pixel, pixel after pixel, and how many each holds; with
// TailAverage, each pixel's tail sum and count too.
struct KBufferTargets {
    struct Entry {
        DepthKey key;
        glm::vec4 color;  // premultiplied
    };
    std::vector<Entry> entries;
    std::vector<std::uint8_t> count;
    std::vector<glm::vec4> tailSum;
    std::vector<std::uint32_t> tailCount;
    std::size_t heapBytes() const { return vectorBytes(entries, count, tailSum, tailCount); }
};

// What a k-buffer frame counts, per tile.
struct KBufferCounters {
    std::uint64_t overflowed = 0;  // fragments beyond K
    std::uint64_t pixelsOver = 0;  // pixels that had some
    static constexpr auto fields() {
        using F = CounterField<KBufferCounters>;
        return std::array{F{"overflow_fragments", &KBufferCounters::overflowed},
                          F{"pixels_beyond_layers", &KBufferCounters::pixelsOver}};
    }
};

// The sorted core of the k-buffer, MLAB and hybrid transparency.
class KBufferStrategy : public TileTargetsStrategy {
public:
    KBufferStrategy(int k, KBufferOverflow overflow) : k_(k), overflow_(overflow) {}
    void beginFrame(const FrameSettings& settings) override;
    void renderTile(TileWork& work, Image& out) const override;
    StrategyReport report() const override;

private:
    int k_;
    KBufferOverflow overflow_;
    mutable PerTileCounters<KBufferCounters> counters_;
};

}  // namespace oitref
