// Reading a glTF file's container and JSON, and the checks made before Assimp reads it
// (gltf_file.h).
#include "gltf_file.h"

#include "input_file.h"
#include "json_parse.h"
#include "memory_budget.h"
#include "scene_error.h"

#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>
#include <tuple>
#include <vector>

namespace oitref {

namespace fs = std::filesystem;

namespace {

// The chunk types of a GLB container ("JSON" and "BIN\0" read as little-endian words).
constexpr std::uint32_t kJsonChunk = 0x4E4F534Au, kBinChunk = 0x004E4942u;

std::uint32_t u32(std::string_view b, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

// The checks of one document, each failure "FILE: KEY: problem".
class Checker {
public:
    Checker(const GltfFile& d, const fs::path& file)
        : g_(d.json), d_(d), file_(file), name_(file.string()) {}

    void run() {
        // glTF 1.0 (Assimp reads it too) has nodes of another shape, unchecked here.
        const Json* asset = member(g_, "asset");
        const Json* version = asset ? member(*asset, "version") : nullptr;
        if (!version || !version->is_string() || version->get<std::string>().rfind("2.", 0) != 0)
            fail("asset.version", std::string(version ? version->dump() : "none") +
                                      ": oitref reads glTF 2.0 files only");
        checkNodes();
        checkScenes();
        checkBuffers();
        checkAccessors();
        checkPrimitives();
        checkSkins();
        checkAnimations();
        checkImages();
        checkMaterials();
        checkLights();
    }

private:
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        throw SceneError(name_ + ": " + key + ": " + problem);
    }

    // "an object", "a string".
    static std::string articled(std::string_view noun) {
        return (noun.find_first_of("aeiou") == 0 ? "an " : "a ") + std::string(noun);
    }

    // The member `key` of `object` when it is there, else nullptr.
    static const Json* member(const Json& object, const char* key) {
        if (!object.is_object()) return nullptr;
        const auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    // The list at the top-level `key`, or an empty one.
    const Json& list(const char* key) const {
        static const Json kEmpty = Json::array();
        const Json* l = member(g_, key);
        if (!l) return kEmpty;
        if (!l->is_array()) fail(key, "expected a list");
        return *l;
    }

    std::size_t index(const Json& v, std::size_t count, const std::string& key) const {
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= count)
            fail(key, v.dump() + " is not an index below " + std::to_string(count));
        return std::size_t(v.get<std::uint64_t>());
    }

    std::uint64_t length(const Json& object, const char* key, const std::string& where,
                         std::uint64_t fallback, std::uint64_t low) const {
        const Json* v = member(object, key);
        if (!v) return fallback;
        if (!v->is_number_unsigned() || v->get<std::uint64_t>() < low)
            fail(where + "." + key, v->dump() + " is not a whole number >= " + std::to_string(low));
        return v->get<std::uint64_t>();
    }

    // `count` numbers (or one, for count 0) in [low, high]; nothing when the key is absent.
    void numbers(const Json& object, const char* key, const std::string& where, std::size_t count,
                 double low, double high, const char* range) const {
        const Json* v = member(object, key);
        if (!v) return;
        const std::string k = where + "." + key;
        const auto check = [&](const Json& x, const std::string& at) {
            const double d = x.is_number() ? x.get<double>() : NAN;
            if (!(d >= low && d <= high))
                fail(at,
                     (x.is_number() ? x.dump() : articled(x.type_name())) + " is outside " + range);
        };
        if (count == 0) return check(*v, k);
        if (!v->is_array() || v->size() != count)
            fail(k, "expected " + std::to_string(count) + " numbers");
        for (std::size_t i = 0; i < count; ++i) check((*v)[i], k + "[" + std::to_string(i) + "]");
    }

    // glTF 2.0 "Nodes and Hierarchy": the hierarchy is a set of disjoint strict trees, each node
    // with at most one parent. Shared children, cycles (even among nodes no scene reaches) and
    // chains deeper than kMaxGltfNodeDepth are refused, iteratively, before Assimp recurses.
    void checkNodes() {
        const Json& nodes = list("nodes");
        const std::size_t n = nodes.size();
        if (n > kMaxGltfNodes)
            fail("nodes", std::to_string(n) + " nodes, more than the " +
                              std::to_string(kMaxGltfNodes) + " oitref reads");
        parent_.assign(n, kNone);
        const Json& meshes = list("meshes");
        const Json& cameras = list("cameras");
        for (std::size_t i = 0; i < n; ++i) {
            const std::string key = "nodes[" + std::to_string(i) + "]";
            const Json& node = nodes[i];
            if (!node.is_object()) fail(key, "expected an object");
            if (const Json* m = member(node, "mesh")) index(*m, meshes.size(), key + ".mesh");
            if (const Json* c = member(node, "camera")) index(*c, cameras.size(), key + ".camera");
            numbers(node, "matrix", key, 16, -FLT_MAX, FLT_MAX, "float's range");
            numbers(node, "translation", key, 3, -FLT_MAX, FLT_MAX, "float's range");
            numbers(node, "rotation", key, 4, -1.0, 1.0, "[-1, 1] (a unit quaternion)");
            numbers(node, "scale", key, 3, -FLT_MAX, FLT_MAX, "float's range");
            const Json* children = member(node, "children");
            if (!children) continue;
            if (!children->is_array()) fail(key + ".children", "expected a list");
            for (std::size_t k = 0; k < children->size(); ++k) {
                const std::string at = key + ".children[" + std::to_string(k) + "]";
                const std::size_t c = index((*children)[k], n, at);
                if (c == i) fail(at, "a node cannot be its own child");
                if (parent_[c] != kNone)
                    fail(at, "nodes[" + std::to_string(c) + "] is a child of nodes[" +
                                 std::to_string(parent_[c]) +
                                 "] already: glTF's node hierarchy "
                                 "is a set of disjoint trees, each node with at most one parent");
                parent_[c] = i;
            }
        }
        // Each node's depth, walking up to a node whose depth is known; a walk that meets its own
        // path is a cycle. Every node is on one finished walk: linear.
        std::vector<int> depth(n, 0);
        std::vector<std::size_t> path;
        std::vector<char> onPath(n, 0);
        for (std::size_t start = 0; start < n; ++start) {
            std::size_t i = start;
            while (i != kNone && depth[i] == 0) {
                if (onPath[i])
                    fail("nodes[" + std::to_string(i) + "]",
                         "its ancestors form a cycle: glTF's node hierarchy has no cycles");
                onPath[i] = 1;
                path.push_back(i);
                i = parent_[i];
            }
            int d = i == kNone ? 0 : depth[i];
            for (auto it = path.rbegin(); it != path.rend(); ++it) {
                depth[*it] = ++d;
                onPath[*it] = 0;
                if (d > kMaxGltfNodeDepth)
                    fail("nodes[" + std::to_string(*it) + "]",
                         "the node hierarchy is deeper than " + std::to_string(kMaxGltfNodeDepth) +
                             " levels");
            }
            path.clear();
        }
    }

    void checkScenes() {
        const Json& scenes = list("scenes");
        if (const Json* s = member(g_, "scene")) index(*s, scenes.size(), "scene");
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            const std::string key = "scenes[" + std::to_string(s) + "]";
            const Json* roots = member(scenes[s], "nodes");
            if (!roots) continue;
            if (!roots->is_array()) fail(key + ".nodes", "expected a list");
            std::vector<char> seen(parent_.size(), 0);
            for (std::size_t k = 0; k < roots->size(); ++k) {
                const std::string at = key + ".nodes[" + std::to_string(k) + "]";
                const std::size_t r = index((*roots)[k], parent_.size(), at);
                if (parent_[r] != kNone)
                    fail(at, "nodes[" + std::to_string(r) + "] is a child of nodes[" +
                                 std::to_string(parent_[r]) + "]: a scene lists root nodes only");
                if (seen[r]) fail(at, "nodes[" + std::to_string(r) + "] is listed twice");
                seen[r] = 1;
            }
        }
        // The scene drawn (the default one, else the first) must reach a mesh: a file that can
        // only pass is a mistake, as a JSON scene without objects is.
        const Json* chosen = member(g_, "scene");
        const std::size_t s = chosen ? std::size_t(chosen->get<std::uint64_t>()) : 0;
        if (s >= scenes.size()) fail("scenes", "nothing to draw: the file has no scene");
        std::vector<std::size_t> stack;
        if (const Json* roots = member(scenes[s], "nodes"))
            for (const Json& r : *roots) stack.push_back(std::size_t(r.get<std::uint64_t>()));
        const Json& nodes = list("nodes");
        while (!stack.empty()) {
            const Json& node = nodes[stack.back()];
            stack.pop_back();
            if (member(node, "mesh")) return;
            if (const Json* children = member(node, "children"))
                for (const Json& c : *children)
                    stack.push_back(std::size_t(c.get<std::uint64_t>()));
        }
        fail("scenes[" + std::to_string(s) + "]",
             "nothing to draw: no node of the scene has a mesh");
    }

