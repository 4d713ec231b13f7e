// The peer benchmark's workloads in OpenGL 4.5 and GLSL: geometry, shaders, render targets and
// the passes of each frame.
#include "gl_workloads.h"
#include "gl_util.h"

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>

namespace oitref::peer {

namespace {

// Per vertex: position (NDC; the view and projection are the identity), straight colour, alpha.
struct Geometry {
    std::vector<float> vertices;  // 7 floats per vertex
    std::vector<std::uint32_t> indices;

    void add(float x, float y, float z, const std::array<float, 4>& color) {
        vertices.insert(vertices.end(), {x, y, z, color[0], color[1], color[2], color[3]});
    }
};

// oitref's `planes`: quad i covers the viewport at NDC z_i = -0.9 + 1.8 (i + 0.5) / N, colour
// ((37i mod 101), (53i mod 101), (71i mod 101)) / 100, alpha 0.5, two triangles wound
// counter-clockwise, drawn i = N-1 ... 0 (b2f) or 0 ... N-1 (f2b). The same float expressions as
// scenes/generators.cpp, so the same bits.
Geometry planes(int n, bool backToFront) {
    Geometry g;
    for (int k = 0; k < n; ++k) {
        const int i = backToFront ? n - 1 - k : k;
        const float z = float(-0.9 + 1.8 * (double(i) + 0.5) / double(n));
        const std::array<float, 4> c{float(37 * i % 101) / 100.0f, float(53 * i % 101) / 100.0f,
                                     float(71 * i % 101) / 100.0f, 0.5f};
        const auto base = std::uint32_t(g.vertices.size() / 7);
        g.add(-1, -1, z, c);
        g.add(1, -1, z, c);
        g.add(1, 1, z, c);
        g.add(-1, 1, z, c);
        g.indices.insert(g.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return g;
}

// bench/raster_bench.cpp's grid: 4x4-pixel cells over a 1024x1024 viewport, each split in two
// triangles of 8 pixels, white, alpha 0.5, at z = 0.
Geometry grid() {
    constexpr int kCells = 256;
    Geometry g;
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i)
            g.add(2.0f * float(i) / kCells - 1.0f, 2.0f * float(j) / kCells - 1.0f, 0.0f,
                  {1, 1, 1, 0.5f});
    for (std::uint32_t j = 0; j < kCells; ++j)
        for (std::uint32_t i = 0; i < kCells; ++i) {
            const std::uint32_t a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 1, d = c + 1;
            g.indices.insert(g.indices.end(), {a, b, d, a, d, c});
        }
    return g;
}

const char* const kGeometryVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;  // straight colour, alpha
out vec4 vColor;
out float vViewDepth;  // -z_view: the view is the identity
void main() {
    gl_Position = vec4(position, 1.0);
    vColor = color;
    vViewDepth = -position.z;
})";

std::string fragment(const std::string& body) {
    return "#version 450 core\nin vec4 vColor;\nin float vViewDepth;\n" + body;
}

// oitref's default WBOIT weight (oit/wboit_weights.h, weight `a`, seed 001 Fig. 3.3):
// clamp(100 / ((z/5)^2 + (z/200)^6), 0.01, 3000) + (alpha + 0.01)^4.
const char* const kWeight = R"(
float weightA(float viewDepth, float alpha) {
    float z = abs(viewDepth);
    float a = z * 0.2, b = z * 0.005;
    float b2 = b * b;
    float t = 100.0 / (a * a + b2 * b2 * b2);
    float s = alpha + 0.01;
    s *= s;
    return clamp(t, 0.01, 3000.0) + s * s;
}
)";

const char* const kWboitResolve = R"(#version 450 core
layout(binding = 0) uniform sampler2D accumTexture;
layout(binding = 1) uniform sampler2D revealageTexture;
out vec4 result;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 accum = texelFetch(accumTexture, p, 0);
    float revealage = texelFetch(revealageTexture, p, 0).r;
    if (!(accum.a > 0.0)) { result = vec4(0.0); return; }  // the background: (0, 0, 0, 0)
    float coverage = 1.0 - revealage;
    result = vec4(accum.rgb / accum.a * coverage, coverage);
})";

