// The A-buffer strategies' own behaviour: counters with the shape seed 000 Fig. 10 describes,
// the post-sort array's limit, pool overflow and growth, and the contended mode.
#include "oit/abuffer_storage.h"
#include "oit/abuffer_strategy.h"
#include "oit/compositing.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include "tests/support/loaded_scene.h"
#include "tests/support/uniform_scenes.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>

namespace oitref {
namespace {

using Frame = test::LoadedScene;

RenderResult renderWith(const Frame& f, const std::string& id, const RenderOptions& options) {
    RenderResult r;
    Renderer renderer(options);
    r.stats = renderer.render(f.input(), f.scene.background, id, r.image);
    return r;
}

bool bitIdentical(const Image& a, const Image& b) {
    return a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0 &&
           a.depth == b.depth && a.transparentCount == b.transparentCount;
}

// The composite of planes `first` .. `last` - 1 (nearest first, the planes colours of
// docs/scene-format.md "Built-in scenes").
glm::dvec4 planesComposite(int first, int last, double alpha) {
    glm::dvec4 acc(0.0);
    for (int i = first; i < last; ++i) {
        const glm::dvec3 c((37 * i % 101) / 100.0, (53 * i % 101) / 100.0, (71 * i % 101) / 100.0);
        acc += (1.0 - acc.a) * glm::dvec4(c * alpha, alpha);
    }
    return acc;
}

double worstAgainst(const Image& image, const glm::dvec4& expected) {
    double worst = 0;
    for (const glm::vec4& c : image.color)
        for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(c[k]) - expected[k]));
    return worst;
}

TEST(ABufferRecord, LayoutIsAsDocumented) {
    EXPECT_EQ(sizeof(RecordHead), 16u);
    EXPECT_EQ(kRecordBytes, 72u);
    EXPECT_EQ(sizeof(StoredSurface), 64u);
    EXPECT_EQ(ABufferStorage::perPixelBytes(), 8u + 8u + 16u + 8u + 64u);
}

TEST(ABufferKeys, OrderAsDepthThenTriangle) {
    EXPECT_LT(fragmentKey(0.25f, 9), fragmentKey(0.5f, 1));
    EXPECT_LT(fragmentKey(0.5f, 1), fragmentKey(0.5f, 2));
    EXPECT_EQ(fragmentKey(-0.0f, 3), fragmentKey(0.0f, 3)) << "-0 and +0 are one depth";
    EXPECT_LT(fragmentKey(1.0f, ~0u - 1), kFarthestKey);
    EXPECT_EQ(keyDepth(fragmentKey(0.375f, 7)), 0.375f);
    EXPECT_LT(linkDepthBits(linkTo(fragmentKey(1.0f, 0), 5)), linkDepthBits(kEndLink));
}

