#include "aerobull/render/video_recorder.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "aerobull/render/error.hpp"

namespace aerobull::render {

namespace {

// frames per simulated second; checks the speed first, before FrameClock checks the rate
double framesPerSimSecond(const VideoSettings& s) {
  if (!std::isfinite(s.speed) || s.speed <= 0) {
    throw RenderError("video recorder: speed must be finite and > 0, got " +
                      std::to_string(s.speed));
  }
  return s.fps / s.speed;
}

}  // namespace

VideoRecorder::VideoRecorder(const mjModel* m, VideoSettings settings)
    : settings_(std::move(settings)), clock_(framesPerSimSecond(settings_)) {
  if (settings_.output_path.empty() && settings_.frames_dir.empty()) {
    throw RenderError("video recorder: neither a video file nor a frames directory was given");
  }

  // the encoder is checked first: its errors (ffmpeg missing, output unwritable) are the likely
  // ones and cost nothing to find, while the renderer compiles shaders and uploads meshes
  if (!settings_.output_path.empty()) {
    EncoderSettings es = settings_.encoder;
    es.output_path = settings_.output_path;
    es.width = settings_.render.width;
    es.height = settings_.render.height;
    es.fps = settings_.fps;
    // frames go straight from glReadPixels into the encoder's buffer, bottom-up, unless the
    // PNG export needs them top-down anyway
    es.bottom_up = settings_.frames_dir.empty();
    encoder_ = std::make_unique<VideoEncoder>(std::move(es));
  }
  if (!settings_.frames_dir.empty()) {
    frames_ = std::make_unique<PngFrameWriter>(settings_.frames_dir);
  }
  renderer_ = startRenderer(m, settings_.render, settings_.stop);
  frame_.resize(settings_.render.width, settings_.render.height);
}

int VideoRecorder::onStep(const mjModel* m, const mjData* d, const Overlay& overlay) {
  const int due = clock_.advance(d->time);
  if (due == 0) {
    return 0;
  }

  // one picture, repeated when the step spanned several frame periods
  if (!frames_) {
    renderer_->renderBottomUp(m, d, &overlay, encoder_->acquire());
    encoder_->submit(due);
    return due;
  }
  renderer_->render(m, d, &overlay, frame_);
  for (int i = 0; i < due; ++i) {
    if (encoder_) {
      encoder_->push(frame_);
    }
    frames_->write(frame_);
  }
  return due;
}

void VideoRecorder::finish() {
  if (encoder_) {
    encoder_->finish();
  }
}

}  // namespace aerobull::render
