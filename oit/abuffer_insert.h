// How a fragment enters its pixel's list: the insertion algorithms compared in seed 000 §5.
//   pushFront      - PPLL gathering (Yang et al. 2010; seed 001 §3.4): one atomic exchange on
//                    the head, unsorted; sorted at resolve.
//   insertSorted   - insertion sort during gathering. Lock-free ([LHL14], GPU Pro 5): walk the
//                    links, which carry their target's depth, to the first one behind the
//                    fragment, and compare-and-swap the new link in; a failed swap means another
//                    thread inserted right there, so compare again from the same place. Or under
//                    a per-pixel critical section ([VF14]) with plain stores.
// With early termination (the * variants, seed 000 Fig. 6) the walk accumulates the opacity of
// the fragments it passes; once 1 - transmittance reaches the saturation threshold the
// fragment is hidden enough to drop, and the caller writes its depth for manual Z-cull.
//
// kAtomic selects the memory operations. In the contended mode threads meet in a pixel, and
// links change by atomic exchange and compare-and-swap with acquire/release ordering. In the
// tile-parallel mode one thread owns the tile, the same operations are plain loads and stores
// (a swap that cannot fail is a store), and locks are not taken: a locked instruction waits
// for the record's stores to reach the cache, and that wait was most of the insertion time
// (bench/RESULTS.md "A-buffer").
#pragma once

#include "abuffer_storage.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

namespace oitref {

enum class InsertResult { Stored, Saturated, Overflow };

struct InsertCounters {
    std::uint64_t steps = 0;      // links walked past during sorted insertion
    std::uint64_t retries = 0;    // failed compare-and-swaps (contention; spurious on some ISAs)
    std::uint64_t abandoned = 0;  // records allocated, then not linked (saturated on a retry)
};

// The records one thread hands out, page by page. In the tile-parallel mode a worker keeps the
// pages it claimed and reuses them for its next block once this one is resolved (`reuse`): the
// memory a frame touches is then the blocks in flight, not the whole frame, and stays in cache.
// In the contended mode every share of a tile claims fresh pages (reuse = nullptr).
//
// A worker claims its pages kRunPages at a time, followed by as many guard pages it leaves
// unused, so that its pages lie together and far from other workers' pages. Two threads' pages
// near each other, each rewritten block after block, made both threads' insertions up to
// several times slower, and the interference fell with the distance between them, as hardware
// prefetchers running past one thread's pages into the other's would make it (planes-16 b2f,
// 2 threads, stage 1 of presort-lf / ppll-postsort: single pages 122 / 72 ms, runs of 16 with
// 2 guard pages 46 / 75 ms, runs of 16 with 16 guard pages 46 / 42 ms, against 92 / 84 ms on
// 1 thread; planes-64 needed runs of 64). Guard pages are never written, so they cost address
// space, not memory.
struct PoolCursor {
    static constexpr std::uint32_t kRunPages = 64, kGuardPages = 64;

    ABufferStorage* storage = nullptr;            // where fresh pages come from
    std::vector<std::uint32_t>* reuse = nullptr;  // page indices, kept from block to block
    std::size_t reused = 0;                       // pages of `reuse` taken by this block
    // Pointers, not indices: the compiler may then keep them in registers across the record
    // stores of a fragment loop (an integer could alias the records' integer fields), where a
    // cursor reloaded per fragment made the insertion wait on its own previous store.
    RecordHead* next = nullptr;
    RecordHead* end = nullptr;
    std::uint32_t nextIndex = 0;  // next's index, kept alongside rather than divided out
    std::uint32_t pages = 0;      // pages this block (or contended share of a tile) used
    bool exhausted = false;

    [[gnu::always_inline]] std::uint32_t allocate(const ABufferView& view) {
        if (next != end) [[likely]] {
            ++next;
            return nextIndex++;
        }
        return allocateFromNewPage(view);
    }

