#include "offscreen/frame_sink.hpp"

#include <time.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <stdexcept>

#include "core/util/atomic_file.hpp"
#include "core/util/atomic_file.hpp"
#include "render/frames_manifest.hpp"
#include "render/png_encoder.hpp"
#include "offscreen/video_pipe.hpp"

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

}  // namespace

FrameSink::FrameSink(std::string dir, int width, int height, VideoPipe* video, long first_index)
    : dir_(std::move(dir)),
      width_(width),
      height_(height),
      video_(video),
      next_index_(first_index),
      written_(first_index) {
  const size_t bytes = static_cast<size_t>(width) * static_cast<size_t>(height) * 4;
  for (int i = 0; i < kDepth; ++i) {
    buffers_[static_cast<size_t>(i)].resize(bytes);
    free_[static_cast<size_t>(free_count_++)] = i;
  }
  png_.reserve(bytes / 4);
  worker_ = std::thread([this] { work(); });
}

FrameSink::~FrameSink() { abandon(); }

void FrameSink::abandon() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

std::string FrameSink::frame_name(long index) { return render::frame_file_name(index); }

std::vector<std::uint8_t>& FrameSink::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return free_count_ > 0 || error_; });
  if (error_) std::rethrow_exception(error_);
  acquired_ = free_[static_cast<size_t>(--free_count_)];
  return buffers_[static_cast<size_t>(acquired_)];
}

long FrameSink::submit() {
  long index = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (acquired_ < 0) throw std::logic_error("FrameSink::submit without acquire");
    index = next_index_++;
    jobs_[static_cast<size_t>((job_head_ + job_count_) % kDepth)] = {acquired_, index};
    ++job_count_;
    acquired_ = -1;
  }
  changed_.notify_all();
  return index;
}

void FrameSink::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return (job_count_ == 0 && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void FrameSink::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return job_count_ > 0 || stop_; });
    if (stop_ || error_) break;  // stopping, or failed: drop the rest
    const Job job = jobs_[static_cast<size_t>(job_head_)];
    job_head_ = (job_head_ + 1) % kDepth;
    --job_count_;
    busy_ = true;
    lock.unlock();
    std::exception_ptr failure;
    const double cpu0 = thread_cpu_seconds();
    try {
      write_frame(job);
    } catch (...) {
      failure = std::current_exception();
    }
    const double cpu = thread_cpu_seconds() - cpu0;
    lock.lock();
    worker_cpu_s_ += cpu;
    busy_ = false;
    free_[static_cast<size_t>(free_count_++)] = job.buffer;
    if (failure) {
      error_ = failure;
    } else {
      written_ = job.index + 1;
    }
    changed_.notify_all();
  }
}

void FrameSink::write_frame(const Job& job) {
  const std::vector<std::uint8_t>& rgba = buffers_[static_cast<size_t>(job.buffer)];
  char path[PATH_MAX];
  frame_path(dir_, job.index, path);
  try {
    render::encode_png(rgba.data(), width_, height_, png_);
  } catch (const std::runtime_error& e) {
    throw IoError(std::string("cannot write '") + path + "': " + e.what());
  }
  write_file_atomically(path, png_.data(), png_.size());
  if (video_ != nullptr) video_->write_frame(rgba.data());
}

}  // namespace mm::offscreen