// Seed 000 Fig. 10: full-screen planes drawn front to back make every insertion walk the whole
// list (n (n - 1) / 2 steps per pixel); back to front every fragment goes at the head. With
// early termination front to back, a pixel stores fragments until their opacity reaches the
// threshold, drops the next one and writes its depth, and culls the rest before shading.
TEST(ABufferCounters, FollowFigure10) {
    const int w = 32, h = 16;
    const double pixels = w * h;
    for (const double alpha : {0.5, 0.8}) {
        // The smallest k with 1 - (1 - alpha)^k >= 0.98.
        const int k = int(std::ceil(std::log(0.02) / std::log(1.0 - alpha) - 1e-9));
        for (const int n : {1, 4, 16, 64}) {
            const std::string planes = "planes:width=32,height=16,alpha=" + std::to_string(alpha) +
                                       ",n=" + std::to_string(n) + ",order=";
            const Frame f2b(planes + "f2b"), b2f(planes + "b2f");
            const StrategyReport lfF = renderWith(f2b, "presort-lf", {0}).stats.report;
            const StrategyReport lfB = renderWith(b2f, "presort-lf", {0}).stats.report;
            EXPECT_EQ(lfF.counter("insert_steps"), pixels * n * (n - 1) / 2) << n;
            EXPECT_EQ(lfB.counter("insert_steps"), 0.0) << n;
            EXPECT_EQ(lfF.counter("stored"), pixels * n);
            EXPECT_EQ(lfF.counter("max_list_length"), n);
            // The back pointer (seed 000 §6) appends front to back without a walk; back to
            // front the fragment goes at the head, in front of the last record.
            const StrategyReport bpF = renderWith(f2b, "presort-lf-bp", {0}).stats.report;
            const StrategyReport bpB = renderWith(b2f, "presort-lf-bp", {0}).stats.report;
            EXPECT_EQ(bpF.counter("insert_steps"), 0.0) << n;
            EXPECT_EQ(bpB.counter("insert_steps"), 0.0) << n;
            EXPECT_EQ(bpF.counter("stored"), pixels * n);

            const StrategyReport early = renderWith(f2b, "presort-lf*", {0}).stats.report;
            EXPECT_EQ(early.counter("stored"), pixels * std::min(n, k)) << alpha << " " << n;
            EXPECT_EQ(early.counter("rejected_saturation"), n > k ? pixels : 0.0);
            EXPECT_EQ(early.counter("rejected_zcull"), pixels * std::max(0, n - k - 1));
            const StrategyReport earlyB = renderWith(b2f, "presort-lf*", {0}).stats.report;
            EXPECT_EQ(earlyB.counter("stored"), pixels * n) << "back to front nothing is culled";
        }
    }
}

// Yang et al.'s array holds N fragments; beyond N the nearest N are kept, whatever the order
// the list holds them in (the order of arrival): drawn back to front or front to back, the
// image is the composite of the 16 nearest planes, and the pixels and fragments left out are
// counted.
TEST(PostSort, BeyondTheArrayKeepsTheNearest) {
    const StrategyOptions o{{"postsort-array", "16"}};
    const RenderOptions options{2, ExecutionMode::TileParallel, o};
    const std::string planes = "planes:width=24,height=16,n=20,alpha=0.5,order=";
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r = renderWith(Frame(planes + order), "ppll-postsort", options);
        EXPECT_LE(worstAgainst(r.image, planesComposite(0, 16, 0.5)), 1e-6) << order;
        EXPECT_EQ(r.stats.report.counter("postsort_array_dropped"), 24.0 * 16.0 * 4.0) << order;
        EXPECT_EQ(r.stats.report.counter("postsort_pixels_beyond_array"), 24.0 * 16.0) << order;
        ASSERT_EQ(r.stats.report.warnings.size(), 1u);
        EXPECT_NE(r.stats.report.warnings[0].find("fragments of the post-sort array"),
                  std::string::npos);
    }
    // Within the array it is exact.
    const RenderResult fits = renderWith(Frame(planes + "f2b"), "ppll-postsort", {2});
    EXPECT_LE(worstAgainst(fits.image, planesComposite(0, 20, 0.5)), 1e-6);
    EXPECT_TRUE(fits.stats.report.warnings.empty());
}

// The contended mode: threads insert into the same lists in an order that changes from run to
// run, and the post-sort array keeps the nearest fragments whatever that order: the image is
// the tile-parallel one, bit for bit, on pixels beyond the array too.
TEST(PostSort, BeyondTheArrayTheContendedModeIsDeterministic) {
    const StrategyOptions o{{"postsort-array", "16"}};
    const Frame frame("planes:n=40,alpha=0.2,width=64,height=64");
    const RenderResult tiles =
        renderWith(frame, "ppll-postsort", {2, ExecutionMode::TileParallel, o});
    ASSERT_GT(tiles.stats.report.counter("postsort_pixels_beyond_array"), 0.0)
        << "the scene must overflow the array";
    for (int run = 0; run < 4; ++run) {
        const RenderResult contended =
            renderWith(frame, "ppll-postsort", {2, ExecutionMode::Contended, o});
        int differ = 0;
        for (std::size_t i = 0; i < tiles.image.color.size(); ++i)
            differ += contended.image.color[i] != tiles.image.color[i];
        EXPECT_EQ(differ, 0) << "pixels that differ from the tile-parallel image, run " << run;
        EXPECT_EQ(contended.stats.report.counter("postsort_pixels_beyond_array"),
                  tiles.stats.report.counter("postsort_pixels_beyond_array"));
    }
}

