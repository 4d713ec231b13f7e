// Sizing and allocating the A-buffer's per-pixel buffers and fragment pool, and clearing them per
// pass and per tile (abuffer_storage.h).
#include "abuffer_storage.h"

#include <algorithm>

namespace oitref {

std::size_t ABufferStorage::perPixelBytes() {
    return sizeof(PixelState) + sizeof(StoredSurface);
}

void ABufferStorage::configure(const TileGrid& grid, std::size_t records) {
    slots_ = std::size_t(grid.tileCount()) * kTilePixels;
    // Record indices are 32 bits with one value reserved for null.
    const std::size_t maxPages = (std::size_t(kNullRecord) - 1) / kPageRecords;
    poolPages_ = std::uint32_t(std::min(records / kPageRecords, maxPages));
    if (slots_ != allocatedSlots_) {
        pixels_ = UninitializedArray<PixelState>(slots_);
        opaqueSurfaces_ = UninitializedArray<StoredSurface>(slots_);
        for (std::size_t i = 0; i < slots_; ++i) pixels_[i].lock = 0;
        allocatedSlots_ = slots_;
    }
    if (poolRecords() != allocatedRecords_) {
        heads_ = UninitializedArray<RecordHead>(poolRecords());
        surfaces_ = UninitializedArray<RecordSurface>(poolRecords());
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
    for (std::size_t i = first; i < last; ++i) {
        PixelState& p = pixels_[i];
        p.cull = p.opaque = kFarthestKey;
        if (lists) {
            p.heads[0] = p.heads[1] = kEndLink;
            p.length = 0;
        }
    }
}

std::size_t ABufferStorage::bytes() const {
    return slots_ * perPixelBytes() + poolRecords() * kRecordBytes;
}

}  // namespace oitref
