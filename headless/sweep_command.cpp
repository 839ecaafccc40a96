// mmsim-headless sweep [SCENARIO] --samples N [--seed S] [--vary KEY=LO:HI]...
//   [--threads K] [--shard I/M] [--duration S] [--margin M] [--target-radius R]
//   --out results.csv [--resume] [--no-early-stop] [--set KEY=VALUE]...
//
// Runs N samples (random initial conditions and --vary values, sample i a
// function of (seed, i) alone) on K threads, without the Box2D world or a
// trace, and writes one CSV row per sample in index order. A sample stops
// once it has settled (study/settle_detector.hpp) unless --no-early-stop.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "cli/cli_args.hpp"
#include "commands.hpp"
#include "core/util/input_error.hpp"
#include "core/study/paired_compare.hpp"
#include "core/study/sweep_csv.hpp"
#include "core/study/sweep_runner.hpp"
#include "core/study/sweep_summary.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/progress.hpp"
#include "offscreen/plot_image.hpp"
#include "render_options.hpp"
#include "sweep_args.hpp"
#include "sweep_results_file.hpp"

namespace mm::headless {

namespace {

struct Shard {
  long index = 0, count = 1;
};

Shard parse_shard(const Args& a) {
  Shard s;
  if (!a.values.count("shard")) return s;
  const std::string& text = a.values.at("shard");
  const size_t slash = text.find('/');
  const auto whole = [](const std::string& t, long& out) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stol(t);
    return true;
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) || !whole(text.substr(slash + 1), s.count) ||
      s.count < 1 || s.index >= s.count) {
    throw InputError("--shard", "option '--shard " + text +
                                    "': expected I/M with 0 <= I < M, e.g. 0/4 (shards are "
                                    "numbered from 0, like a Slurm array 0-3)");
  }
  return s;
}

// Ctrl-C (SIGINT) or SIGTERM during the run: set here, seen by the runner's
// hooks on the main thread, which stop the sweep with what it has written.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void note_stop(int signal) { g_stop_signal = signal; }

struct Interrupted {};

// The handlers for the run only; a second signal ends the process at once
// (SA_RESETHAND), as it would without them.
struct StopOnSignal {
  struct sigaction old_int {
  }, old_term{};
  StopOnSignal() {
    struct sigaction sa {};
    sa.sa_handler = note_stop;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
};

// Each --compare value paired with the first.
std::vector<study::PairedComparison> comparisons(const study::CompareSpec& compare,
                                                 const std::vector<study::RowDigest>& rows) {
  const auto side = [&](const std::string& value) {
    std::vector<study::RowDigest> out;
    for (const study::RowDigest& r : rows) {
      if (r.compare_value == value) out.push_back(r);
    }
    return out;
  };
  const std::vector<study::RowDigest> first = side(compare.values.front());
  std::vector<study::PairedComparison> out;
  for (std::size_t j = 1; j < compare.values.size(); ++j) {
    study::PairedComparison c = study::compare_paired(first, side(compare.values[j]));
    c.a.label = compare.key + " = " + compare.values.front();
    c.b.label = compare.key + " = " + compare.values[j];
    out.push_back(std::move(c));
  }
  return out;
}

// --plot FILE.png: the chart of each pair; with more than two values, pair
// j goes to FILE-j.png.
std::vector<std::string> plot_paths(const std::string& path, std::size_t values) {
  if (values <= 2) return {path};
  const std::filesystem::path p(path);
  std::vector<std::string> out;
  for (std::size_t j = 1; j < values; ++j) {
    std::filesystem::path one = p;
    one.replace_filename(p.stem().string() + "-" + std::to_string(j) + p.extension().string());
    out.push_back(one.string());
  }
  return out;
}

}  // namespace