// The PPLL's nodes: three words each (colour as packUnorm4x8 of the premultiplied colour, window
// depth, next), in as many 128 MiB shader storage blocks as they need: llvmpipe's
// GL_MAX_SHADER_STORAGE_BLOCK_SIZE is 128 MiB, and planes-64 has 64 M fragments.
constexpr int kNodeBlocks = 8;
constexpr std::uint32_t kWordsPerBlock = 1u << 25;

std::string nodeStorage() {
    std::string s;
    for (int b = 0; b < kNodeBlocks; ++b)
        s += "layout(std430, binding = " + std::to_string(b) + ") buffer Nodes" +
             std::to_string(b) + " { uint words" + std::to_string(b) + "[]; };\n";
    s += "uint readWord(uint w) {\n    uint o = w & 0x1FFFFFFu;\n    switch (w >> 25) {\n";
    for (int b = 0; b < kNodeBlocks; ++b)
        s += "    case " + std::to_string(b) + "u: return words" + std::to_string(b) + "[o];\n";
    s += "    }\n    return 0xFFFFFFFFu;\n}\n";
    s += "void writeWord(uint w, uint v) {\n    uint o = w & 0x1FFFFFFu;\n    switch (w >> 25) {\n";
    for (int b = 0; b < kNodeBlocks; ++b)
        s +=
            "    case " + std::to_string(b) + "u: words" + std::to_string(b) + "[o] = v; return;\n";
    s += "    }\n}\n";
    return s;
}

// State that the frame closures share; freed with the last copy of Workload::frame.
struct Objects {
    GLuint vao = 0, vertexBuffer = 0, indexBuffer = 0, fullScreenVao = 0;
    GLsizei indexCount = 0;
    int width = 0, height = 0;

