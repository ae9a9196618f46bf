#include "aerobull/render/video_encoder.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <utility>

#include "aerobull/process/child_process.hpp"
#include "aerobull/render/error.hpp"
#include "size_text.hpp"

namespace aerobull::render {

namespace {

// How long finish() waits for ffmpeg to write the end of the file after its input closes. The
// x264 lookahead holds at most a few dozen frames, encoded in well under a second here.
constexpr std::chrono::seconds kFinishTimeout{120};
// How long a failed ffmpeg gets to exit by itself before it is killed.
constexpr std::chrono::seconds kReapTimeout{2};
// A push() waiting this long for a free buffer means ffmpeg stopped reading: fail, not hang.
constexpr std::chrono::seconds kStallTimeout{60};

// Pipe capacity asked for (Linux allows 1 MiB unprivileged); fewer, larger writes per frame.
constexpr int kPipeCapacityBytes = 1 << 20;

// Tail of ffmpeg's log quoted in error messages.
constexpr std::size_t kLogTailBytes = 4096;
constexpr std::size_t kLogTailLines = 3;
constexpr std::size_t kMaxQuotedChars = 400;

// Distinguishes temporary files of several encoders in one process.
std::atomic<unsigned> g_encoder_serial{0};

std::string errnoText(int error) { return std::strerror(error); }

std::string fpsText(double fps) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", fps);
  return text;
}

}  // namespace

VideoEncoder::VideoEncoder(EncoderSettings settings) : settings_(std::move(settings)) {
  const std::string& out = settings_.output_path;

  // settings the encoder cannot honour
  if (out.empty()) {
    throw RenderError("video: no output path given");
  }
  if (settings_.width <= 0 || settings_.height <= 0 || settings_.width % 2 != 0 ||
      settings_.height % 2 != 0) {
    throw RenderError("video " + out + ": size " + sizeText(settings_.width, settings_.height) +
                      " must be positive and even (yuv420p stores chroma at half resolution)");
  }
  if (!std::isfinite(settings_.fps) || settings_.fps <= 0) {
    throw RenderError("video " + out + ": fps must be finite and > 0, got " +
                      fpsText(settings_.fps));
  }
  if (settings_.queue_frames < 1) {
    throw RenderError("video " + out + ": queue_frames must be >= 1");
  }
  if (settings_.threads < 0) {
    throw RenderError("video " + out + ": threads must be >= 0 (0: x264 chooses)");
  }
  frame_bytes_ = Image::bytesFor(settings_.width, settings_.height);

  // the temporary file proves up front that the output location is writable
  const std::filesystem::path target(out);
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec)) {
    throw RenderError("video " + out + ": is a directory");
  }
  std::filesystem::path temp = target;
  temp.replace_filename("." + target.filename().string() + ".partial-" +
                        std::to_string(::getpid()) + "-" + std::to_string(g_encoder_serial++) +
                        ".mp4");
  temp_path_ = temp.string();
  const int probe = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (probe < 0) {
    const int error = errno;
    const std::string dir =
        target.has_parent_path() ? target.parent_path().string() : std::string(".");
    temp_path_.clear();
    const bool missing_dir = error == ENOENT && !std::filesystem::is_directory(dir, ec);
    throw RenderError("video " + out + ": cannot create a file in " + dir + ": " +
                      (missing_dir ? std::string("directory does not exist") : errnoText(error)));
  }
  ::close(probe);

  try {
    // ffmpeg's messages go to an unlinked temporary file, read back only to explain failures;
    // a file cannot fill up and block ffmpeg the way an unread pipe would
    const char* tmpdir = std::getenv("TMPDIR");
    std::string log_template =
        std::string(tmpdir != nullptr && tmpdir[0] != '\0' ? tmpdir : "/tmp") +
        "/aerobull-ffmpeg-XXXXXX";
    log_fd_ = ::mkostemp(log_template.data(), O_CLOEXEC);
    if (log_fd_ < 0) {
      throw RenderError("video " + out + ": cannot create ffmpeg's log file " + log_template +
                        ": " + errnoText(errno));
    }
    ::unlink(log_template.c_str());

    // raw rgb24 frames in, H.264 yuv420p MP4 out
    arguments_ = {settings_.ffmpeg_program,
                  "-hide_banner",
                  "-loglevel",
                  "error",
                  "-y",
                  "-f",
                  "rawvideo",
                  "-pix_fmt",
                  "rgb24",
                  "-video_size",
                  sizeText(settings_.width, settings_.height),
                  "-framerate",
                  fpsText(settings_.fps),
                  "-i",
                  "pipe:0",
                  "-an"};
    if (settings_.bottom_up) {
      arguments_.insert(arguments_.end(), {"-vf", "vflip"});
    }
    arguments_.insert(arguments_.end(),
                      {"-c:v", "libx264", "-preset", settings_.preset, "-crf",
                       std::to_string(settings_.crf), "-threads", std::to_string(settings_.threads),
                       "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", temp_path_});

    // frames over a pipe into its stdin, stdout+stderr to the log
    process::Redirects redirects;
    redirects.stdin_pipe = true;
    redirects.output_fd = log_fd_;
    try {
      child_ = std::make_unique<process::ChildProcess>(arguments_, redirects);
    } catch (const process::ProcessError& e) {
      throw RenderError(std::string(e.what()) +
                        (e.notFound() && settings_.ffmpeg_program == "ffmpeg"
                             ? "; install the Debian package ffmpeg"
                             : ""));
    }
    pipe_fd_ = child_->stdinFd();
    ::fcntl(pipe_fd_, F_SETPIPE_SZ, kPipeCapacityBytes);  // best effort: the default works too

    // the bounded queue: every buffer starts free
    const auto n = static_cast<std::size_t>(settings_.queue_frames);
    buffers_.assign(n, std::vector<std::uint8_t>(frame_bytes_));
    free_ring_.resize(n);
    ready_ring_.resize(n);
    copies_.assign(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
      free_ring_[i] = static_cast<int>(i);
    }
    free_count_ = n;
    writer_ = std::thread([this] { writerLoop(); });
  } catch (...) {
    abortChild();
    cleanup();
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
      failed_ = true;
    }
    frame_ready_.notify_all();
    buffer_free_.notify_all();
    abortChild();  // unblocks a writer stuck in write() with EPIPE
    if (writer_.joinable()) {
      writer_.join();
    }
  }
  cleanup();
}

