// Video: a short scene renders to a playable MP4 with DISPLAY unset, and every way the encoder
// can fail (ffmpeg killed, missing, failing; output unwritable) is a clear error, not a hang,
// a crash or a half-written file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../common/tolerances.hpp"
#include "aerobull/render/error.hpp"
#include "aerobull/render/frame_clock.hpp"
#include "aerobull/render/offscreen_renderer.hpp"
#include "aerobull/render/video_encoder.hpp"
#include "aerobull/render/video_recorder.hpp"
#include "render_test_support.hpp"

namespace aerobull::render {
namespace {

using test::contains;

constexpr int kWidth = 640;
constexpr int kHeight = 360;
constexpr double kFps = 30.0;
constexpr double kDuration_s = 2.0;
// a failure must surface within this wall time [s]: ffmpeg is given 2 s to exit by itself
constexpr double kMaxFailureLatency_s = 10.0;

VideoSettings videoSettings(const std::string& output) {
  VideoSettings vs;
  vs.output_path = output;
  vs.fps = kFps;
  vs.render.width = kWidth;
  vs.render.height = kHeight;
  vs.render.camera = CameraSpec::named("side");
  vs.render.multisamples = 0;
  vs.render.shadows = false;
  return vs;
}

// runs the slider scene for duration_s, feeding every step to the recorder
void runScene(test::Sim& sim, VideoRecorder& recorder, double duration_s) {
  const Overlay overlay = makeScenarioOverlay("approach", 0.0, 0.0, 0.0);
  recorder.onStep(sim.m, sim.d, overlay);
  while (sim.d->time < duration_s - 0.5 * sim.m->opt.timestep) {
    sim.d->qvel[0] = 1.0;
    mj_step(sim.m, sim.d);
    recorder.onStep(sim.m, sim.d, overlay);
  }
}

// ffprobe's view of the first video stream: key -> value
std::map<std::string, std::string> probe(const std::string& path) {
  const test::ProgramResult r = test::runProgram(
      {"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
       "stream=codec_name,pix_fmt,width,height,nb_read_frames,profile", "-of",
       "default=noprint_wrappers=1", path});
  EXPECT_EQ(r.exit_code, 0) << "ffprobe failed on " << path;
  std::map<std::string, std::string> fields;
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) {
      fields[line.substr(0, eq)] = line.substr(eq + 1);
    }
  }
  return fields;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(Video, ShortSceneRendersToPlayableMp4) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::TempDir dir;
  const std::string out = dir.file("slider.mp4");
  {
    VideoRecorder recorder(sim->m, videoSettings(out));
    runScene(*sim, recorder, kDuration_s);
    recorder.finish();
    EXPECT_EQ(recorder.framesEmitted(), FrameClock::expectedFrameCount(kDuration_s, kFps));
  }

  const auto info = probe(out);
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("pix_fmt"), "yuv420p");
  EXPECT_NE(info.at("profile"), "High 4:4:4 Predictive");
  EXPECT_EQ(info.at("width"), std::to_string(kWidth));
  EXPECT_EQ(info.at("height"), std::to_string(kHeight));
  const long frames = std::stol(info.at("nb_read_frames"));
  EXPECT_NEAR(static_cast<double>(frames), kDuration_s * kFps, test::kVideoFrameCountTol);
  // only the video: the temporary file was renamed, nothing else left behind
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"slider.mp4"});
}