    void drawGeometry() const {
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
    }
    void drawFullScreen() const {
        glBindVertexArray(fullScreenVao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
};

std::shared_ptr<Objects> upload(const Geometry& g, int width, int height) {
    auto o = std::make_shared<Objects>();
    o->width = width;
    o->height = height;
    o->indexCount = GLsizei(g.indices.size());
    glCreateBuffers(1, &o->vertexBuffer);
    glNamedBufferStorage(o->vertexBuffer, GLsizeiptr(g.vertices.size() * sizeof(float)),
                         g.vertices.data(), 0);
    glCreateBuffers(1, &o->indexBuffer);
    glNamedBufferStorage(o->indexBuffer, GLsizeiptr(g.indices.size() * sizeof(std::uint32_t)),
                         g.indices.data(), 0);
    glCreateVertexArrays(1, &o->vao);
    glVertexArrayVertexBuffer(o->vao, 0, o->vertexBuffer, 0, 7 * sizeof(float));
    glVertexArrayElementBuffer(o->vao, o->indexBuffer);
    glEnableVertexArrayAttrib(o->vao, 0);
    glEnableVertexArrayAttrib(o->vao, 1);
    glVertexArrayAttribFormat(o->vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribFormat(o->vao, 1, 4, GL_FLOAT, GL_FALSE, 3 * sizeof(float));
    glVertexArrayAttribBinding(o->vao, 0, 0);
    glVertexArrayAttribBinding(o->vao, 1, 0);
    glCreateVertexArrays(1, &o->fullScreenVao);
    return o;
}

void setViewport(const Objects& o) {
    glViewport(0, 0, o.width, o.height);
}

const float kZero[4] = {0, 0, 0, 0};
const float kOne[4] = {1, 1, 1, 1};

// Clears fbo's depth to 1. A clear obeys glDepthMask, which a pass without depth writes leaves
// off: it is turned on first.
void clearDepth(GLuint fbo) {
    glDepthMask(GL_TRUE);
    glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, kOne);
}

// A forward pass into one colour target with a depth buffer: opaque, blend, additive,
// multiplicative. colorFormat GL_RGBA16 for additive: a normalized target clamps the sum at 1,
// as oitref's additive blending does (an 8-bit framebuffer's saturation) and a float one does
// not.
Workload forward(std::shared_ptr<Objects> o, const std::string& workload, int layers) {
    const bool additive = workload == "additive";
    const GLuint color = makeTexture(additive ? GL_RGBA16 : GL_RGBA32F, o->width, o->height);
    const GLuint depth = makeTexture(GL_DEPTH_COMPONENT32F, o->width, o->height);
    const GLuint fbo = makeFramebuffer(color, 0, depth);
    std::string body;
    if (workload == "opaque")
        body = "out vec4 result;\nvoid main() { result = vec4(vColor.rgb, 1.0); }";
    else if (workload == "blend")
        body = "out vec4 result;\nvoid main() { result = vec4(vColor.rgb * vColor.a, vColor.a); }";
    else
        body = "out vec4 result;\nvoid main() { result = vColor; }";  // straight colour
    const GLuint program = linkProgram(kGeometryVertex, fragment(body));
    Workload w;
    w.resultFramebuffer = fbo;
    if (additive) {
        w.note = "RGBA16 unorm target (clamps at 1 like oitref's additive)";
        w.tolerance = layers * 0.5 / 65535.0 + 1e-5;  // half a step per blend
    }
    w.frame = [o, fbo, program, workload] {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        setViewport(*o);
        glClearNamedFramebufferfv(fbo, GL_COLOR, 0, kZero);
        clearDepth(fbo);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(workload == "opaque" ? GL_TRUE : GL_FALSE);
        if (workload == "opaque") {
            glDisable(GL_BLEND);
        } else {
            glEnable(GL_BLEND);
            if (workload == "blend")
                glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            else if (workload == "additive")
                glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            else
                glBlendFuncSeparate(GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE);
        }
        glUseProgram(program);
        o->drawGeometry();
    };
    return w;
}

// Weighted blended OIT (McGuire & Bavoil 2013): accumulation into RGBA32F (ONE, ONE) and
// revealage into R32F (ZERO, ONE_MINUS_SRC_COLOR) in one pass, then the full-screen resolve.
// With `prepass`, a first pass finds each pixel's nearest surface (depth test and write), and
// the weight is taken at the fragment's view depth behind it, as oitref's wboit-prepass does
// (weight `a` reads no window depth).
Workload wboit(std::shared_ptr<Objects> o, bool prepass) {
    const GLuint accum = makeTexture(GL_RGBA32F, o->width, o->height);
    const GLuint revealage = makeTexture(GL_R32F, o->width, o->height);
    const GLuint depth = makeTexture(GL_DEPTH_COMPONENT32F, o->width, o->height);
    const GLuint result = makeTexture(GL_RGBA32F, o->width, o->height);
    const GLuint nearView = makeTexture(GL_R32F, o->width, o->height);
    const GLuint nearDepth = makeTexture(GL_DEPTH_COMPONENT32F, o->width, o->height);
    // The accumulation tests against the opaque depth (here: cleared, no opaque surface), as
    // oitref's does, with or without the pre-pass, which it reads as a texture.
    const GLuint accumFbo = makeFramebuffer(accum, revealage, depth);
    const GLuint nearFbo = makeFramebuffer(nearView, 0, nearDepth);
    const GLuint resultFbo = makeFramebuffer(result, 0, 0);
    const std::string accumulate =
        std::string("layout(location = 0) out vec4 accum;\n"
                    "layout(location = 1) out vec4 revealage;\n") +
        (prepass ? "layout(binding = 0) uniform sampler2D nearViewTexture;\n" : "") + kWeight +
        (prepass ? "void main() {\n"
                   "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
                   "    float z = vViewDepth - texelFetch(nearViewTexture, p, 0).r;\n"
                   "    vec4 c = vec4(vColor.rgb * vColor.a, vColor.a);\n"
                   "    accum = c * weightA(z, c.a);\n"
                   "    revealage = vec4(c.a);\n"
                   "}"
                 : "void main() {\n"
                   "    vec4 c = vec4(vColor.rgb * vColor.a, vColor.a);\n"
                   "    accum = c * weightA(vViewDepth, c.a);\n"
                   "    revealage = vec4(c.a);\n"
                   "}");
    const GLuint accumProgram = linkProgram(kGeometryVertex, fragment(accumulate));
    const GLuint nearProgram =
        linkProgram(kGeometryVertex,
                    fragment("out vec4 nearView;\nvoid main() { nearView = vec4(vViewDepth); }"));
    const GLuint resolveProgram = linkProgram(kFullScreenVertex, kWboitResolve);
    Workload w;
    w.resultFramebuffer = resultFbo;
    if (prepass) w.note = "two geometry passes";
    w.frame = [=] {
        setViewport(*o);
        if (prepass) {
            glBindFramebuffer(GL_FRAMEBUFFER, nearFbo);
            glClearNamedFramebufferfv(nearFbo, GL_COLOR, 0, kZero);
            clearDepth(nearFbo);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            glDepthMask(GL_TRUE);
            glDisable(GL_BLEND);
            glUseProgram(nearProgram);
            o->drawGeometry();
        }
        glBindFramebuffer(GL_FRAMEBUFFER, accumFbo);
        glClearNamedFramebufferfv(accumFbo, GL_COLOR, 0, kZero);
        glClearNamedFramebufferfv(accumFbo, GL_COLOR, 1, kOne);
        if (prepass) glBindTextureUnit(0, nearView);
        clearDepth(accumFbo);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_FALSE);
        glEnable(GL_BLEND);
        glBlendFunci(0, GL_ONE, GL_ONE);
        glBlendFunci(1, GL_ZERO, GL_ONE_MINUS_SRC_COLOR);
        glUseProgram(accumProgram);
        o->drawGeometry();

        glBindFramebuffer(GL_FRAMEBUFFER, resultFbo);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glBindTextureUnit(0, accum);
        glBindTextureUnit(1, revealage);
        glUseProgram(resolveProgram);
        o->drawFullScreen();
        // The next frame renders into these: no texture unit may still sample them.
        glBindTextureUnit(0, 0);
        glBindTextureUnit(1, 0);
    };
    return w;
}

// Front-to-back depth peeling (Everitt 2001; seed 002 §2.4.3), K passes: pass k draws every
// triangle with the depth test, discarding what is not behind the layer pass k-1 peeled (its
// depth buffer, read as a texture), then puts the layer under the accumulated colour
// (ONE_MINUS_DST_ALPHA, ONE) in a full-screen pass.
Workload peel(std::shared_ptr<Objects> o, int passes) {
    const GLuint layer = makeTexture(GL_RGBA32F, o->width, o->height);
    const GLuint depth[2] = {makeTexture(GL_DEPTH_COMPONENT32F, o->width, o->height),
                             makeTexture(GL_DEPTH_COMPONENT32F, o->width, o->height)};
    const GLuint result = makeTexture(GL_RGBA32F, o->width, o->height);
    const GLuint layerFbo[2] = {makeFramebuffer(layer, 0, depth[0]),
                                makeFramebuffer(layer, 0, depth[1])};
    const GLuint resultFbo = makeFramebuffer(result, 0, 0);
    const GLuint peelProgram = linkProgram(
        kGeometryVertex,
        fragment(
            "layout(binding = 0) uniform sampler2D previousDepth;\n"
            "layout(location = 0) uniform int firstPass;\n"
            "out vec4 result;\n"
            "void main() {\n"
            "    if (firstPass == 0 &&\n"
            "        gl_FragCoord.z <= texelFetch(previousDepth, ivec2(gl_FragCoord.xy), 0).r)\n"
            "        discard;\n"
            "    result = vec4(vColor.rgb * vColor.a, vColor.a);\n"
            "}"));
    const GLuint compositeProgram =
        linkProgram(kFullScreenVertex, "#version 450 core\n"
                                       "layout(binding = 0) uniform sampler2D layerTexture;\n"
                                       "out vec4 result;\n"
                                       "void main() {\n"
                                       "    result = texelFetch(layerTexture, "
                                       "ivec2(gl_FragCoord.xy), 0);\n"
                                       "}");
    Workload w;
    w.resultFramebuffer = resultFbo;
    w.frame = [=] {
        setViewport(*o);
        glClearNamedFramebufferfv(resultFbo, GL_COLOR, 0, kZero);
        for (int k = 0; k < passes; ++k) {
            const GLuint fbo = layerFbo[k % 2];
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glClearNamedFramebufferfv(fbo, GL_COLOR, 0, kZero);
            clearDepth(fbo);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
            glDepthMask(GL_TRUE);
            glDisable(GL_BLEND);
            glBindTextureUnit(0, depth[(k + 1) % 2]);
            glUseProgram(peelProgram);
            glUniform1i(0, k == 0 ? 1 : 0);
            o->drawGeometry();

            glBindFramebuffer(GL_FRAMEBUFFER, resultFbo);
            glDisable(GL_DEPTH_TEST);
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
            glBindTextureUnit(0, layer);
            glUseProgram(compositeProgram);
            o->drawFullScreen();
        }
    };
    return w;
}

// Per-pixel linked lists (Yang et al. 2010; seed 001 §2.3.4): the geometry pass appends each
// fragment to its pixel's list (an atomic counter for the node, an atomic exchange on the head
// image); the full-screen resolve reads each list into a local array, insertion-sorting as it
// goes, and composites it front to back. `maxLayers` is the local array's size: the scene's
// depth complexity, so that the resolve is exact.
Workload ppll(std::shared_ptr<Objects> o, int maxLayers, std::uint32_t maxNodes) {
    const std::uint64_t words = std::uint64_t(maxNodes) * 3;
    if (words > std::uint64_t(kNodeBlocks) * kWordsPerBlock)
        throw std::runtime_error("ppll: too many fragments for " + std::to_string(kNodeBlocks) +
                                 " node blocks");
    const GLuint heads = makeTexture(GL_R32UI, o->width, o->height);
    const GLuint result = makeTexture(GL_RGBA32F, o->width, o->height);
    const GLuint resultFbo = makeFramebuffer(result, 0, 0);
    GLuint emptyFbo = 0;
    glCreateFramebuffers(1, &emptyFbo);
    glNamedFramebufferParameteri(emptyFbo, GL_FRAMEBUFFER_DEFAULT_WIDTH, o->width);
    glNamedFramebufferParameteri(emptyFbo, GL_FRAMEBUFFER_DEFAULT_HEIGHT, o->height);
    std::vector<GLuint> blocks;
    for (std::uint64_t first = 0; first < words; first += kWordsPerBlock) {
        GLuint b = 0;
        glCreateBuffers(1, &b);
        const std::uint64_t size = std::min<std::uint64_t>(kWordsPerBlock, words - first);
        glNamedBufferStorage(b, GLsizeiptr(size * 4), nullptr, 0);
        blocks.push_back(b);
    }
    GLuint counter = 0;
    glCreateBuffers(1, &counter);
    glNamedBufferStorage(counter, 4, nullptr, GL_DYNAMIC_STORAGE_BIT);

    const std::string storage = nodeStorage();
    const GLuint buildProgram = linkProgram(
        kGeometryVertex,
        fragment("layout(binding = 0, r32ui) uniform coherent uimage2D heads;\n"
                 "layout(binding = 0) uniform atomic_uint nodeCount;\n"
                 "layout(location = 0) uniform uint maxNodes;\n" +
                 storage +
                 "void main() {\n"
                 "    uint n = atomicCounterIncrement(nodeCount);\n"
                 "    if (n >= maxNodes) return;\n"
                 "    uint next = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), n);\n"
                 "    vec4 c = vec4(vColor.rgb * vColor.a, vColor.a);\n"
                 "    writeWord(3u * n, packUnorm4x8(c));\n"
                 "    writeWord(3u * n + 1u, floatBitsToUint(gl_FragCoord.z));\n"
                 "    writeWord(3u * n + 2u, next);\n"
                 "}"));
    const GLuint resolveProgram = linkProgram(
        kFullScreenVertex, "#version 450 core\n#define MAX_LAYERS " + std::to_string(maxLayers) +
                               "\nlayout(binding = 0, r32ui) uniform readonly uimage2D heads;\n" +
                               storage +
                               "out vec4 result;\n"
                               "void main() {\n"
                               "    uint color[MAX_LAYERS];\n"
                               "    float depth[MAX_LAYERS];\n"
                               "    int count = 0;\n"
                               "    uint i = imageLoad(heads, ivec2(gl_FragCoord.xy)).r;\n"
                               "    while (i != 0xFFFFFFFFu && count < MAX_LAYERS) {\n"
                               "        uint c = readWord(3u * i);\n"
                               "        float d = uintBitsToFloat(readWord(3u * i + 1u));\n"
                               "        int k = count++;\n"
                               "        while (k > 0 && depth[k - 1] > d) {\n"
                               "            color[k] = color[k - 1];\n"
                               "            depth[k] = depth[k - 1];\n"
                               "            --k;\n"
                               "        }\n"
                               "        color[k] = c;\n"
                               "        depth[k] = d;\n"
                               "        i = readWord(3u * i + 2u);\n"
                               "    }\n"
                               "    vec4 acc = vec4(0.0);\n"
                               "    for (int k = 0; k < count; ++k)\n"
                               "        acc += (1.0 - acc.a) * unpackUnorm4x8(color[k]);\n"
                               "    result = acc;\n"
                               "}");
    Workload w;
    w.resultFramebuffer = resultFbo;
    w.note = "nodes of 12 bytes: the colour as RGBA8";
    // Half a step of each node's colour, times the transmittances in front, which sum to at most
    // 1 / 0.5 for planes' alpha.
    w.tolerance = 2.0 * 0.5 / 255.0 + 1e-5;
    w.frame = [=] {
        setViewport(*o);
        const GLuint none = 0xFFFFFFFFu, zero = 0;
        glClearTexImage(heads, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &none);
        glNamedBufferSubData(counter, 0, 4, &zero);
        for (std::size_t b = 0; b < blocks.size(); ++b)
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(b), blocks[b]);
        glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 0, counter);
        glBindImageTexture(0, heads, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
        glBindFramebuffer(GL_FRAMEBUFFER, emptyFbo);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glUseProgram(buildProgram);
        glUniform1ui(0, maxNodes);
        o->drawGeometry();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);

