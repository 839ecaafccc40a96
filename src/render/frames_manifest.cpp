#include "render/frames_manifest.hpp"
#include "core/util/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <cstdio>

namespace mm::render {

std::string frame_file_name(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", index);
  return name;
}

namespace {

void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char text[32];
  out.append(text, write_number(text, v, NumberStyle::Shortest));
}

void string(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(c));
          out += esc;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace

std::string manifest_json(const FramesManifest& m) {
  std::string out;
  out.reserve(200 + 80 * m.frames.size());
  out += "{\n  \"fps\": ";
  number(out, m.fps);
  out += ",\n  \"size\": [" + std::to_string(m.width) + ", " + std::to_string(m.height) + "]";
  out += ",\n  \"count\": " + std::to_string(m.frames.size());
  out += ",\n  \"dt\": ";
  number(out, m.dt);
  out += ",\n  \"scenario\": {\"name\": ";
  string(out, m.scenario_name);
  out += ", \"source\": ";
  string(out, m.scenario_source);
  out += "},\n  \"camera\": {\"center\": [";
  number(out, m.camera.center.x());
  out += ", ";
  number(out, m.camera.center.y());
  out += "], \"pixels_per_meter\": ";
  number(out, m.camera.pixels_per_meter);
  out += "},\n  \"complete\": ";
  out += m.complete ? "true" : "false";
  if (m.render) {
    out += ",\n  \"render\": {\"duration\": ";
    number(out, m.render->duration);
    out += ", \"panel\": ";
    out += m.render->panel ? "true" : "false";
    out += ", \"panel_sections\": ";
    string(out, m.render->panel_sections);
    out += ", \"scenario_key\": ";
    string(out, m.render->scenario_key);
    out += "}";
  }
  out += ",\n  \"frames\": [";
  for (size_t i = 0; i < m.frames.size(); ++i) {
    const FrameRecord& f = m.frames[i];
    out += i == 0 ? "\n    " : ",\n    ";
    out += "{\"index\": " + std::to_string(f.index) + ", \"t\": ";
    number(out, f.t);
    out += ", \"step\": " + std::to_string(f.step) + ", \"mode\": \"";
    out += mode_char(f.mode);
    out += "\", \"file\": \"" + frame_file_name(f.index) + "\"}";
  }
  out += "\n  ]\n}\n";
  return out;
}

}  // namespace mm::render
