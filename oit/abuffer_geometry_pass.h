// The A-buffer's geometry pass (abuffer_strategy.cpp's ABufferStrategy runs it): each
// fragment routed by its alpha to the G-buffer (depth test and write) or, past manual
// conservative Z-cull, into its pixel's list by the variant's insertion (seed 000 Fig. 6
// submit_fragment), and the blocks the tile-parallel mode runs a tile in. Internal to the
// A-buffer strategy: included by abuffer_strategy.cpp only.
#pragma once

#include "abuffer_common.h"
#include "abuffer_insert.h"
#include "abuffer_storage.h"
#include "abuffer_strategy.h"

#include "raster/limits.h"
#include "raster/tile_rasterizer.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace oitref::abuffer {

// Which of the two merge2 lists a fragment joins: a multiplicative hash of its triangle, so
// that neighbouring triangles (the two halves of a quad) land in different lists.
int listOf(std::uint32_t triangle) {
    return int((triangle * 0x9E3779B1u) >> 31);
}

// a < b where both are atomic in the contended mode: keeps the smaller key.
template <bool kAtomic> void lowerKey(FragmentKey& slot, FragmentKey key) {
    if constexpr (kAtomic) {
        std::atomic_ref ref(slot);
        FragmentKey seen = ref.load(std::memory_order_relaxed);
        while (key < seen && !ref.compare_exchange_weak(seen, key, std::memory_order_relaxed)) {
        }
    } else {
        slot = std::min(slot, key);
    }
}

template <bool kAtomic> FragmentKey loadKey(FragmentKey& slot) {
    if constexpr (kAtomic)
        return std::atomic_ref(slot).load(std::memory_order_relaxed);
    else
        return slot;
}

