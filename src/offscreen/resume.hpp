// render --resume: what a previous render of the same arguments left in the
// frames directory, and where to continue. The previous frames.json must
// exist and name the same fps, size, duration, --panel, --panel-sections
// and scenario (the parameters in force, --set included); the frames kept
// are the longest
// run frame_000000.png, frame_000001.png, ... of files that decode as
// complete PNGs of the right size. Everything from the first missing or
// damaged frame on is rendered again.
#pragma once

#include <string>

#include "render/frames_manifest.hpp"

namespace mm::offscreen {

// The number of leading frames that can be kept (0 .. expected frame count).
// Throws InputError ("--resume") when there is no frames.json in dir, or it
// does not match `expected` (the manifest this run would write); the message
// names the file and the argument that differs.
long resumable_frames(const std::string& dir, const render::FramesManifest& expected, long frame_count);

// A short digest (16 hex digits, FNV-1a 64) of text, for RenderKey.
std::string text_digest(const std::string& text);

}  // namespace mm::offscreen
