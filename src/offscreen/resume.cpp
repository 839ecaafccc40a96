#include "offscreen/resume.hpp"

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "core/util/input_error.hpp"

namespace mm::offscreen {

namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& why) {
  throw InputError("--resume", "option '--resume': cannot continue the render in '" + file + "': " + why);
}

// The text after "\"key\": " up to the next ',' or '}' (frames.json is
// written by manifest_json, one known layout; see frames_manifest.cpp).
std::optional<std::string> raw_value(const std::string& json, const std::string& key) {
  const std::string needle = "\"" + key + "\": ";
  const std::size_t at = json.find(needle);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t from = at + needle.size();
  std::size_t to = from;
  if (json[from] == '"') {  // a string without escapes (a hex digest)
    to = json.find('"', from + 1);
    if (to == std::string::npos) return std::nullopt;
    return json.substr(from + 1, to - from - 1);
  }
  if (json[from] == '[')
    to = json.find(']', from) + 1;
  else
    to = json.find_first_of(",}\n", from);
  if (to == std::string::npos || to <= from) return std::nullopt;
  return json.substr(from, to - from);
}

std::string shortest(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// A full decode: a truncated or corrupt file fails its CRC or zlib checks.
bool complete_png_of_size(const std::string& path, int width, int height, std::vector<png_byte>& buffer) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  if (static_cast<int>(image.width) != width || static_cast<int>(image.height) != height) {
    png_image_free(&image);
    return false;
  }
  image.format = PNG_FORMAT_RGBA;
  buffer.resize(PNG_IMAGE_SIZE(image));
  return png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr) != 0;
}

}  // namespace

std::string text_digest(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

long resumable_frames(const std::string& dir, const render::FramesManifest& expected, long frame_count) {
  const std::string file = dir + "/frames.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) refuse(file, "there is no frames.json from an earlier render there");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  const render::RenderKey& key = *expected.render;

  // Each argument as it was and as it is now, in the words of the options.
  struct Check {
    const char* json_key;
    std::string now;
    const char* option;
    const char* absent = nullptr;  // the value a file without this key had
  };
  const Check checks[] = {
      {"fps", shortest(expected.fps), "--fps"},
      {"size", "[" + std::to_string(expected.width) + ", " + std::to_string(expected.height) + "]", "--size"},
      {"duration", shortest(key.duration), "--duration"},
      {"panel", key.panel ? "true" : "false", "--panel"},
      {"panel_sections", key.panel_sections, "--panel-sections", ""},  // older files: none chosen
      {"scenario_key", key.scenario_key, "SCENARIO and --set"},
  };
  for (const Check& c : checks) {
    std::optional<std::string> was = raw_value(json, c.json_key);
    if (!was && c.absent) was = c.absent;
    if (!was) {
      refuse(file, std::string("it has no \"") + c.json_key + "\" (not written by a render of this version)");
    }
    // Numbers are compared by value: the file has the shortest round trip.
    const bool number = c.json_key == std::string("fps") || c.json_key == std::string("duration");
    const bool same =
        number ? std::strtod(was->c_str(), nullptr) == std::strtod(c.now.c_str(), nullptr) : *was == c.now;
    if (!same) {
      refuse(file, std::string("it was rendered with different ") + c.option + " (" + c.json_key + " " + *was +
                       " there, " + c.now + " now); give the same arguments, or render into a new directory");
    }
  }

  std::vector<png_byte> buffer;
  long k = 0;
  while (k < frame_count &&
         complete_png_of_size(dir + "/" + render::frame_file_name(k), expected.width, expected.height, buffer)) {
    ++k;
  }
  return k;
}

}  // namespace mm::offscreen
