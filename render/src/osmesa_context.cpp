#include "aerobull/render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <GL/gl.h>

#include "aerobull/render/error.hpp"

namespace aerobull::render {

namespace {

// Depth, stencil and accumulation bits MuJoCo's renderer expects (as in its record sample).
constexpr GLint kDepthBits = 24;
constexpr GLint kStencilBits = 8;
constexpr GLint kAccumBits = 8;

// Edge of the default framebuffer [px]: MuJoCo renders into its own FBO, so this buffer is only
// what OSMesaMakeCurrent needs to bind; keeping it tiny avoids allocating a full frame twice.
constexpr GLsizei kDefaultFramebufferEdge = 16;

}  // namespace

OsmesaContext::OsmesaContext()
    : buffer_(static_cast<std::size_t>(kDefaultFramebufferEdge) * kDefaultFramebufferEdge) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, kDepthBits, kStencilBits, kAccumBits, nullptr);
  if (context_ == nullptr) {
    throw RenderError(
        "OSMesa: could not create an RGBA context (24 depth, 8 stencil bits); is libosmesa6 "
        "installed and working?");
  }
  makeCurrent();

  // query the limits the renderer checks its requested size and multisampling against
  GLint value = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &value);
  max_renderbuffer_size_ = value;
  value = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &value);
  max_samples_ = value;
}

OsmesaContext::~OsmesaContext() {
  if (context_ != nullptr) {
    // release it first: Mesa frees a context's framebuffer only when it is not bound
    release();
    OSMesaDestroyContext(context_);
  }
}

void OsmesaContext::makeCurrent() {
  if (isCurrent()) {
    return;
  }
  if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kDefaultFramebufferEdge,
                        kDefaultFramebufferEdge) != GL_TRUE) {
    throw RenderError("OSMesa: OSMesaMakeCurrent failed for the offscreen context");
  }
}

void OsmesaContext::release() {
  if (isCurrent()) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
}

bool OsmesaContext::isCurrent() const { return OSMesaGetCurrentContext() == context_; }

const char* OsmesaContext::rendererName() const {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name != nullptr ? name : "unknown";
}

}  // namespace aerobull::render
