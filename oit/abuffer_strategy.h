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

#include "strategy.h"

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

template <ABufferVariant V> std::unique_ptr<Strategy> makeABufferStrategy(const StrategyOptions&);

}  // namespace oitref