TEST(PostSort, ArraySizeAndSaturationAreChecked) {
    StrategyOptions o;
    EXPECT_THROW(o.set("postsort-array", "24"), std::invalid_argument);
    for (const char* t : {"0", "1", "1.0", "nan", "-0.5", "inf"})
        EXPECT_THROW(o.set("saturation", t), std::invalid_argument) << t;
    o.set("postsort-array", "32");
    o.set("saturation", "0.5");
    EXPECT_EQ(guaranteeOf(*findStrategy("ppll-postsort"), o).layers, 32);
    EXPECT_EQ(guaranteeOf(*findStrategy("presort-lf*"), o).saturation, 0.5);
}

// `bytes` as an --abuffer-mb value, exactly (a power-of-two division is exact in a double, and
// to_chars prints the shortest text that reads back the same).
std::string mebibytes(std::size_t bytes) {
    char text[64];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, double(bytes) / double(1 << 20));
    return std::string(text, end);
}

// A pool too small for the frame: the image is still produced, the dropped fragments are
// counted and reported, and the result is the same for every thread count (the renderer
// runs an overflowing frame again in tile order). --abuffer-grow renders it again with a pool
// that fits, and then it is exact.
TEST(ABufferPool, OverflowIsCountedDeterministicAndGrowFixesIt) {
    const Frame f("planes:width=200,height=150,n=40,alpha=0.2");
    const std::size_t perPixel = ABufferStorage::perPixelBytes() * 4 * 3 * 4096;
    const std::string budgetMiB = mebibytes(perPixel + 8 * ABufferStorage::kPageRecords * 72);
    for (const char* id : {"presort-lf", "ppll-postmerge16", "presort-cs*"}) {
        const StrategyOptions small{{"abuffer-mb", budgetMiB}};
        const RenderResult sync = renderWith(f, id, {0, ExecutionMode::TileParallel, small});
        EXPECT_GT(sync.stats.report.counter("dropped_overflow"), 0.0) << id;
        ASSERT_FALSE(sync.stats.report.warnings.empty()) << id;
        EXPECT_NE(sync.stats.report.warnings[0].find("overflow"), std::string::npos);
        for (const int threads : {1, 2}) {
            const RenderResult r = renderWith(f, id, {threads, ExecutionMode::TileParallel, small});
            EXPECT_TRUE(bitIdentical(sync.image, r.image)) << id << ", " << threads << " threads";
            EXPECT_EQ(r.stats.report.counter("dropped_overflow"),
                      sync.stats.report.counter("dropped_overflow"));
            EXPECT_EQ(r.stats.passes, 2) << "the run in tile order";
        }
        StrategyOptions grow = small;
        grow.set("abuffer-grow", "true");
        const RenderResult grown = renderWith(f, id, {2, ExecutionMode::TileParallel, grow});
        const RenderResult roomy = renderWith(f, id, {2});
        EXPECT_EQ(grown.stats.report.counter("dropped_overflow"), 0.0) << id;
        EXPECT_EQ(grown.stats.passes, 2);
        EXPECT_TRUE(bitIdentical(grown.image, roomy.image)) << id;
        EXPECT_NE(grown.stats.report.warnings.at(0).find("grew"), std::string::npos);
    }
    // A renderer keeps the grown pool for the next frames of the same size: it grows once.
    const StrategyOptions grow{{"abuffer-mb", budgetMiB}, {"abuffer-grow", "true"}};
    Renderer renderer(RenderOptions{2, ExecutionMode::TileParallel, grow});
    Image image;
    EXPECT_EQ(renderer.render(f.input(), f.scene.background, "presort-lf", image).passes, 2);
    const RenderStats again = renderer.render(f.input(), f.scene.background, "presort-lf", image);
    EXPECT_EQ(again.passes, 1);
    EXPECT_TRUE(again.report.warnings.empty());
}