void VideoEncoder::push(const Image& image) {
  if (image.width != settings_.width || image.height != settings_.height) {
    throw RenderError("video " + settings_.output_path + ": frame is " +
                      sizeText(image.width, image.height) + ", expected " +
                      sizeText(settings_.width, settings_.height));
  }
  push(image.rgb.data(), image.rgb.size());
}

void VideoEncoder::push(const std::uint8_t* rgb, std::size_t size) {
  if (size != frame_bytes_) {
    throw RenderError("video " + settings_.output_path + ": frame has " + std::to_string(size) +
                      " bytes, expected " + std::to_string(frame_bytes_));
  }
  std::uint8_t* buffer = acquire();
  std::memcpy(buffer, rgb, size);  // the buffer is ours until submitted: no lock held
  submit();
}

std::uint8_t* VideoEncoder::acquire() {
  if (finished_) {
    throw RenderError("video " + settings_.output_path + ": frame after finish()");
  }
  if (acquired_ >= 0) {
    throw RenderError("video " + settings_.output_path +
                      ": acquire() again before submit() of the last buffer");
  }

  // take a free buffer, waiting while the writer catches up
  std::unique_lock<std::mutex> lock(mutex_);
  const bool got =
      buffer_free_.wait_for(lock, kStallTimeout, [this] { return free_count_ > 0 || failed_; });
  if (!got) {
    failWith("it has not read a frame for " + std::to_string(kStallTimeout.count()) + " s");
  }
  if (failed_) {
    lock.unlock();
    throwFailure();
  }
  acquired_ = free_ring_[free_head_];
  free_head_ = (free_head_ + 1) % free_ring_.size();
  --free_count_;
  return buffers_[static_cast<std::size_t>(acquired_)].data();
}

void VideoEncoder::submit(int copies) {
  if (acquired_ < 0) {
    throw RenderError("video " + settings_.output_path + ": submit() without acquire()");
  }
  if (copies < 1) {
    throw RenderError("video " + settings_.output_path + ": a frame is submitted >= 1 times");
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    copies_[static_cast<std::size_t>(acquired_)] = copies;
    ready_ring_[(ready_head_ + ready_count_) % ready_ring_.size()] = acquired_;
    ++ready_count_;
  }
  acquired_ = -1;
  frame_ready_.notify_one();
  frames_pushed_ += copies;
}

void VideoEncoder::writerLoop() {
  // a write to a pipe whose reader died raises SIGPIPE, whose default action kills the whole
  // process: block it in this thread (the only one writing) and handle EPIPE instead
  sigset_t sigpipe;
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &sigpipe, nullptr);

  while (true) {
    // next frame, or the end
    int index = -1;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      frame_ready_.wait(lock, [this] { return ready_count_ > 0 || closing_ || failed_; });
      if (failed_ || ready_count_ == 0) {
        return;
      }
      index = ready_ring_[ready_head_];
      ready_head_ = (ready_head_ + 1) % ready_ring_.size();
      --ready_count_;
    }

    // send it whole, as many times as it stands for; pipes take partial writes
    const std::uint8_t* frame = buffers_[static_cast<std::size_t>(index)].data();
    const std::size_t total =
        frame_bytes_ * static_cast<std::size_t>(copies_[static_cast<std::size_t>(index)]);
    std::size_t sent = 0;
    int error = 0;
    while (sent < total) {
      const std::size_t offset = sent % frame_bytes_;
      const std::uint8_t* data = frame + offset;
      const std::size_t left = frame_bytes_ - offset;
      const ssize_t n = ::write(pipe_fd_, data, left);
      if (n < 0) {
        if (errno == EINTR) {
          continue;
        }
        error = errno;
        break;
      }
      sent += static_cast<std::size_t>(n);
    }
    if (error != 0) {
      // consume the SIGPIPE our write raised, so it is not left pending
      const timespec no_wait{0, 0};
      while (::sigtimedwait(&sigpipe, nullptr, &no_wait) == SIGPIPE) {
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        failWith("it stopped reading frames (write: " + errnoText(error) + ")");
      }
      buffer_free_.notify_all();
      return;
    }

    // buffer back to the pool
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_ring_[(free_head_ + free_count_) % free_ring_.size()] = index;
      ++free_count_;
    }
    buffer_free_.notify_one();
  }
}