// The geometry pass of one tile (or one thread's share of it): seed 000 Fig. 6's
// submit_fragment. kContended: other threads write the same pixels at the same time.
template <ABufferVariant V, bool kContended> struct GeometrySink {
    const ABufferView storage;
    const int tile;
    const int localBase;  // tile-local index of the rasterized rectangle's first pixel
    const float saturation;
    PoolCursor cursor;
    InsertCounters insert;
    TileCounters counters;

    bool accepts(Opacity) const { return true; }

    // Manual conservative Z-cull, before the material runs: depth alone against the cull
    // depth (the G-buffer's, or a saturated fragment's). Equal depths pass; write() orders them.
    bool test(int local, const DepthKey& key) {
        const FragmentKey cull =
            loadKey<kContended>(storage.cullKey(ABufferStorage::slot(tile, localBase + local)));
        return depthBits(key.depth) <= std::uint32_t(cull >> 32);
    }

    template <class F> bool write(int local, const DepthKey& depthKey, const F& f) {
        const std::size_t slot = ABufferStorage::slot(tile, localBase + local);
        const FragmentKey key = fragmentKey(depthKey.depth, f.triangle);
        if (culled(slot, key)) return false;
        if (f.opaque()) return writeOpaque(slot, key, f.surface, f.input.worldPosition, f.triangle);
        if (f.uniformSurface) return place(slot, key, uniformRecord(f.triangle, f.surface.alpha));
        // Float by float: the material wrote the surface as scalars, and the 16-byte loads of a
        // struct copy could not take them from the store buffer, so each waited for the record
        // stores ahead of it to reach the cache (stage 1 129 -> 99 ms on planes-16).
        static_assert(sizeof(Surface) == 12 * sizeof(float));
        const float* from = &f.surface.baseColor.x;
        const ABufferView& view = storage;
        const auto record = [&f, from, view](std::uint32_t r) {
            RecordHead& head = view.record(r);
            head.triangle = f.triangle;
            head.alpha = f.surface.alpha;
            // The Surface without its alpha (floats 0-2 and 4-11), then the position.
            float* to = &view.recordSurface(r).baseColor.x;
#pragma GCC unroll 3
            for (int k = 0; k < 3; ++k) to[k] = from[k];
#pragma GCC unroll 8
            for (int k = 4; k < 12; ++k) to[k - 1] = from[k];
            view.recordSurface(r).position = f.input.worldPosition;
        };
        const bool stored = place(slot, key, record);
        counters.surfacesStored += stored ? 1 : 0;
        return stored;
    }

    // A row of a uniform triangle's fragments, untested (the rasterizer's RowSink): test()'s
    // and write()'s work for each, in one loop, with what is the same over the row (its
    // opacity, its records' fill, where its pixels' state lies) decided once. The depths come
    // first, in a loop the compiler vectorizes (RowPlane: the bits of the scalar path); the
    // insertion into a linked list is a fragment's own. Only where one thread owns the tile.
    RowCounts writeRow(const UniformSpan& span) requires(!kContended) {
        const RowPlane& plane = span.plane;
        float depth[limits::kTileSize];
        for (int k = span.lo; k <= span.hi; ++k) depth[k] = plane.depth(plane.l1(k), plane.l2(k));
        const Surface& surface = span.surface;
        const std::uint32_t triangle = span.index;
        // What the rasterizer gives a uniform surface's fragment: no position.
        const glm::vec3 position = FragmentInput{}.worldPosition;
        const auto record = uniformRecord(triangle, surface.alpha);
        const bool opaque = surface.alpha >= 1.0f;
        const std::size_t first = ABufferStorage::slot(tile, localBase + span.local);
        RowCounts counts{0, 0};
        for (int k = span.lo; k <= span.hi; ++k) {
            const std::size_t slot = first + std::size_t(k);
            const FragmentKey stored = storage.cullKey(slot);
            if (depthBits(depth[k]) > std::uint32_t(stored >> 32)) continue;  // test()
            ++counts.passed;
            const FragmentKey key = fragmentKey(depth[k], triangle);
            if (key >= stored) {
                ++counters.zCulled;
                continue;
            }
            counts.stored += (opaque ? writeOpaque(slot, key, surface, position, triangle)
                                     : place(slot, key, record))
                                 ? 1
                                 : 0;
        }
        return counts;
    }

private:
    // write()'s test of the whole key against the cull key (test() compared depths only).
    bool culled(std::size_t slot, FragmentKey key) {
        if (key < loadKey<kContended>(storage.cullKey(slot))) return false;
        ++counters.zCulled;
        return true;
    }

    // The record of a fragment whose surface is uniform over its triangle: its head alone.
    auto uniformRecord(std::uint32_t triangle, float alpha) const {
        const ABufferView& view = storage;
        return [view, triangle, alpha](std::uint32_t r) {
            RecordHead& head = view.record(r);
            head.triangle = triangle;
            head.alpha = alpha;
        };
    }

    // Links the fragment `key` into the pixel's list by the variant's insertion, `record(r)`
    // filling its record; true when it was stored.
    template <class Record>
    [[gnu::always_inline]] bool place(std::size_t slot, FragmentKey key, const Record& record) {
        InsertResult r;
        if constexpr (V.insertion == ListInsertion::PushFront) {
            r = pushFront<kContended>(storage, storage.head(slot, 0), key, record, cursor);
        } else if constexpr (V.backPointer) {
            r = insertWithTail<kContended>(storage, storage.head(slot, 0), storage.tail(slot), key,
                                           record, cursor, insert);
        } else if constexpr (V.insertion == ListInsertion::LockFree) {
            const int list = V.lists == 2 ? listOf(std::uint32_t(key)) : 0;
            r = insertSorted<kContended, V.earlyTermination>(storage, storage.head(slot, list), key,
                                                             record, cursor, saturation, insert);
        } else if constexpr (kContended) {
            const PixelLock lock(storage.lock(slot));
            r = insertSorted<false, V.earlyTermination>(storage, storage.head(slot, 0), key, record,
                                                        cursor, saturation, insert);
        } else {
            r = insertSorted<false, V.earlyTermination>(storage, storage.head(slot, 0), key, record,
                                                        cursor, saturation, insert);
        }
        switch (r) {
        case InsertResult::Stored:
            if constexpr (kContended)
                std::atomic_ref(storage.listLength(slot)).fetch_add(1, std::memory_order_relaxed);
            else
                ++storage.listLength(slot);
            return true;
        case InsertResult::Saturated:
            // Seed 000 Fig. 6: instead of just discarding, write the depth, so that later
            // fragments behind it are culled before insertion and allocate nothing.
            ++counters.saturated;
            lowerKey<kContended>(storage.cullKey(slot), key);
            return false;
        case InsertResult::Overflow: ++counters.overflow; return false;
        }
        return false;
    }

    // The G-buffer: depth test and write of the surface (copied float by float, as write()'s
    // records are). In the contended mode the key and the surface must change together, under
    // the pixel's lock.
    bool writeOpaque(std::size_t slot, FragmentKey key, const Surface& surface,
                     const glm::vec3& position, std::uint32_t triangle) {
        const auto update = [&] {
            if (key >= storage.opaqueKey(slot)) return false;
            storage.opaqueKey(slot) = key;
            StoredSurface& s = storage.opaqueSurface(slot);
            const float* from = &surface.baseColor.x;
            float* to = &s.surface.baseColor.x;
#pragma GCC unroll 12
            for (int k = 0; k < 12; ++k) to[k] = from[k];
            s.position = position;
            s.triangle = triangle;
            lowerKey<kContended>(storage.cullKey(slot), key);
            return true;
        };
        bool written;
        if constexpr (kContended) {
            const PixelLock lock(storage.lock(slot));
            written = update();
        } else {
            written = update();
        }
        counters.opaqueWritten += written ? 1 : 0;
        return written;
    }
};

