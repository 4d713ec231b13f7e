// What the A-buffer's two passes share: the counters of a tile, which the geometry pass and the
// resolve both add to and the report names (TileCounters), their stage timer, and whether a
// frame has lists at all. Internal to the A-buffer strategy.
#pragma once

#include "raster/counters.h"
#include "raster/fragment_sink.h"
#include "shading/material.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>

namespace oitref::abuffer {

// Counters of one tile (summed over the threads that worked on it in the contended mode); the
// named ones go into the strategy's report as they are.
struct TileCounters {
    std::uint64_t generated = 0, zCulled = 0, opaqueWritten = 0, stored = 0, saturated = 0;
    std::uint64_t overflow = 0, steps = 0, retries = 0, abandoned = 0, arrayDropped = 0;
    std::uint64_t pixelsBeyondArray = 0;  // post-sort lists longer than the array
    std::uint64_t surfacesStored = 0;     // stored fragments whose record holds their surface
    std::uint64_t composited = 0, maxList = 0, pagesWanted = 0, maxBlockPages = 0;
    std::uint64_t insertNs = 0, resolveNs = 0;

    static constexpr auto fields() {
        using F = CounterField<TileCounters>;
        return std::array{F{"fragments_generated", &TileCounters::generated},
                          F{"rejected_zcull", &TileCounters::zCulled},
                          F{"rejected_saturation", &TileCounters::saturated},
                          F{"stored", &TileCounters::stored},
                          F{"dropped_overflow", &TileCounters::overflow},
                          F{"opaque_written", &TileCounters::opaqueWritten},
                          F{"max_list_length", &TileCounters::maxList, true},
                          F{"insert_steps", &TileCounters::steps},
                          F{"cas_retries", &TileCounters::retries},
                          F{"abandoned_records", &TileCounters::abandoned},
                          F{"composited", &TileCounters::composited},
                          F{"postsort_array_dropped", &TileCounters::arrayDropped},
                          F{"postsort_pixels_beyond_array", &TileCounters::pixelsBeyondArray},
                          F{"surfaces_stored", &TileCounters::surfacesStored},
                          F{nullptr, &TileCounters::pagesWanted},
                          F{nullptr, &TileCounters::maxBlockPages, true},
                          F{nullptr, &TileCounters::insertNs},
                          F{nullptr, &TileCounters::resolveNs}};
    }
};

inline std::uint64_t nsSince(std::chrono::steady_clock::time_point t0) {
    return std::uint64_t(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count());
}

// False when no material of the frame can give a transparent fragment: the A-buffer path is
// then left out (no list heads to clear or walk), seed 000's "path removed" case.
inline bool mayBeTransparent(const FrameGeometry& frame) {
    return std::any_of(frame.materials.begin(), frame.materials.end(), [](const Material& m) {
        return opacityOf(base(m)) != Opacity::AlwaysOpaque;
    });
}

}  // namespace oitref::abuffer
