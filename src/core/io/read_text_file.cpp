// scenario_io::read_text_file (toml_reader.hpp), apart from the readers:
// <fstream> would bring std::quoted into their overload sets.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/util/input_error.hpp"
#include "core/io/toml_reader.hpp"

namespace mm::scenario_io {

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError("", "scenario file '" + path + "' is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", "scenario file '" + path + "': cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mm::scenario_io
