// The A-buffer strategy template: the frame lifecycle (pool sizing, overflow and growth), the
// tile's schedule of its two passes (the geometry pass, abuffer_geometry_pass.h, and the
// shade-compositing pass, abuffer_resolve_pass.h), and the report of the counters; one
// instantiation per variant (abuffer_strategy.h).
#include "abuffer_strategy.h"

#include "abuffer_geometry_pass.h"
#include "abuffer_insert.h"
#include "abuffer_resolve_pass.h"
#include "abuffer_storage.h"

#include "raster/limits.h"
#include "raster/tile_rasterizer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace oitref {

namespace {

// The default pool: room for 16 fragments per pixel of the frame (seed 000 ran with 1 GB at
// 1024x1024, room for 18), and at least for 4 tiles of 256 layers (in the tile-parallel mode
// the pool holds only the blocks in flight, so deep scenes fit on any thread count). Pages
// cost nothing until touched.
constexpr std::size_t kDefaultRecordsPerPixel = 16;
constexpr std::size_t kDefaultMinRecords =
    4 * 256 * std::size_t(limits::kTileSize) * std::size_t(limits::kTileSize);
// Render attempts --abuffer-grow makes before it reports the overflow anyway.
constexpr int kMaxGrowPasses = 4;

// setLitResolveInVectors's switch.
std::atomic<bool> litResolveInVectors{true};

// The A-buffer options as the strategy uses them.
struct ABufferOptions {
    std::size_t budgetBytes;  // pool + per-pixel buffers; 0 = the default for the resolution
    bool grow;                // on overflow, render again with a pool that fits
    int postsortArray;        // ppll-postsort's local array
    float saturation;         // early termination threshold of the * variants, in (0, 1)

