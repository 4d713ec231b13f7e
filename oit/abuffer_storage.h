// The A-buffer as a GPU builds it (seed 000 §4.2, seed 001 §3.4): a fragment pool allocated up
// front and handed out through an atomic counter, per-pixel head links updated with atomics,
// and the G-buffer of the deferred pipeline (seed 000 §3-4): each pixel's nearest opaque
// surface and the depth that manual Z-cull tests against.
//
// Layout. Per-pixel buffers are tile-major (slot = tile * kTileSize^2 + local), so that a tile
// touches one contiguous range. The pool is handed out in pages of kPageRecords records: a
// tile (or, in the contended mode, each thread's share of a tile) claims a page with one
// atomic add and fills it alone, so records of one pixel's list sit close together and the
// counter is not a point of contention.
//
// Memory is plain storage allocated without initialisation (pages cost nothing until
// touched) and accessed through std::atomic_ref where threads may meet.
#pragma once

#include "shading/fragment.h"

#include "raster/binner.h"
#include "raster/limits.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>

namespace oitref {

// A fragment's place in the total order (docs/pipeline.md "Conventions"): window depth, then the
// set-up triangle (in submission order, so the same order as DepthKey's draw and primitive). Depths
// are in [0, 1], where float bits order as unsigned integers; + 0.0f turns -0 into +0.
using FragmentKey = std::uint64_t;
inline constexpr FragmentKey kFarthestKey = ~FragmentKey{0};

inline std::uint32_t depthBits(float depth) {
    return std::bit_cast<std::uint32_t>(depth + 0.0f);
}
inline FragmentKey fragmentKey(float depth, std::uint32_t triangle) {
    return FragmentKey{depthBits(depth)} << 32 | triangle;
}
inline float keyDepth(FragmentKey k) {
    return std::bit_cast<float>(std::uint32_t(k >> 32));
}

// A list link: the depth bits of the record it points to, and the record's index. Keeping the
// target's depth in the link lets an insertion walk compare without reading the record, and
// lets one 64-bit compare-and-swap check both ([LHL14], seed 000 §4.2).
using Link = std::uint64_t;
inline constexpr std::uint32_t kNullRecord = ~std::uint32_t{0};
inline constexpr Link kEndLink = ~Link{0};  // depth bits above every real depth, null index

// The link to `record`, which holds the fragment `key`: its depth bits are the key's.
inline Link linkTo(FragmentKey key, std::uint32_t record) {
    return (key & ~Link{0xFFFFFFFF}) | record;
}
inline std::uint32_t linkRecord(Link l) {
    return std::uint32_t(l);
}
inline std::uint32_t linkDepthBits(Link l) {
    return std::uint32_t(l >> 32);
}

// What shading needs of a fragment in the G-buffer: the material's Surface, the world position
// (for lights and the view vector) and the set-up triangle (its material, and the tie-break of
// the order). Kept in full precision, so that deferred shading gives the bits forward shading
// gives.
struct StoredSurface {
    Surface surface;           // 48 bytes
    glm::vec3 position{0.0f};  // 12
    std::uint32_t triangle = 0;
};

// A pool record is split in two arrays at the same index, so that a fragment writes only what
// it must. The head (16 bytes) is what building and walking the lists read, and all a fragment
// whose surface is the same over its triangle stores: its material reads no fragment input
// (readsAttributes), so the resolve evaluates the same Surface again from the material (a pure
// function of the same inputs: the same bits) instead of reading it back.
struct RecordHead {
    Link next;               // accessed through std::atomic_ref
    std::uint32_t triangle;  // the set-up triangle: its material, and the order's tie-break
    float alpha;             // the Surface's opacity: early termination accumulates it
};
static_assert(sizeof(RecordHead) == 16);

// The rest of a fragment whose surface varies over its triangle (56 bytes): the Surface but its
// alpha, and the world position. Seed 000 stores 48 bytes per fragment (packed normal and
// colour) and seed 001 24 (a shaded colour, depth and next pointer); oitref keeps the Surface
// unpacked, because its point is to match the ground truth to 1e-5, and lighting at resolve
// (seed 000's deferred shade-compositing) needs normal, position and material.
struct RecordSurface {
    glm::vec3 baseColor;
    glm::vec3 emissive;
    glm::vec3 normal;
    float roughness, metallic;
    glm::vec3 position;
};
static_assert(sizeof(RecordSurface) == 56);
// The fragment path copies the Surface in float by float in this order (GeometrySink).
static_assert(offsetof(RecordSurface, emissive) == 12 && offsetof(RecordSurface, normal) == 24 &&
              offsetof(RecordSurface, metallic) == 40 && offsetof(RecordSurface, position) == 44);
inline constexpr std::size_t kRecordBytes = sizeof(RecordHead) + sizeof(RecordSurface);

// An array whose elements are left uninitialised: make_unique_for_overwrite still runs default
// member initialisers, which would touch every page of a pool that may be mostly unused. The
// element types are implicit-lifetime aggregates, so storage from operator new holds them.
template <class T> class UninitializedArray {
public:
    UninitializedArray() = default;
    explicit UninitializedArray(std::size_t n)
        : data_(static_cast<T*>(::operator new(n * sizeof(T), kAlignment))) {}
    T& operator[](std::size_t i) { return data_.get()[i]; }
    T* get() { return data_.get(); }

private:
    // Cache-line aligned, so that pool pages (whole lines) of different threads share no line.
    static constexpr std::align_val_t kAlignment{std::max<std::size_t>(alignof(T), 64)};
    struct Free {
        void operator()(T* p) const { ::operator delete(p, kAlignment); }
    };
    std::unique_ptr<T, Free> data_;
};

// What a fragment touches of its pixel, side by side: one cache line serves the cull test, the
// insertion and the length, where separate arrays cost a line each (and, being multiples of 4 KiB
// apart, stalled loads behind stores to the other arrays).
struct PixelState {
    FragmentKey cull;    // G-buffer key, or a saturated fragment's: manual Z-cull
    FragmentKey opaque;  // G-buffer key
    Link heads[2];       // the second: merge2's second list, or presort-lf-bp's last record
    std::uint32_t length;
    std::uint32_t lock;  // 0 = free; left at 0 between frames
};

// The per-pixel buffers and the pool of an ABufferStorage, as the fragment path and the resolve
// address them. A copy lives in each thread's sink, so that the fragment path reads the
// pointers from its own stack rather than through the storage object that all threads share.
class ABufferView {
public:
    Link& head(std::size_t slot, int list) const { return pixels_[slot].heads[list]; }
    Link& tail(std::size_t slot) const { return pixels_[slot].heads[1]; }
    FragmentKey& opaqueKey(std::size_t slot) const { return pixels_[slot].opaque; }
    FragmentKey& cullKey(std::size_t slot) const { return pixels_[slot].cull; }
    StoredSurface& opaqueSurface(std::size_t slot) const { return opaqueSurfaces_[slot]; }
    std::uint32_t& listLength(std::size_t slot) const { return pixels_[slot].length; }
    std::uint32_t& lock(std::size_t slot) const { return pixels_[slot].lock; }
    RecordHead& record(std::uint32_t i) const { return heads_[i]; }
    RecordSurface& recordSurface(std::uint32_t i) const { return surfaces_[i]; }

private:
    friend class ABufferStorage;
    PixelState* pixels_ = nullptr;
    StoredSurface* opaqueSurfaces_ = nullptr;
    RecordHead* heads_ = nullptr;
    RecordSurface* surfaces_ = nullptr;
};

class ABufferStorage {
public:
    static constexpr std::uint32_t kPageRecords = 256;
    static constexpr int kTilePixels = limits::kTileSize * limits::kTileSize;