// The video path reads frames bottom-up straight into the encoder's buffers and lets ffmpeg
// flip them: the first decoded frame must be the still of the same state, upright.
TEST(Video, FramesReachTheVideoUprightWithoutACopy) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::TempDir dir;
  const std::string out = dir.file("upright.mp4");
  const Overlay overlay = makeScenarioOverlay("approach", 0.0, 0.0, 0.0);
  VideoSettings vs = videoSettings(out);
  {
    VideoRecorder recorder(sim->m, vs);
    ASSERT_TRUE(recorder.encoder()->settings().bottom_up);
    ASSERT_EQ(recorder.onStep(sim->m, sim->d, overlay), 1);
    recorder.finish();
  }
  OffscreenRenderer renderer(sim->m, vs.render);
  const Image still = renderer.render(sim->m, sim->d, &overlay);

  const test::ProgramResult decoded =
      test::runProgram({"ffmpeg", "-v", "error", "-i", out, "-frames:v", "1", "-f", "rawvideo",
                        "-pix_fmt", "rgb24", "pipe:1"});
  ASSERT_EQ(decoded.exit_code, 0);
  ASSERT_EQ(decoded.output.size(), still.rgb.size());
  Image frame;
  frame.resize(kWidth, kHeight);
  std::copy(decoded.output.begin(), decoded.output.end(), frame.rgb.begin());
  Image flipped;
  flipped.resize(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    std::copy_n(still.pixel(0, kHeight - 1 - y), 3 * kWidth, flipped.rgb.begin() + 3 * kWidth * y);
  }
  // yuv420p halves the chroma resolution and crf 20 is lossy: compare with a wide per-channel
  // tolerance, and demand that the upright still explains the frame far better than its mirror
  constexpr int kCodecTolerance = 40;
  constexpr std::int64_t kMirrorMargin = 10;
  const std::int64_t upright = test::differingPixels(frame, still, kCodecTolerance);
  const std::int64_t mirrored = test::differingPixels(frame, flipped, kCodecTolerance);
  EXPECT_GT(mirrored, 0) << "the scene is symmetric top to bottom: the test proves nothing";
  EXPECT_LT(upright * kMirrorMargin, mirrored) << upright << " vs mirrored " << mirrored;
}

// a buffer submitted with copies = n stands for n frames of the video, sent without copying
TEST(Video, OneSubmittedBufferCanStandForSeveralFrames) {
  test::TempDir dir;
  EncoderSettings es;
  es.output_path = dir.file("repeated.mp4");
  es.width = 64;
  es.height = 48;
  VideoEncoder encoder(es);
  std::uint8_t* buffer = encoder.acquire();
  std::fill_n(buffer, Image::bytesFor(es.width, es.height), std::uint8_t{128});
  EXPECT_THROW(encoder.acquire(), RenderError);  // one buffer at a time
  encoder.submit(3);
  std::fill_n(encoder.acquire(), Image::bytesFor(es.width, es.height), std::uint8_t{30});
  encoder.submit();
  EXPECT_EQ(encoder.framesPushed(), 4);
  encoder.finish();
  EXPECT_EQ(probe(es.output_path).at("nb_read_frames"), "4");
}

TEST(Video, KillingFfmpegMidRunIsAClearError) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::TempDir dir;
  const std::string out = dir.file("killed.mp4");
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  bool killed = false;
  try {
    VideoRecorder recorder(sim->m, videoSettings(out));
    const Overlay overlay;
    while (sim->d->time < kDuration_s) {
      sim->d->qvel[0] = 1.0;
      mj_step(sim->m, sim->d);
      recorder.onStep(sim->m, sim->d, overlay);
      if (!killed && recorder.framesEmitted() == 10) {
        ASSERT_EQ(::kill(recorder.encoder()->pid(), SIGKILL), 0);
        killed = true;
      }
    }
    recorder.finish();
  } catch (const RenderError& e) {
    message = e.what();
  }
  ASSERT_TRUE(killed);
  EXPECT_TRUE(contains(message, "ffmpeg")) << message;
  EXPECT_TRUE(contains(message, "killed by signal 9")) << message;
  EXPECT_TRUE(contains(message, out)) << message;
  EXPECT_LT(secondsSince(start), kMaxFailureLatency_s);
  EXPECT_TRUE(dir.entries().empty()) << "a partial video was left behind";
}

