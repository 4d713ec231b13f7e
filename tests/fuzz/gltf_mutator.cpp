// Mutates glTF 2.0 files (.gltf text and .glb containers) for the fuzz tests.
#include "gltf_mutator.h"

#include "scenes/gltf_data.h"
#include "scenes/gltf_file.h"
#include "tests/support/gltf_builder.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>

namespace oitref::test {

namespace {

using Json = nlohmann::ordered_json;

// The chunk types of a GLB container ("JSON" and "BIN\0" read as little-endian words).
constexpr std::uint32_t kJsonChunk = 0x4E4F534Au, kBinChunk = 0x004E4942u;

std::uint32_t u32At(const std::string& b, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

void setU32(std::string& b, std::size_t at, std::uint32_t v) {
    std::memcpy(b.data() + at, &v, 4);
}

// A GLB container of `json` and `bin`, each chunk padded to 4 bytes as the specification asks
// (the JSON with spaces, the BIN with zeros) unless `pad` is false.
std::string container(std::string json, const std::optional<std::string>& bin, bool pad = true) {
    while (pad && json.size() % 4) json += ' ';
    std::string body = u32(std::uint32_t(json.size())) + "JSON" + json;
    if (bin) {
        std::string b = *bin;
        while (pad && b.size() % 4) b += '\0';
        body += u32(std::uint32_t(b.size())) + std::string("BIN\0", 4) + b;
    }
    return "glTF" + u32(2) + u32(std::uint32_t(12 + body.size())) + body;
}

const std::string kDataUri = "data:application/octet-stream;base64,";

// Every byte of `text` percent-encoded, in upper or lower case hex.
std::string percentEncoded(const std::string& text, bool upper) {
    std::string out;
    for (const char c : text) {
        char hex[4];
        std::snprintf(hex, sizeof hex, upper ? "%%%02X" : "%%%02x", unsigned(std::uint8_t(c)));
        out += hex;
    }
    return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
        text.replace(at, from.size(), to);
    return text;
}

// The top-level list `key`, made when missing or not a list.
Json& list(Json& doc, const char* key) {
    Json& l = doc[key];
    if (!l.is_array()) l = Json::array();
    return l;
}

// The roots of the scene drawn (the default one, else the first), made when missing.
Json& roots(Json& doc) {
    Json& scenes = list(doc, "scenes");
    if (scenes.empty()) scenes.push_back(Json::object());
    const auto chosen = doc.find("scene");
    const std::size_t s = chosen != doc.end() && chosen->is_number_unsigned() &&
                                  chosen->get<std::uint64_t>() < scenes.size()
                              ? std::size_t(chosen->get<std::uint64_t>())
                              : 0;
    if (!scenes[s].is_object()) scenes[s] = Json::object();
    Json& r = scenes[s]["nodes"];
    if (!r.is_array()) r = Json::array();
    return r;
}

// A new node that draws the first mesh when there is one.
Json meshNode(const Json& doc) {
    const auto meshes = doc.find("meshes");
    return meshes != doc.end() && meshes->is_array() && !meshes->empty() ? Json{{"mesh", 0}}
                                                                         : Json::object();
}

// `from` without the entries equal to `value`.
void drop(Json& from, const Json& value) {
    if (!from.is_array()) return;
    Json kept = Json::array();
    for (const Json& v : from)
        if (v != value) kept.push_back(v);
    from = std::move(kept);
}

// Nothing named `name` in the work folder any more (no file, link, FIFO or device): each name
// is made once.
void place(FuzzInput& in, const std::string& name) {
    const auto named = [&](const auto& entry) { return entry.first == name; };
    std::erase_if(in.files, named);
    std::erase_if(in.links, named);
    std::erase(in.fifos, name);
    std::erase(in.devices, name);
}

void link(FuzzInput& in, const std::string& name, const std::string& target) {
    place(in, name);
    in.links.emplace_back(name, target);
}

void fifo(FuzzInput& in, const std::string& name) {
    place(in, name);
    in.fifos.push_back(name);
}

void device(FuzzInput& in, const std::string& name) {
    place(in, name);
    in.devices.push_back(name);
}

}  // namespace

std::vector<GltfSeed> quadSeeds() {
    // Textured: a data-URI image with a sampler and a transform, and an image file beside it.
    Json dataImage = quadGltf("quad.bin"), fileImage = quadGltf("quad.bin");
    makeTextured(dataImage, {{"uri", std::string("data:image/png;base64,") + kOneTexelPngBase64}},
                 {{"magFilter", 9728}, {"minFilter", 9987}, {"wrapS", 33648}});
    dataImage["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform", {{"offset", {0.5, 0}}, {"rotation", 0.3}, {"scale", {2, 2}}}}};
    makeTextured(fileImage, {{"uri", "t.png"}});
    // Every texture role on one image: emissive (sRGB) and metallic-roughness (linear) too.
    Json roles = fileImage;
    roles["materials"][0]["emissiveTexture"] = {{"index", 0}};
    roles["materials"][0]["emissiveFactor"] = {1, 0.5, 0.25};
    roles["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0},
                                                                                 {"texCoord", 0}};
    const std::string png =
        decodeDataUri(std::string("data:;base64,") + kOneTexelPngBase64, "seed");
    return {
        {"quad.gltf", quadGltf("quad.bin").dump(), {{"quad.bin", quadBytes()}}},
        {"quad-data.gltf", quadGltf(kDataUri + base64(quadBytes())).dump(), {}},
        {"quad.glb", container(quadGltf(std::nullopt).dump(), quadBytes()), {}},
        {"quad-texture-data.gltf", dataImage.dump(), {{"quad.bin", quadBytes()}}},
        {"quad-texture-file.gltf", fileImage.dump(), {{"quad.bin", quadBytes()}, {"t.png", png}}},
        {"quad-texture-roles.gltf", roles.dump(), {{"quad.bin", quadBytes()}, {"t.png", png}}}};
}

// A document being mutated: its JSON, a GLB's BIN chunk, and the rest of the input.
struct GltfMutator::Draft {
    Json doc;
    bool glb = false;
    std::optional<std::string> bin;
    FuzzInput input;  // all but the document itself
    std::vector<std::pair<std::string, std::string>> seedFiles;
    bool fifoDocument = false;  // the document's name made a FIFO
};

FuzzInput GltfMutator::mutate(const GltfSeed& seed) {
    Draft d;
    d.seedFiles = seed.files;
    d.input.files = seed.files;
    d.input.scene = "{dir}/" + seed.name;
    d.input.outside = {{"quad.bin", quadBytes()}};
    for (const auto& f : seed.files)
        if (f.first != "quad.bin") d.input.outside.push_back(f);
    const std::string& b = seed.bytes;
    std::string json = b;
    d.glb = b.size() >= 20 && b.compare(0, 4, "glTF") == 0;
    if (d.glb) {
        // The seeds are well-formed: a JSON chunk, then maybe a BIN chunk.
        const std::size_t jsonLength = std::min<std::size_t>(u32At(b, 12), b.size() - 20);
        json = b.substr(20, jsonLength);
        const std::size_t binAt = 20 + jsonLength;
        if (binAt + 8 <= b.size() && u32At(b, binAt + 4) == kBinChunk)
            d.bin = b.substr(binAt + 8, u32At(b, binAt));
    }
    d.doc = Json::parse(json, nullptr, false);
    if (d.doc.is_discarded() || !d.doc.is_object()) {
        d.input.files.insert(d.input.files.begin(), {seed.name, generic_.mutateBytes(b)});
        return d.input;
    }
    bool generic = false, lengths = false;
    // One change mostly, so that a change that keeps the file good is seen getting past the
    // loader; sometimes two or three.
    for (int c = 0, changes = pick(4) == 0 ? 2 + int(pick(2)) : 1; c < changes; ++c) {
        switch (pick(d.glb ? 10 : 8)) {
        case 0:
        case 1:
        case 2: mutateGraph(d); break;
        case 3:
        case 4:
        case 5: mutateUri(d); break;
        case 6: mutateLength(d); break;
        case 7: generic = true; break;
        default: lengths = true;
        }
    }
    std::string text = d.doc.dump(pick(2) == 0 ? -1 : 1);
    // Mutator's JSON mutations walk every node: not on the documents of 100,000 nodes.
    if (generic && text.size() < (256u << 10)) text = generic_.mutateJson(text);
    std::string bytes = text;
    if (d.glb) {
        bytes = container(text, d.bin);
        if (lengths) mutateContainer(d, text, bytes);
    }
    if (d.fifoDocument)
        d.input.fifos.push_back(seed.name);
    else
        d.input.files.insert(d.input.files.begin(), {seed.name, bytes});
    // A glTF file is read as a scene, or, named as a mesh file by a scene file, by the mesh
    // import: both must hold it to the same rules.
    if (pick(4) == 0) {
        d.input.files.emplace_back("s.json",
                                   R"({"materials": {"m": {"model": "lambert", )"
                                   R"("color": [0.2, 0.6, 1], "alpha": 0.5}}, )"
                                   R"("camera": {"eye": [0, 0, 4], "target": [0, 0, 0]}, )"
                                   R"("objects": [{"material": "m", "mesh": {"file": ")" +
                                       seed.name + R"("}}]})");
        d.input.scene = "{dir}/s.json";
    }
    return d.input;
}

