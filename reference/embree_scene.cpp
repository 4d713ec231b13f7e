// Embree 3 scene and all-hits traversal over window-space triangles parallel to the window.
// Facts relied on (confirmed by tests/reference): a context filter that rejects every candidate
// sees every hit and needs RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION (Debian's build asserts on
// it), for packets too (rtcIntersect8 with the COHERENT flag: 1.3-1.4x faster per ray than
// rtcIntersect1); robust mode uses the Pluecker test on the stored vertices, whose error the
// covers' margin absorbs (docs/reference.md "Why no owned pixel centre can be missed"); hits
// arrive unsorted.
#include "embree_scene.h"

#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace oitref {

namespace {

// The device error callback runs inside Embree, where no exception may pass: it records the
// first message, and the calling code throws it.
struct ErrorSink {
    std::mutex mutex;
    std::string message;
};

void onDeviceError(void* user, RTCError code, const char* str) {
    auto* sink = static_cast<ErrorSink*>(user);
    const std::lock_guard lock(sink->mutex);
    if (sink->message.empty())
        sink->message = "Embree error " + std::to_string(int(code)) + ": " + (str ? str : "");
}

// The intersect context, extended with where the hits go (Embree passes the context pointer
// to the filter unchanged, so the embedded context must come first).
struct HitCollector {
    RTCIntersectContext context;
    std::vector<std::uint32_t>* found;  // one list per packet lane
};

void collectAndReject(const RTCFilterFunctionNArguments* args) {
    auto* collector = reinterpret_cast<HitCollector*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        // The ray's id is its lane in the caller's packet, whatever packet size Embree hands
        // the filter.
        const unsigned lane = RTCRayN_id(args->ray, args->N, i);
        collector->found[lane].push_back(RTCHitN_primID(args->hit, args->N, i));
        args->valid[i] = 0;  // reject: traversal goes on to the next candidate
    }
}

}  // namespace

struct EmbreeScene::State {
    ErrorSink errors;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    int version = 0;

    void check() {
        const std::lock_guard lock(errors.mutex);
        if (!errors.message.empty()) throw EmbreeError(errors.message);
    }
    ~State() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

EmbreeScene::EmbreeScene(std::span<const glm::vec3> triangleVertices, int threads)
    : state_(std::make_unique<State>()) {
    State& s = *state_;
    const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
    s.device = rtcNewDevice(config.c_str());
    if (!s.device) throw EmbreeError("cannot create an Embree device");
    rtcSetDeviceErrorFunction(s.device, onDeviceError, &s.errors);
    // What the candidate search relies on (docs/reference.md): filters, and no back-face
    // culling (covers keep the set-up triangles' two windings).
    if (rtcGetDeviceProperty(s.device, RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED) != 0)
        throw EmbreeError("this Embree build culls back faces; the ground truth needs both");
    if (rtcGetDeviceProperty(s.device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) == 0)
        throw EmbreeError("this Embree build has no filter functions; the ground truth needs them");
    s.version = int(rtcGetDeviceProperty(s.device, RTC_DEVICE_PROPERTY_VERSION));
    s.scene = rtcNewScene(s.device);
    // Robust: the Pluecker test on the stored vertices (Triangle4v), the test the covers'
    // margin is derived for; MEDIUM builds without spatial splits, so each triangle sits in one
    // leaf and is reported at most once per ray.
    rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_MEDIUM);
    const std::size_t triangles = triangleVertices.size() / 3;
    if (triangles > 0) {
        RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree allocates the buffers with the padding its SIMD loads need.
        auto* vertices = static_cast<float*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), triangleVertices.size()));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
        s.check();
        for (std::size_t i = 0; i < triangleVertices.size(); ++i) {
            vertices[3 * i] = triangleVertices[i].x;
            vertices[3 * i + 1] = triangleVertices[i].y;
            vertices[3 * i + 2] = triangleVertices[i].z;
            indices[i] = unsigned(i);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(s.scene, geometry);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(s.scene);
    s.check();
}

EmbreeScene::~EmbreeScene() = default;

int EmbreeScene::version() const {
    return state_->version;
}

void EmbreeScene::trianglesAt(const glm::vec2 points[8], int count,
                              std::vector<std::uint32_t> found[8]) const {
    HitCollector collector;
    rtcInitIntersectContext(&collector.context);
    collector.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    collector.context.filter = collectAndReject;
    collector.found = found;
    alignas(32) RTCRayHit8 rh{};
    alignas(32) int valid[8];
    for (int i = 0; i < 8; ++i) {
        valid[i] = i < count ? -1 : 0;
        const int j = i < count ? i : 0;
        // From z = -1 along +z: every triangle, at a z in [0, 1], is met at a t in [1, 2] (up
        // to Embree's reciprocal), well inside [tnear, tfar].
        rh.ray.org_x[i] = points[j].x;
        rh.ray.org_y[i] = points[j].y;
        rh.ray.org_z[i] = -1.0f;
        rh.ray.dir_x[i] = 0.0f;
        rh.ray.dir_y[i] = 0.0f;
        rh.ray.dir_z[i] = 1.0f;
        rh.ray.tnear[i] = 0.0f;
        rh.ray.tfar[i] = 3.0f;
        rh.ray.mask[i] = ~0u;
        rh.ray.flags[i] = 0;
        rh.ray.id[i] = unsigned(i);
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, state_->scene, &collector.context, &rh);
    state_->check();
}

}  // namespace oitref
