// Deep images (app/deep_image.h): the ground truth's deep EXR flattens with OpenImageIO's
// `oiiotool --flatten` to the flat reference within the float rounding of a composite, and
// composites back with oitref's own; the A-buffer strategies record the truth's lists; the list
// comparison counts a dropped, an added and a reordered surface and nothing else; unsorted,
// overlapping and damaged files are refused.
#include "app/deep_compare.h"
#include "app/deep_image.h"
#include "app/exit_status.h"
#include "app/foreign_image.h"
#include "app/image_io.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"
#include "tests/support/input_refusal.h"
#include "tests/support/oitref_command.h"

#include <gtest/gtest.h>

#include <OpenImageIO/deepdata.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

namespace oitref {
namespace {

namespace fs = std::filesystem;

class DeepImageTest : public testing::Test {
protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() / ("oitref-deep-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    struct Truth {
        Scene scene;
        std::vector<Draw> draws;
        ReferenceResult result;
        DeepImage deep;
    };
    static Truth truthOf(const std::string& spec, int w, int h) {
        Truth t{loadScene(spec), {}, {}, {}};
        t.scene.setResolution(w, h);
        t.draws = t.scene.draws();
        ReferenceOptions options;
        options.threads = 2;
        options.recordSurfaces = true;
        t.result = renderReference(frameInput(t.scene, 0, t.draws), t.scene.background, options);
        t.deep = referenceDeepImage(t.result, t.draws, t.scene.background);
        return t;
    }
    fs::path dir_;
};

// oiiotool's flatten composites in float; per pixel it may differ from the exact composite by
// the rounding of each of its n + 1 steps, relative to the magnitudes that enter it.
TEST_F(DeepImageTest, OiiotoolFlattenGivesTheFlatReference) {
    for (const char* spec : {"three-objects", "planes:n=8", "engine", "many-lights"}) {
        const Truth t = truthOf(spec, 64, 48);
        writeDeepExr(dir_ / "d.exr", t.deep);
        const std::string cmd = "oiiotool " + (dir_ / "d.exr").string() + " --flatten -o " +
                                (dir_ / "flat.exr").string() + " >/dev/null 2>&1";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        const ForeignImage flat = readForeignImage(dir_ / "flat.exr");
        int nonEmpty = 0;
        for (std::size_t i = 0; i < t.deep.pixels(); ++i) {
            const double n = double(t.deep.at(i).size());
            nonEmpty += n > 0;
            const double bound = (n + 1.0) * 0x1p-23 * double(t.result.magnitude[i]) + 1e-30;
            for (int k = 0; k < 4; ++k)
                ASSERT_LE(std::abs(double(flat.value[i][k]) - double(t.result.image.color[i][k])),
                          bound)
                    << spec << " pixel " << i << " channel " << k << ", " << n << " samples";
        }
        EXPECT_GT(nonEmpty, 0) << spec;
    }
}

// oitref's composite of its own deep file is the reference within the rounding of its samples
// to float (the reference composites the double values it shaded), and the file keeps every
// sample and id.
TEST_F(DeepImageTest, CompositeOfTheTruthsDeepFileIsTheReference) {
    int files = 0;
    for (const char* spec : {"three-objects", "planes:n=8,order=f2b", "hairball"}) {
        const Truth t = truthOf(spec, 48, 40);
        // A file of its own each: the process may not write over a file it has read.
        const fs::path file = dir_ / ("d" + std::to_string(files++) + ".exr");
        writeDeepExr(file, t.deep);
        const DeepImage back = readDeepExr(file);
        ASSERT_EQ(back.samples.size(), t.deep.samples.size()) << spec;
        EXPECT_TRUE(back.hasDrawIds && back.hasObjectIds);
        for (std::size_t s = 0; s < back.samples.size(); ++s) {
            EXPECT_EQ(back.samples[s].primitiveId, t.deep.samples[s].primitiveId);
            EXPECT_EQ(back.samples[s].z, t.deep.samples[s].z);
        }
        const Image flat = compositeDeep(back);
        for (std::size_t i = 0; i < t.deep.pixels(); ++i) {
            const double bound =
                double(t.deep.at(i).size() + 1) * 0x1p-24 * double(t.result.magnitude[i]);
            for (int k = 0; k < 4; ++k)
                ASSERT_LE(std::abs(double(flat.color[i][k]) - double(t.result.image.color[i][k])),
                          bound)
                    << spec << " pixel " << i;
        }
        EXPECT_EQ(flat.transparentCount, t.result.image.transparentCount) << spec;
    }
}

// A surface dropped, one added and two swapped are each counted once, in their pixel only; an
// excluded pixel is counted apart; without ids only counts are compared.
TEST_F(DeepImageTest, ListComparisonCountsMissingExtraAndMisordered) {
    const Truth t = truthOf("three-objects", 40, 30);
    EXPECT_EQ(compareDeepLists(t.deep, t.deep, {}).pixelsDiffering, 0u);
    // Pixels with at least three transparent surfaces in front of anything opaque.
    std::vector<std::size_t> deep;
    for (std::size_t i = 0; i < t.deep.pixels() && deep.size() < 4; ++i) {
        const auto px = t.deep.at(i);
        if (px.size() >= 3 && px[0].color.a < 1 && px[1].color.a < 1 && px[2].color.a < 1)
            deep.push_back(i);
    }
    ASSERT_EQ(deep.size(), 4u);
    DeepImage edited;
    edited.width = t.deep.width;
    edited.height = t.deep.height;
    edited.hasDrawIds = edited.hasObjectIds = true;
    for (std::size_t i = 0; i < t.deep.pixels(); ++i) {
        edited.first.push_back(std::uint32_t(edited.samples.size()));
        std::vector<DeepSample> px(t.deep.at(i).begin(), t.deep.at(i).end());
        if (i == deep[0]) px.erase(px.begin() + 1);  // missing
        if (i == deep[1]) {                          // extra: a surface of another draw
            DeepSample extra = px[0];
            extra.primitiveId += 100000;
            px.insert(px.begin() + 1, extra);
        }
        if (i == deep[2]) {  // misordered: the ids of the first two swapped, the depths kept
            std::swap(px[0].drawIndex, px[1].drawIndex);
            std::swap(px[0].primitiveId, px[1].primitiveId);
            std::swap(px[0].objectId, px[1].objectId);
        }
        edited.samples.insert(edited.samples.end(), px.begin(), px.end());
    }
    edited.first.push_back(std::uint32_t(edited.samples.size()));
    std::vector<std::uint8_t> exclude(t.deep.pixels(), 0);
    DeepListComparison c = compareDeepLists(edited, t.deep, exclude);
    EXPECT_EQ(c.matching, DeepListComparison::Matching::DrawAndPrimitive);
    EXPECT_EQ(c.pixelsDiffering, 3u);
    EXPECT_EQ(c.missing, 1u);
    EXPECT_EQ(c.extra, 1u);
    EXPECT_EQ(c.misordered, 1u);
    EXPECT_EQ(std::size_t(c.firstY) * std::size_t(t.deep.width) + std::size_t(c.firstX), deep[0]);
    exclude[deep[1]] = 1;
    c = compareDeepLists(edited, t.deep, exclude);
    EXPECT_EQ(c.pixelsDiffering, 2u);
    EXPECT_EQ(c.excludedDiffering, 1u);
    edited.hasDrawIds = false;  // objectId and primitiveId still identify the surfaces
    EXPECT_EQ(compareDeepLists(edited, t.deep, {}).misordered, 1u);
    // Without ids every sample is a surface: the background sample goes.
    edited.hasObjectIds = false;
    DeepImage noIds = edited;
    noIds.samples.clear();
    noIds.first.clear();
    for (std::size_t i = 0; i < edited.pixels(); ++i) {
        noIds.first.push_back(std::uint32_t(noIds.samples.size()));
        for (const DeepSample& d : edited.at(i))
            if (d.primitiveId != DeepSample::kNoId) noIds.samples.push_back(d);
    }
    noIds.first.push_back(std::uint32_t(noIds.samples.size()));
    edited = noIds;
    c = compareDeepLists(edited, t.deep, {});
    EXPECT_EQ(c.matching, DeepListComparison::Matching::CountOnly);
    EXPECT_EQ(c.pixelsDiffering, 2u) << "a swap keeps the counts";
    // Without ids every sample counts, whatever its Z (a camera distance, say): none is taken
    // for the background.
    for (DeepSample& d : edited.samples) d.z = d.zBack = d.z + 5.0f;
    EXPECT_EQ(compareDeepLists(edited, t.deep, {}).pixelsDiffering, 2u);
}

// render --deep: the lists an exact A-buffer strategy composites are the truth's, surface for
// surface, at every pixel, edge-ambiguous ones included (they rasterize alike), and composite
// to its image; early termination shows as missing surfaces and nothing else; the lists are
// the same for every thread count; a strategy without lists is refused.
TEST_F(DeepImageTest, AbufferStrategiesRecordTheTruthsLists) {
    for (const char* spec : {"three-objects", "engine"}) {
        const Truth t = truthOf(spec, 48, 40);
        const FrameInput input = frameInput(t.scene, 0, t.draws);
        for (const char* id : {"presort-lf", "ppll-postsort", "presort-cs"}) {
            Renderer renderer({2, ExecutionMode::TileParallel, {}});
            Image image;
            DeepFrame frame;
            renderer.render(input, t.scene.background, id, image, &frame);
            const DeepImage deep = deepImageOf(frame, 48, 40, t.scene.background);
            const DeepListComparison c = compareDeepLists(deep, t.deep, {});
            EXPECT_EQ(c.pixelsDiffering, 0u)
                << spec << " " << id << " first " << c.firstX << "," << c.firstY;
            const Image flat = compositeDeep(deep);
            for (std::size_t i = 0; i < deep.pixels(); ++i)
                for (int k = 0; k < 4; ++k)
                    ASSERT_NEAR(flat.color[i][k], image.color[i][k],
                                double(deep.at(i).size() + 1) * 0x1p-23 *
                                    double(t.result.magnitude[i]))
                        << spec << " " << id << " pixel " << i;
        }
    }
    const Truth hair = truthOf("hairball", 48, 40);
    const FrameInput input = frameInput(hair.scene, 0, hair.draws);
    StrategyOptions saturated;
    saturated.set(*findStrategyOption("saturation"), "0.9");
    std::vector<DeepFragment> firstRun;
    for (const int threads : {0, 2}) {
        Renderer renderer({threads, ExecutionMode::TileParallel, saturated});
        Image image;
        DeepFrame frame;
        renderer.render(input, hair.scene.background, "presort-lf*", image, &frame);
        const DeepListComparison c =
            compareDeepLists(deepImageOf(frame, 48, 40, hair.scene.background), hair.deep, {});
        EXPECT_GT(c.missing, 0u);
        EXPECT_EQ(c.extra, 0u);
        EXPECT_EQ(c.misordered, 0u);
        std::vector<DeepFragment> all;
        for (const auto& px : frame.pixels) all.insert(all.end(), px.begin(), px.end());
        if (threads == 0) {
            firstRun = all;
        } else {
            ASSERT_EQ(all.size(), firstRun.size());
            for (std::size_t i = 0; i < all.size(); ++i) {
                EXPECT_EQ(all[i].premultiplied, firstRun[i].premultiplied);
                EXPECT_EQ(all[i].primitiveIndex, firstRun[i].primitiveIndex);
            }
        }
        Image unused;
        DeepFrame none;
        EXPECT_THROW(renderer.render(input, hair.scene.background, "wboit", unused, &none),
                     std::invalid_argument);
    }
}

// Ids written as floats: integers are ids, -1 is none, a fraction (what oiiotool --ch makes of
// uint ids) is refused rather than read as id 0.
TEST_F(DeepImageTest, FloatIdsAreIntegersOrRefused) {
    const auto write = [&](float id) {
        OIIO::ImageSpec spec(1, 1, 6, OIIO::TypeDesc::FLOAT);
        spec.deep = true;
        spec.channelnames = {"R", "G", "B", "A", "Z", "objectId"};
        OIIO::DeepData data;
        data.init(spec);
        data.set_samples(0, 1);
        for (int c = 0; c < 4; ++c) data.set_deep_value(0, c, 0, 0.5f);
        data.set_deep_value(0, 4, 0, 0.25f);
        data.set_deep_value(0, 5, 0, id);
        auto out = OIIO::ImageOutput::create((dir_ / "ids.exr").string());
        ASSERT_TRUE(out->open((dir_ / "ids.exr").string(), spec));
        ASSERT_TRUE(out->write_deep_image(data));
        out->close();
    };
    write(7.0f);
    EXPECT_EQ(readDeepExr(dir_ / "ids.exr").samples.at(0).objectId, 7u);
    EXPECT_EQ(readDeepExr(dir_ / "ids.exr").samples.at(0).zBack, 0.25f) << "ZBack = Z";
    write(-1.0f);
    EXPECT_EQ(readDeepExr(dir_ / "ids.exr").samples.at(0).objectId, DeepSample::kNoId);
    for (const float bad : {1.58e-7f, -2.0f, 1e10f, std::nanf("")}) {
        write(bad);
        EXPECT_THROW(readDeepExr(dir_ / "ids.exr"), InputError) << bad;
    }
}

TEST_F(DeepImageTest, UnsortedOverlappingAndDamagedFilesAreRefused) {
    DeepImage d;
    d.width = 2;
    d.height = 1;
    d.first = {0, 2, 2};
    d.samples.resize(2);
    d.samples[0].color = d.samples[1].color = glm::vec4(0.1f, 0.1f, 0.1f, 0.5f);
    d.samples[0].z = d.samples[0].zBack = 0.5f;
    d.samples[1].z = d.samples[1].zBack = 0.25f;  // nearer than the one before it
    writeDeepExr(dir_ / "unsorted.exr", d);
    EXPECT_THROW(compositeDeep(readDeepExr(dir_ / "unsorted.exr")), InputError);
    d.samples[1].z = d.samples[1].zBack = 0.5f;
    d.samples[0].zBack = 0.75f;  // a volume reaching past the next sample's start
    writeDeepExr(dir_ / "overlap.exr", d);
    try {
        compositeDeep(readDeepExr(dir_ / "overlap.exr"));
        ADD_FAILURE() << "overlap accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("pixel 0,0, sample 1: overlaps"), std::string::npos)
            << e.what();
    }
    d.samples[0].zBack = 0.5f;
    for (const float alpha : {std::nanf(""), 3.0f, -0.5f}) {
        d.samples[0].color.a = alpha;
        const fs::path file = dir_ / ("alpha" + std::to_string(alpha) + ".exr");
        writeDeepExr(file, d);
        EXPECT_THROW(compositeDeep(readDeepExr(file)), InputError) << alpha;
    }
    writeExr(dir_ / "flat.exr", {Image(2, 2)});
    EXPECT_THROW(readDeepExr(dir_ / "flat.exr"), InputError);
    EXPECT_FALSE(isDeepImage(dir_ / "flat.exr"));
    EXPECT_TRUE(isDeepImage(dir_ / "overlap.exr"));
    const std::string bytes = test::readText(dir_ / "overlap.exr");
    std::ofstream(dir_ / "cut.exr", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    EXPECT_TRUE(test::refusesInput([&] { readDeepExr(dir_ / "cut.exr"); }));
    EXPECT_TRUE(test::refusesInput([&] { readDeepExr(dir_ / "missing.exr"); }));
}

// The commands: reference --deep writes the file; validate --image judges a deep image by its
// composite and its lists; composite writes the flat image; bad deep input is exit 2.
TEST_F(DeepImageTest, CommandsWriteValidateAndComposite) {
    const fs::path ref = dir_ / "ref";
    ASSERT_EQ(
        test::runOitref("reference --scene three-objects --width 40 --height 30 --deep --out " +
                            ref.string(),
                        dir_)
            .exitCode,
        0);
    ASSERT_TRUE(fs::exists(ref / "reference.deep.exr"));
    const test::CommandResult v = test::runOitref(
        "validate --scene three-objects --image " + (ref / "reference.deep.exr").string(), dir_);
    EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("0 pixels whose lists differ"), std::string::npos) << v.out;
    const test::CommandResult c =
        test::runOitref("composite " + (ref / "reference.deep.exr").string() + " --out " +
                            (dir_ / "f.exr").string(),
                        dir_);
    EXPECT_EQ(c.exitCode, 0) << c.err;
    const test::CommandResult same = test::runOitref(
        "compare " + (dir_ / "f.exr").string() + " " + (ref / "reference.exr").string() +
            " --fail 1e-6",  // the rounding of the samples to float
        dir_);
    EXPECT_EQ(same.exitCode, 0) << same.out;
    const test::CommandResult flat = test::runOitref(
        "composite " + (ref / "reference.exr").string() + " --out " + (dir_ / "g.exr").string(),
        dir_);
    EXPECT_EQ(flat.exitCode, 2);
    EXPECT_NE(flat.err.find("not a deep image"), std::string::npos) << flat.err;
    EXPECT_FALSE(fs::exists(dir_ / "g.exr"));
    const test::CommandResult png =
        test::runOitref("composite " + (ref / "reference.deep.exr").string() + " --out " +
                            (dir_ / "g.png").string(),
                        dir_);
    EXPECT_EQ(png.exitCode, 2) << png.err;
    const test::CommandResult flatDebug =
        test::runOitref("validate --scene three-objects --image " +
                            (ref / "reference.exr").string() + " --debug-pixel 1,1",
                        dir_);
    EXPECT_EQ(flatDebug.exitCode, 2) << flatDebug.out;
    EXPECT_NE(flatDebug.err.find("only a deep --image"), std::string::npos) << flatDebug.err;
}

}  // namespace
}  // namespace oitref
