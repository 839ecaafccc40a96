// What a failed render leaves: the frames it finished, each a complete PNG
// under its final name, and frames.json listing them with "complete": false,
// so that `render --resume` can continue. Nothing is half-written: every
// file goes through write_file_atomically.
#pragma once

#include <string>

#include "render/frames_manifest.hpp"

namespace mm::offscreen {

class FrameSink;

// Writes m as DIR/frames.json atomically; throws IoError naming the file.
void save_manifest(const std::string& path, const render::FramesManifest& m);

// Scope guard of the frame loop. When the loop ends by an exception (a
// frame that cannot be written, or any other), it stops the sink, rewrites
// frames.json with the frames on disk (a best effort: on a full disk the
// earlier frames.json stays, which is valid too) and tells on stderr how to
// continue. dismiss() once the render has succeeded.
class FinishedFramesGuard {
 public:
  // resumable: the same command may add --resume (not with --video, which
  // refuses it), so the note on failure says so.
  FinishedFramesGuard(std::string dir, render::FramesManifest& manifest, FrameSink& sink, bool resumable = true);
  ~FinishedFramesGuard();
  FinishedFramesGuard(const FinishedFramesGuard&) = delete;
  FinishedFramesGuard& operator=(const FinishedFramesGuard&) = delete;
  void dismiss() { armed_ = false; }

 private:
  std::string dir_;
  render::FramesManifest& manifest_;
  FrameSink& sink_;
  bool resumable_;
  bool armed_ = true;
};

}  // namespace mm::offscreen