    std::uint32_t allocateFromNewPage(const ABufferView& view) {
        std::uint32_t page;
        if (reuse && reused < reuse->size()) {
            page = (*reuse)[reused++];
        } else {
            const ABufferStorage::PageRun run =
                exhausted ? ABufferStorage::PageRun{}
                          : storage->claimPages(reuse ? kRunPages + kGuardPages : 1);
            if (run.count == 0) {
                exhausted = true;
                return kNullRecord;
            }
            page = run.first;
            if (reuse) {
                for (std::uint32_t k = 0; k < std::min(run.count, kRunPages); ++k)
                    reuse->push_back(run.first + k);
                ++reused;
            }
        }
        const std::uint32_t first = page * ABufferStorage::kPageRecords;
        ++pages;
        next = &view.record(first) + 1;
        end = &view.record(first) + ABufferStorage::kPageRecords;
        nextIndex = first + 1;
        return first;
    }
};

inline void spinPause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Loads and stores of a word threads may share (kAtomic) or that one thread owns.
template <bool kAtomic> struct Memory {
    template <class T> static T load(T& word, std::memory_order order) {
        if constexpr (kAtomic)
            return std::atomic_ref(word).load(order);
        else
            return word;
    }
    template <class T> static void store(T& word, T value, std::memory_order order) {
        if constexpr (kAtomic)
            std::atomic_ref(word).store(value, order);
        else
            word = value;
    }
    template <class T> static T exchange(T& word, T value) {
        if constexpr (kAtomic) {
            return std::atomic_ref(word).exchange(value, std::memory_order_acq_rel);
        } else {
            const T old = word;
            word = value;
            return old;
        }
    }
    // Compare-and-swap; on failure `expected` receives the current value.
    template <class T> static bool swap(T& word, T& expected, T value) {
        if constexpr (kAtomic) {
            return std::atomic_ref(word).compare_exchange_weak(
                expected, value, std::memory_order_release, std::memory_order_acquire);
        } else {
            word = value;  // one owner: the value is still `expected`
            return true;
        }
    }
};

// A per-pixel spin lock (test and test-and-set).
class PixelLock {
public:
    explicit PixelLock(std::uint32_t& word) : word_(word) {
        while (word_.exchange(1, std::memory_order_acquire) != 0)
            while (word_.load(std::memory_order_relaxed) != 0) spinPause();
    }
    ~PixelLock() { word_.store(0, std::memory_order_release); }
    PixelLock(const PixelLock&) = delete;
    PixelLock& operator=(const PixelLock&) = delete;

private:
    std::atomic_ref<std::uint32_t> word_;
};

// True when the fragment `key` goes before the record `link` points to.
inline bool goesBefore(FragmentKey key, Link link, const ABufferView& view) {
    const std::uint32_t depth = std::uint32_t(key >> 32), linkDepth = linkDepthBits(link);
    if (depth != linkDepth) return depth < linkDepth;
    return std::uint32_t(key) < view.record(linkRecord(link)).triangle;
}

// `fill(r)` writes the fragment into record r but its link: straight from the rasterizer's
// values, since a copy through a temporary cost a store-forwarding stall per fragment.
template <bool kAtomic, class Fill>
[[gnu::always_inline]] inline InsertResult pushFront(const ABufferView& view, Link& head,
                                                     FragmentKey key, const Fill& fill,
                                                     PoolCursor& cursor) {
    using M = Memory<kAtomic>;
    const std::uint32_t r = cursor.allocate(view);
    if (r == kNullRecord) return InsertResult::Overflow;
    RecordHead& record = view.record(r);
    fill(r);
    const Link old = M::exchange(head, linkTo(key, r));
    M::store(record.next, old, std::memory_order_relaxed);
    return InsertResult::Stored;
}

// kAtomic: links are swapped in lock-free; otherwise stored (the caller owns the pixel, or holds
// its lock). kEarly: early termination at `saturation`.
// `stored`, where given, receives the record of a stored fragment.
template <bool kAtomic, bool kEarly, class Fill>
[[gnu::always_inline]] inline InsertResult
insertSorted(const ABufferView& view, Link& head, FragmentKey key, const Fill& fill,
             PoolCursor& cursor, float saturation, InsertCounters& c,
             std::uint32_t* stored = nullptr) {
    using M = Memory<kAtomic>;
    Link* at = &head;
    Link current = M::load(*at, std::memory_order_acquire);
    float transmittance = 1.0f;
    std::uint32_t r = kNullRecord;
    for (;;) {
        // Walk to the first link behind the fragment.
        while (!goesBefore(key, current, view)) {
            RecordHead& passed = view.record(linkRecord(current));
            if constexpr (kEarly) {
                transmittance *= 1.0f - std::clamp(passed.alpha, 0.0f, 1.0f);
                if (1.0f - transmittance >= saturation) {
                    if (r != kNullRecord) ++c.abandoned;
                    return InsertResult::Saturated;
                }
            }
            at = &passed.next;
            current = M::load(*at, std::memory_order_acquire);
            ++c.steps;
        }
        if (r == kNullRecord) {
            r = cursor.allocate(view);
            if (r == kNullRecord) return InsertResult::Overflow;
            fill(r);
        }
        M::store(view.record(r).next, current, std::memory_order_relaxed);
        if (M::swap(*at, current, linkTo(key, r))) {
            if (stored) *stored = r;
            return InsertResult::Stored;
        }
        ++c.retries;  // `current` now holds what another thread put here (or the swap failed
                      // spuriously, which x86 does not do): compare again from the same place
    }
}

// presort-lf with the back pointer seed 000 §6 proposes for front-to-back submission: each pixel
// also links its list's last record (`tail`). A fragment behind that record is inserted from
// there, in O(1) when geometry arrives front to back, instead of after a walk of the whole list;
// any other starts from the head. Records are never removed and the list is sorted, so every
// record in front of the fragment is a valid place to start: in the contended mode a tail that
// another thread has appended past is still one, and the walk goes on from it.
template <bool kAtomic, class Fill>
[[gnu::always_inline]] inline InsertResult
insertWithTail(const ABufferView& view, Link& head, Link& tail, FragmentKey key, const Fill& fill,
               PoolCursor& cursor, InsertCounters& c) {
    using M = Memory<kAtomic>;
    const Link last = M::load(tail, std::memory_order_acquire);
    const bool behindLast = last != kEndLink && !goesBefore(key, last, view);
    Link& start = behindLast ? view.record(linkRecord(last)).next : head;
    std::uint32_t r = kNullRecord;
    const InsertResult result =
        insertSorted<kAtomic, false>(view, start, key, fill, cursor, 1.0f, c, &r);
    if (result != InsertResult::Stored) return result;
    const Link link = linkTo(key, r);
    if constexpr (!kAtomic) {
        // One owner: `last` is the last record, so the new one is last exactly when it went
        // behind it or the list was empty. Checking as below, through the new record's link
        // and the tail again, took stage 1 of planes-16 on 1 thread from 85 to 123 ms back to
        // front and from 89 to 133 ms front to back.
        if (behindLast || last == kEndLink) tail = link;
        return result;
    }
    // Raise the tail to the new record if it is the last one: only ever to a later record, so
    // racing raises keep the latest.
    Link seen = M::load(tail, std::memory_order_acquire);  // goesBefore reads its record
    while (M::load(view.record(r).next, std::memory_order_acquire) == kEndLink &&
           (seen == kEndLink || !goesBefore(key, seen, view)) && !M::swap(tail, seen, link)) {
    }
    return result;
}

}  // namespace oitref
