// `mlab-bucket`: multi-layer alpha blending in depth buckets (the MLABBucket renderer of
// PixelSyncOIT, the testbed of Kern, Neuhauser, Maack, Han, Usher & Westermann 2020, "A
// Comparison of Rendering Techniques for 3D Line Sets with Transparency", IEEE TVCG; its
// depth-bucket mode). The depth range of the scene in view (all its set-up vertices, opaque
// ones too, so a distant backdrop stretches every bucket; the camera's planes without one) is
// cut into B buckets (--mlab-buckets) by its logarithmic warp (DepthWarp): bucket floor(B u)
// for a fragment at warped depth u. Each bucket is an MLAB of N layers (--mlab-bucket-layers;
// mlab.h): sorted insertion, the two farthest merged (nearer over farther, at the nearer's depth)
// on overflow. The resolve composites the buckets front to back, each one's layers front to back. A
// merge stays inside its bucket, so the error of a crowded range does not spill into the others: at
// the same memory as one MLAB of B N layers it trades the exactness of the B N nearest for
// exactness per depth range. A pixel with at most N transparent surfaces in front of its
// nearest opaque one is exact (ToleranceClass::ExactWithinLayers with N), and so is one whose
// surfaces fall at most N to a bucket; with B = 1 it is `mlab` with N layers, bit for bit.
//
// Memory per pixel: B N x (4 B depth + 16 B RGBA) on a GPU (PixelSyncOIT packs RGBA8: 8 B a
// layer); here B (N + 1) slots of the k-buffer's 28 B and a count a bucket, plus 32 B of
// TileTargets. One geometry pass for the transparent surfaces, with pixel synchronization on a
// GPU (fragment-shader interlock, as PixelSyncOIT uses); here a tile runs on one thread in
// draw order: deterministic.
#pragma once

#include "depth_warp.h"
#include "kbuffer.h"

#include <array>

namespace oitref {

inline constexpr OptionSpec kMlabBucketsOption{
    "mlab-buckets",
    "Depth buckets of mlab-bucket per pixel (1 ... 8), cut by the logarithm of the view "
    "distance across the scene's depth range",
    OptionSpec::Kind::Integer,
    "4",
    1,
    8};
inline constexpr OptionSpec kMlabBucketLayersOption{
    "mlab-bucket-layers",
    "Layers of each of mlab-bucket's buckets (1 ... 16)",
    OptionSpec::Kind::Integer,
    "2",
    1,
    16};
inline constexpr const OptionSpec* kMlabBucketOptions[] = {&kMlabBucketsOption,
                                                           &kMlabBucketLayersOption};

// What a bucketed MLAB frame counts, per tile.
struct MlabBucketCounters {
    std::uint64_t merged = 0;  // fragments merged on overflow
    static constexpr auto fields() {
        return std::array{
            CounterField<MlabBucketCounters>{"merged_fragments", &MlabBucketCounters::merged}};
    }
};

class MlabBucketStrategy : public TileTargetsStrategy {
public:
    explicit MlabBucketStrategy(const StrategyOptions& options)
        : buckets_(int(options.integer(kMlabBucketsOption))),
          layers_(int(options.integer(kMlabBucketLayersOption))) {}
    void beginFrame(const FrameSettings& settings) override;
    void renderTile(TileWork& work, Image& out) const override;
    StrategyReport report() const override;

    // The bucket of a fragment at this window depth.
    int bucketOf(float windowDepth) const;

private:
    int buckets_, layers_;
    DepthWarp warp_;
    mutable PerTileCounters<MlabBucketCounters> counters_;
};

}  // namespace oitref