// Nothing transparent: every fragment lands in the G-buffer, lit at resolve, and the image is
// the forward-shaded `opaque` strategy's bit for bit, with the A-buffer path left out (every
// material opaque) or present (a lens whose alpha could vary, of radius 0.5: no pixel centre
// inside).
TEST(ABufferPool, AllOpaqueScenesGiveTheOpaqueImage) {
    for (const char* spec :
         {"engine:material=opaque", "engine:material=lens,lens_radius=0.5,lens_feather=0"}) {
        const Frame f(spec, 96);
        const RenderResult opaque = renderWith(f, "opaque", {2});
        const RenderResult lf = renderWith(f, "presort-lf", {2});
        EXPECT_TRUE(bitIdentical(opaque.image, lf.image)) << spec;
        EXPECT_EQ(lf.stats.report.counter("stored"), 0.0) << spec;
        EXPECT_GT(lf.stats.report.counter("opaque_written"), 0.0) << spec;
    }
}

// What a GPU A-buffer of this frame needs per pixel: the per-pixel buffers and a reserved record
// for each of the 4 fragments every pixel stores.
TEST(ABufferPool, BytesPerPixelAreTheBuffersAndTheStoredRecords) {
    const RenderResult r = renderWith(Frame("planes:n=4,width=40,height=24"), "presort-lf", {2});
    EXPECT_EQ(r.stats.bytesPerPixel, double(ABufferStorage::perPixelBytes()) + 4.0 * 72.0);
}

TEST(ABufferPool, BudgetBelowThePerPixelBuffersIsRejected) {
    const StrategyOptions o{{"abuffer-mb", "1"}};
    const Frame f("planes:width=512,height=512");
    EXPECT_THROW(renderWith(f, "presort-lf", {0, ExecutionMode::TileParallel, o}),
                 std::invalid_argument);
}

// Every variant with its defaults, then early termination that saturates and a post-sort array
// that drops.
std::vector<std::pair<const char*, StrategyOptions>> variantCases() {
    std::vector<std::pair<const char*, StrategyOptions>> cases;
    for (const char* id :
         {"ppll-postsort", "ppll-postmerge16", "presort-lf", "presort-lf*", "presort-lf-merge2",
          "presort-lf-merge2*", "presort-lf-bp", "presort-cs", "presort-cs*"})
        cases.emplace_back(id, StrategyOptions{});
    cases.emplace_back("presort-lf*", StrategyOptions{{"saturation", "0.6"}});
    cases.emplace_back("ppll-postsort", StrategyOptions{{"postsort-array", "16"}});
    return cases;
}

