// Where rendered frames go: DIR/frame_000000.png, frame_000001.png, ...,
// encoded by a small pool of encoder threads while the next frames render,
// and written (atomically) strictly in order, optionally piped to a video
// encoder too.
//
// Encoding runs in parallel, writing does not: a frame is written only
// after every frame before it, so the frames on disk are always a complete
// prefix first_index .. frames_written() - 1, whatever fails or stops the
// run (frames.json and render --resume rely on it). An encoder that
// finishes early holds its PNG until its turn.
//
// A fixed pool of frame buffers bounds the queue: acquire() blocks while
// all of them are queued or being encoded, so memory stays at depth()
// frames and nothing is allocated per frame once each encoder's PNG buffer
// has grown to a frame's size.
#pragma once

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
  // dir must exist; "" writes no PNG files (the video only). video may be
  // null; it must outlive the sink. The first
  // frame submitted gets first_index (render --resume starts past 0).
  // encoders: the number of encoder threads; 0 means one per core.
  FrameSink(std::string dir, int width, int height, VideoPipe* video, long first_index = 0, int encoders = 0);
  // Stops the encoders. The frames written stay: each is a complete PNG
  // under its final name, and render --resume can continue from them.
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // A free buffer for the next frame: width * height * 4 bytes of RGBA,
  // rows bottom to top. Rethrows an encoder's error (an IoError naming the
  // file) if one has failed.
  std::vector<std::uint8_t>& acquire();
  // Queues the acquired buffer as the next frame; returns its index.
  long submit();
  // Waits until every queued frame is written; rethrows an encoder's error.
  void finish();
  // After a failure: waits for the frame being written (if any), drops the
  // queued and encoded ones and stops the encoders. Then frames first_index
  // .. frames_written() - 1 are on disk, and nothing else.
  void abandon();
  long frames_written() const;

  int encoders() const { return static_cast<int>(threads_.size()); }
  int depth() const { return static_cast<int>(buffers_.size()); }

  static std::string frame_name(long index);  // "frame_000042.png"
  // CPU time the encoders spent encoding and writing, summed over them [s];
  // read after finish().
  double worker_cpu_seconds() const;

 private:
  struct Job {
    int buffer = 0;
    long index = 0;
  };
  void work(int encoder);
  void encode_frame(const Job& job, std::vector<std::uint8_t>& png) const;
  void write_frame(const Job& job, const std::vector<std::uint8_t>& png) const;

  std::string dir_;
  int width_, height_;
  VideoPipe* video_;
  std::vector<std::vector<std::uint8_t>> buffers_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<int> free_;  // stack of free buffers
  std::vector<Job> jobs_;  // ring of queued frames, in index order
  int job_head_ = 0, job_count_ = 0;
  int busy_ = 0;  // encoders holding a job
  bool stop_ = false;
  std::exception_ptr error_;
  int acquired_ = -1;
  long next_index_ = 0;
  long written_ = 0;  // frames first_index .. written_-1 are on disk
  double worker_cpu_s_ = 0;

  std::vector<std::vector<std::uint8_t>> pngs_;  // each encoder's PNG buffer
  std::vector<std::thread> threads_;
};

}  // namespace mm::offscreen