    // glTF 2.0 "Buffers and Buffer Views" and "GLB-stored Buffer": each buffer's bytes are
    // there, in the BIN chunk, a data URI or a file beside this one, and each view lies within
    // its buffer.
    void checkBuffers() {
        const Json& buffers = list("buffers");
        std::vector<std::uint64_t> sizes;
        std::uint64_t total = 0;
        for (std::size_t b = 0; b < buffers.size(); ++b) {
            const std::string key = "buffers[" + std::to_string(b) + "]";
            if (!buffers[b].is_object()) fail(key, "expected an object");
            const Json* bytes = member(buffers[b], "byteLength");
            if (!bytes) fail(key, "no byteLength");
            const std::uint64_t size = length(buffers[b], "byteLength", key, 0, 1);
            sizes.push_back(size);
            const Json* uri = member(buffers[b], "uri");
            std::uint64_t held = 0;
            std::string source;
            if (!uri) {
                if (b != 0 || !d_.binLength)
                    fail(key, "no uri, and it is not the first buffer of a GLB with a BIN chunk");
                held = *d_.binLength;
                source = "the BIN chunk";
            } else {
                if (!uri->is_string()) fail(key + ".uri", "expected a string");
                const std::string text = uri->get<std::string>();
                if (text.rfind("data:", 0) == 0) {
                    held = dataUriBytes(text, key + ".uri");
                    source = "its data URI";
                } else {
                    const fs::path path = referenced(text, key + ".uri", "buffer");
                    try {
                        held = InputFile(path, "buffer").size();
                    } catch (const SceneError& e) {
                        fail(key + ".uri", e.what());
                    }
                    source = "its file";
                }
            }
            if (held < size)
                fail(key, "byteLength " + std::to_string(size) + " is more than the " +
                              std::to_string(held) + " bytes of " + source);
            // Over the document, each use of a file counted: forty buffers naming one file
            // each within the budget took five times it. Assimp holds a buffer three times
            // while it reads it (oitref's read, the stream's copy, its own).
            total += held;
            if (total > memoryAvailable() / 3)
                fail(key, "the buffers up to this one hold " + std::to_string(total >> 20) +
                              " MiB, more than a third of the " +
                              std::to_string(memoryAvailable() >> 20) +
                              " MiB this run may use (Assimp holds each buffer three times)");
        }
        const Json& views = list("bufferViews");
        for (std::size_t v = 0; v < views.size(); ++v) {
            const std::string key = "bufferViews[" + std::to_string(v) + "]";
            if (!views[v].is_object()) fail(key, "expected an object");
            const Json* buffer = member(views[v], "buffer");
            if (!buffer) fail(key, "no buffer");
            const std::size_t b = index(*buffer, sizes.size(), key + ".buffer");
            const std::uint64_t offset = length(views[v], "byteOffset", key, 0, 0);
            if (!member(views[v], "byteLength")) fail(key, "no byteLength");
            const std::uint64_t size = length(views[v], "byteLength", key, 0, 1);
            if (offset > sizes[b] || size > sizes[b] - offset)
                fail(key, "bytes " + std::to_string(offset) + " to " +
                              std::to_string(offset + size) + " lie beyond buffers[" +
                              std::to_string(b) + "]'s " + std::to_string(sizes[b]));
        }
    }

