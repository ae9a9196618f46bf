#include "aerobull/render/offscreen_renderer.hpp"

#include <GL/gl.h>

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>

#include "aerobull/render/error.hpp"
#include "aerobull/render/osmesa_context.hpp"
#include "size_text.hpp"

namespace aerobull::render {

namespace {

// mjtFontScale values mjr_makeContext accepts [percent]
constexpr int kMinFontScale = mjFONTSCALE_50;
constexpr int kMaxFontScale = mjFONTSCALE_300;
constexpr int kFontScaleStep = 50;

// heights [px] below which the automatic font scale is 100 % or 150 % (200 % above)
constexpr int kSmallFrameHeight = 600;
constexpr int kMediumFrameHeight = 1000;

int chooseFontScale(const RenderSettings& s) {
  if (s.font_scale == 0) {
    if (s.height < kSmallFrameHeight) {
      return mjFONTSCALE_100;
    }
    return s.height < kMediumFrameHeight ? mjFONTSCALE_150 : mjFONTSCALE_200;
  }
  if (s.font_scale < kMinFontScale || s.font_scale > kMaxFontScale ||
      s.font_scale % kFontScaleStep != 0) {
    throw RenderError("renderer: font scale " + std::to_string(s.font_scale) +
                      " is not one of 50, 100, ..., 300 (or 0 for automatic)");
  }
  return s.font_scale;
}

// Fills the pixels mjr_render left at the far plane (depth 1, nothing drawn) with a vertical
// gradient: a full-viewport quad at depth 1 passes GL_LEQUAL exactly there and nowhere else.
// Fixed-function GL, as MuJoCo 2.2 itself uses; every state touched is restored.
void drawSky(const mjrRect& view, const std::array<float, 3>& top,
             const std::array<float, 3>& bottom) {
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glViewport(view.left, view.bottom, view.width, view.height);
  glScissor(view.left, view.bottom, view.width, view.height);
  glEnable(GL_SCISSOR_TEST);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, 1, 0, 1, -1, 1);  // z = -1 maps to window depth exactly 1
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_BLEND);
  glDisable(GL_FOG);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor3f(bottom[0], bottom[1], bottom[2]);
  glVertex3f(0, 0, -1);
  glVertex3f(1, 0, -1);
  glColor3f(top[0], top[1], top[2]);
  glVertex3f(1, 1, -1);
  glVertex3f(0, 1, -1);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopAttrib();
}

}  // namespace

void RenderSettings::setViews(std::string_view camera_list) {
  std::vector<CameraSpec> views = parseCameraViews(camera_list);
  camera = views.front();
  more_views.assign(views.begin() + 1, views.end());
}

bool OffscreenRenderer::ModelShape::operator==(const ModelShape& o) const {
  return ngeom == o.ngeom && nbody == o.nbody && nmesh == o.nmesh && ntex == o.ntex &&
         nmat == o.nmat && ncam == o.ncam && nu == o.nu;
}

OffscreenRenderer::ModelShape OffscreenRenderer::shapeOf(const mjModel* m) {
  return ModelShape{m->ngeom, m->nbody, m->nmesh, m->ntex, m->nmat, m->ncam, m->nu};
}

