// The A-buffer family of seed 000 §5 on the deferred pipeline of seed 000 §3-4, one strategy per
// variant. The geometry pass routes each fragment by the alpha its material computed: opaque
// ones (alpha >= 1) to the G-buffer with depth test and write, transparent ones through manual
// conservative Z-cull (their depth against the G-buffer's, before shading) into the pixel's
// list. Fragments store their Surface (or only their triangle where the surface is the same
// over it); the shade-compositing pass lights each one once (with its light-grid cell's lights
// when the frame has a grid), front to back, until the G-buffer depth (or the saturation
// threshold), then the G-buffer surface and the background.
//
//   id                  insertion                         resolve
//   ppll-postsort       push at the head (unsorted)       insertion sort of <= N in a local array
//   ppll-postmerge16    push at the head                  sort chunks of 16, multi-way merge
//   presort-lf          lock-free insertion sort          walk the sorted list
//   presort-lf*         ... with early termination        walk until saturated
//   presort-lf-merge2   two lock-free lists per pixel     merge the two lists while walking
//   presort-lf-merge2*  ... with early termination        merge until saturated
//   presort-cs          insertion sort under a lock       walk the sorted list
//   presort-cs*         ... with early termination        walk until saturated
//   presort-lf-bp       presort-lf with a back pointer    walk the sorted list
//                       (seed 000 §6's proposal: O(1) insertion front to back)
#pragma once

#include "registry.h"
#include "strategy.h"
#include "tolerance.h"

#include <memory>

namespace oitref {

enum class ListInsertion { PushFront, LockFree, Locked };
enum class ListResolve { Walk, PostSort, PostMerge16 };

struct ABufferVariant {
    ListInsertion insertion;
    int lists;              // 1, or 2 for merge2 (fragments split by a hash of their triangle)
    bool earlyTermination;  // the * variants
    ListResolve resolve;
    bool backPointer = false;  // presort-lf-bp: each pixel also links its list's last record
};

inline constexpr ABufferVariant kPpllPostSort{ListInsertion::PushFront, 1, false,
                                              ListResolve::PostSort};
inline constexpr ABufferVariant kPpllPostMerge16{ListInsertion::PushFront, 1, false,
                                                 ListResolve::PostMerge16};
inline constexpr ABufferVariant kPresortLf{ListInsertion::LockFree, 1, false, ListResolve::Walk};
inline constexpr ABufferVariant kPresortLfEarly{ListInsertion::LockFree, 1, true,
                                                ListResolve::Walk};
inline constexpr ABufferVariant kPresortLfMerge2{ListInsertion::LockFree, 2, false,
                                                 ListResolve::Walk};
inline constexpr ABufferVariant kPresortLfMerge2Early{ListInsertion::LockFree, 2, true,
                                                      ListResolve::Walk};
inline constexpr ABufferVariant kPresortLfBp{ListInsertion::LockFree, 1, false, ListResolve::Walk,
                                             true};
inline constexpr ABufferVariant kPresortCs{ListInsertion::Locked, 1, false, ListResolve::Walk};
inline constexpr ABufferVariant kPresortCsEarly{ListInsertion::Locked, 1, true, ListResolve::Walk};

// The options of the A-buffer family.
inline constexpr OptionSpec kABufferMbOption{
    "abuffer-mb",
    "A-buffer memory budget in MiB: per-pixel buffers and fragment pool; 0 = room for 16 "
    "fragments per pixel, and at least for 4 tiles of 256 layers",
    OptionSpec::Kind::Number,
    "0",
    0,
    1e7};
inline constexpr OptionSpec kABufferGrowOption{
    "abuffer-grow", "When the fragment pool overflows, render again with a pool that fits",
    OptionSpec::Kind::Flag, "false"};
inline constexpr std::string_view kPostsortArrays[] = {"16", "32", "64"};
inline constexpr OptionSpec kPostsortArrayOption{
    "postsort-array",
    "ppll-postsort's local array: 16, 32 or 64 fragments",
    OptionSpec::Kind::Choice,
    "64",
    0,
    0,
    kPostsortArrays};
inline constexpr OptionSpec kSaturationOption{
    "saturation",
    "Early termination threshold of the * variants: the accumulated alpha that ends a walk",
    OptionSpec::Kind::Number,
    "0.98",
    0,
    1,
    {},
    true};

inline constexpr const OptionSpec* kABufferOptions[] = {&kABufferMbOption, &kABufferGrowOption};
inline constexpr const OptionSpec* kPostSortOptions[] = {&kABufferMbOption, &kABufferGrowOption,
                                                         &kPostsortArrayOption};
inline constexpr const OptionSpec* kEarlyTerminationOptions[] = {
    &kABufferMbOption, &kABufferGrowOption, &kSaturationOption};

template <ABufferVariant V> constexpr std::span<const OptionSpec* const> abufferOptions() {
    if constexpr (V.resolve == ListResolve::PostSort) return kPostSortOptions;
    if constexpr (V.earlyTermination) return kEarlyTerminationOptions;
    return kABufferOptions;
}

// Exact; exact within the post-sort array; bounded by (1 - t) C with early termination.
template <ABufferVariant V> Guarantee abufferGuarantee(const StrategyOptions& options) {
    if constexpr (V.resolve == ListResolve::PostSort)
        return layersGuarantee<kPostsortArrayOption>(options);
    if constexpr (V.earlyTermination)
        return {ToleranceClass::Bounded, 0, options.number(kSaturationOption)};
    return {ToleranceClass::Exact};
}

template <ABufferVariant V> std::unique_ptr<Strategy> makeABufferStrategy(const StrategyOptions&);

// For the tests that compare the resolve's two ways of compositing a frame with lit transparent
// materials: true (the default) lights its fragments in vectors after the walk; false shades and
// composites each as the walk meets it, as for an unlit frame. The images, counters and deep
// captures must not differ. Global; not to be called while a frame renders.
void setLitResolveInVectors(bool on);

}  // namespace oitref