    // glTF 2.0 "Accessors" ("Data Alignment"): every element of an accessor lies within its
    // view, computed without overflow (an offset near 2^64 wrapped Assimp's own check into a read
    // before the buffer); an accessor without a view (zeros) within the memory budget. Sparse
    // accessors, whose indices would have to be read to be checked, are refused.
    void checkAccessors() {
        const Json& accessors = list("accessors");
        const Json& views = list("bufferViews");
        for (std::size_t a = 0; a < accessors.size(); ++a) {
            const std::string key = "accessors[" + std::to_string(a) + "]";
            const Json& accessor = accessors[a];
            if (!accessor.is_object()) fail(key, "expected an object");
            if (member(accessor, "sparse"))
                fail(key + ".sparse",
                     "sparse accessors are not read (their indices are not checked)");
            const std::uint64_t count = length(accessor, "count", key, 0, 1);
            if (!member(accessor, "count")) fail(key, "no count");
            const Json* component = member(accessor, "componentType");
            const std::uint64_t bytes = component ? componentBytes(*component) : 0;
            if (bytes == 0) fail(key + ".componentType", "expected one of glTF's component types");
            const Json* type = member(accessor, "type");
            const std::uint64_t element =
                type && type->is_string() ? elementBytes(*type, bytes) : 0;
            if (element == 0) fail(key + ".type", "expected SCALAR, VEC2 to VEC4 or MAT2 to MAT4");
            const Json* view = member(accessor, "bufferView");
            if (!view) {
                if (count > std::numeric_limits<std::uint64_t>::max() / element ||
                    count * element > memoryAvailable())
                    fail(key, std::to_string(count) +
                                  " elements of zeros need more than the memory "
                                  "this run may use");
                continue;
            }
            const std::size_t v = index(*view, views.size(), key + ".bufferView");
            const std::uint64_t viewBytes = length(views[v], "byteLength", "", 0, 0);
            const std::uint64_t stride =
                std::max(length(views[v], "byteStride", "", 0, 0), element);
            const std::uint64_t offset = length(accessor, "byteOffset", key, 0, 0);
            // offset + stride * (count - 1) + element <= viewBytes, in steps that cannot wrap.
            const bool fits = offset <= viewBytes && element <= viewBytes - offset &&
                              (count - 1) <= (viewBytes - offset - element) / stride;
            if (!fits)
                fail(key, std::to_string(count) + " elements of " + std::to_string(element) +
                              " bytes from byte " + std::to_string(offset) + " (stride " +
                              std::to_string(stride) + ") reach beyond bufferViews[" +
                              std::to_string(v) + "]'s " + std::to_string(viewBytes) + " bytes");
        }
    }

