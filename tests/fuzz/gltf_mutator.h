// Deterministic mutation of glTF 2.0 files for the fuzz tests, aimed at what the loader must
// refuse before Assimp reads a byte (scenes/gltf_file.h): node graphs that are not disjoint trees
// (cycles no scene reaches, shared children, diamonds, chains past the depth limit, roots with
// parents, children that are not indices, more nodes than the limit); URIs that leave the file's
// folder (.., absolute paths, percent-encoded escapes, schemes, symbolic links out, FIFOs,
// devices, folders, missing files, data URIs shorter than their buffer); buffer, view and
// accessor lengths that lie; GLB containers whose lengths disagree with the file; and sometimes
// the generic JSON mutations of Mutator. A mutation depends only on the seed and the generator's
// state, so a fixed seed gives the same inputs on every machine.
#pragma once

#include "fuzz_campaign.h"
#include "mutator.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace oitref::test {

// A seed document: its file name in the work folder ("x.gltf" or "x.glb"), its bytes, and the
// files its buffer URIs name, by those names.
struct GltfSeed {
    std::string name;
    std::string bytes;
    std::vector<std::pair<std::string, std::string>> files;
};

// The quad of tests/support/gltf_builder.h as seeds: a .gltf with its buffer in quad.bin, one
// with a data URI, and a GLB with a BIN chunk.
std::vector<GltfSeed> quadSeeds();

class GltfMutator {
public:
    // `outside` names the canary folder relative to the work folder ("../work-outside").
    GltfMutator(std::uint64_t seed, std::string outside)
        : generic_(seed), outside_(std::move(outside)) {}

    // The seed with one to three mutations, as an input that validates {dir}/NAME (or, one time
    // in four, a scene file that names it as a mesh file): the document, the files it names, the
    // links, FIFOs and devices the mutations make, and the canary folder's files (quad.bin and a
    // copy of each file the seed names, so that a URI or a link that escaped to them would read
    // a buffer that works).
    FuzzInput mutate(const GltfSeed& seed);

    // A uniform index in [0, n).
    std::size_t pick(std::size_t n) { return generic_.pick(n); }

private:
    struct Draft;
    void mutateGraph(Draft& d);
    void mutateUri(Draft& d);
    void mutateLength(Draft& d);
    void mutateContainer(const Draft& d, const std::string& json, std::string& glb);
    Mutator generic_;
    std::string outside_;
};

}  // namespace oitref::test