        glBindFramebuffer(GL_FRAMEBUFFER, resultFbo);
        glUseProgram(resolveProgram);
        o->drawFullScreen();
    };
    return w;
}

}  // namespace

std::vector<std::string> workloadNames() {
    return {"opaque", "blend",         "additive", "multiplicative",
            "wboit",  "wboit-prepass", "peel",     "ppll"};
}

namespace {

Workload workload(const WorkloadOptions& options) {
    Geometry g;
    if (options.scene == "planes")
        g = planes(options.n, options.backToFront);
    else if (options.scene == "grid")
        g = grid();
    else
        throw std::runtime_error("unknown scene '" + options.scene + "' (planes or grid)");
    const std::shared_ptr<Objects> o = upload(g, options.width, options.height);
    const std::string& name = options.workload;
    if (name == "opaque" || name == "blend" || name == "additive" || name == "multiplicative")
        return forward(o, name, options.scene == "planes" ? options.n : 1);
    if (name == "wboit" || name == "wboit-prepass") return wboit(o, name == "wboit-prepass");
    if (name == "peel") return peel(o, options.layers);
    if (name == "ppll") {
        const int layers = options.scene == "planes" ? options.n : 1;
        return ppll(o, layers,
                    std::uint32_t(std::uint64_t(layers) * std::uint64_t(options.width) *
                                  std::uint64_t(options.height)));
    }
    throw std::runtime_error("unknown workload '" + name + "'");
}

}  // namespace

Workload makeWorkload(const WorkloadOptions& options) {
    Workload w = workload(options);
    w.width = options.width;
    w.height = options.height;
    return w;
}

}  // namespace oitref::peer