    // glTF 2.0 "Meshes": a primitive's mode is one of seven, and its indices (or, without them,
    // its positions) are enough for it: Assimp 5.2 asserts on a line loop of one index and
    // counts count - 2 faces of a strip or fan in unsigned arithmetic.
    void checkPrimitives() {
        const Json& meshes = list("meshes");
        const Json& accessors = list("accessors");
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            const Json* primitives = member(meshes[m], "primitives");
            const std::string mesh = "meshes[" + std::to_string(m) + "]";
            if (!primitives || !primitives->is_array() || primitives->empty())
                fail(mesh + ".primitives", "expected a list of at least one primitive");
            for (std::size_t p = 0; p < primitives->size(); ++p) {
                const std::string key = mesh + ".primitives[" + std::to_string(p) + "]";
                const Json& primitive = (*primitives)[p];
                const std::uint64_t mode = length(primitive, "mode", key, 4, 0);
                if (mode > 6) fail(key + ".mode", std::to_string(mode) + " is not a mode (0 to 6)");
                const Json* attributes = member(primitive, "attributes");
                const Json* position = attributes ? member(*attributes, "POSITION") : nullptr;
                if (position) checkAttributes(primitive, *attributes, *position, key);
                const Json* indices = member(primitive, "indices");
                const Json* counted = indices ? indices : position;
                if (!counted) continue;  // Assimp refuses a primitive without positions
                const std::size_t a = index(*counted, accessors.size(),
                                            key + (indices ? ".indices" : ".attributes.POSITION"));
                const std::uint64_t n = length(accessors[a], "count", "", 0, 0);
                // Points 1, lines 2 (in pairs), loops and strips 2, triangles 3 (in threes),
                // strips and fans 3.
                static constexpr std::uint64_t kLeast[] = {1, 2, 2, 2, 3, 3, 3};
                const bool paired = mode == 1 && n % 2 != 0, triples = mode == 4 && n % 3 != 0;
                if (n < kLeast[mode] || paired || triples)
                    fail(key, std::to_string(n) + (indices ? " indices" : " vertices") +
                                  " cannot make primitives of mode " + std::to_string(mode));
            }
        }
    }

    // The accessor `v` names at `key`: its count, and whether it is of `type` with float
    // components.
    std::uint64_t accessorCount(const Json& v, const std::string& key, const char* type) const {
        const Json& accessors = list("accessors");
        const Json& a = accessors[index(v, accessors.size(), key)];
        const Json* t = member(a, "type");
        const Json* component = member(a, "componentType");
        if (!t || *t != type || !component || *component != 5126)
            fail(key, std::string("expected an accessor of ") + type + " floats");
        return length(a, "count", "", 0, 0);
    }

    // glTF 2.0 "Skins": oitref leaves skins out, but Assimp reads them: its joints are nodes,
    // and inverseBindMatrices holds a MAT4 for each ("MUST have at least as many elements as
    // joints"); Assimp read past a shorter one.
    void checkSkins() {
        const Json& skins = list("skins");
        const Json& nodes = list("nodes");
        for (std::size_t i = 0; i < skins.size(); ++i) {
            const std::string key = "skins[" + std::to_string(i) + "]";
            const Json* joints = member(skins[i], "joints");
            if (!joints || !joints->is_array() || joints->empty())
                fail(key + ".joints", "expected a list of at least one node");
            for (std::size_t j = 0; j < joints->size(); ++j)
                index((*joints)[j], nodes.size(), key + ".joints[" + std::to_string(j) + "]");
            if (const Json* skeleton = member(skins[i], "skeleton"))
                index(*skeleton, nodes.size(), key + ".skeleton");
            // Optional in glTF 2.0 (identities), but Assimp 5.2 crashes without them.
            const Json* matrices = member(skins[i], "inverseBindMatrices");
            if (!matrices)
                fail(key, "no inverseBindMatrices: a skin without them is not read (Assimp 5.2 "
                          "crashes on one)");
            {
                const std::uint64_t n =
                    accessorCount(*matrices, key + ".inverseBindMatrices", "MAT4");
                if (n < joints->size())
                    fail(key + ".inverseBindMatrices", std::to_string(n) + " matrices for " +
                                                           std::to_string(joints->size()) +
                                                           " joints");
            }
        }
        for (std::size_t i = 0; i < nodes.size(); ++i)
            if (const Json* skin = member(nodes[i], "skin"))
                index(*skin, skins.size(), "nodes[" + std::to_string(i) + "].skin");
    }

