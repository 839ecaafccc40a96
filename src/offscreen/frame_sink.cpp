#include "offscreen/frame_sink.hpp"

#include <time.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <stdexcept>

#include "core/util/atomic_file.hpp"
#include "offscreen/video_pipe.hpp"
#include "render/frames_manifest.hpp"
#include "render/png_encoder.hpp"

namespace mm::offscreen {

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// dir/frame_NNNNNN.png into a fixed buffer: no allocation per frame.
void frame_path(const std::string& dir, long index, char (&out)[PATH_MAX]) {
  if (std::snprintf(out, sizeof out, "%s/frame_%06ld.png", dir.c_str(), index) >= static_cast<int>(sizeof out)) {
    throw IoError("cannot write frames in '" + dir + "': the path is too long");
  }
}

int encoder_count(int asked) {
  if (asked > 0) return asked;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace

FrameSink::FrameSink(std::string dir, int width, int height, VideoPipe* video, long first_index, int encoders)
    : dir_(std::move(dir)),
      width_(width),
      height_(height),
      video_(video),
      next_index_(first_index),
      written_(first_index) {
  const int n = encoder_count(encoders);
  // One buffer being rendered, one queued, and one per encoder.
  const int depth = n + 2;
  const size_t bytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
  buffers_.resize(static_cast<size_t>(depth));
  for (int i = 0; i < depth; ++i) {
    buffers_[static_cast<size_t>(i)].resize(bytes);
    free_.push_back(i);
  }
  jobs_.resize(static_cast<size_t>(depth));
  pngs_.resize(static_cast<size_t>(n));
  for (std::vector<std::uint8_t>& png : pngs_) png.reserve(bytes / 4);
  threads_.reserve(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) threads_.emplace_back([this, e] { work(e); });
}

FrameSink::~FrameSink() { abandon(); }

void FrameSink::abandon() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

long FrameSink::frames_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

double FrameSink::worker_cpu_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return worker_cpu_s_;
}

std::string FrameSink::frame_name(long index) { return render::frame_file_name(index); }

std::vector<std::uint8_t>& FrameSink::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !free_.empty() || error_; });
  if (error_) std::rethrow_exception(error_);
  acquired_ = free_.back();
  free_.pop_back();
  return buffers_[static_cast<size_t>(acquired_)];
}

long FrameSink::submit() {
  long index = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (acquired_ < 0) throw std::logic_error("FrameSink::submit without acquire");
    index = next_index_++;
    const size_t slot = static_cast<size_t>(job_head_ + job_count_) % jobs_.size();
    jobs_[slot] = {acquired_, index};
    ++job_count_;
    acquired_ = -1;
  }
  changed_.notify_all();
  return index;
}

void FrameSink::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return (job_count_ == 0 && busy_ == 0) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void FrameSink::work(int encoder) {
  std::vector<std::uint8_t>& png = pngs_[static_cast<size_t>(encoder)];
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return job_count_ > 0 || stop_ || error_; });
    if (stop_ || error_) break;  // stopping, or failed: drop the rest
    const Job job = jobs_[static_cast<size_t>(job_head_)];
    job_head_ = static_cast<int>(static_cast<size_t>(job_head_ + 1) % jobs_.size());
    --job_count_;
    ++busy_;
    lock.unlock();

    double cpu0 = thread_cpu_seconds();
    double cpu = 0.0;
    std::exception_ptr failure;
    try {
      encode_frame(job, png);
    } catch (...) {
      failure = std::current_exception();
    }
    cpu += thread_cpu_seconds() - cpu0;

    // Wait for this frame's turn: every earlier frame written. An encoding
    // error is reported at its turn too, so the frames before it still get
    // written, as they would have been one at a time.
    lock.lock();
    changed_.wait(lock, [&] { return written_ == job.index || stop_ || error_; });
    const bool turn = written_ == job.index && !stop_ && !error_;
    if (turn && !failure) {
      lock.unlock();
      cpu0 = thread_cpu_seconds();
      try {
        write_frame(job, png);
      } catch (...) {
        failure = std::current_exception();
      }
      cpu += thread_cpu_seconds() - cpu0;
      lock.lock();
      if (!failure) written_ = job.index + 1;
    }
    if (turn && failure) error_ = failure;
    worker_cpu_s_ += cpu;
    --busy_;
    free_.push_back(job.buffer);
    changed_.notify_all();
  }
}

void FrameSink::encode_frame(const Job& job, std::vector<std::uint8_t>& png) const {
  if (dir_.empty()) return;  // the video only
  const std::vector<std::uint8_t>& rgba = buffers_[static_cast<size_t>(job.buffer)];
  try {
    render::encode_png(rgba.data(), width_, height_, png);
  } catch (const std::runtime_error& e) {
    char path[PATH_MAX];
    frame_path(dir_, job.index, path);
    throw IoError(std::string("cannot write '") + path + "': " + e.what());
  }
}

void FrameSink::write_frame(const Job& job, const std::vector<std::uint8_t>& png) const {
  if (!dir_.empty()) {
    char path[PATH_MAX];
    frame_path(dir_, job.index, path);
    write_file_atomically(path, png.data(), png.size());
  }
  if (video_ != nullptr) video_->write_frame(buffers_[static_cast<size_t>(job.buffer)].data());
}

}  // namespace mm::offscreen