int sweep_command(const std::vector<std::string>& argv) {
  std::vector<std::string> options = {"samples", "threads", "shard", "out", "compare", "plot"};
  options.insert(options.end(), sample_options().begin(), sample_options().end());
  const Args a = parse_args(argv, options, {"resume", "no-early-stop"});
  if (!a.values.count("samples")) throw InputError("--samples", "sweep needs --samples N");
  if (!a.values.count("out")) throw InputError("--out", "sweep needs --out FILE.csv");
  const long samples = a.get_count("samples", 1);
  const unsigned hw = std::thread::hardware_concurrency();
  // --threads 0: every core, as the default and as Python's threads=0.
  const long cores = hw > 0 ? hw : 1;
  long threads = cores;
  if (a.has("threads") && a.get("threads", "") != "0") {
    const std::string text = a.get("threads", "");
    const auto refuse = [&] {
      throw InputError("--threads", "option '--threads " + text + "': expected 0 (every core) or 1 to 1024 threads");
    };
    try {
      threads = a.get_count("threads", cores);
    } catch (const InputError&) {
      refuse();
    }
    if (threads > 1024) refuse();
  }
  const Shard shard = parse_shard(a);

  study::SweepSpec spec = sweep_spec_from(a, samples);
  spec.early_stop = !a.has("no-early-stop");
  if (a.has("compare")) spec.compare = study::parse_compare(a.get("compare", ""));
  const std::string plot = read_plot_path(a);
  if (!plot.empty() && !spec.compare) {
    throw InputError("--plot", "option '--plot " + plot +
                                   "': draws the comparison of a --compare sweep; a plain sweep has none "
                                   "(sweep-compare A.csv B.csv --plot pairs two)");
  }
  const RunSpec base = study::load_sweep_base(spec);
  show_warnings(base.warnings, a.has("strict"), "mmsim-headless");
  study::check_step_count(spec, base);
  const study::IndexRange range = study::shard_range(study::row_count(spec), shard.index, shard.count);

  std::vector<std::string> vary_keys;
  for (const study::VaryRange& v : spec.varies) vary_keys.push_back(v.key);
  const std::string compare_key = spec.compare ? spec.compare->key : std::string();
  const study::CsvLayout layout = study::csv_layout(vary_keys, base, compare_key);
  const std::string columns = study::csv_header(layout);
  const std::string header = study::sweep_identity(spec, base) + "\n" +
                             study::shard_line(shard.index, shard.count, range.first, range.last) + "\n" + columns +
                             "\n";
  const std::vector<std::string> column_names = study::split_csv(columns);

  // The charts' files, opened first: an unwritable one fails before the run.
  std::vector<std::unique_ptr<AtomicFile>> plots;
  if (!plot.empty()) {
    for (const std::string& p : plot_paths(plot, spec.compare->values.size())) {
      plots.push_back(std::make_unique<AtomicFile>(p));
    }
  }
  SweepResultsFile out(a.get("out", ""), header, range.first, a.has("resume"));
  std::vector<study::RowDigest> digests;
  for (const std::string& row : out.kept_rows()) {
    try {
      digests.push_back(study::digest_row(column_names, study::split_csv(row), compare_key));
    } catch (const std::invalid_argument& e) {
      throw InputError("--resume", "cannot resume from '" + a.get("out", "") + ".partial': row " +
                                       std::to_string(range.first + static_cast<long>(digests.size())) + ": " +
                                       e.what() + "; remove the file to start again");
    }
  }
  if (!out.kept_rows().empty()) {
    std::cerr << "sweep: resuming " << a.get("out", "") << ".partial at row " << out.next_index() << " ("
              << out.kept_rows().size() << " rows kept)\n";
  }

  const long total = range.last - range.first;
  long done = static_cast<long>(out.kept_rows().size());
  Progress progress = Progress::for_stderr("sweep", total);
  study::RunnerHooks hooks;
  hooks.on_result = [&](const study::SampleResult& r) {
    const std::string row = study::csv_row(r, layout);
    out.append(row);
    digests.push_back(study::digest_row(column_names, study::split_csv(row), compare_key));
    progress.update(++done);
    if (g_stop_signal != 0) throw Interrupted{};
  };
  hooks.on_tick = [&] {
    progress.update(done);
    if (g_stop_signal != 0) throw Interrupted{};
  };
  try {
    const StopOnSignal stop_on_signal;
    study::run_range(spec, base, {out.next_index(), range.last}, static_cast<int>(threads), hooks);
  } catch (const Interrupted&) {
    // The rows written stay in OUT.partial, each complete (one write per
    // row): --resume continues after the last.
    progress.finish(done);
    const long next = range.first + done;
    std::cerr << "sweep: stopped by " << (g_stop_signal == SIGTERM ? "SIGTERM" : "Ctrl-C") << ": " << done << " of "
              << total << " rows are in " << a.get("out", "") << ".partial (indices " << range.first << " to "
              << next - 1 << "); the same command with --resume continues from row " << next << "\n";
    return 128 + static_cast<int>(g_stop_signal);
  }
  out.commit();
  progress.finish(done);

  if (spec.compare) {
    // Each value against the first, on the rows of this file (one shard:
    // the samples it holds; sweep-merge's output: all of them).
    const std::vector<study::PairedComparison> pairs = comparisons(*spec.compare, digests);
    for (std::size_t j = 0; j < pairs.size(); ++j) {
      std::cerr << study::paired_text(pairs[j]);
      if (j < plots.size()) offscreen::write_png(*plots[j], offscreen::compare_plot_png(pairs[j]));
    }
  } else {
    std::cerr << study::sweep_summary_text(digests);
  }
  std::cerr << "wrote " << a.get("out", "") << " (" << total << " rows, indices " << range.first << " to "
            << range.last - 1 << ")\n";
  return 0;
}

}  // namespace mm::headless