    // glTF 2.0 "Animations": left out too, and read by Assimp: each channel names a sampler and
    // a node, and a sampler's output holds a value (three for CUBICSPLINE) per input time, one
    // per morph target for weights.
    void checkAnimations() {
        const Json& animations = list("animations");
        const Json& nodes = list("nodes");
        for (std::size_t i = 0; i < animations.size(); ++i) {
            const std::string key = "animations[" + std::to_string(i) + "]";
            const Json* samplers = member(animations[i], "samplers");
            const Json* channels = member(animations[i], "channels");
            if (!samplers || !samplers->is_array() || !channels || !channels->is_array())
                fail(key, "expected lists of samplers and channels");
            std::vector<std::uint64_t> keys(samplers->size()), values(samplers->size());
            const Json& accessors = list("accessors");
            for (std::size_t k = 0; k < samplers->size(); ++k) {
                const std::string at = key + ".samplers[" + std::to_string(k) + "]";
                const Json& sampler = (*samplers)[k];
                const Json* input = member(sampler, "input");
                const Json* output = member(sampler, "output");
                if (!input || !output) fail(at, "expected an input and an output");
                keys[k] = accessorCount(*input, at + ".input", "SCALAR");
                const Json& out = accessors[index(*output, accessors.size(), at + ".output")];
                values[k] = length(out, "count", "", 0, 0);
                const Json* interpolation = member(sampler, "interpolation");
                if (interpolation && *interpolation == "CUBICSPLINE") {
                    if (values[k] % 3 != 0)
                        fail(at + ".output", "CUBICSPLINE: a count not in threes");
                    values[k] /= 3;
                }
            }
            for (std::size_t c = 0; c < channels->size(); ++c) {
                const std::string at = key + ".channels[" + std::to_string(c) + "]";
                const Json* sampler = member((*channels)[c], "sampler");
                const Json* target = member((*channels)[c], "target");
                if (!sampler || !target) fail(at, "expected a sampler and a target");
                const std::size_t k = index(*sampler, samplers->size(), at + ".sampler");
                const Json* node = member(*target, "node");
                std::uint64_t perKey = 1;
                if (node) {
                    const Json& n = nodes[index(*node, nodes.size(), at + ".target.node")];
                    const Json* path = member(*target, "path");
                    if (path && *path == "weights")
                        perKey = std::max<std::uint64_t>(1, morphTargets(n));
                }
                if (keys[k] > values[k] / perKey)
                    fail(at, "its sampler's output holds " + std::to_string(values[k]) +
                                 " values for " + std::to_string(keys[k]) + " times of " +
                                 std::to_string(perKey) + " each");
            }
        }
    }

    // The morph targets of the mesh of `node`: the most of any of its primitives.
    std::uint64_t morphTargets(const Json& node) const {
        const Json* mesh = member(node, "mesh");
        const Json& meshes = list("meshes");
        if (!mesh || !mesh->is_number_unsigned() || mesh->get<std::uint64_t>() >= meshes.size())
            return 0;
        const Json* primitives = member(meshes[mesh->get<std::size_t>()], "primitives");
        std::uint64_t most = 0;
        if (primitives && primitives->is_array())
            for (const Json& p : *primitives)
                if (const Json* targets = member(p, "targets"); targets && targets->is_array())
                    most = std::max<std::uint64_t>(most, targets->size());
        return most;
    }

    // glTF 2.0 "Meshes": every attribute of a primitive, and of each of its morph targets, has
    // POSITION's count ("All attribute accessors for a given primitive MUST have the same
    // count"), and JOINTS_n and WEIGHTS_n come in pairs: Assimp 5.2 read past a shorter
    // JOINTS_1 and freed a pointer it never had for a WEIGHTS_1 without its JOINTS_1.
    void checkAttributes(const Json& primitive, const Json& attributes, const Json& position,
                         const std::string& key) const {
        const Json& accessors = list("accessors");
        const auto count = [&](const Json& v, const std::string& at) {
            return length(accessors[index(v, accessors.size(), at)], "count", "", 0, 0);
        };
        const std::uint64_t n = count(position, key + ".attributes.POSITION");
        const auto same = [&](const Json& set, const std::string& at) {
            if (!set.is_object()) fail(at, "expected an object of attributes");
            for (const auto& [name, v] : set.items()) {
                const std::string here = at + "." + name;
                if (count(v, here) != n)
                    fail(here, std::to_string(count(v, here)) + " elements, POSITION has " +
                                   std::to_string(n));
                for (const char* pair : {"JOINTS_", "WEIGHTS_"})
                    if (name.rfind(pair, 0) == 0) {
                        const std::string other = (pair[0] == 'J' ? "WEIGHTS_" : "JOINTS_") +
                                                  name.substr(std::strlen(pair));
                        if (!set.contains(other)) fail(here, "without its " + other);
                    }
            }
        };
        same(attributes, key + ".attributes");
        if (const Json* targets = member(primitive, "targets")) {
            if (!targets->is_array()) fail(key + ".targets", "expected a list");
            for (std::size_t t = 0; t < targets->size(); ++t)
                same((*targets)[t], key + ".targets[" + std::to_string(t) + "]");
        }
    }