TEST(Video, MissingFfmpegIsAClearError) {
  test::TempDir dir;
  test::TempDir empty_bin;
  const std::string saved_path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", empty_bin.path().c_str(), 1);
  std::string message;
  try {
    EncoderSettings es;
    es.output_path = dir.file("none.mp4");
    es.width = kWidth;
    es.height = kHeight;
    VideoEncoder encoder(es);
  } catch (const RenderError& e) {
    message = e.what();
  }
  ::setenv("PATH", saved_path.c_str(), 1);
  EXPECT_TRUE(contains(message, "ffmpeg: not found on PATH")) << message;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Video, UnwritableOutputIsAClearError) {
  test::TempDir dir;
  auto expectError = [](const std::string& out, const std::string& reason) {
    EncoderSettings es;
    es.output_path = out;
    es.width = kWidth;
    es.height = kHeight;
    try {
      VideoEncoder encoder(es);
      ADD_FAILURE() << "expected RenderError for " << out;
    } catch (const RenderError& e) {
      EXPECT_TRUE(contains(e.what(), out)) << e.what();
      EXPECT_TRUE(contains(e.what(), reason)) << e.what();
    }
  };
  expectError(dir.file("no/such/dir/out.mp4"), "directory does not exist");
  { std::ofstream(dir.file("plain_file")) << "x"; }
  expectError(dir.file("plain_file/out.mp4"), "Not a directory");
  ::mkdir(dir.file("a_directory").c_str(), 0755);
  expectError(dir.file("a_directory"), "is a directory");
  if (::geteuid() != 0) {  // root writes anywhere
    ::mkdir(dir.file("read_only").c_str(), 0555);
    expectError(dir.file("read_only/out.mp4"), "Permission denied");
  }
}

TEST(Video, FfmpegErrorsAreReportedWithWhatItSaid) {
  test::TempDir dir;
  EncoderSettings es;
  es.output_path = dir.file("bad_preset.mp4");
  es.width = kWidth;
  es.height = kHeight;
  es.preset = "no-such-preset";
  const Image frame{kWidth, kHeight, std::vector<std::uint8_t>(Image::bytesFor(kWidth, kHeight))};
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  try {
    VideoEncoder encoder(es);
    for (int i = 0; i < 30; ++i) {
      encoder.push(frame);
    }
    encoder.finish();
  } catch (const RenderError& e) {
    message = e.what();
  }
  EXPECT_TRUE(contains(message, "exited with status")) << message;
  EXPECT_TRUE(contains(message, "no-such-preset")) << "quotes ffmpeg's own message: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  EXPECT_LT(secondsSince(start), kMaxFailureLatency_s);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Video, AbandonedEncoderLeavesNoFile) {
  test::TempDir dir;
  EncoderSettings es;
  es.output_path = dir.file("abandoned.mp4");
  es.width = kWidth;
  es.height = kHeight;
  const Image frame{kWidth, kHeight, std::vector<std::uint8_t>(Image::bytesFor(kWidth, kHeight))};
  {
    VideoEncoder encoder(es);
    for (int i = 0; i < 5; ++i) {
      encoder.push(frame);
    }
    EXPECT_EQ(dir.entries().size(), 1U) << "the temporary file exists while encoding";
  }  // destroyed without finish(): e.g. the run failed
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Video, RejectsSizesAndRatesItCannotEncode) {
  test::TempDir dir;
  EncoderSettings odd;
  odd.output_path = dir.file("odd.mp4");
  odd.width = 641;
  odd.height = 360;
  EXPECT_THROW(VideoEncoder{odd}, RenderError);
  EncoderSettings no_fps = odd;
  no_fps.width = 640;
  no_fps.fps = 0.0;
  EXPECT_THROW(VideoEncoder{no_fps}, RenderError);

  EncoderSettings ok = no_fps;
  ok.fps = kFps;
  VideoEncoder encoder(ok);
  EXPECT_THROW(encoder.push(Image{320, 180, std::vector<std::uint8_t>(Image::bytesFor(320, 180))}),
               RenderError);
  EXPECT_TRUE(dir.entries().size() == 1U);
}

TEST(Video, ArgumentsAskForPlayableH264) {
  test::TempDir dir;
  EncoderSettings es;
  es.output_path = dir.file("args.mp4");
  es.width = kWidth;
  es.height = kHeight;
  VideoEncoder encoder(es);
  const auto& args = encoder.arguments();
  auto follows = [&](const std::string& flag, const std::string& value) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == flag && args[i + 1] == value) {
        return true;
      }
    }
    return false;
  };
  EXPECT_EQ(args.front(), "ffmpeg");
  EXPECT_TRUE(follows("-c:v", "libx264"));
  EXPECT_TRUE(follows("-preset", "veryfast"));
  EXPECT_TRUE(follows("-pix_fmt", "yuv420p"));
  EXPECT_TRUE(follows("-pix_fmt", "rgb24"));  // the input
  EXPECT_TRUE(follows("-video_size", "640x360"));
  EXPECT_TRUE(follows("-framerate", "30"));
}

}  // namespace
}  // namespace aerobull::render
