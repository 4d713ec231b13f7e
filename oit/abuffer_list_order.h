// The orders in which the A-buffer's resolve visits a pixel's fragments, nearest first, one per
// variant's ListResolve: the sorted lists of the pre-sorting variants walked as they are (several
// pixels in lockstep, or merge2's two lists merged), ppll-postsort's fixed array sorted at
// resolve (Yang et al. 2010), ppll-postmerge16's chunks of 16 sorted and merged (Knowles et al.).
// Each calls step(key, record) until it returns false. All are forced inline into the resolve
// pass, where the step inlines into their loops, as when they were one function (out of line,
// presort-lf's stage 2 on planes-64 took 1.3x as long). Internal to the A-buffer strategy.
#pragma once

#include "abuffer_common.h"
#include "abuffer_storage.h"
#include "abuffer_strategy.h"

#include "raster/worker_scratch.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace oitref::abuffer {

// Pixels of a row resolved side by side (walkInLockstep).
inline constexpr int kResolveLanes = 8;

// A fragment of a pixel's list, in the order the resolve composites.
struct Entry {
    FragmentKey key;
    std::uint32_t record;
    bool operator<(const Entry& o) const { return key < o.key; }
};

inline void insertionSort(Entry* first, Entry* last) {
    for (Entry* i = first + 1; i < last; ++i) {
        const Entry e = *i;
        Entry* j = i;
        for (; j > first && e < *(j - 1); --j) *j = *(j - 1);
        *j = e;
    }
}

// A worker's sorting scratch, kept from tile to tile: a list's entries and the heads of its
// sorted chunks (PostMerge16).
struct ListOrderScratch {
    std::vector<Entry> entries;
    std::vector<std::pair<Entry, std::size_t>> heads;  // (head, its index in entries)
    std::size_t heapBytes() const { return vectorBytes(entries, heads); }
};

// The key of the record a link points at.
inline FragmentKey keyOf(const ABufferView& view, Link l) {
    return FragmentKey{linkDepthBits(l)} << 32 | view.record(linkRecord(l)).triangle;
}

// The sorted lists of n pixels (Pixel::slot), nearest first, one step of every pixel's walk
// after the other: the records of one step are independent loads that overlap, where a single
// pixel's walk waits on each record for its link to the next. Each pixel sees the same
// step(pixel, key, record) calls in the same order as a walk of its own.
template <class Pixel, class Step>
[[gnu::always_inline]] inline void walkInLockstep(const ABufferView& view,
                                                  std::array<Pixel, kResolveLanes>& pixels, int n,
                                                  const Step& step) {
    std::array<Link, kResolveLanes> links;
    unsigned active = 0;
    for (int i = 0; i < n; ++i) {
        links[std::size_t(i)] = view.head(pixels[std::size_t(i)].slot, 0);
        if (links[std::size_t(i)] != kEndLink) active |= 1u << i;
    }
    while (active != 0)
        for (unsigned lanes = active; lanes != 0; lanes &= lanes - 1) {
            const int i = std::countr_zero(lanes);
            const Link l = links[std::size_t(i)];
            const RecordHead& record = view.record(linkRecord(l));
            links[std::size_t(i)] = record.next;
            const FragmentKey key = FragmentKey{linkDepthBits(l)} << 32 | record.triangle;
            if (!step(pixels[std::size_t(i)], key, linkRecord(l)) ||
                links[std::size_t(i)] == kEndLink)
                active &= ~(1u << i);
        }
}

// merge2: the pixel's two sorted lists merged.
template <class Step>
[[gnu::always_inline]] inline void mergeTwoLists(const ABufferView& view, std::size_t slot,
                                                 const Step& step) {
    Link a = view.head(slot, 0), b = view.head(slot, 1);
    while (a != kEndLink || b != kEndLink) {
        const bool takeA = b == kEndLink || (a != kEndLink && keyOf(view, a) < keyOf(view, b));
        Link& l = takeA ? a : b;
        const Link taken = l;
        l = view.record(linkRecord(l)).next;
        if (!step(keyOf(view, taken), linkRecord(taken))) return;
    }
}