    // The bytes of one element of `type` with components of `bytes`: a matrix's columns start
    // on 4-byte boundaries ("Data Alignment").
    static std::uint64_t elementBytes(const Json& type, std::uint64_t bytes) {
        const std::string t = type.get<std::string>();
        for (const auto& [name, rows, columns] : {std::tuple{"SCALAR", 1, 1},
                                                  {"VEC2", 2, 1},
                                                  {"VEC3", 3, 1},
                                                  {"VEC4", 4, 1},
                                                  {"MAT2", 2, 2},
                                                  {"MAT3", 3, 3},
                                                  {"MAT4", 4, 4}}) {
            if (t != name) continue;
            const std::uint64_t column = std::uint64_t(rows) * bytes;
            return columns == 1 ? column : std::uint64_t(columns) * ((column + 3) / 4 * 4);
        }
        return 0;
    }
    static std::uint64_t componentBytes(const Json& type) {
        if (!type.is_number_unsigned()) return 0;
        switch (type.get<std::uint64_t>()) {
        case 5120:
        case 5121: return 1;  // BYTE, UNSIGNED_BYTE
        case 5122:
        case 5123: return 2;  // SHORT, UNSIGNED_SHORT
        case 5125:
        case 5126: return 4;  // UNSIGNED_INT, FLOAT
        default: return 0;
        }
    }

    // glTF 2.0 "Images", "Textures", "Samplers": an image is a URI (a file held to the rule, or
    // a data URI) or a buffer view with its MIME type; a texture names an image and a sampler
    // that exist; a sampler's values are the ones glTF defines.
    void checkImages() {
        const Json& images = list("images");
        for (std::size_t i = 0; i < images.size(); ++i) {
            const std::string key = "images[" + std::to_string(i) + "]";
            if (!images[i].is_object()) fail(key, "expected an object");
            const Json* uri = member(images[i], "uri");
            const Json* view = member(images[i], "bufferView");
            if (bool(uri) == bool(view)) fail(key, "expected a uri or a bufferView, one of them");
            if (view) {
                index(*view, list("bufferViews").size(), key + ".bufferView");
                const Json* mime = member(images[i], "mimeType");
                if (!mime || !mime->is_string())
                    fail(key, "an image in a buffer view needs its mimeType");
                continue;
            }
            if (!uri->is_string()) fail(key + ".uri", "expected a string");
            const std::string text = uri->get<std::string>();
            if (text.rfind("data:", 0) == 0)
                dataUriBytes(text, key + ".uri");
            else
                referenced(text, key + ".uri", "image");
        }
        const Json& textures = list("textures");
        for (std::size_t t = 0; t < textures.size(); ++t) {
            const std::string key = "textures[" + std::to_string(t) + "]";
            if (!textures[t].is_object()) fail(key, "expected an object");
            if (const Json* source = member(textures[t], "source"))
                index(*source, images.size(), key + ".source");
            if (const Json* sampler = member(textures[t], "sampler"))
                index(*sampler, list("samplers").size(), key + ".sampler");
        }
        const Json& samplers = list("samplers");
        for (std::size_t i = 0; i < samplers.size(); ++i) {
            const std::string key = "samplers[" + std::to_string(i) + "]";
            if (!samplers[i].is_object()) fail(key, "expected an object");
            const auto defined = [&](const char* name, std::initializer_list<std::uint64_t> values,
                                     const char* which) {
                const Json* v = member(samplers[i], name);
                if (!v) return;
                for (const std::uint64_t value : values)
                    if (v->is_number_unsigned() && v->get<std::uint64_t>() == value) return;
                fail(key + "." + name, v->dump() + " is not one of glTF's " + which);
            };
            defined("magFilter", {9728, 9729}, "9728 NEAREST, 9729 LINEAR");
            defined("minFilter", {9728, 9729, 9984, 9985, 9986, 9987},
                    "9728 NEAREST, 9729 LINEAR, 9984 to 9987 (the mipmap filters)");
            defined("wrapS", {33071, 33648, 10497},
                    "33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT, 10497 REPEAT");
            defined("wrapT", {33071, 33648, 10497},
                    "33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT, 10497 REPEAT");
        }
    }

