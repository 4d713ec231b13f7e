// The workloads of the llvmpipe peer benchmark, each as OpenGL 4.5 would draw it in an engine:
// oitref's `planes` scene and the grid of 8-pixel triangles of bench/raster_bench.cpp, drawn
// with the blending, weighted blended OIT, depth peeling and per-pixel linked lists of the
// strategies they are compared with (docs/scene-format.md "Built-in scenes" defines planes; the
// formulas below repeat it).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace oitref::peer {

struct WorkloadOptions {
    std::string scene = "planes";  // planes | grid
    int n = 16;                    // planes: quads
    bool backToFront = true;       // planes: b2f (i = N-1 ... 0) or f2b
    std::string workload;          // opaque | blend | additive | multiplicative | wboit |
                                   // wboit-prepass | peel | ppll
    int layers = 16;               // peel: passes
    int width = 1024, height = 1024;
};

// Every GL object a workload needs, made once; frame() renders one frame and reads nothing back.
struct Workload {
    std::function<void()> frame;
    unsigned resultFramebuffer = 0;  // holds the frame's premultiplied RGBA
    std::string note;                // how it differs from oitref's strategy, if at all
    int width = 0, height = 0;       // the result's size
    // The largest per-channel difference from oitref's image that the storage formats explain:
    // float rounding in float targets, a step of a normalized target per blend or node.
    double tolerance = 1e-5;
};

// Throws std::runtime_error for an unknown workload or a GL failure.
Workload makeWorkload(const WorkloadOptions& options);

// The names makeWorkload takes.
std::vector<std::string> workloadNames();

}  // namespace oitref::peer
