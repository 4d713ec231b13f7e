// Deep list comparison (deep_compare.h): each pixel's visible surfaces as keys, matched with the
// truth's, the misordered ones counted through a longest increasing subsequence.
#include "deep_compare.h"

#include "printf.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace oitref {

namespace {

using Key = std::pair<std::uint32_t, std::uint32_t>;

// The surfaces of a pixel's list that a composite sees, as keys in list order. A sample
// without ids is the background where the file has ids (the truth's always has), and a surface
// where it has none: its Z need not be window depth.
std::vector<Key> visibleKeys(std::span<const DeepSample> px, DeepListComparison::Matching m,
                             bool withIds) {
    std::vector<Key> keys;
    for (const DeepSample& d : px) {
        if (withIds && d.primitiveId == DeepSample::kNoId &&
            (m == DeepListComparison::Matching::DrawAndPrimitive ? d.drawIndex : d.objectId) ==
                DeepSample::kNoId)
            continue;  // the background sample
        keys.emplace_back(m == DeepListComparison::Matching::DrawAndPrimitive ? d.drawIndex
                                                                              : d.objectId,
                          d.primitiveId);
        if (d.color.a >= 1.0f) break;
    }
    return keys;
}

// The length of the longest subsequence of `positions` that increases.
std::size_t longestIncreasing(const std::vector<std::size_t>& positions) {
    std::vector<std::size_t> tails;
    for (const std::size_t p : positions) {
        const auto it = std::lower_bound(tails.begin(), tails.end(), p);
        if (it == tails.end())
            tails.push_back(p);
        else
            *it = p;
    }
    return tails.size();
}

}  // namespace

DeepListComparison compareDeepLists(const DeepImage& image, const DeepImage& truth,
                                    std::span<const std::uint8_t> exclude) {
    using Matching = DeepListComparison::Matching;
    DeepListComparison c{image.hasDrawIds     ? Matching::DrawAndPrimitive
                         : image.hasObjectIds ? Matching::ObjectAndPrimitive
                                              : Matching::CountOnly};
    for (std::size_t i = 0; i < image.pixels(); ++i) {
        const bool ids = c.matching != Matching::CountOnly;
        const std::vector<Key> a = visibleKeys(image.at(i), c.matching, ids);
        const std::vector<Key> t = visibleKeys(truth.at(i), c.matching, true);
        std::uint64_t missing = 0, extra = 0, misordered = 0;
        if (c.matching == Matching::CountOnly) {
            missing = t.size() > a.size() ? t.size() - a.size() : 0;
            extra = a.size() > t.size() ? a.size() - t.size() : 0;
        } else {
            std::map<Key, std::size_t> truthPosition;
            for (std::size_t k = 0; k < t.size(); ++k) truthPosition.emplace(t[k], k);
            std::vector<std::size_t> positions;  // truth positions of the image's matches
            std::set<Key> seen;
            for (const Key& k : a) {
                const auto it = truthPosition.find(k);
                if (it == truthPosition.end() || !seen.insert(k).second)
                    ++extra;
                else
                    positions.push_back(it->second);
            }
            missing = t.size() - positions.size();
            misordered = positions.size() - longestIncreasing(positions);
        }
        if (missing + extra + misordered == 0) continue;
        if (!exclude.empty() && exclude[i]) {
            ++c.excludedDiffering;
            continue;
        }
        ++c.pixelsDiffering;
        c.missing += missing;
        c.extra += extra;
        c.misordered += misordered;
        if (c.firstX < 0) {
            c.firstX = int(i % std::size_t(image.width));
            c.firstY = int(i / std::size_t(image.width));
        }
    }
    return c;
}

std::string describeDeepPixel(const DeepImage& image, std::size_t pixel) {
    std::string text;
    const auto id = [](std::uint32_t v) {
        return v == DeepSample::kNoId ? std::string("-") : std::to_string(v);
    };
    for (const DeepSample& d : image.at(pixel))
        text += strprintf("    Z %.9g  ZBack %.9g  (%.6f, %.6f, %.6f) alpha %.6f  draw %s "
                          "primitive %s object %s\n",
                          double(d.z), double(d.zBack), double(d.color.r), double(d.color.g),
                          double(d.color.b), double(d.color.a), id(d.drawIndex).c_str(),
                          id(d.primitiveId).c_str(), id(d.objectId).c_str());
    return text.empty() ? "    (no samples)\n" : text;
}

}  // namespace oitref