OffscreenRenderer::OffscreenRenderer(const mjModel* m, const RenderSettings& settings)
    : settings_(settings), shape_(shapeOf(m)) {
  // cheap checks first: they need no GL context
  if (settings_.width <= 0 || settings_.height <= 0) {
    throw RenderError("renderer: image size " + sizeText(settings_.width, settings_.height) +
                      " must be positive");
  }
  if (settings_.multisamples < 0) {
    throw RenderError("renderer: multisamples must be >= 0, got " +
                      std::to_string(settings_.multisamples));
  }
  if (settings_.max_geoms <= 0) {
    throw RenderError("renderer: max_geoms must be > 0");
  }
  const int font_scale = chooseFontScale(settings_);
  std::vector<CameraSpec> specs{settings_.camera};
  specs.insert(specs.end(), settings_.more_views.begin(), settings_.more_views.end());
  if (static_cast<int>(specs.size()) > settings_.width) {
    throw RenderError("renderer: " + std::to_string(specs.size()) + " views do not fit in " +
                      std::to_string(settings_.width) + " px");
  }
  for (const CameraSpec& spec : specs) {
    View view;
    view.camera = resolveCamera(m, spec);
    if (view.camera.type == mjCAMERA_TRACKING) {
      // MuJoCo's tracking camera low-pass filters its look-at point once per rendered frame,
      // so its lag would depend on the frame rate; a free camera re-aimed at the body every
      // frame follows it exactly and looks the same at any fps
      view.tracked_body = view.camera.trackbodyid;
      view.camera.type = mjCAMERA_FREE;
    }
    views_.push_back(view);
  }
  const int samples = settings_.multisamples > 1 ? settings_.multisamples : 0;

  gl_ = std::make_unique<OsmesaContext>();
  try {
    // refuse what the GL implementation cannot allocate, before MuJoCo tries and errors out
    if (settings_.width > gl_->maxRenderbufferSize() ||
        settings_.height > gl_->maxRenderbufferSize()) {
      throw RenderError("renderer: offscreen buffer " +
                        sizeText(settings_.width, settings_.height) +
                        " exceeds the OpenGL maximum renderbuffer size " +
                        std::to_string(gl_->maxRenderbufferSize()) + " px");
    }
    if (samples > gl_->maxSamples()) {
      throw RenderError("renderer: " + std::to_string(samples) +
                        "x multisampling exceeds the OpenGL maximum of " +
                        std::to_string(gl_->maxSamples()));
    }

    // MuJoCo sizes its offscreen buffer from the model: hand it a shallow copy (the struct
    // only, the arrays stay shared and are only read) with our size and sample count, so the
    // caller's model is neither copied in depth nor written to
    mjModel sized = *m;
    sized.vis.global.offwidth = settings_.width;
    sized.vis.global.offheight = settings_.height;
    sized.vis.quality.offsamples = samples;
    mjr_defaultContext(&context_);
    mjr_makeContext(&sized, &context_, font_scale);
    context_made_ = true;

    // the offscreen buffer must cover the whole viewport, or part of each frame is never drawn
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) {
      throw RenderError("renderer: MuJoCo could not select its offscreen framebuffer");
    }
    if (context_.offWidth < settings_.width || context_.offHeight < settings_.height) {
      throw RenderError("renderer: offscreen buffer is " +
                        sizeText(context_.offWidth, context_.offHeight) + ", smaller than the " +
                        sizeText(settings_.width, settings_.height) + " viewport");
    }
    if (const int error = mjr_getError(); error != 0) {
      char text[64];
      std::snprintf(text, sizeof(text), "0x%x", static_cast<unsigned>(error));
      throw RenderError(std::string("renderer: OpenGL error ") + text +
                        " while creating the MuJoCo context");
    }

    // abstract scene and visual options
    mjv_defaultScene(&scene_);
    mjv_makeScene(m, &scene_, settings_.max_geoms);
    scene_made_ = true;
    scene_.flags[mjRND_SHADOW] = settings_.shadows ? 1 : 0;
    scene_.flags[mjRND_REFLECTION] = settings_.reflections ? 1 : 0;
    scene_.flags[mjRND_SKYBOX] = settings_.skybox ? 1 : 0;
    mjv_defaultOption(&option_);
    option_.flags[mjVIS_CONTACTPOINT] = settings_.contact_forces ? 1 : 0;
    // MuJoCo's own arrows scale with the model's mean mass and size; ours are in newtons
    option_.flags[mjVIS_CONTACTFORCE] = 0;

    bottom_up_.resize(Image::bytesFor(settings_.width, settings_.height));
  } catch (...) {
    if (scene_made_) {
      mjv_freeScene(&scene_);
    }
    if (context_made_) {
      mjr_freeContext(&context_);
    }
    throw;
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  if (scene_made_) {
    mjv_freeScene(&scene_);
  }
  if (context_made_) {
    // GL objects can only be deleted with their context current
    try {
      gl_->makeCurrent();
      mjr_freeContext(&context_);
    } catch (const RenderError&) {
      // the context is going away with its objects anyway; nothing else to release
    }
  }
}

