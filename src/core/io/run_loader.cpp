#include "core/io/run_loader.hpp"

#include "core/io/coop_loader.hpp"
#include "core/io/scenario_document.hpp"
#include "core/io/toml_overrides.hpp"
#include "core/io/toml_reader.hpp"

namespace mm {

RunSpec load_run_text(std::string_view text, const std::string& source, const std::vector<Override>& overrides,
                      LoadFor load_for) {
  toml::table doc = scenario_io::parse_document(text, source);
  scenario_io::apply_overrides(doc, overrides);
  if (doc.contains("robots")) return coop_io::load_coop_document(doc, source, overrides, load_for);
  return single_robot_run(scenario_io::load_scenario_document(doc, source, overrides, load_for));
}

RunSpec load_run_arg(const std::string& arg, const std::vector<Override>& overrides, LoadFor load_for) {
  const std::string path = resolve_scenario_path(arg);
  if (path.empty()) return load_run_text(default_scenario_text(), "<built-in paper_3r>", overrides, load_for);
  return load_run_text(scenario_io::read_text_file(path), path, overrides, load_for);
}

}  // namespace mm