    // Bytes per pixel of the per-pixel buffers: G-buffer key, cull key and two head links (8
    // each; merge2 uses the second head), list length and lock (4 each), G-buffer surface (64).
    static std::size_t perPixelBytes();

    // Sizes the buffers for `grid`: the per-pixel buffers, and a pool of `records` records
    // (rounded down to whole pages). Keeps the allocations when the sizes did not change.
    void configure(const TileGrid& grid, std::size_t records);

    // Starts a frame (or a new attempt at one): no page handed out yet, and a new pass id. With
    // clearPixels, also clears every pixel's buffers (the contended mode, where no single
    // thread owns a tile).
    void beginPass(bool clearPixels);
    // Unique over all storages and passes: pages a worker kept belong to this pass only.
    std::uint64_t pass() const { return pass_; }
    // Clears the per-pixel buffers of one tile; the list heads and lengths only with `lists`.
    void clearTile(int tile, bool lists = true);

    // Up to `n` consecutive fresh pages: the first one's index and how many (none when the pool
    // is exhausted).
    struct PageRun {
        std::uint32_t first = 0, count = 0;
    };
    PageRun claimPages(std::uint32_t n) {
        const std::uint32_t first = nextPage_.fetch_add(n, std::memory_order_relaxed);
        return first < poolPages_ ? PageRun{first, std::min(n, poolPages_ - first)} : PageRun{};
    }
    std::uint32_t pagesClaimed() const {
        return std::min(nextPage_.load(std::memory_order_relaxed), poolPages_);
    }
    std::uint32_t poolPages() const { return poolPages_; }
    std::size_t poolRecords() const { return std::size_t(poolPages_) * kPageRecords; }
    std::size_t bytes() const;

    static std::size_t slot(int tile, int local) {
        return std::size_t(tile) * kTilePixels + std::size_t(local);
    }
    // Valid until the next configure().
    ABufferView view() {
        ABufferView v;
        v.pixels_ = pixels_.get();
        v.opaqueSurfaces_ = opaqueSurfaces_.get();
        v.heads_ = heads_.get();
        v.surfaces_ = surfaces_.get();
        return v;
    }

private:
    std::size_t slots_ = 0;
    std::uint32_t poolPages_ = 0;
    std::uint64_t pass_ = 0;
    UninitializedArray<PixelState> pixels_;
    UninitializedArray<StoredSurface> opaqueSurfaces_;
    UninitializedArray<RecordHead> heads_;  // the pool: record heads and surfaces
    UninitializedArray<RecordSurface> surfaces_;
    std::size_t allocatedSlots_ = 0, allocatedRecords_ = 0;
    std::atomic<std::uint32_t> nextPage_{0};
};

}  // namespace oitref