// The geometry pass's row path (GeometrySink::writeRow, taken for uniform surfaces) against its
// per-fragment path: every variant, on the row tests' scenes, with early termination that
// saturates, a post-sort array that drops, and a pool that overflows, with 0 and 2 threads. Same
// images and counters, but those that depend on the records' layout (a per-fragment surface is
// stored whole) or on the threads' timing. The oracle is the attribute-reading path, so the
// G-buffer's position and triangle that the row writes compare only through the unlit images.
TEST(ABufferRows, EveryVariantGivesThePerFragmentBitsAndCounters) {
    std::vector<std::pair<const char*, StrategyOptions>> cases = variantCases();
    cases.emplace_back("presort-cs*", StrategyOptions{{"saturation", "0.6"}});
    std::vector<Scene> scenes = test::uniformScenes();
    // 40 layers, the farthest opaque, and a pool of a few pages: a block needs 40.
    scenes.push_back(loadScene("planes:n=40,width=64,height=48,order=f2b"));
    std::get<UnlitMaterial>(scenes.back().materials.back()).alpha.value = 1.0f;
    const std::vector<std::pair<const char*, StrategyOptions>> deepCases = {
        {"presort-lf", {{"abuffer-mb", "0.6"}}}, {"ppll-postsort", {{"abuffer-mb", "0.6"}}}};
    // Besides the records' layout, the times, and the pages claimed, which depend on how many
    // of the task arena's threads took a tile.
    const std::set<std::string> uncompared = {"surfaces_stored", "pool_bytes_written", "stage1_ms",
                                              "stage2_ms", "pool_bytes_claimed"};
    bool saturated = false, dropped = false, overflowed = false;
    for (const Scene& scene : scenes) {
        const std::vector<Draw> draws = scene.draws();
        const FrameInput in = frameInput(scene, 0, draws);
        const Scene reference = test::perFragment(scene);
        const std::vector<Draw> referenceDraws = reference.draws();
        const FrameInput referenceIn = frameInput(reference, 0, referenceDraws);
        std::vector<std::pair<const char*, StrategyOptions>> sceneCases = cases;
        if (&scene == &scenes.back())
            sceneCases.insert(sceneCases.end(), deepCases.begin(), deepCases.end());
        for (const auto& [id, options] : sceneCases)
            for (const int threads : {0, 2}) {
                const RenderOptions o{threads, ExecutionMode::TileParallel, options};
                const RenderResult expected = render(referenceIn, scene.background, id, o);
                const RenderResult got = render(in, scene.background, id, o);
                const std::string what = scene.name + " " + id + " " + std::to_string(threads);
                EXPECT_TRUE(bitIdentical(got.image, expected.image)) << what;
                EXPECT_EQ(got.stats.raster.depthPassed, expected.stats.raster.depthPassed) << what;
                EXPECT_EQ(got.stats.raster.stored, expected.stats.raster.stored) << what;
                const auto& want = expected.stats.report.counters;
                ASSERT_EQ(got.stats.report.counters.size(), want.size()) << what;
                for (std::size_t i = 0; i < want.size(); ++i) {
                    if (!uncompared.contains(want[i].first)) {
                        EXPECT_EQ(got.stats.report.counters[i], want[i]) << what;
                    }
                }
                EXPECT_GT(expected.stats.report.counter("surfaces_stored"), 0) << what;
                EXPECT_EQ(got.stats.report.counter("surfaces_stored"), 0) << what;
                saturated |= expected.stats.report.counter("rejected_saturation") > 0;
                dropped |= expected.stats.report.counter("postsort_array_dropped") > 0;
                overflowed |= expected.stats.report.counter("dropped_overflow") > 0;
            }
    }
    EXPECT_TRUE(saturated && dropped && overflowed) << saturated << dropped << overflowed;
}

// The same scene lit by no light: every unlit material (colour c, emissive e) turned into a
// Lambert one whose radiance is then exactly its emissive, set to c + e, which is the unlit
// radiance; and, as the oracle, the unlit twin (colour 0, emissive c + e). With a lit material
// the resolve collects a pixel's fragments first and shades them in vectors (shadeCollected);
// without, it shades and composites as it walks. Both must composite the same colours in the
// same order and stop at the same fragment.
Scene litTwin(Scene scene, bool lit) {
    scene.lights = LightSet{};
    for (Material& m : scene.materials) {
        const UnlitMaterial u = std::get<UnlitMaterial>(m);
        const glm::vec3 radiance = u.color + u.emissive;
        if (lit) {
            LambertMaterial l;
            static_cast<MaterialBase&>(l) = u;
            l.color = glm::vec3(0.25f, 0.5f, 0.75f);
            l.emissive = radiance;
            m = l;
        } else {
            UnlitMaterial twin = u;
            twin.color = glm::vec3(0.0f);
            twin.emissive = radiance;
            m = twin;
        }
    }
    return scene;
}