void VideoEncoder::failWith(std::string message) {
  if (!failed_) {
    failed_ = true;
    failure_ = std::move(message);
  }
}

void VideoEncoder::finish() {
  if (finished_) {
    return;
  }
  bool failed_before = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    failed_before = failed_;
    closing_ = true;
  }
  if (failed_before) {
    throwFailure();
  }

  // drain the queue, then end ffmpeg's input
  frame_ready_.notify_all();
  writer_.join();
  if (failed_) {
    throwFailure();
  }
  child_->closeStdin();
  pipe_fd_ = -1;

  // ffmpeg must finish the file and exit 0
  if (!child_->waitFor(kFinishTimeout)) {
    failure_ = "it did not finish within " + std::to_string(kFinishTimeout.count()) +
               " s after its input ended";
    failed_ = true;
    throwFailure();
  }
  if (child_->exitCode() != 0) {
    failure_.clear();  // how it exited says it all
    failed_ = true;
    throwFailure();
  }

  // publish the finished file under its name
  if (std::rename(temp_path_.c_str(), settings_.output_path.c_str()) != 0) {
    failure_ = "cannot rename " + temp_path_ + " to the output: " + errnoText(errno);
    failed_ = true;
    throwFailure();
  }
  temp_path_.clear();
  finished_ = true;
  cleanup();
}

std::string VideoEncoder::reapAndDescribe() {
  if (!child_) {
    return "never started";
  }
  if (!child_->waitFor(kReapTimeout)) {
    child_->kill();
    return "did not exit and was killed";
  }
  return child_->describeExit();
}

void VideoEncoder::throwFailure() {
  static constexpr std::string_view kFinalMarker = "; no video written";
  const bool composed = failure_.size() >= kFinalMarker.size() &&
                        failure_.compare(failure_.size() - kFinalMarker.size(), kFinalMarker.size(),
                                         kFinalMarker) == 0;
  if (!composed) {
    // stop the writer; it exits once ffmpeg is gone (EPIPE) or sees the flag
    {
      std::lock_guard<std::mutex> lock(mutex_);
      failed_ = true;
      closing_ = true;
    }
    frame_ready_.notify_all();
    const std::string how = reapAndDescribe();
    if (writer_.joinable()) {
      writer_.join();
    }

    // one line: what happened, how ffmpeg ended, what it said
    std::string message = settings_.ffmpeg_program + " (pid " + std::to_string(pid()) +
                          ") failed while encoding " + settings_.output_path + " after " +
                          std::to_string(frames_pushed_) + " frames: ";
    if (!failure_.empty()) {
      message += failure_ + "; ";
    }
    message += "it " + how;
    const std::string said = lastErrorLine();
    if (!said.empty()) {
      message += "; it said: " + said;
    }
    failure_ = message + std::string(kFinalMarker);
    cleanup();
  }
  throw RenderError(failure_);
}

std::string VideoEncoder::lastErrorLine() const {
  if (log_fd_ < 0) {
    return {};
  }
  struct stat st {};
  if (::fstat(log_fd_, &st) != 0 || st.st_size <= 0) {
    return {};
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  const std::size_t count = std::min(size, kLogTailBytes);
  std::string tail(count, '\0');
  const ssize_t n = ::pread(log_fd_, tail.data(), count, static_cast<off_t>(size - count));
  if (n <= 0) {
    return {};
  }
  tail.resize(static_cast<std::size_t>(n));

  // the last few non-empty lines, joined on one line
  std::vector<std::string> lines;
  std::size_t end = tail.size();
  while (end > 0 && lines.size() < kLogTailLines) {
    const std::size_t start = tail.rfind('\n', end - 1);
    const std::size_t from = start == std::string::npos ? 0 : start + 1;
    std::string line = tail.substr(from, end - from);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) {
      line.pop_back();
    }
    if (!line.empty()) {
      lines.insert(lines.begin(), line);
    }
    if (start == std::string::npos) {
      break;
    }
    end = start;
  }
  std::string joined;
  for (const std::string& line : lines) {
    joined += (joined.empty() ? "" : " | ") + line;
  }
  if (joined.size() > kMaxQuotedChars) {
    joined = "..." + joined.substr(joined.size() - kMaxQuotedChars);
  }
  return joined;
}

void VideoEncoder::abortChild() {
  if (child_) {
    child_->kill();
  }
}

void VideoEncoder::cleanup() noexcept {
  if (child_ && !writer_.joinable()) {
    child_->closeStdin();
    pipe_fd_ = -1;
  }
  if (log_fd_ >= 0) {
    ::close(log_fd_);
    log_fd_ = -1;
  }
  if (!temp_path_.empty()) {
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }
}

}  // namespace aerobull::render
