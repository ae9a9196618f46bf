// H.264 MP4 encoding through the `ffmpeg` program: frames go over a pipe from a writer thread,
// so rendering the next frame overlaps with encoding the previous ones.
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aerobull/process/child_process.hpp"
#include "aerobull/render/image.hpp"

namespace aerobull::render {

/// How the video is encoded.
struct EncoderSettings {
  std::string output_path;  ///< the .mp4 to write (replaced if it exists)
  int width = 1280;         ///< [px], even (yuv420p halves the chroma resolution)
  int height = 720;         ///< [px], even
  double fps = 30.0;        ///< frames per second of playback [1/s]
  /// Program to run, looked up on PATH like a shell would, but never through a shell
  /// (process::ChildProcess): arguments go in an argument vector.
  std::string ffmpeg_program = "ffmpeg";
  std::string preset = "veryfast";  ///< x264 preset: veryfast encodes ~340 fps at 640x480 here
  int crf = 20;                     ///< x264 constant rate factor: 0 lossless .. 51 worst
  /// x264 threads. One: the renderer (llvmpipe) already keeps every core busy, and x264's frame
  /// threads cost a third more CPU for the same file at 640x480 (5.3 -> 3.5 ms per frame here),
  /// while one thread still encodes faster than the renderer draws (~140 fps at 640x480, ~70 at
  /// 1280x720 on this 2-core machine). 0: x264 chooses.
  int threads = 1;
  /// Rows arrive bottom-up (OpenGL's order, OffscreenRenderer::renderBottomUp): ffmpeg's vflip
  /// flips them by moving pointers, so no one copies the frame to turn it over.
  bool bottom_up = false;
  /// Frames buffered between the renderer and the writer thread. When full, push() blocks:
  /// memory stays bounded (queue_frames x width x height x 3 bytes) and a slow encoder slows
  /// the simulation rather than growing the queue.
  int queue_frames = 8;
};

/// One ffmpeg process writing one MP4.
///
/// Output: H.264 (libx264, preset veryfast), pixel format yuv420p (ffmpeg's default for rgb24
/// input is yuv444p, High 4:4:4, which browsers and most players cannot play), +faststart.
/// ffmpeg writes to a temporary file next to the output, renamed into place by finish() once
/// ffmpeg has exited with status 0: a failed or interrupted run leaves no half-written video
/// under the output name.
///
/// Failures are exceptions, never hangs or crashes: SIGPIPE is blocked in the writer thread,
/// so ffmpeg dying mid-run turns into EPIPE there, and the next push() or finish() throws a
/// RenderError with ffmpeg's exit status or signal and the last line of its error output.
///
/// push() and finish() must be called from one thread (the producer).
class VideoEncoder {
 public:
  /// Checks the settings, creates the temporary output file and starts ffmpeg.
  /// @throws RenderError when the size is odd or not positive, fps is not finite and > 0,
  /// the output cannot be created (missing directory, permission, a directory in the way), or
  /// the program is not on PATH.
  explicit VideoEncoder(EncoderSettings settings);

  /// Without a successful finish(): stops ffmpeg (SIGKILL) and deletes the temporary file.
  ~VideoEncoder();

  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;
  VideoEncoder(VideoEncoder&&) = delete;
  VideoEncoder& operator=(VideoEncoder&&) = delete;

  /// Queues one frame of width x height RGB24 pixels, rows top-down unless bottom_up (copied;
  /// the caller may
  /// reuse its buffer at once). Blocks while the queue is full.
  /// @throws RenderError if the frame has the wrong size, or ffmpeg has failed.
  void push(const std::uint8_t* rgb, std::size_t size);
  void push(const Image& image);

  /// push() without the copy: a free frame buffer (width x height x 3 bytes, rows in the
  /// order of EncoderSettings::bottom_up) for the caller to fill, then submit() it. Blocks
  /// while the queue is full. One buffer at a time.
  /// @throws RenderError if ffmpeg has failed or a buffer is already acquired.
  std::uint8_t* acquire();
  /// Queues the acquired buffer as `copies` consecutive frames (a step spanning several frame
  /// periods shows one picture for each), without copying it.
  void submit(int copies = 1);

  /// Sends the queued frames, closes ffmpeg's input, waits for it to exit and renames the
  /// temporary file to the output path. Idempotent after success.
  /// @throws RenderError if ffmpeg failed or the file cannot be renamed; no output is left.
  void finish();

  /// Process id of ffmpeg (for diagnostics and for tests that kill it).
  pid_t pid() const { return child_ ? child_->pid() : -1; }
  /// Frames accepted by push().
  std::int64_t framesPushed() const { return frames_pushed_; }
  const EncoderSettings& settings() const { return settings_; }
  /// The ffmpeg argument vector (for logs and tests).
  const std::vector<std::string>& arguments() const { return arguments_; }

 private:
  void writerLoop();
  void failWith(std::string message);  // records the first error (holding mutex_)
  [[noreturn]] void throwFailure();    // reaps ffmpeg, cleans up, throws the recorded error
  std::string reapAndDescribe();       // waits (bounded) for ffmpeg, describes how it ended
  std::string lastErrorLine() const;   // last line ffmpeg wrote to its log
  void abortChild();
  void cleanup() noexcept;

  EncoderSettings settings_;
  std::size_t frame_bytes_ = 0;
  std::string temp_path_;
  std::vector<std::string> arguments_;
  std::unique_ptr<process::ChildProcess> child_;  // ffmpeg
  int pipe_fd_ = -1;                              // write end of ffmpeg's stdin (owned by child_)
  int log_fd_ = -1;  // ffmpeg's stdout + stderr (an unlinked temporary file)

  // bounded queue: a fixed pool of frame buffers cycling between free and ready rings
  std::vector<std::vector<std::uint8_t>> buffers_;
  std::vector<int> free_ring_;
  std::vector<int> ready_ring_;
  std::vector<int> copies_;  // per buffer: how many frames it stands for
  int acquired_ = -1;        // buffer handed out by acquire(), not yet submitted
  std::size_t free_head_ = 0, free_count_ = 0;
  std::size_t ready_head_ = 0, ready_count_ = 0;
  std::mutex mutex_;
  std::condition_variable frame_ready_;
  std::condition_variable buffer_free_;
  bool closing_ = false;
  bool failed_ = false;
  std::string failure_;
  std::thread writer_;

  std::int64_t frames_pushed_ = 0;
  bool finished_ = false;
};

}  // namespace aerobull::render
