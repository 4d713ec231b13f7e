// The output channel table as the files show it: each EXR holds exactly the channels of the
// table its frame has, with the values of their sources; --debug-pixel prints
// the AOVs of the pixel.
#include "app/image_io.h"
#include "app/output_channels.h"
#include "reference/reference_renderer.h"

#include "tests/support/loaded_scene.h"
#include "tests/support/oitref_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace oitref {
namespace {

namespace fs = std::filesystem;

// Sorted: OpenEXR keeps a file's channels sorted by name.
std::vector<std::string> namesOf(const FrameChannels& frame) {
    std::vector<std::string> names;
    for (const OutputChannel* c : channelsOf(frame)) names.emplace_back(c->name);
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> namesIn(const fs::path& exr) {
    std::vector<std::string> names = exrChannelNames(exr);
    std::sort(names.begin(), names.end());
    return names;
}

TEST(OutputChannels, EachFileHoldsTheChannelsItsFrameHas) {
    const fs::path dir = fs::path(testing::TempDir()) / "oitref-channels";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string scene = "many-lights:lights=16,width=48,height=32";
    const test::CommandResult render =
        test::runOitref("render --scene " + scene +
                            " --strategy presort-lf --light-culling raster --threads 2 "
                            "--out " +
                            (dir / "r").string(),
                        dir);
    ASSERT_EQ(render.exitCode, 0) << render.err;
    const test::CommandResult reference = test::runOitref(
        "reference --scene " + scene + " --threads 2 --out " + (dir / "t").string(), dir);
    ASSERT_EQ(reference.exitCode, 0) << reference.err;

    const Image image(48, 32);
    const std::vector<float> some(image.color.size(), 1.0f);
    const std::vector<std::uint8_t> mask(image.color.size(), 0);
    EXPECT_EQ(namesIn(dir / "r" / "presort-lf.exr"), namesOf({image, {}, {}, some}));
    EXPECT_EQ(namesIn(dir / "t" / "reference.exr"), namesOf({image, mask, some}));
    EXPECT_EQ(namesOf({image}),
              (std::vector<std::string>{"A", "B", "G", "R", "Z", "transparentCount"}));

    // The reference's magnitude channel holds the bound's M as the renderer computes it.
    const test::LoadedScene l(scene);
    ReferenceOptions options;
    options.threads = 2;
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, options);
    EXPECT_EQ(readExrChannel(dir / "t" / "reference.exr", "magnitude"), truth.magnitude);
    const std::vector<float> edges = readExrChannel(dir / "t" / "reference.exr", "edgeAmbiguous");
    for (std::size_t i = 0; i < edges.size(); ++i)
        ASSERT_EQ(edges[i], float(truth.edgeAmbiguous[i])) << i;
    const std::vector<float> lights = readExrChannel(dir / "r" / "presort-lf.exr", "lightCount");
    EXPECT_GT(*std::max_element(lights.begin(), lights.end()), 0.0f);
    EXPECT_THROW(readExrChannel(dir / "r" / "presort-lf.exr", "magnitude"), std::runtime_error);

    // --debug-pixel prints the pixel's AOVs beside its colour.
    const test::CommandResult debug =
        test::runOitref("render --scene " + scene +
                            " --strategy presort-lf --light-culling raster --threads 0 "
                            "--debug-pixel 20,10 --out " +
                            (dir / "d").string(),
                        dir);
    ASSERT_EQ(debug.exitCode, 0) << debug.err;
    for (const char* aov : {", Z ", ", transparentCount ", ", lightCount "})
        EXPECT_NE(debug.out.find(aov), std::string::npos) << aov << "\n" << debug.out;
    fs::remove_all(dir);
}

TEST(OutputChannels, NamesAreUniqueAndDescribed) {
    std::vector<std::string_view> seen;
    for (const OutputChannel& c : outputChannels()) {
        EXPECT_EQ(std::count(seen.begin(), seen.end(), c.name), 0) << c.name;
        seen.push_back(c.name);
        EXPECT_FALSE(c.meaning.empty()) << c.name;
        EXPECT_EQ(findOutputChannel(c.name), &c);
    }
    EXPECT_EQ(findOutputChannel("nope"), nullptr);
}

}  // namespace
}  // namespace oitref