void OffscreenRenderer::releaseContext() { gl_->release(); }

void OffscreenRenderer::render(const mjModel* m, const mjData* d, const Overlay* overlay,
                               Image& out) {
  renderBottomUp(m, d, overlay, bottom_up_.data());

  // OpenGL rows are bottom-up; images and videos are top-down
  out.resize(settings_.width, settings_.height);
  const std::size_t stride = static_cast<std::size_t>(settings_.width) * 3U;
  const auto rows = static_cast<std::size_t>(settings_.height);
  for (std::size_t y = 0; y < rows; ++y) {
    std::memcpy(out.rgb.data() + y * stride, bottom_up_.data() + (rows - 1 - y) * stride, stride);
  }
}

void OffscreenRenderer::renderBottomUp(const mjModel* m, const mjData* d, const Overlay* overlay,
                                       std::uint8_t* rgb) {
  if (!(shapeOf(m) == shape_)) {
    throw RenderError(
        "renderer: model structure differs from the one the renderer was created for "
        "(meshes and textures are uploaded once); create a renderer for this model");
  }
  gl_->makeCurrent();

  // each view: abstract scene from the current state plus our decorations, drawn into its
  // column of the offscreen buffer
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const int count = static_cast<int>(views_.size());
  for (int i = 0; i < count; ++i) {
    View& view = views_[static_cast<std::size_t>(i)];
    if (view.tracked_body >= 0) {
      mju_copy3(view.camera.lookat, d->xpos + 3 * static_cast<std::ptrdiff_t>(view.tracked_body));
    }
    // MuJoCo 2.2 declares mjv_updateScene's data non-const but only reads it (geoms, lights and
    // cameras from the kinematics mj_forward/mj_step computed): renderers never change a run
    mjv_updateScene(m, const_cast<mjData*>(d), &option_, nullptr, &view.camera, mjCAT_ALL, &scene_);
    if (settings_.rotor_thrust) {
      addThrustArrows(m, d, settings_.thrust, &scene_);
    }
    if (settings_.contact_forces) {
      addContactForceArrows(m, d, settings_.contact, &scene_);
    }
    const int left = settings_.width * i / count;
    const mjrRect column{left, 0, settings_.width * (i + 1) / count - left, settings_.height};
    mjr_render(column, &scene_, &context_);
    if (settings_.sky) {
      drawSky(column, settings_.sky_top, settings_.sky_bottom);
    }
  }

  // the text panel on top, over the whole frame
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  if (overlay != nullptr) {
    drawOverlay(*overlay, d->time, viewport, context_);
  }

  // tightly packed rows: a width*3 row is not a multiple of GL's default 4-byte alignment
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // (synchronous: with llvmpipe the frame is drawn on the CPU, so a pixel buffer object would
  // only add a copy; the overlap comes from encoding on other threads)
  mjr_readPixels(rgb, nullptr, viewport, &context_);
  if (const int error = mjr_getError(); error != 0) {
    char text[64];
    std::snprintf(text, sizeof(text), "0x%x", static_cast<unsigned>(error));
    throw RenderError(std::string("renderer: OpenGL error ") + text + " while rendering a frame");
  }
}

Image OffscreenRenderer::render(const mjModel* m, const mjData* d, const Overlay* overlay) {
  Image image;
  render(m, d, overlay, image);
  return image;
}

}  // namespace aerobull::render
