// Where rendered frames go: DIR/frame_000000.png, frame_000001.png, ...,
// each encoded and written (atomically) on a worker thread while the next
// frame renders, and optionally piped to a video encoder too.
//
// A fixed pool of frame buffers bounds the queue: acquire() blocks while
// all of them wait for the worker, so memory stays at kDepth frames and
// nothing is allocated per frame.
#pragma once

#include <array>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mm::offscreen {

class VideoPipe;

class FrameSink {
 public:
  static constexpr int kDepth = 3;  // one rendering, up to two queued

  // dir must exist. video may be null; it must outlive the sink. The first
  // frame submitted gets first_index (render --resume starts past 0).
  FrameSink(std::string dir, int width, int height, VideoPipe* video, long first_index = 0);
  // Stops the worker. The frames written stay: each is a complete PNG under
  // its final name, and render --resume can continue from them.
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // A free buffer for the next frame: width * height * 4 bytes of RGBA,
  // rows bottom to top. Rethrows the worker's error (an IoError naming the
  // file) if it has failed.
  std::vector<std::uint8_t>& acquire();
  // Queues the acquired buffer as the next frame; returns its index.
  long submit();
  // Waits until every queued frame is written; rethrows the worker's error.
  void finish();
  // After a failure: waits for the frame being written (if any), drops the
  // queued ones and stops the worker. Then frames first_index ..
  // frames_written() - 1 are on disk, and nothing else.
  void abandon();
  long frames_written() const { return written_; }

  static std::string frame_name(long index);  // "frame_000042.png"
  // CPU time the worker spent encoding and writing [s]; read after finish().
  double worker_cpu_seconds() const { return worker_cpu_s_; }

 private:
  struct Job {
    int buffer = 0;
    long index = 0;
  };
  void work();
  void write_frame(const Job& job);

  std::string dir_;
  int width_, height_;
  VideoPipe* video_;
  std::array<std::vector<std::uint8_t>, kDepth> buffers_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::array<int, kDepth> free_{};  // stack of free buffers
  int free_count_ = 0;
  std::array<Job, kDepth> jobs_{};  // ring of queued frames
  int job_head_ = 0, job_count_ = 0;
  bool busy_ = false;  // the worker holds a job
  bool stop_ = false;
  std::exception_ptr error_;
  int acquired_ = -1;
  long next_index_ = 0;
  long written_ = 0;  // frames first_index .. written_-1 are on disk
  double worker_cpu_s_ = 0;

  std::vector<std::uint8_t> png_;  // the worker's encoding buffer
  std::thread worker_;
};

}  // namespace mm::offscreen