    // A material's textureInfo (glTF 2.0 "Texture Data"): a texture that exists, a texture
    // coordinate set number, and KHR_texture_transform's numbers finite.
    void checkTextureInfo(const Json& material, const char* name, const std::string& where) {
        const Json* info = member(material, name);
        if (!info) return;
        const std::string key = where + "." + name;
        if (!info->is_object()) fail(key, "expected an object");
        const Json* texture = member(*info, "index");
        if (!texture) fail(key, "no index");
        index(*texture, list("textures").size(), key + ".index");
        length(*info, "texCoord", key, 0, 0);
        const Json* ext = member(*info, "extensions");
        const Json* transform = ext ? member(*ext, "KHR_texture_transform") : nullptr;
        if (!transform) return;
        const std::string k = key + ".extensions.KHR_texture_transform";
        if (!transform->is_object()) fail(k, "expected an object");
        numbers(*transform, "offset", k, 2, -FLT_MAX, FLT_MAX, "float's finite range");
        numbers(*transform, "rotation", k, 0, -FLT_MAX, FLT_MAX, "float's finite range");
        numbers(*transform, "scale", k, 2, -FLT_MAX, FLT_MAX, "float's finite range");
        length(*transform, "texCoord", k, 0, 0);
    }

    // glTF 2.0 "Materials" (and KHR_materials_emissive_strength): factors in their ranges.
    void checkMaterials() {
        const Json& materials = list("materials");
        for (std::size_t m = 0; m < materials.size(); ++m) {
            const std::string key = "materials[" + std::to_string(m) + "]";
            const Json& material = materials[m];
            if (!material.is_object()) fail(key, "expected an object");
            if (const Json* pbr = member(material, "pbrMetallicRoughness")) {
                const std::string k = key + ".pbrMetallicRoughness";
                numbers(*pbr, "baseColorFactor", k, 4, 0.0, 1.0, "glTF's [0, 1]");
                numbers(*pbr, "metallicFactor", k, 0, 0.0, 1.0, "glTF's [0, 1]");
                numbers(*pbr, "roughnessFactor", k, 0, 0.0, 1.0, "glTF's [0, 1]");
            }
            numbers(material, "emissiveFactor", key, 3, 0.0, 1.0, "glTF's [0, 1]");
            if (const Json* pbr = member(material, "pbrMetallicRoughness")) {
                checkTextureInfo(*pbr, "baseColorTexture", key + ".pbrMetallicRoughness");
                checkTextureInfo(*pbr, "metallicRoughnessTexture", key + ".pbrMetallicRoughness");
            }
            for (const char* t : {"normalTexture", "occlusionTexture", "emissiveTexture"})
                checkTextureInfo(material, t, key);
            numbers(material, "alphaCutoff", key, 0, 0.0, FLT_MAX, "[0, float's largest]");
            if (const Json* ext = member(material, "extensions"))
                if (const Json* s = member(*ext, "KHR_materials_emissive_strength"))
                    numbers(*s, "emissiveStrength",
                            key + ".extensions.KHR_materials_emissive_strength", 0, 0.0, FLT_MAX,
                            "[0, float's largest]");
        }
    }

    // KHR_lights_punctual: colour in [0, 1], intensity and range within float.
    void checkLights() {
        const Json* ext = member(g_, "extensions");
        const Json* punctual = ext ? member(*ext, "KHR_lights_punctual") : nullptr;
        const Json* lights = punctual ? member(*punctual, "lights") : nullptr;
        if (!lights) return;
        if (!lights->is_array()) fail("KHR_lights_punctual.lights", "expected a list");
        for (std::size_t l = 0; l < lights->size(); ++l) {
            const std::string key = "KHR_lights_punctual.lights[" + std::to_string(l) + "]";
            numbers((*lights)[l], "color", key, 3, 0.0, 1.0, "[0, 1]");
            numbers((*lights)[l], "intensity", key, 0, 0.0, FLT_MAX, "[0, float's largest]");
            numbers((*lights)[l], "range", key, 0, FLT_MIN, FLT_MAX, "(0, float's largest]");
        }
    }

    // The file a URI names, held to the rule (input_file.h). A URI is a relative reference
    // with percent-encoding (glTF 2.0 "URIs"); one with a scheme or a host is not a file here.
    fs::path referenced(const std::string& uri, const std::string& key, const char* what) const {
        std::size_t scheme = 0;
        while (scheme < uri.size() &&
               (std::isalnum(static_cast<unsigned char>(uri[scheme])) || uri[scheme] == '+' ||
                uri[scheme] == '-' || uri[scheme] == '.'))
            ++scheme;
        if ((scheme > 0 && scheme < uri.size() && uri[scheme] == ':') || uri.rfind("//", 0) == 0)
            fail(key, "'" + uri + "': only relative file names and data: URIs are read");
        const std::optional<std::string> path = percentDecoded(uri);
        if (!path) fail(key, "'" + uri + "': a % not followed by two hex digits");
        return resolveReference(file_, *path, what, name_ + ": " + key);
    }

