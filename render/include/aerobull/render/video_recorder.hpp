// What the scenario runner calls: renders a frame whenever one is due in simulation time and
// sends it to the video encoder and/or a PNG frame directory.
#pragma once

#include <mujoco/mujoco.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "aerobull/render/frame_clock.hpp"
#include "aerobull/render/image.hpp"
#include "aerobull/render/offscreen_renderer.hpp"
#include "aerobull/render/overlays.hpp"
#include "aerobull/render/png_writer.hpp"
#include "aerobull/render/renderer_startup.hpp"
#include "aerobull/render/video_encoder.hpp"

namespace aerobull::render {

/// `--video out.mp4 --width --height --fps --camera` and `--frames DIR` in one struct.
struct VideoSettings {
  std::string output_path;  ///< MP4 to write; empty: no video
  std::string frames_dir;   ///< directory for frame_%06d.png; empty: no PNG export
  double fps = 30.0;        ///< frames per second of the video [1/s]
  /// Seconds of simulation per second of video: 1 plays in real time, 8 is an 8x time-lapse
  /// (fps / speed frames per simulated second), 0.5 slow motion.
  double speed = 1.0;
  RenderSettings render;  ///< size, camera, shadows, multisampling, arrows
  /// ffmpeg program, preset, crf, queue length. Size, fps and output are taken from above.
  EncoderSettings encoder;
  /// A signal handler's flag, or nullptr: once it is true the renderer's start-up is abandoned
  /// within 20 ms (renderer_startup.hpp) and the constructor throws RenderStartupInterrupted.
  const std::atomic<bool>* stop = nullptr;
};

/// Renderer + frame clock + encoder. Typical use in the runner:
///
///   render::VideoSettings vs;  vs.output_path = "case1.mp4";  vs.render.camera =
///   render::parseCameraSpec(camera_arg);
///   render::VideoRecorder video(model, vs);
///   for (...) { plant.step(cmd);  video.onStep(model, data,
///       render::makeScenarioOverlay(phase.name, delta_p_m, l_m, force_N)); }
///   video.finish();
///
/// The renderer is built on a worker thread the caller waits for (startRenderer, so a stop
/// flag can end the wait); frames are rendered on the calling thread (llvmpipe already spreads one
/// frame over all cores, so a separate render thread would not make frames faster); encoding runs
/// on the encoder's writer thread and in ffmpeg, overlapping with the simulation. Without a PNG
/// export a frame is read by glReadPixels straight into a buffer of the encoder's bounded queue and
/// reaches ffmpeg's pipe without another copy (see VideoEncoder::acquire).
class VideoRecorder {
 public:
  /// @throws RenderError / std::invalid_argument as OffscreenRenderer, VideoEncoder,
  /// PngFrameWriter and FrameClock; also when neither a video nor a frames directory is asked;
  /// RenderStartupInterrupted when settings.stop rose during the renderer's start-up (the
  /// encoder is then gone: ffmpeg killed, its temporary file removed).
  VideoRecorder(const mjModel* m, VideoSettings settings);

  /// Call after every physics or control step. Renders one picture when at least one frame is
  /// due at d->time and emits it as many times as frames are due (see FrameClock), so the video
  /// plays at the simulation's speed whatever the step. Cheap when no frame is due.
  /// @return frames emitted by this call (usually 0 or 1).
  /// @throws RenderError when rendering or encoding failed (e.g. ffmpeg died).
  int onStep(const mjModel* m, const mjData* d, const Overlay& overlay);

  /// Flushes and closes the video (see VideoEncoder::finish).
  /// @throws RenderError when encoding failed; no partial video is left.
  void finish();

  /// Frames emitted so far (for a progress line).
  std::int64_t framesEmitted() const { return clock_.framesEmitted(); }
  const VideoSettings& settings() const { return settings_; }
  OffscreenRenderer& renderer() { return *renderer_; }
  /// The encoder, or nullptr when no video is written.
  VideoEncoder* encoder() { return encoder_.get(); }

 private:
  VideoSettings settings_;
  FrameClock clock_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<VideoEncoder> encoder_;
  std::unique_ptr<PngFrameWriter> frames_;
  Image frame_;
};

}  // namespace aerobull::render
