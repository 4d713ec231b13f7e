// An outside project: the compositing math in its own check, a render through the library,
// and the ground truth of the same frame.
#include <oit/compositing.h>
#include <oit/renderer.h>
#include <reference/reference_renderer.h>

#include <cmath>
#include <cstdio>

int main() {
    using namespace oitref;
    const glm::vec4 layer = compositing::premultiply({1.0f, 0.0f, 0.0f, 0.5f});
    const glm::vec4 two = compositing::over(layer, layer);
    if (std::abs(two.a - 0.75f) > 1e-6f) return 1;

    // One full-screen unlit quad at alpha 0.5, blended unsorted over a black background.
    Mesh quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    UnlitMaterial m;
    m.color = {0.0f, 1.0f, 0.0f};
    m.alpha.value = 0.5f;
    const Material materials[] = {m};
    const Draw draws[] = {{&quad, glm::mat4(1.0f), 0, 0}};
    const LightSet lights;
    FrameInput in;
    in.view.width = 16;
    in.view.height = 8;
    in.draws = draws;
    in.materials = materials;
    in.lights = &lights;
    const RenderResult r = render(in, glm::vec4(0.0f), "blend-unsorted", RenderOptions{2});
    const glm::vec4 c = r.image.at(3, 5);
    if (std::abs(c.g - 0.5f) > 1e-6f || std::abs(c.a - 0.5f) > 1e-6f) return 2;
    ReferenceOptions options;
    options.threads = 2;
    const ReferenceResult truth = renderReference(in, glm::vec4(0.0f), options);
    if (glm::any(glm::greaterThan(glm::abs(truth.image.at(3, 5) - c), glm::vec4(1e-6f)))) return 3;
    std::printf("consumer: ok (%llu fragments)\n", (unsigned long long)r.stats.raster.generated);
    return 0;
}
