// An OpenGL context in main memory (Mesa's OSMesa, llvmpipe rasteriser): needs no display
// server and no GPU, so it works on servers and CI runners with DISPLAY unset.
#pragma once

#include <cstdint>
#include <vector>

// OSMesa's context handle is a pointer to this opaque struct; declaring it here keeps GL
// headers out of render/'s public interface.
struct osmesa_context;

namespace aerobull::render {

/// Owns one OSMesa context and the small colour buffer it is bound to.
///
/// MuJoCo draws into its own offscreen framebuffer object (sized from the model's visual
/// settings, see OffscreenRenderer), so the buffer here only satisfies OSMesaMakeCurrent and is
/// never read. A GL context is current on one thread at a time; all mjr_* calls must come from
/// the thread on which makeCurrent() last ran (mjr_* calls without a current context do nothing
/// and report nothing).
class OsmesaContext {
 public:
  /// Creates an RGBA context with 24 depth bits, 8 stencil bits and 8 accumulation bits and
  /// makes it current on the calling thread.
  /// @throws RenderError when OSMesa cannot create the context or make it current.
  OsmesaContext();
  ~OsmesaContext();

  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  OsmesaContext(OsmesaContext&&) = delete;
  OsmesaContext& operator=(OsmesaContext&&) = delete;

  /// Makes this context current on the calling thread; cheap when it already is.
  /// @throws RenderError when OSMesaMakeCurrent fails.
  void makeCurrent();

  /// Unbinds this context from the calling thread when it is current there, so that another
  /// thread may make it current (a context is current on one thread at a time).
  void release();

  /// True when this context is current on the calling thread.
  bool isCurrent() const;

  /// Largest renderbuffer edge the GL implementation accepts [px] (GL_MAX_RENDERBUFFER_SIZE).
  int maxRenderbufferSize() const { return max_renderbuffer_size_; }

  /// Largest multisample count for renderbuffers (GL_MAX_SAMPLES).
  int maxSamples() const { return max_samples_; }

  /// GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", for logs and benchmarks.
  const char* rendererName() const;

 private:
  osmesa_context* context_ = nullptr;
  std::vector<std::uint32_t> buffer_;  // RGBA8 pixels of the (unused) default framebuffer
  int max_renderbuffer_size_ = 0;
  int max_samples_ = 0;
};

}  // namespace aerobull::render