    explicit ABufferOptions(const StrategyOptions& o)
        : budgetBytes(std::size_t(o.number(kABufferMbOption) * double(1 << 20))),
          grow(o.flag(kABufferGrowOption)), postsortArray(int(o.integer(kPostsortArrayOption))),
          saturation(float(o.number(kSaturationOption))) {}
};

using namespace abuffer;

template <ABufferVariant V> class ABufferStrategy final : public Strategy {
public:
    explicit ABufferStrategy(const StrategyOptions& options)
        : options_(options), storage_(std::make_unique<ABufferStorage>()) {}

    void checkSettings(const FrameSettings& settings) const override { poolRecordsFor(settings); }

    void beginFrame(const FrameSettings& settings) override {
        settings_ = settings;
        grid_ = TileGrid::forViewport(settings.width, settings.height);
        // A pool grown for an earlier frame of this size stays grown: a camera path grows once.
        const std::size_t records = poolRecordsFor(settings);
        const bool keepGrown = options_.grow && grown_.width == settings.width &&
                               grown_.height == settings.height && grown_.mode == settings.mode;
        storage_->configure(grid_, keepGrown ? std::max(records, grown_.records) : records);
        initialRecords_ = storage_->poolRecords();
        passes_ = 1;
        inTileOrder_ = false;
        beginPass();
    }

    // Tile-parallel: block by block, the geometry pass, then the shade-compositing pass, with
    // the worker's pool pages reused by its next block.
    void renderTile(TileWork& work, Image& out) const override {
        storage_->clearTile(work.tileIndex, mayBeTransparent(*work.frame));
        BlockBins& bins = work.scratch<BlockBins>();
        bins.fill(work);
        const TileRect& r = work.rect;
        for (int by = 0; r.y0 + by * kBlockSize < r.y1; ++by)
            for (int bx = 0; r.x0 + bx * kBlockSize < r.x1; ++bx) {
                const int x0 = r.x0 + bx * kBlockSize, y0 = r.y0 + by * kBlockSize;
                const TileRect block{x0, y0, std::min(x0 + kBlockSize, r.x1),
                                     std::min(y0 + kBlockSize, r.y1)};
                insert<false>(work, block, bins.block(bx, by));
                resolve(work, block, out);
            }
    }

    void insertTile(TileWork& work) const override {
        insert<true>(work, work.rect, work.triangles);
    }
    void resolveTile(TileWork& work, Image& out) const override { resolve(work, work.rect, out); }

    FrameEnd endFrame() override {
        totals_ = tiles_.total();
        if (totals_.overflow == 0) return FrameEnd::Done;
        if (options_.grow && passes_ < kMaxGrowPasses) {
            // neededPages() is an upper bound in the tile-parallel mode, unless more distinct
            // threads than settings_.threads claimed pages (a task arena may change its
            // workers); in the contended mode what the shares want varies from run to run.
            // Where it is not above the pool, double.
            const std::size_t pool = storage_->poolPages();
            const std::size_t pages =
                settings_.mode == ExecutionMode::Contended || neededPages() <= pool
                    ? std::max(neededPages(), 2 * pool)
                    : neededPages();
            storage_->configure(grid_, pages * ABufferStorage::kPageRecords);
            grown_ = {settings_.width, settings_.height, settings_.mode, storage_->poolRecords()};
            ++passes_;
            beginPass();
            return FrameEnd::RenderAgain;
        }
        // Which worker had how many pages depended on the threads' timing: render again with
        // one thread, block after block, each block then reusing the whole pool, so that a
        // block overflows exactly when it alone needs more than the pool, for every thread
        // count.
        if (settings_.mode == ExecutionMode::TileParallel && settings_.threads > 0 &&
            !inTileOrder_) {
            inTileOrder_ = true;
            ++passes_;
            beginPass();
            return FrameEnd::RenderAgainInTileOrder;
        }
        return FrameEnd::Done;
    }

    StrategyReport report() const override {
        const TileCounters& t = totals_;
        const double pixels = double(settings_.width) * double(settings_.height);
        // The tile-order pass runs on one thread.
        const double threads = inTileOrder_ ? 1.0 : double(std::max(settings_.threads, 1));
        StrategyReport r;
        r.append(t);
        r.counters.insert(
            r.counters.end(),
            {
                {"mean_list_length", pixels > 0 ? double(t.stored) / pixels : 0.0},
                {"steps_per_insertion", t.stored + t.saturated > 0
                                            ? double(t.steps) / double(t.stored + t.saturated)
                                            : 0.0},
                {"record_bytes", double(kRecordBytes)},
                {"pool_records", double(storage_->poolRecords())},
                // What the frame's lists hold at once on a GPU (seed 000's budget question): a pool
                // of this layout reserves whole records.
                {"pool_bytes_frame", double(t.stored * kRecordBytes)},
                // Of them, what the fragments wrote: record heads, and surfaces where they vary
                // (surfaces_stored).
                {"pool_bytes_written",
                 double(t.stored * sizeof(RecordHead) + t.surfacesStored * sizeof(RecordSurface))},
                // The pages threads claimed: in the tile-parallel mode the blocks in flight
                // (workers reuse their pages, claimed in runs with guard pages that are never
                // written), so it depends on the thread count.
                {"pool_bytes_claimed", double(std::size_t(storage_->pagesClaimed()) *
                                              ABufferStorage::kPageRecords * kRecordBytes)},
                {"buffer_bytes", double(storage_->bytes())},
                // CPU time of each stage summed over tiles, over the thread count: comparable to
                // wall time when the threads were busy (seed 000 Table 1's 1st and 2nd stage).
                {"stage1_ms", double(t.insertNs) * 1e-6 / threads},
                {"stage2_ms", double(t.resolveNs) * 1e-6 / threads},
                {"passes", double(passes_)},
            });
        if (t.overflow > 0) {
            const double needMiB =
                double(storage_->bytes() - storage_->poolRecords() * kRecordBytes +
                       neededPages() * ABufferStorage::kPageRecords * kRecordBytes) /
                double(1 << 20);
            r.warnings.push_back("A-buffer overflow: " + std::to_string(t.overflow) +
                                 " fragments did not fit the pool of " +
                                 std::to_string(storage_->poolRecords()) +
                                 " and were dropped; the frame needs about " +
                                 std::to_string(int(std::ceil(needMiB))) +
                                 " MiB (--abuffer-mb), or use --abuffer-grow");
        }
        if (storage_->poolRecords() != initialRecords_ && t.overflow == 0)
            r.warnings.push_back("A-buffer grew from " + std::to_string(initialRecords_) + " to " +
                                 std::to_string(storage_->poolRecords()) + " records");
        if (t.arrayDropped > 0)
            r.warnings.push_back(
                std::to_string(t.pixelsBeyondArray) + " pixels held more than the " +
                std::to_string(options_.postsortArray) +
                " fragments of the post-sort array; their " + std::to_string(t.arrayDropped) +
                " farthest were left out: such a pixel is exact only if its "
                "transparent surfaces in front of the nearest opaque one fit");
        return r;
    }

    std::size_t bufferBytes() const override { return storage_->bytes(); }
    // The per-pixel buffers and a reserved record for every stored fragment; the tile scratch
    // (block bins, sort arrays) is the CPU's working memory, which a GPU does not keep.
    double bytesPerPixel(std::size_t) const override {
        const double pixels = double(settings_.width) * double(settings_.height);
        return double(ABufferStorage::perPixelBytes()) +
               (pixels > 0 ? double(totals_.stored * kRecordBytes) / pixels : 0.0);
    }

private:
    // The fragment records the budget leaves after the per-pixel buffers of a frame of these
    // settings; throws std::invalid_argument when that is not one page.
    std::size_t poolRecordsFor(const FrameSettings& settings) const {
        const TileGrid grid = TileGrid::forViewport(settings.width, settings.height);
        const std::size_t slots = std::size_t(grid.tileCount()) * ABufferStorage::kTilePixels;
        const std::size_t perPixel = slots * ABufferStorage::perPixelBytes();
        const std::size_t budget =
            options_.budgetBytes
                ? options_.budgetBytes
                : perPixel +
                      std::max(slots * kDefaultRecordsPerPixel, kDefaultMinRecords) * kRecordBytes;
        const std::size_t minimum = perPixel + ABufferStorage::kPageRecords * kRecordBytes;
        if (budget < minimum)
            throw std::invalid_argument(
                "A-buffer budget of " + std::to_string(budget >> 20) + " MiB cannot hold the " +
                std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                " per-pixel buffers and one page of fragments: it needs at least " +
                std::to_string((minimum + (1 << 20) - 1) >> 20) + " MiB");
        return (budget - perPixel) / kRecordBytes;
    }

    // Pages that would have held the last pass. Tile-parallel: each worker reuses its pages
    // block after block, so the largest block's pages, in whole runs, per thread always fit.
    // Contended: every thread's share of every tile claims its own pages.
    std::size_t neededPages() const {
        const std::size_t threads = std::size_t(std::max(settings_.threads, 1));
        if (settings_.mode == ExecutionMode::Contended)
            return totals_.pagesWanted + std::size_t(grid_.tileCount()) * threads;
        const std::size_t run = PoolCursor::kRunPages;
        const std::size_t runs = (totals_.maxBlockPages + run - 1) / run;
        return threads * runs * (run + PoolCursor::kGuardPages);
    }

    void beginPass() {
        tiles_.reset(std::size_t(grid_.tileCount()));
        storage_->beginPass(settings_.mode == ExecutionMode::Contended);
    }

    // The geometry pass of `triangles` (in the contended mode, one thread's share of the
    // tile's) over `rect`, a block of the work's tile or the whole tile.
    template <bool kContended>
    void insert(TileWork& work, const TileRect& rect,
                std::span<const std::uint32_t> triangles) const {
        const auto start = std::chrono::steady_clock::now();
        const RasterCounters before = work.counters;
        const int localBase =
            (rect.y0 - work.rect.y0) * limits::kTileSize + (rect.x0 - work.rect.x0);
        GeometrySink<V, kContended> sink{
            storage_->view(), work.tileIndex, localBase, options_.saturation, {}, {}, {}};
        sink.cursor.storage = storage_.get();
        if constexpr (!kContended) sink.cursor.reuse = &workerPages(work, *storage_);
        rasterizeTile(*work.frame, triangles, rect, sink, work.counters);
        TileCounters& c = sink.counters;
        c.generated = work.counters.generated - before.generated;
        // write() returns true for stored and for opaque fragments written: counted by the
        // rasterizer in a register, where a count in the sink would be a chain through memory.
        c.stored = work.counters.stored - before.stored - c.opaqueWritten;
        c.zCulled += (work.counters.generated - before.generated) -
                     (work.counters.depthPassed - before.depthPassed);
        c.steps = sink.insert.steps;
        c.retries = sink.insert.retries;
        c.abandoned = sink.insert.abandoned;
        c.pagesWanted = sink.cursor.pages + (c.overflow + ABufferStorage::kPageRecords - 1) /
                                                ABufferStorage::kPageRecords;
        c.maxBlockPages = c.pagesWanted;
        c.insertNs = nsSince(start);
        addCounters(tiles_[std::size_t(work.tileIndex)], c, kContended);
    }

    // The shade-compositing pass over `rect`, a block of the work's tile or the whole tile.
    void resolve(TileWork& work, const TileRect& r, Image& out) const {
        if (work.frame->lightGrid)
            resolveWith<true>(work, r, out);
        else
            resolveWith<false>(work, r, out);
    }

    template <bool kGrid> void resolveWith(TileWork& work, const TileRect& r, Image& out) const {
        const auto start = std::chrono::steady_clock::now();
        const FrameGeometry& frame = *work.frame;
        const ABufferView view = storage_->view();
        const bool batched =
            litResolveInVectors.load(std::memory_order_relaxed) &&
            std::any_of(frame.materials.begin(), frame.materials.end(), [](const Material& m) {
                return litModel(m) && opacityOf(base(m)) != Opacity::AlwaysOpaque;
            });
        TileCounters c;
        ResolvePass<V, kGrid>(frame, view, work.scratch<ResolveScratch>(),
                              {settings_.background, options_.saturation, options_.postsortArray,
                               settings_.deep, batched})
            .run(work, r, out, c);
        c.resolveNs = nsSince(start);
        addCounters(tiles_[std::size_t(work.tileIndex)], c,
                    settings_.mode == ExecutionMode::Contended);
    }

    ABufferOptions options_;
    FrameSettings settings_;
    TileGrid grid_;
    std::unique_ptr<ABufferStorage> storage_;
    // Per-tile counters, written by the tiles' tasks (one slot each, or atomically).
    mutable PerTileCounters<TileCounters> tiles_;
    TileCounters totals_;
    std::size_t initialRecords_ = 0;
    struct Grown {
        int width = 0, height = 0;
        ExecutionMode mode = ExecutionMode::TileParallel;
        std::size_t records = 0;
    } grown_;  // the pool --abuffer-grow reached, and for which frames
    int passes_ = 1;
    bool inTileOrder_ = false;
};

}  // namespace

void setLitResolveInVectors(bool on) {
    litResolveInVectors.store(on, std::memory_order_relaxed);
}

template <ABufferVariant V>
std::unique_ptr<Strategy> makeABufferStrategy(const StrategyOptions& options) {
    return std::make_unique<ABufferStrategy<V>>(options);
}

template std::unique_ptr<Strategy> makeABufferStrategy<kPpllPostSort>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPpllPostMerge16>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPresortLf>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPresortLfEarly>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPresortLfMerge2>(const StrategyOptions&);
template std::unique_ptr<Strategy>
makeABufferStrategy<kPresortLfMerge2Early>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPresortLfBp>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPresortCs>(const StrategyOptions&);
template std::unique_ptr<Strategy> makeABufferStrategy<kPresortCsEarly>(const StrategyOptions&);

}  // namespace oitref
