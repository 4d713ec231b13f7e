// A headless OpenGL 4.5 core context on EGL's surfaceless platform (EGL_MESA_platform_surfaceless):
// what the peer benchmark renders with, Mesa's llvmpipe when LIBGL_ALWAYS_SOFTWARE=1. Rendering
// goes to framebuffer objects; there is no window or default framebuffer.
#pragma once

#include <EGL/egl.h>

#include <string>

namespace oitref::peer {

class EglContext {
public:
    // Throws std::runtime_error, naming the EGL call that failed.
    EglContext();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa
    // 22.3.6".
    std::string description() const;

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace oitref::peer