// The pool pages this worker claimed in the storage's current pass (PoolCursor::reuse), kept in
// its tile scratch.
struct WorkerPages {
    std::uint64_t pass = 0;
    std::vector<std::uint32_t> pages;
    std::size_t heapBytes() const { return vectorBytes(pages); }
};
inline std::vector<std::uint32_t>& workerPages(TileWork& work, const ABufferStorage& storage) {
    WorkerPages& w = work.scratch<WorkerPages>();
    if (w.pass != storage.pass()) {
        w.pass = storage.pass();
        w.pages.clear();
    }
    return w.pages;
}

// The tile-parallel mode runs a tile block by block, the geometry pass of a block and then its
// shade-compositing pass, so that the resolve finds the block's records in L2 (16x16 pixels of
// 64 layers are 1.2 MB of records, a 64x64 tile 19 MB): planes-64 stage 2 432 -> 239 ms.
constexpr int kBlockSize = std::min(16, limits::kTileSize);
constexpr int kBlocksPerSide = limits::kTileSize / kBlockSize;

// A tile's triangles by the blocks their bounding boxes touch, in submission order.
class BlockBins {
public:
    void fill(const TileWork& work) {
        for (std::vector<std::uint32_t>& list : lists_) list.clear();
        const TileRect& r = work.rect;
        for (const std::uint32_t i : work.triangles) {
            const SetupTriangle& t = work.frame->triangles[i];
            const int x0 = std::max(t.minX, r.x0), x1 = std::min(t.maxX, r.x1 - 1);
            const int y0 = std::max(t.minY, r.y0), y1 = std::min(t.maxY, r.y1 - 1);
            if (x0 > x1 || y0 > y1) continue;
            for (int by = (y0 - r.y0) / kBlockSize; by <= (y1 - r.y0) / kBlockSize; ++by)
                for (int bx = (x0 - r.x0) / kBlockSize; bx <= (x1 - r.x0) / kBlockSize; ++bx)
                    lists_[std::size_t(by * kBlocksPerSide + bx)].push_back(i);
        }
    }
    std::span<const std::uint32_t> block(int bx, int by) const {
        return lists_[std::size_t(by * kBlocksPerSide + bx)];
    }

    std::size_t heapBytes() const {
        std::size_t bytes = 0;
        for (const std::vector<std::uint32_t>& list : lists_) bytes += vectorBytes(list);
        return bytes;
    }

private:
    std::array<std::vector<std::uint32_t>, kBlocksPerSide * kBlocksPerSide> lists_;
};

}  // namespace oitref::abuffer