// Yang et al. 2010: copy into a fixed local array of `capacity` (at most 64), insertion sort,
// composite. A longer list keeps its `capacity` nearest fragments (the insertion drops the
// farthest once the array is full), so which fragments survive does not depend on the list's
// order, the order of arrival, which the threads decide in the contended mode; and a pixel is
// exact whenever its transparent surfaces in front of the nearest opaque one fit the array.
template <class Step>
[[gnu::always_inline]] inline void postSortArray(const ABufferView& view, std::size_t slot,
                                                 int capacity, TileCounters& c, const Step& step) {
    std::array<Entry, 64> local;
    int n = 0;
    bool beyond = false;
    for (Link l = view.head(slot, 0); l != kEndLink; l = view.record(linkRecord(l)).next) {
        const Entry e{keyOf(view, l), linkRecord(l)};
        if (n == capacity) {
            ++c.arrayDropped;
            beyond = true;
            if (!(e < local[std::size_t(n - 1)])) continue;
            --n;  // the farthest kept so far makes room
        }
        int j = n++;
        for (; j > 0 && e < local[std::size_t(j - 1)]; --j)
            local[std::size_t(j)] = local[std::size_t(j - 1)];
        local[std::size_t(j)] = e;
    }
    c.pixelsBeyondArray += beyond ? 1 : 0;
    for (int i = 0; i < n; ++i)
        if (!step(local[std::size_t(i)].key, local[std::size_t(i)].record)) return;
}

// Knowles et al.: sort chunks of 16 in place, then merge the chunks through a heap of their
// heads; no limit on the list length.
template <class Step>
[[gnu::always_inline]] inline void postMerge16(const ABufferView& view, std::size_t slot,
                                               ListOrderScratch& scratch, const Step& step) {
    std::vector<Entry>& entries = scratch.entries;
    entries.clear();
    for (Link l = view.head(slot, 0); l != kEndLink; l = view.record(linkRecord(l)).next)
        entries.push_back({keyOf(view, l), linkRecord(l)});
    constexpr std::size_t kChunk = 16;
    const std::size_t n = entries.size();
    std::vector<std::pair<Entry, std::size_t>>& heads = scratch.heads;
    heads.clear();
    for (std::size_t k = 0; k < n; k += kChunk) {
        insertionSort(entries.data() + k, entries.data() + std::min(n, k + kChunk));
        heads.push_back({entries[k], k});
    }
    const auto later = [](const auto& a, const auto& b) { return b.first < a.first; };
    std::make_heap(heads.begin(), heads.end(), later);
    while (!heads.empty()) {
        std::pop_heap(heads.begin(), heads.end(), later);
        auto& [e, index] = heads.back();
        if (!step(e.key, e.record)) return;
        if (++index % kChunk != 0 && index < n) {
            e = entries[index];
            std::push_heap(heads.begin(), heads.end(), later);
        } else {
            heads.pop_back();
        }
    }
}

// Visits n pixels' fragments in variant V's order, calling step(pixel, key, record): single
// sorted lists in lockstep, the others pixel by pixel.
template <ABufferVariant V, class Pixel, class Step>
[[gnu::always_inline]] inline void
visitInOrder(const ABufferView& view, std::array<Pixel, kResolveLanes>& pixels, int n,
             int postsortArray, ListOrderScratch& scratch, TileCounters& c, const Step& step) {
    if constexpr (V.resolve == ListResolve::Walk && V.lists == 1) {
        walkInLockstep(view, pixels, n, step);
    } else {
        for (int i = 0; i < n; ++i) {
            Pixel& p = pixels[std::size_t(i)];
            const auto stepOf = [&](FragmentKey key, std::uint32_t record) {
                return step(p, key, record);
            };
            if constexpr (V.resolve == ListResolve::Walk) {
                static_assert(V.lists == 2, "single lists are walked in lockstep");
                mergeTwoLists(view, p.slot, stepOf);
            } else if constexpr (V.resolve == ListResolve::PostSort) {
                postSortArray(view, p.slot, postsortArray, c, stepOf);
            } else {
                postMerge16(view, p.slot, scratch, stepOf);
            }
        }
    }
}

}  // namespace oitref::abuffer
