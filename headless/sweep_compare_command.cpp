// mmsim-headless sweep-compare A.csv B.csv
//
// Pairs the rows of two sweeps' results files by sample and prints the
// comparison of study/paired_compare.hpp. The files must draw the same
// samples: the same seed, sample count, margin and target radius.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/study/paired_compare.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/input_error.hpp"
#include "offscreen/plot_image.hpp"
#include "results_file_reader.hpp"

namespace mm::headless {

namespace {

// "seed=1" in the identity line: the value after "NAME=", up to a space.
std::string identity_value(const std::string& identity, const std::string& name) {
  const std::size_t at = identity.find(" " + name + "=");
  if (at == std::string::npos) return "";
  const std::size_t from = at + name.size() + 2;
  return identity.substr(from, identity.find(' ', from) - from);
}

std::vector<study::RowDigest> digests_of(const ResultsFile& f) {
  const std::vector<std::string> names = study::split_csv(f.columns);
  const std::string compare = study::compare_column(names);
  if (!compare.empty()) {
    throw InputError("", "sweep-compare: '" + f.path + "': is a --compare sweep of " + compare +
                             ", whose values are already paired by sample (its summary says so); give the results "
                             "of two plain sweeps");
  }
  std::vector<study::RowDigest> out;
  for (const auto& [index, line] : f.rows) {
    try {
      out.push_back(study::digest_row(names, study::split_csv(line)));
    } catch (const std::invalid_argument& e) {
      throw InputError("", "sweep-compare: '" + f.path + "': row " + std::to_string(index) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

int sweep_compare_command(const std::vector<std::string>& argv) {
  std::vector<std::string> files;
  std::string plot;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == "--plot") {
      if (i + 1 >= argv.size() || argv[i + 1].empty()) {
        throw InputError("--plot", "option '--plot' needs a file name, e.g. --plot compare.png");
      }
      plot = argv[++i];
    } else {
      files.push_back(argv[i]);
    }
  }
  if (files.size() != 2) throw InputError("", "usage: mmsim-headless sweep-compare A.csv B.csv [--plot FILE.png]");
  std::unique_ptr<AtomicFile> plot_file;
  if (!plot.empty()) plot_file = std::make_unique<AtomicFile>(plot);
  const ResultsFile a = read_results_file(files[0], "sweep-compare");
  const ResultsFile b = read_results_file(files[1], "sweep-compare");
  // Sample i is the same start in both only if both drew it the same way.
  for (const char* name : {"samples", "seed", "margin", "target_radius"}) {
    const std::string va = identity_value(a.identity, name), vb = identity_value(b.identity, name);
    if (va != vb) {
      throw InputError("", "sweep-compare: '" + a.path + "' has " + name + "=" + va + " and '" + b.path + "' has " +
                               name + "=" + vb + ": their samples are not the same starts, so they cannot be paired; " +
                               "run both sweeps with the same --samples, --seed, --margin and --target-radius");
    }
  }
  study::PairedComparison c = study::compare_paired(digests_of(a), digests_of(b));
  c.a.label = a.path;
  c.b.label = b.path;
  std::cout << study::paired_text(c);
  std::cout.flush();
  if (!std::cout) throw IoError("writing the comparison to standard output failed");
  if (plot_file) offscreen::write_png(*plot_file, offscreen::compare_plot_png(c));
  return 0;
}

}  // namespace mm::headless