// glTF 2.0 "Nodes and Hierarchy": the hierarchy must be a set of disjoint strict trees. Most
// changes break that; a new tree, a chain within the depth limit, nodes within the count limit
// and a node moved under another keep it.
void GltfMutator::mutateGraph(Draft& d) {
    Json& doc = d.doc;
    // Both made first: adding a key to the document moves its other members.
    roots(doc);
    list(doc, "nodes");
    Json& nodes = doc["nodes"];
    Json& scene = roots(doc);
    const auto add = [&](Json node) {
        nodes.push_back(std::move(node));
        return nodes.size() - 1;
    };
    // An existing node, or now and then a new one.
    const auto some = [&](Json fresh) {
        return nodes.empty() || pick(4) == 0 ? add(std::move(fresh)) : pick(nodes.size());
    };
    // An existing node other than `node`, of two or more (a node its own child is a change of
    // its own); or now and then, and when there is no other, a new one.
    const auto existingOther = [&](const Json& node) {
        const std::size_t k = pick(nodes.size() - 1);
        return node.is_number_unsigned() && k >= node.get<std::uint64_t>() ? k + 1 : k;
    };
    const auto other = [&](const Json& node) {
        return nodes.size() < 2 || pick(4) == 0 ? add(Json::object()) : existingOther(node);
    };
    const auto adopt = [&](std::size_t parent, Json child) {
        if (!nodes[parent].is_object()) return;
        Json& children = nodes[parent]["children"];
        if (!children.is_array()) children = Json::array();
        children.push_back(std::move(child));
    };
    switch (pick(11)) {
    case 0: {  // a cycle of new nodes no scene lists, sometimes above a root of the scene
        const std::size_t k = 1 + pick(4), base = nodes.size();
        for (std::size_t j = 0; j < k; ++j) add({{"children", Json::array({base + (j + 1) % k})}});
        if (pick(3) == 0 && !scene.empty()) {
            adopt(base + pick(k), scene[pick(scene.size())]);
        } else if (pick(2) == 0) {
            // The reported crash: the root a chain's top, the chain as long as the node limit
            // allows (Assimp overflowed its stack on 100,000 nodes, accepted the cycle on 5,000).
            const std::size_t room = kMaxGltfNodes - std::min(kMaxGltfNodes, nodes.size());
            const std::size_t length =
                std::max<std::size_t>(1, std::array<std::size_t, 3>{10, 5'000, room}[pick(3)]);
            const std::size_t top = nodes.size();
            for (std::size_t n = 0; n + 1 < length; ++n)
                add({{"children", Json::array({top + n + 1})}});
            add(meshNode(doc));
            scene.push_back(top);
            adopt(base + pick(k), top);
        }
        break;
    }
    case 1: {  // a child of two parents, or of one parent twice
        const std::size_t child = some(meshNode(doc)), first = other(child);
        adopt(first, child);
        adopt(pick(3) == 0 ? first : other(child), child);
        break;
    }
    case 2: {  // a diamond: each level's two nodes share the next one, 2^levels paths down
        const std::size_t levels = std::array{2, 3, 10, 25, 40}[pick(5)], top = nodes.size();
        for (std::size_t l = 0; l < levels; ++l) {
            add({{"children", Json::array({top + 2 * l + 1, top + 2 * l + 2})}});
            add({{"children", Json::array({top + 2 * l + 2})}});
        }
        add(meshNode(doc));
        scene.push_back(top);
        break;
    }
    case 3: {  // a chain about the depth limit, ending in a mesh or above a root of the scene
        const std::size_t depth = std::array<std::size_t, 6>{2,
                                                             kMaxGltfNodeDepth - 1,
                                                             kMaxGltfNodeDepth,
                                                             kMaxGltfNodeDepth + 1,
                                                             kMaxGltfNodeDepth + 500,
                                                             30'000}[pick(6)];
        const std::size_t top = nodes.size();
        for (std::size_t k = 0; k + 1 < depth; ++k) add({{"children", Json::array({top + k + 1})}});
        if (!scene.empty() && pick(2) == 0) {
            const Json root = scene[pick(scene.size())];
            drop(scene, root);
            add({{"children", Json::array({root})}});
        } else {
            add(meshNode(doc));
        }
        scene.push_back(top);
        break;
    }
    case 4:  // a root of the scene given a parent, maybe one no scene lists
        if (!scene.empty()) {
            const Json root = scene[pick(scene.size())];
            adopt(other(root), root);
        }
        break;
    case 5: {  // a child that is not the index of a node, or children that are not a list
        const std::size_t parent = some(meshNode(doc)), n = nodes.size();
        const std::array<Json, 15> bad = {
            n,    n + 1, 4294967296ull, UINT64_MAX, -1,   -4294967296ll,    0.5,           1.0,
            -0.0, 1e300, "0",           nullptr,    true, Json::array({0}), Json::object()};
        if (pick(4) == 0 && nodes[parent].is_object())
            nodes[parent]["children"] = bad[pick(bad.size())];
        else
            adopt(parent, bad[pick(bad.size())]);
        break;
    }
    case 6: {  // a node its own child
        const std::size_t node = some(meshNode(doc));
        adopt(node, node);
        break;
    }
    case 7: {  // very many nodes no scene lists, on either side of the limit
        const std::size_t n = std::min(nodes.size(), kMaxGltfNodes);
        const std::size_t count = std::array<std::size_t, 4>{
            5'000, kMaxGltfNodes - n, kMaxGltfNodes + 1 - n, 250'000}[pick(4)];
        for (std::size_t k = 0; k < count; ++k) nodes.push_back(Json::object());
        break;
    }
    case 8:  // the scene's roots, or which scene is drawn, broken
        switch (pick(6)) {
        case 0:
            if (!scene.empty()) scene.push_back(scene[0]);  // listed twice
            break;
        case 1: scene.push_back(nodes.size() + pick(3)); break;
        case 2: scene.push_back(std::array<Json, 4>{-1, "0", 0.5, nullptr}[pick(4)]); break;
        case 3:  // a node with a parent listed as a root
            for (const Json& node : nodes)
                if (node.is_object() && node.contains("children") && node["children"].is_array() &&
                    !node["children"].empty()) {
                    scene.push_back(node["children"][0]);
                    break;
                }
            break;
        case 4: scene = std::array<Json, 3>{0, Json::object(), "0"}[pick(3)]; break;
        default:  // last: the document's members move
            doc["scene"] =
                std::array<Json, 5>{doc["scenes"].size(), -1, "0", 0.5, nullptr}[pick(5)];
        }
        break;
    case 9: {  // a new tree, a root of the scene: each node with two children, the leaves meshes
        const std::size_t levels = 1 + pick(10), top = nodes.size();
        for (std::size_t k = 0; k + 1 < (std::size_t(1) << levels); ++k)
            add(k < (std::size_t(1) << (levels - 1)) - 1
                    ? Json{{"children", Json::array({top + 2 * k + 1, top + 2 * k + 2})}}
                    : meshNode(doc));
        scene.push_back(top);
        break;
    }
    default:  // a node moved under another, or under a new root: a tree still, unless it lands
              // in its own subtree
        if (!nodes.empty()) {
            const std::size_t child = pick(nodes.size());
            const bool fresh = nodes.size() < 2 || pick(4) == 0;
            const std::size_t parent = fresh ? add(Json::object()) : existingOther(child);
            drop(scene, child);
            for (Json& node : nodes)
                if (node.is_object() && node.contains("children")) drop(node["children"], child);
            if (fresh) scene.push_back(parent);
            adopt(parent, child);
        }
    }
}

// glTF 2.0 "URIs": a buffer's or an image's URI (a new image's when there is none) aimed out
// of the folder, at a link, a FIFO, a device, a folder or nothing, or a data URI that holds less
// than it should.
void GltfMutator::mutateUri(Draft& d) {
    Json& doc = d.doc;
    std::vector<std::pair<const char*, std::size_t>> slots;
    for (const char* key : {"buffers", "images"})
        if (doc.contains(key) && doc[key].is_array())
            for (std::size_t i = 0; i < doc[key].size(); ++i)
                if (doc[key][i].is_object()) slots.emplace_back(key, i);
    if (slots.empty() || pick(5) == 0) {
        list(doc, "images").push_back(Json::object());
        slots = {{"images", doc["images"].size() - 1}};
    }
    const auto [key, index] = slots[pick(slots.size())];
    Json& slot = doc[key][index];
    const std::string was =
        slot.contains("uri") && slot["uri"].is_string() ? slot["uri"].get<std::string>() : "";
    const auto file = std::find_if(d.seedFiles.begin(), d.seedFiles.end(),
                                   [&](const auto& f) { return f.first == was; });
    const bool seedFile = file != d.seedFiles.end();
    // The file the escapes aim at: the canary holds a copy of each seed file, and quad.bin.
    const std::string name = seedFile ? was : "quad.bin";
    const std::string bytes = seedFile ? file->second : quadBytes();
    const std::string out = outside_ + "/" + name;
    // A .gltf may name the canary by its absolute path; a GLB's JSON chunk length could not
    // follow the path put in its place.
    const std::string absolute = d.glb ? "/etc/passwd" : "{outside}/" + name;
    FuzzInput& in = d.input;
    std::optional<std::string> uri;
    switch (pick(11)) {
    case 0: uri = out; break;
    case 1: {
        std::string up;
        for (std::size_t k = 1 + pick(12); k > 0; --k) up += "../";
        uri = std::array{up + "etc/passwd", "./" + out, replaced(out, "/", "//"),
                         "missing/../" + out}[pick(4)];
        break;
    }
    case 2:
        uri = std::array<std::string, 8>{"/etc/passwd", "/dev/zero",      "/dev/stdin",
                                         "/dev/fd/0",   "/proc/self/mem", "/proc/self/environ",
                                         "/",           absolute}[pick(8)];
        break;
    case 3:  // escapes that only percent-decoding shows (and one that decoding twice would)
        uri = std::array{"%2e%2e/" + out.substr(3),
                         replaced(out, "/", "%2F"),
                         percentEncoded(out, pick(2) == 0),
                         "%252e%252e/" + out.substr(3),
                         std::string("%2Fetc%2Fpasswd"),
                         d.glb ? std::string("%2fdev%2fzero") : "{outside}%2F" + name}[pick(6)];
        break;
    case 4:
        uri = std::array{"file://" + absolute,
                         std::string("file:///etc/passwd"),
                         "file:" + name,
                         "FILE:" + name,
                         "http://127.0.0.1/" + name,
                         "//localhost/" + name,
                         "C:\\" + name,
                         "urn:" + name}[pick(8)];
        break;
    case 5:  // symbolic links out of the folder
        switch (pick(6)) {
        case 0:  // the file itself replaced by a link out: the document unchanged
            if (seedFile) {
                link(in, was, pick(2) == 0 ? out : "{outside}/" + was);
                break;
            }
            [[fallthrough]];
        case 1:
            link(in, "link-out.bin", pick(2) == 0 ? out : "{outside}/" + name);
            uri = "link-out.bin";
            break;
        case 2:
            link(in, "dir-out", pick(2) == 0 ? outside_ : "{outside}");
            uri = "dir-out/" + name;
            break;
        case 3:  // a chain of links, the last one out
            link(in, "a.bin", "b.bin");
            link(in, "b.bin", out);
            uri = "a.bin";
            break;
        case 4:  // a link out behind a component that does not resolve (a missing folder, a
                 // file, a loop): judged by its spelling, the open followed the link out
            link(in, "dir-out", pick(2) == 0 ? outside_ : "{outside}");
            if (pick(3) == 0) link(in, "loop", "loop");
            uri = std::array{std::string("missing"), name, std::string("loop")}[pick(3)] +
                  "/../dir-out/" + name;
            break;
        default:  // a link to the folder above
            link(in, "up", "..");
            uri = "up/" + out.substr(3);
        }
        break;
    case 6:  // links inside the folder: to a file or a folder beside (fine), a loop, nothing,
             // the folder itself, devices
    {
        const std::string device = std::array{"/dev/zero", "/dev/null", "/dev/urandom",
                                              "/dev/stdin", "/proc/self/fd/0"}[pick(5)];
        switch (pick(8)) {
        case 0:
            link(in, "alias.bin", name);
            uri = "alias.bin";
            break;
        case 1:
            link(in, "here", ".");
            uri = "here/" + name;
            break;
        case 2:  // the file renamed, a link by its old name: the document unchanged
            if (seedFile) {
                place(in, "real.bin");
                in.files.emplace_back("real.bin", bytes);
                link(in, was, "real.bin");
            }
            break;
        case 3:
            link(in, "loop.bin", "loop.bin");
            uri = "loop.bin";
            break;
        case 4:
            link(in, "gone.bin", "nowhere.bin");
            uri = "gone.bin";
            break;
        case 5:
            link(in, "self", ".");
            uri = "self";
            break;
        case 6:
            link(in, "dev.bin", device);
            uri = "dev.bin";
            break;
        default:  // the file itself replaced by a link to a device
            if (seedFile) {
                link(in, was, device);
            } else {
                link(in, "dev.bin", device);
                uri = "dev.bin";
            }
        }
        break;
    }
    case 7:  // FIFOs (an open for reading would wait on one forever) and devices in the folder
        switch (pick(5)) {
        case 0:  // the file itself replaced by a FIFO
            if (seedFile) {
                fifo(in, was);
                break;
            }
            [[fallthrough]];
        case 1:
            fifo(in, "fifo.bin");
            uri = "fifo.bin";
            break;
        case 2:
            fifo(in, "fifo.bin");
            link(in, "to-fifo.bin", "fifo.bin");
            uri = "to-fifo.bin";
            break;
        case 3:  // the file itself replaced by a device, or a new one
            if (seedFile) {
                device(in, was);
            } else {
                device(in, "zero.bin");
                uri = "zero.bin";
            }
            break;
        default: d.fifoDocument = true;
        }
        break;
    case 8: {  // folders, missing files and odd names
        const std::array<std::string, 19> names = {"",
                                                   ".",
                                                   "./",
                                                   "..",
                                                   outside_,
                                                   outside_ + "/",
                                                   "meshes",
                                                   "meshes/bunny.ply",
                                                   "missing.bin",
                                                   "sub/missing.bin",
                                                   name + "/",
                                                   "%00",
                                                   name + "%00.png",
                                                   "%zz",
                                                   "%4",
                                                   std::string(300, 'a') + ".bin",
                                                   std::string(5000, 'a'),
                                                   "a%20b.bin",
                                                   "a b.bin"};
        uri = names[pick(names.size())];
        if (*uri == "a%20b.bin" || *uri == "a b.bin") {
            place(in, "a b.bin");
            in.files.emplace_back("a b.bin", bytes);
        }
        break;
    }
    case 9:  // the same file named another way (fine)
        uri = std::array{"./" + name, "missing/../" + name,
                         percentEncoded(name, pick(2) == 0)}[pick(3)];
        break;
    default: {  // data URIs: all the bytes (fine), fewer than byteLength, or not base64
        const Json length = slot.value("byteLength", Json(bytes.size()));
        const std::size_t declared =
            length.is_number_unsigned()
                ? std::min<std::size_t>(length.get<std::uint64_t>(), bytes.size())
                : bytes.size();
        const std::size_t fewer =
            declared - std::min(declared, std::array<std::size_t, 5>{1, 2, 3, declared / 2,
                                                                     declared}[pick(5)]);
        const std::string all = base64(bytes.substr(0, declared));
        uri =
            std::array{kDataUri + all,
                       kDataUri + base64(bytes.substr(0, fewer)),
                       kDataUri + all.substr(0, all.size() - std::min<std::size_t>(1, all.size())),
                       "data:application/octet-stream," + all,
                       std::string("data:application/octet-stream;base64"),
                       kDataUri + "AA=A" + all,
                       kDataUri + "@" + all.substr(std::min<std::size_t>(1, all.size())),
                       "data:;base64," + all,
                       "DATA:application/octet-stream;base64," + all}[pick(9)];
    }
    }
    if (uri) slot["uri"] = *uri;
}

// glTF 2.0 "Buffers and Buffer Views", "Accessors" and "Meshes": a length, an offset, a stride,
// a count, a type or a primitive's mode that lies about the data (a strip or fan of fewer than
// three vertices, say).
void GltfMutator::mutateLength(Draft& d) {
    const std::array<std::pair<const char*, const char*>, 9> targets = {
        {{"buffers", "byteLength"},
         {"bufferViews", "byteOffset"},
         {"bufferViews", "byteLength"},
         {"bufferViews", "byteStride"},
         {"accessors", "byteOffset"},
         {"accessors", "count"},
         {"accessors", "componentType"},
         {"accessors", "type"},
         {"meshes", "mode"}}};
    const auto [array, key] = targets[pick(targets.size())];
    if (!d.doc.contains(array) || !d.doc[array].is_array() || d.doc[array].empty()) return;
    Json* object = &d.doc[array][pick(d.doc[array].size())];
    if (std::strcmp(array, "meshes") == 0) {  // the mode is a primitive's
        if (!object->is_object() || !object->contains("primitives") ||
            !(*object)["primitives"].is_array() || (*object)["primitives"].empty())
            return;
        object = &(*object)["primitives"][pick((*object)["primitives"].size())];
    }
    if (!object->is_object()) return;
    Json& value = (*object)[key];
    if (std::strcmp(key, "mode") == 0) {
        value = std::array<Json, 10>{0, 1, 2, 3, 4, 5, 6, 7, -1, 4.5}[pick(10)];
    } else if (std::strcmp(key, "componentType") == 0) {
        value = std::array{5120, 5121, 5122, 5123, 5124, 5125, 5126, 0, 65535}[pick(9)];
    } else if (std::strcmp(key, "type") == 0) {
        value = std::array{"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT4", "X"}[pick(7)];
    } else {
        const std::uint64_t v = value.is_number_unsigned() ? value.get<std::uint64_t>() : 0;
        const std::array<Json, 14> values = {
            v > 0 ? v - 1 : 0, v + 1,      v + 4,      2 * v,      0,  1,   1ull << 31,
            (1ull << 32) + v,  1ull << 53, 1ull << 63, UINT64_MAX, -1, 0.5, std::to_string(v)};
        value = values[pick(values.size())];
    }
}

// glTF 2.0 "GLB File Format Specification": the header's and the chunks' lengths, versions and
// types made to disagree with the file.
void GltfMutator::mutateContainer(const Draft& d, const std::string& json, std::string& b) {
    const std::size_t binAt = 20 + u32At(b, 12);  // the BIN chunk's header, when there is one
    const bool bin = d.bin && binAt + 8 <= b.size();
    const auto delta = [&] { return std::array{-8, -4, -3, -1, 1, 3, 4, 8}[pick(8)]; };
    switch (pick(11)) {
    case 0: setU32(b, 8, 0xFFFFFFFFu); break;
    case 1: setU32(b, 8, std::uint32_t(int(b.size()) + delta())); break;
    case 2: setU32(b, 8, pick(2) == 0 ? 0 : 12); break;
    case 3:  // the JSON chunk's length
        setU32(b, 12,
               std::array<std::uint32_t, 3>{0xFFFFFFFFu, std::uint32_t(b.size()),
                                            std::uint32_t(int(u32At(b, 12)) + delta())}[pick(3)]);
        break;
    case 4:  // the BIN chunk's length beyond the file
        if (bin)
            setU32(b, binAt,
                   pick(2) == 0 ? 0xFFFFFFFFu : std::uint32_t(b.size() - binAt - 8 + 1 + pick(8)));
        break;
    case 5:  // the BIN chunk shorter than buffers[0].byteLength, every length agreeing
        if (bin) b = container(json, d.bin->substr(0, pick(d.bin->size())));
        break;
    case 6:  // cut short, the header's length agreeing or not
        b.resize(pick(b.size()));
        if (b.size() >= 12 && pick(2) == 0) setU32(b, 8, std::uint32_t(b.size()));
        break;
    case 7:  // more after the chunks: a chunk to ignore (fine), or too few bytes for a chunk
        b += pick(2) == 0 ? u32(4) + "XTRA" + "abcd" : std::string(1 + pick(7), '\0');
        setU32(b, 8, std::uint32_t(b.size()));
        break;
    case 8:  // a second JSON chunk, or the BIN chunk after another one
        if (pick(2) == 0 || !bin) {
            const std::string again = b.substr(20, u32At(b, 12));
            b += u32(std::uint32_t(again.size())) + "JSON" + again;
        } else {
            b.insert(binAt, u32(4) + "XTRA" + "abcd");
        }
        setU32(b, 8, std::uint32_t(b.size()));
        break;
    case 9:  // the version, the magic or a chunk's type
        switch (pick(4)) {
        case 0: setU32(b, 4, std::array{0u, 1u, 3u, 0xFFFFFFFFu}[pick(4)]); break;
        case 1: b[3] = 'f'; break;
        case 2: setU32(b, 16, kBinChunk); break;
        default:
            if (bin) setU32(b, binAt + 4, pick(2) == 0 ? kJsonChunk : 0x41414141u);
        }
        break;
    default: {  // chunks unpadded, or the JSON padded with zeros instead of spaces
        std::string zeros = json;
        while (zeros.size() % 4) zeros += '\0';
        b = pick(2) == 0 ? container(json, d.bin, false) : container(zeros, d.bin);
    }
    }
}

}  // namespace oitref::test
