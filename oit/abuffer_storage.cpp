#include "abuffer_storage.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace oitref {

std::size_t ABufferStorage::perPixelBytes(int lists) {
    return std::size_t(lists) * sizeof(Link) + 2 * sizeof(FragmentKey) + sizeof(StoredSurface) +
           2 * sizeof(std::uint32_t);
}

void ABufferStorage::configure(const TileGrid& grid, int lists, std::size_t records) {
    slots_ = std::size_t(grid.tileCount()) * kTilePixels;
    lists_ = lists;
    // Record indices are 32 bits with one value reserved for null.
    const std::size_t maxPages = (std::size_t(kNullRecord) - 1) / kPageRecords;
    poolPages_ = std::uint32_t(std::min(records / kPageRecords, maxPages));
    if (slots_ != allocatedSlots_ || lists_ != allocatedLists_) {
        heads_ = UninitializedArray<Link>(slots_ * std::size_t(lists_));
        opaqueKeys_ = UninitializedArray<FragmentKey>(slots_);
        cullKeys_ = UninitializedArray<FragmentKey>(slots_);
        opaqueSurfaces_ = UninitializedArray<StoredSurface>(slots_);
        lengths_ = UninitializedArray<std::uint32_t>(slots_);
        locks_ = std::make_unique<std::uint32_t[]>(slots_);
        allocatedSlots_ = slots_;
        allocatedLists_ = lists_;
    }
    if (poolRecords() != allocatedRecords_) {
        pool_ = UninitializedArray<FragmentRecord>(poolRecords());
        allocatedRecords_ = poolRecords();
    }
}

void ABufferStorage::beginPass(bool clearPixels) {
    static std::atomic<std::uint64_t> passes{0};
    pass_ = passes.fetch_add(1, std::memory_order_relaxed) + 1;
    nextPage_.store(0, std::memory_order_relaxed);
    if (clearPixels)
        for (int t = 0; t < int(slots_ / kTilePixels); ++t) clearTile(t);
}

void ABufferStorage::clearTile(int tile, bool lists) {
    const std::size_t first = slot(tile, 0), last = first + kTilePixels;
    std::fill(opaqueKeys_.get() + first, opaqueKeys_.get() + last, kFarthestKey);
    std::fill(cullKeys_.get() + first, cullKeys_.get() + last, kFarthestKey);
    if (!lists) return;
    std::fill(heads_.get() + first * std::size_t(lists_), heads_.get() + last * std::size_t(lists_),
              kEndLink);
    std::fill(lengths_.get() + first, lengths_.get() + last, 0u);
}

std::size_t ABufferStorage::bytes() const {
    return slots_ * perPixelBytes(lists_) + poolRecords() * sizeof(FragmentRecord);
}

}  // namespace oitref
