// Small OpenGL helpers of the peer benchmark: shader programs that throw with the compiler's log,
// textures and framebuffers of a given format.
#pragma once

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <string>

namespace oitref::peer {

// The vertex shader of a full-screen pass: one triangle that covers the viewport, drawn as 3
// vertices without attributes.
extern const char* const kFullScreenVertex;

// A vertex and a fragment shader linked into a program; throws std::runtime_error with the log.
GLuint linkProgram(const std::string& vertexSource, const std::string& fragmentSource);

// A width x height texture of `format` (GL_RGBA32F, GL_R32F, GL_DEPTH_COMPONENT32F ...) with
// nearest filtering, read with texelFetch.
GLuint makeTexture(GLenum format, int width, int height);

// A framebuffer with up to two colour attachments and a depth attachment (0 for none); throws
// when it is incomplete.
GLuint makeFramebuffer(GLuint color0, GLuint color1, GLuint depth);

}  // namespace oitref::peer
