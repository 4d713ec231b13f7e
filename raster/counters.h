// One mechanism for the pipeline's and the strategies' counters: a struct of std::uint64_t
// fields lists each field once, in a static `fields()` table, with the name the stats JSON
// and the strategy reports give it and how two values combine (sum, or maximum). Summing
// (plainly, or atomically where threads share the totals), visiting for the JSON writers and
// reports, and per-tile totals (PerTileCounters) all read that table, so that a new counter is
// one field and one row.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

namespace oitref {

template <class C> struct CounterField {
    const char* name;  // in the stats JSON or the strategy's report; nullptr: internal only
    std::uint64_t C::*member;
    bool maximum = false;  // combines as the larger value, not the sum
};

// to += from, field by field; atomically when other threads add to `to` at the same time.
template <class C> void addCounters(C& to, const C& from, bool atomically = false) {
    static_assert(alignof(std::uint64_t) >= std::atomic_ref<std::uint64_t>::required_alignment,
                  "counters are added with std::atomic_ref");
    for (const CounterField<C>& f : C::fields()) {
        std::uint64_t& t = to.*f.member;
        const std::uint64_t v = from.*f.member;
        if (!atomically) {
            t = f.maximum ? std::max(t, v) : t + v;
        } else if (!f.maximum) {
            std::atomic_ref(t).fetch_add(v, std::memory_order_relaxed);
        } else {
            std::atomic_ref ref(t);
            std::uint64_t seen = ref.load(std::memory_order_relaxed);
            while (seen < v && !ref.compare_exchange_weak(seen, v)) {
            }
        }
    }
}

// visit(name, value) for each named field, in the table's order.
template <class C, class Visit> void forEachCounter(const C& c, Visit&& visit) {
    for (const CounterField<C>& f : C::fields())
        if (f.name) visit(f.name, c.*f.member);
}

// A frame's counters of type C per tile, each written by the thread that runs the tile (in the
// A-buffer's contended mode by several threads at once, through addCounters' atomic path),
// and their total, summed in tile order: the same for every thread count.
template <class C> class PerTileCounters {
public:
    void reset(std::size_t tiles) { tiles_.assign(tiles, C{}); }
    C& operator[](std::size_t tile) { return tiles_[tile]; }
    C total() const {
        C sum{};
        for (const C& t : tiles_) addCounters(sum, t);
        return sum;
    }

private:
    std::vector<C> tiles_;
};

}  // namespace oitref