    // The bytes a data URI holds ("data:[type][;base64],DATA"), decoded.
    std::uint64_t dataUriBytes(const std::string& uri, const std::string& key) const {
        const std::size_t comma = uri.find(',');
        if (comma == std::string::npos) fail(key, "a data URI without a comma");
        const std::string_view header(uri.data() + 5, comma - 5);
        const std::string_view data(uri.data() + comma + 1, uri.size() - comma - 1);
        if (header.size() < 7 || header.substr(header.size() - 7) != ";base64")
            fail(key, "a data URI that is not base64");
        std::uint64_t digits = 0, padding = 0;
        for (const char c : data) {
            const bool digit = std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
            if (!(digit && padding == 0) && c != '=')
                fail(key, "a data URI holding a character that is not base64, or one after '='");
            (digit ? digits : padding) += 1;
        }
        if ((digits + padding) % 4 != 0 || padding > 2)
            fail(key, "a data URI whose base64 length is not a multiple of 4");
        return (digits + padding) / 4 * 3 - padding;
    }

    static constexpr std::size_t kNone = std::size_t(-1);
    const Json& g_;
    const GltfFile& d_;
    fs::path file_;
    std::string name_;
    std::vector<std::size_t> parent_;
};

}  // namespace

std::optional<std::string> percentDecoded(std::string_view uri) {
    const auto hex = [&](std::size_t at) {
        const int c = at < uri.size() ? std::tolower(static_cast<unsigned char>(uri[at])) : 0;
        return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    };
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        const int hi = hex(i + 1), lo = hex(i + 2);
        if (hi < 0 || lo < 0) return std::nullopt;
        out += char(hi * 16 + lo);
        i += 2;
    }
    return out;
}

bool looksLikeGltf(std::string_view bytes) {
    if (bytes.starts_with("glTF")) return true;
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    return first != std::string_view::npos && bytes[first] == '{';
}

GltfFile readGltfFile(const fs::path& file) {
    return parseGltfFile(readInputFile(file, "scene file"), file.string());
}

GltfFile parseGltfFile(std::string bytes, const std::string& name) {
    GltfFile d;
    d.bytes = std::move(bytes);
    const std::string_view b = d.bytes;
    if (b.size() < 4 || b.compare(0, 4, "glTF") != 0) {
        d.json = parseJson(b, name);
        return d;
    }
    // glTF 2.0 "GLB File Format Specification": a 12-byte header (magic, version 2, the length
    // of the whole file), a JSON chunk, then an optional BIN chunk and chunks to ignore; each
    // chunk a length, a type and its data.
    const auto damaged = [&](const std::string& what) {
        return SceneError(name + ": not a glTF 2.0 binary file: " + what);
    };
    if (b.size() < 12) throw damaged("the header is cut short");
    if (u32(b, 4) != 2) throw damaged("version " + std::to_string(u32(b, 4)) + ", not 2");
    if (u32(b, 8) != b.size())
        throw damaged("the header gives a length of " + std::to_string(u32(b, 8)) +
                      " bytes; the file has " + std::to_string(b.size()));
    std::optional<std::string_view> json;
    for (std::size_t at = 12, chunk = 0; at < b.size(); ++chunk) {
        if (b.size() - at < 8) throw damaged("chunk " + std::to_string(chunk) + " is cut short");
        const std::uint64_t length = u32(b, at), type = u32(b, at + 4);
        if (length > b.size() - at - 8)
            throw damaged("chunk " + std::to_string(chunk) + " claims " + std::to_string(length) +
                          " bytes; " + std::to_string(b.size() - at - 8) + " follow it");
        // "The start and the end of each chunk must be aligned to a 4-byte boundary": Assimp
        // rounds a length up to find the next chunk, and would read another BIN than this.
        if (length % 4 != 0)
            throw damaged("chunk " + std::to_string(chunk) + "'s length " + std::to_string(length) +
                          " is not a multiple of 4");
        if (chunk == 0 && type != kJsonChunk) throw damaged("the first chunk is not JSON");
        if (chunk == 0) json = b.substr(at + 8, length);
        if (chunk == 1 && type == kBinChunk) {
            d.binOffset = at + 8;
            d.binLength = length;
        }
        if (chunk > 0 && type == kJsonChunk) throw damaged("a second JSON chunk");
        if (chunk > 1 && type == kBinChunk) throw damaged("a BIN chunk that is not the second");
        at += 8 + length;
    }
    if (!json) throw damaged("no JSON chunk");
    d.json = parseJson(*json, name);
    return d;
}

void checkGltfFile(const GltfFile& document, const fs::path& file) {
    Checker(document, file).run();
}

}  // namespace oitref