// The lit resolve against the unlit one, every variant, with early termination that saturates
// and a post-sort array that drops, on 0 and 2 threads: the same images and counts.
TEST(ABufferResolve, LitFramesCompositeAsUnlitOnes) {
    const std::vector<std::pair<const char*, StrategyOptions>> cases = variantCases();
    std::vector<Scene> scenes = test::uniformScenes();
    scenes.push_back(loadScene("planes:n=40,width=64,height=48,order=f2b"));
    std::get<UnlitMaterial>(scenes.back().materials.back()).alpha.value = 1.0f;
    // Varying alphas too: the lens's soft edge, through the stored surfaces of the unlit twin.
    Scene lens = loadScene("soup:count=800,seed=9,width=120,height=90");
    for (Material& m : lens.materials) {
        AlphaProgram& alpha = std::get<UnlitMaterial>(m).alpha;
        const float outside = alpha.value;
        alpha = AlphaProgram{};
        alpha.kind = AlphaProgram::Kind::ScreenLens;
        alpha.value = outside;
        alpha.lensCenter = {60.0f, 45.0f};
        alpha.lensRadius = 20.0f;
        alpha.lensFeather = 15.0f;
        alpha.lensAlpha = 1.0f;
    }
    scenes.push_back(std::move(lens));
    bool saturated = false, dropped = false;
    for (const Scene& scene : scenes) {
        const Scene lit = litTwin(scene, true), unlit = litTwin(scene, false);
        const std::vector<Draw> litDraws = lit.draws(), unlitDraws = unlit.draws();
        const FrameInput litIn = frameInput(lit, 0, litDraws);
        const FrameInput unlitIn = frameInput(unlit, 0, unlitDraws);
        for (const auto& [id, options] : cases)
            for (const int threads : {0, 2}) {
                const RenderOptions o{threads, ExecutionMode::TileParallel, options};
                const RenderResult expected = render(unlitIn, scene.background, id, o);
                const RenderResult got = render(litIn, scene.background, id, o);
                const std::string what = scene.name + " " + id + " " + std::to_string(threads);
                EXPECT_TRUE(bitIdentical(got.image, expected.image)) << what;
                EXPECT_EQ(got.stats.report.counter("composited"),
                          expected.stats.report.counter("composited"))
                    << what;
                saturated |= expected.stats.report.counter("rejected_saturation") > 0;
                dropped |= expected.stats.report.counter("postsort_array_dropped") > 0;
            }
    }
    EXPECT_TRUE(saturated && dropped) << saturated << dropped;
}

// Lit frames, lit in vectors after the walk (the default) and shaded as the walk meets each
// fragment (setLitResolveInVectors(false), the unlit frames' path): the same images, counters
// and deep captures, for every variant, on 0 and 2 threads, without a light grid, and for three
// of them with a 2D and a sliced one. The scenes mix materials: Lambert, Blinn-Phong and physically
// based ones, unlit smoke among lit ones (particles), many lights.
TEST(ABufferResolve, LitVectorsGiveTheWalksBitsCountersAndDeepCaptures) {
    struct Restore {
        ~Restore() { setLitResolveInVectors(true); }
    } restore;
    const std::vector<std::pair<const char*, StrategyOptions>> cases = variantCases();
    const LightGridSettings grids[] = {{LightCulling::None, 16, 0},
                                       {LightCulling::Raster, 16, 0},
                                       {LightCulling::Analytic, 16, 8}};
    std::uint64_t gridded = 0;
    for (const char* name :
         {"many-lights", "particles", "engine:material=glass", "hairball:count=300"}) {
        Scene scene = loadScene(name);
        scene.camera.width = 120;
        scene.camera.height = 90;
        const std::vector<Draw> draws = scene.draws();
        const FrameInput in = frameInput(scene, 0, draws);
        // Every variant without a grid; three, on 2 threads, with one where there are lights.
        const bool lights = scene.lights.localCount() > 0;
        for (const LightGridSettings& grid : grids)
            for (const auto& [id, options] : cases)
                for (const int threads : {0, 2}) {
                    if (grid.culling != LightCulling::None &&
                        (!lights || threads == 0 ||
                         !std::set<std::string>{"presort-lf", "ppll-postmerge16", "presort-lf*"}
                              .contains(id)))
                        continue;
                    RenderOptions o{threads, ExecutionMode::TileParallel, options};
                    o.lightGrid = grid;
                    const char* const strategy = id;  // a lambda may not capture a binding
                    const auto run = [&](bool vectors, Image& image, DeepFrame& deep) {
                        setLitResolveInVectors(vectors);
                        Renderer renderer(o);
                        return renderer.render(in, scene.background, strategy, image, &deep);
                    };
                    Image walked, vectored;
                    DeepFrame walkedDeep, vectoredDeep;
                    const RenderStats expected = run(false, walked, walkedDeep);
                    const RenderStats got = run(true, vectored, vectoredDeep);
                    const std::string what = std::string(name) + " " + id + " " +
                                             std::to_string(threads) + " threads, grid " +
                                             std::to_string(int(grid.culling));
                    EXPECT_TRUE(bitIdentical(vectored, walked)) << what;
                    EXPECT_EQ(got.report.counter("composited"),
                              expected.report.counter("composited"))
                        << what;
                    ASSERT_EQ(vectoredDeep.pixels.size(), walkedDeep.pixels.size()) << what;
                    std::size_t differ = 0;
                    for (std::size_t p = 0; p < walkedDeep.pixels.size(); ++p) {
                        const auto& a = walkedDeep.pixels[p];
                        const auto& b = vectoredDeep.pixels[p];
                        differ += a.size() != b.size() ||
                                          (!a.empty() && std::memcmp(a.data(), b.data(),
                                                                     a.size() * sizeof(a[0])) != 0)
                                      ? 1
                                      : 0;
                    }
                    EXPECT_EQ(differ, 0u) << what;
                    gridded += got.lightGrid.culling != LightCulling::None ? 1 : 0;
                }
    }
    EXPECT_GT(gridded, 0u);
}

