// The back-to-front draw orders: NDC-depth keys of draws' box centres or triangles' centroids, and
// the stable sort of the set-up triangles by them (draw_order.h).
#include "draw_order.h"

#include <algorithm>
#include <limits>

namespace oitref {

float drawOrderDepth(const glm::mat4& clipFromWorld, const glm::vec3& world) {
    const glm::vec4 clip = clipFromWorld * glm::vec4(world, 1.0f);
    const float depth = clip.z / clip.w;
    // NaN would break the sort's ordering; it sorts with the points behind the camera.
    if (!(clip.w > 0.0f) || depth != depth) return -std::numeric_limits<float>::infinity();
    return depth;
}

namespace {

// The centre of the draw's bounding box in world space (of its transformed vertices).
glm::vec3 boxCentre(const Draw& draw) {
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
    for (const glm::vec3& p : draw.mesh->positions) {
        const glm::vec3 w(draw.worldFromObject * glm::vec4(p, 1.0f));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    return draw.mesh->positions.empty() ? glm::vec3(0.0f) : 0.5f * (lo + hi);
}

glm::vec3 centroid(const Draw& draw, std::uint32_t primitive) {
    const Mesh& m = *draw.mesh;
    glm::vec3 sum(0.0f);
    for (int k = 0; k < 3; ++k) sum += m.positions[m.indices[3 * std::size_t(primitive) + k]];
    return glm::vec3(draw.worldFromObject * glm::vec4(sum / 3.0f, 1.0f));
}

}  // namespace

void sortDrawOrder(DrawOrder order, std::span<const Draw> draws, const View& view,
                   std::span<const SetupTriangle> triangles, std::vector<std::uint32_t>& out) {
    out.clear();
    if (order == DrawOrder::Submission) return;
    const glm::mat4 clipFromWorld = view.clipFromWorld();
    std::vector<float> drawKey;
    if (order == DrawOrder::ObjectsBackToFront) {
        drawKey.reserve(draws.size());
        for (const Draw& d : draws) drawKey.push_back(drawOrderDepth(clipFromWorld, boxCentre(d)));
    }
    struct Keyed {
        float key;
        std::uint32_t index;
    };
    std::vector<Keyed> keyed(triangles.size());
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        const SetupTriangle& t = triangles[i];
        keyed[i] = {
            order == DrawOrder::ObjectsBackToFront
                ? drawKey[t.drawIndex]
                : drawOrderDepth(clipFromWorld, centroid(draws[t.drawIndex], t.primitiveIndex)),
            i};
    }
    std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
        if (a.key != b.key) return a.key > b.key;
        return a.index < b.index;
    });
    out.reserve(keyed.size());
    for (const Keyed& k : keyed) out.push_back(k.index);
}

}  // namespace oitref
