#include "offscreen/finished_frames.hpp"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <iostream>

#include "core/util/atomic_file.hpp"
#include "offscreen/frame_sink.hpp"

namespace mm::offscreen {

void save_manifest(const std::string& path, const render::FramesManifest& m) {
  const std::string json = render::manifest_json(m);
  write_file_atomically(path.c_str(), reinterpret_cast<const std::uint8_t*>(json.data()), json.size());
}

FinishedFramesGuard::FinishedFramesGuard(std::string dir, render::FramesManifest& manifest, FrameSink& sink,
                                         bool resumable)
    : dir_(std::move(dir)), manifest_(manifest), sink_(sink), resumable_(resumable) {}

FinishedFramesGuard::~FinishedFramesGuard() {
  if (!armed_) return;
  // An early return (an internal error) also lands here: the frames on disk
  // are just as complete then.
  sink_.abandon();
  const long on_disk = sink_.frames_written();
  manifest_.complete = false;
  manifest_.frames.resize(
      static_cast<size_t>(std::clamp<long>(on_disk, 0, static_cast<long>(manifest_.frames.size()))));
  try {
    save_manifest(dir_ + "/frames.json", manifest_);
  } catch (const std::exception&) {
    // The disk is full or the directory gone: the frames.json written at
    // the start (or by the run that is being resumed) stays as it was.
  }
  if (on_disk > 0 && resumable_) {
    std::cerr << "mmsim-headless: note: frames 0 .. " << on_disk - 1 << " are complete in '" << dir_
              << "'; the same command with --resume continues from frame " << on_disk << "\n";
  } else if (on_disk > 0) {
    // --video refuses --resume: the frames are there to encode by hand.
    std::cerr << "mmsim-headless: note: frames 0 .. " << on_disk - 1 << " are complete in '" << dir_
              << "'; no video was written (a video cannot be resumed: run the command again)\n";
  }
}

}  // namespace mm::offscreen