// Several threads insert into the same pixels at once; after resolve every exact variant gives
// the tile-parallel image bit for bit (the sort key is a total order). More threads than cores,
// so that threads are preempted in the middle of an insertion. The geometry stages run
// synchronously (threads 0): CI runs these tests under ThreadSanitizer, which cannot see the
// synchronisation inside the uninstrumented TBB library.
RenderOptions contendedOptions() {
    RenderOptions o{0, ExecutionMode::Contended};
    o.contendedThreads = 4;
    return o;
}

TEST(Contended, ExactVariantsEqualTheTileParallelImage) {
    for (const char* spec : {"planes:width=16,height=16,n=64,alpha=0.3,order=f2b",
                             "planes:width=16,height=16,n=64,alpha=0.3,order=b2f",
                             "soup:count=600,width=48,height=32", "three-objects"}) {
        const Frame f(spec, 64);
        for (const char* id : {"ppll-postsort", "ppll-postmerge16", "presort-lf",
                               "presort-lf-merge2", "presort-lf-bp", "presort-cs"}) {
            const RenderResult tiles = renderWith(f, id, {0});
            double retries = 0;
            for (int attempt = 0; attempt < 3; ++attempt) {
                const RenderResult c = renderWith(f, id, contendedOptions());
                // (What gets stored may differ: a transparent fragment arriving before the
                // opaque one in front of it is stored, and skipped at resolve.)
                EXPECT_TRUE(bitIdentical(tiles.image, c.image)) << spec << ", " << id;
                retries += c.stats.report.counter("cas_retries");
            }
            std::cout << "[ measured ] contended " << spec << " " << id << ": " << retries
                      << " failed compare-and-swaps in 3 runs\n";
        }
    }
}

TEST(Contended, EarlyTerminationStaysWithinItsBound) {
    const Frame f("planes:width=16,height=16,n=64,alpha=0.3,order=f2b");
    const glm::dvec4 exact = planesComposite(0, 64, 0.3) +
                             (1.0 - planesComposite(0, 64, 0.3).a) * glm::dvec4(f.scene.background);
    for (const char* id : {"presort-lf*", "presort-lf-merge2*", "presort-cs*"}) {
        const RenderResult c = renderWith(f, id, contendedOptions());
        EXPECT_LE(worstAgainst(c.image, exact), 0.02 + 1e-5) << id;
    }
}

TEST(Contended, StrategiesWithoutAtomicsRefuse) {
    const Frame f("planes:width=16,height=16");
    EXPECT_THROW(renderWith(f, "blend-unsorted", contendedOptions()), std::invalid_argument);
}

}  // namespace
}  // namespace oitref
