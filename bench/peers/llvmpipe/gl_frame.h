// A frame exported by `oitref export` (docs/interop.md), drawn by OpenGL 4.5 as an engine
// would from its files: each draw of frame.json with the glTF's mesh and the frame's
// clip_from_object matrix, each texture uploaded level by level from its PNGs with the
// frame's sampler, shaded by GLSL texture() in the fragment shader, and composited exactly by
// per-pixel linked lists sorted on oitref's surface order. It renders with an upper-left
// origin (glClipControl), so that window y grows downwards as oitref's y_w = (1/2 - y_ndc/2) H
// does: row 0 is the top row, read back as it is, and the 2x2 quads whose top row gives the
// coarse derivatives are oitref's. Unlit materials with a
// constant alpha only (the GLSL of the lit models is another task): anything else is refused,
// named.
#pragma once

#include "gl_workloads.h"

#include <string>

namespace oitref::peer {

// How the textures are sampled. By default as an engine samples them: 8-bit textures (sRGB
// where the frame says so) and GLSL texture(), the implementation's own level of detail. The
// options take the implementation's approximations out one at a time, to tell the differences
// from oitref apart (docs/interop.md "An exported frame in OpenGL").
struct FrameOptions {
    // The level of detail: texture()'s own; or textureLod at the level of detail of the Vulkan
    // specification's "Scale Factor Operation" (oitref's), or at llvmpipe's approximation of it,
    // each computed in the shader from the quad's coarse derivatives.
    enum class Lod { Implicit, Vulkan, Llvmpipe };
    Lod lod = Lod::Implicit;
    // Float textures holding the 8-bit codes decoded on the CPU (UNORM, or the sRGB EOTF),
    // instead of GL_SRGB8_ALPHA8 and GL_RGBA8, which the implementation decodes itself.
    bool floatTexels = false;
};

// Throws std::runtime_error naming the file and the key for a frame it cannot draw.
Workload makeFrameWorkload(const std::string& folder, const FrameOptions& options);

}  // namespace oitref::peer
