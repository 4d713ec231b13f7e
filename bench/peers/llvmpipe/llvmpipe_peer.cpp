// The peer benchmark's command line: renders one workload with OpenGL (Mesa's llvmpipe when
// LIBGL_ALWAYS_SOFTWARE=1, LP_NUM_THREADS its rasterizer threads), or a frame that `oitref
// export` wrote (--frame), prints each frame's time as one JSON line, and writes the last frame
// as an EXR in glReadPixels order: row 0 at the bottom for a workload (`oitref compare
// --flip-y` reads it), at the top for a frame, drawn with an upper-left origin.
#include "egl_context.h"
#include "gl_frame.h"
#include "gl_util.h"
#include "gl_workloads.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace oitref::peer {
namespace {

const char* const kUsage =
    "usage: llvmpipe_peer --workload NAME [--scene planes|grid] [--n N] [--order b2f|f2b]\n"
    "                     [--layers K] [--frames F] [--warmup W] [--image FILE.exr]\n"
    "       llvmpipe_peer --frame EXPORT_FOLDER [--lod implicit|vulkan|llvmpipe] [--texels "
    "8bit|float]\n"
    "                     [--frames F] [--warmup W] [--image FILE.exr]\n"
    "workloads: opaque blend additive multiplicative wboit wboit-prepass peel ppll\n"
    "--frame: an `oitref export` folder of unlit materials, drawn into sorted linked lists,\n"
    "         rows top first (no --flip-y)\n";

struct Arguments {
    WorkloadOptions workload;
    int frames = 5, warmup = 2;
    std::string image;
    std::string frame;  // an export folder instead of a workload
    FrameOptions frameOptions;
    std::string lodName = "implicit";
};

int positiveInt(const std::string& flag, const char* text) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (*text == '\0' || *end != '\0' || v < 0 || v > 1 << 20)
        throw std::runtime_error(flag + " takes a whole number in [0, 2^20], not '" + text + "'");
    return int(v);
}

Arguments parse(int argc, char** argv) {
    Arguments a;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--help") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        }
        if (i + 1 >= argc) throw std::runtime_error(flag + " needs a value");
        const char* value = argv[++i];
        if (flag == "--workload")
            a.workload.workload = value;
        else if (flag == "--scene")
            a.workload.scene = value;
        else if (flag == "--n")
            a.workload.n = positiveInt(flag, value);
        else if (flag == "--order") {
            const std::string order = value;
            if (order != "b2f" && order != "f2b") throw std::runtime_error("--order: b2f or f2b");
            a.workload.backToFront = order == "b2f";
        } else if (flag == "--layers")
            a.workload.layers = positiveInt(flag, value);
        else if (flag == "--frames")
            a.frames = positiveInt(flag, value);
        else if (flag == "--warmup")
            a.warmup = positiveInt(flag, value);
        else if (flag == "--image")
            a.image = value;
        else if (flag == "--frame")
            a.frame = value;
        else if (flag == "--lod") {
            const std::string lod = value;
            if (lod != "implicit" && lod != "vulkan" && lod != "llvmpipe")
                throw std::runtime_error("--lod: implicit, vulkan or llvmpipe");
            a.lodName = lod;
            a.frameOptions.lod = lod == "implicit" ? FrameOptions::Lod::Implicit
                                 : lod == "vulkan" ? FrameOptions::Lod::Vulkan
                                                   : FrameOptions::Lod::Llvmpipe;
        } else if (flag == "--texels") {
            const std::string texels = value;
            if (texels != "8bit" && texels != "float")
                throw std::runtime_error("--texels: 8bit or float");
            a.frameOptions.floatTexels = texels == "float";
        } else
            throw std::runtime_error("unknown option " + flag + "\n" + kUsage);
    }
    if (!a.frame.empty()) {
        if (!a.workload.workload.empty())
            throw std::runtime_error("--frame and --workload exclude each other");
        a.workload.workload = "frame";
        a.workload.scene = a.frame;
    } else if (a.workload.workload.empty())
        throw std::runtime_error(std::string("no --workload\n") + kUsage);
    if (a.frames < 1) throw std::runtime_error("--frames must be at least 1");
    if (a.workload.n < 1) throw std::runtime_error("--n must be at least 1");
    return a;
}

// `text` inside a JSON string: quotes, backslashes and control characters escaped.
std::string jsonEscaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char code[8];
            std::snprintf(code, sizeof code, "\\u%04x", c);
            out += code;
        } else {
            out += c;
        }
    }
    return out;
}

// The result framebuffer as a float RGBA EXR, rows as glReadPixels gives them, written to a
// temporary name and renamed, so that a failure leaves no half-written file.
void writeImage(const std::string& file, unsigned framebuffer, int width, int height) {
    std::vector<float> pixels(std::size_t(width) * std::size_t(height) * 4);
    glNamedFramebufferReadBuffer(framebuffer, GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
    Imf::Header header(width, height);
    Imf::FrameBuffer fb;
    const char* const names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c) {
        header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
        fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data() + c),
                                       4 * sizeof(float), std::size_t(width) * 4 * sizeof(float)));
    }
    const std::string tmp = file + ".tmp";
    {
        Imf::OutputFile out(tmp.c_str(), header);
        out.setFrameBuffer(fb);
        out.writePixels(height);
    }
    std::filesystem::rename(tmp, file);
}

int run(int argc, char** argv) {
    const Arguments a = parse(argc, argv);
    EglContext context;
    const Workload w =
        a.frame.empty() ? makeWorkload(a.workload) : makeFrameWorkload(a.frame, a.frameOptions);
    std::vector<double> ms;
    for (int f = 0; f < a.warmup + a.frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        w.frame();
        glFinish();
        const auto end = std::chrono::steady_clock::now();
        if (f >= a.warmup)
            ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
        throw std::runtime_error("GL error 0x" + std::to_string(e) + " in the frame");
    if (!a.image.empty()) writeImage(a.image, w.resultFramebuffer, w.width, w.height);
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("{\"peer\": \"%s\", ", context.description().c_str());
    if (a.frame.empty())
        std::printf("\"scene\": \"%s\", \"n\": %d, \"order\": \"%s\", \"workload\": \"%s\", "
                    "\"layers\": %d, \"tolerance\": %.3g, ",
                    a.workload.scene.c_str(), a.workload.n, a.workload.backToFront ? "b2f" : "f2b",
                    a.workload.workload.c_str(), a.workload.layers, w.tolerance);
    else
        std::printf("\"frame\": \"%s\", \"lod\": \"%s\", \"texels\": \"%s\", ",
                    jsonEscaped(a.frame).c_str(), a.lodName.c_str(),
                    a.frameOptions.floatTexels ? "float" : "8bit");
    std::printf("\"lp_num_threads\": \"%s\", \"note\": \"%s\", \"ms\": [",
                threads ? jsonEscaped(threads).c_str() : "", w.note.c_str());
    for (std::size_t i = 0; i < ms.size(); ++i) std::printf("%s%.3f", i ? ", " : "", ms[i]);
    std::printf("], \"median_ms\": %.3f}\n", sorted[sorted.size() / 2]);
    return 0;
}

}  // namespace
}  // namespace oitref::peer

int main(int argc, char** argv) {
    try {
        return oitref::peer::run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "llvmpipe_peer: %s\n", e.what());
        return 2;
    }
}
