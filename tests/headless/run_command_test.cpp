// End-to-end tests of `mmsim-headless run`: the binary is started as a child
// process, and its exit code, stdout, stderr and trace files are checked.
#include <unistd.h>
#include <sys/wait.h>
#include <spawn.h>
#include <fcntl.h>

#include <gtest/gtest.h>

#include "support/run_binary.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kBin = MMSIM_HEADLESS_BIN;
const std::string kScenarioDir = std::string(MMSIM_SOURCE_DIR) + "/assets/scenarios";
const std::string kPaperPath = kScenarioDir + "/paper_3r.toml";
const std::string kPrismaticPath = kScenarioDir + "/prismatic_4.toml";

const std::string kTraceHeader =
    "t,mode,from,to,x,y,theta,q1,q2,q3,ee_x,ee_y,ref_x,ref_y,u_v,u_w,u_q1,u_q2,u_q3,jpinv,d_feas,"
    "align,s";

// ---- Files ----

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

// ---- Running the binary ----

using mm::test::RunResult;

std::string command_line(const std::vector<std::string>& args) {
  std::string text = "mmsim-headless";
  for (const std::string& a : args) text += " " + a;
  return text;
}

// For failure messages: what was run and everything it said.
std::string describe(const std::vector<std::string>& args, const RunResult& r) {
  return command_line(args) + "\nexit code " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" +
         r.err;
}

// Runs mmsim-headless with args and collects its exit code, stdout and stderr.
RunResult run(const std::vector<std::string>& args) {
  RunResult result = mm::test::run_binary(kBin, args);
  if (result.exit_code == -1) ADD_FAILURE() << "could not run " << command_line(args);
  return result;
}

// ---- A tiny CSV reader: no quoting, columns looked up by name ----

class Csv {
 public:
  explicit Csv(const std::string& path) {
    std::istringstream in(read_file(path));
    std::string line;
    if (!std::getline(in, header_line_)) throw std::runtime_error("'" + path + "' is empty");
    header_ = split(header_line_);
    while (std::getline(in, line)) {
      rows_.push_back(split(line));
      if (rows_.back().size() != header_.size()) {
        ADD_FAILURE() << path << " row " << rows_.size() << " has " << rows_.back().size() << " fields, the header "
                      << header_.size() << ": " << line;
      }
    }
  }

  const std::string& header_line() const { return header_line_; }
  std::size_t rows() const { return rows_.size(); }

  const std::string& text(std::size_t row, const std::string& column) const { return rows_.at(row).at(index(column)); }

  double number(std::size_t row, const std::string& column) const {
    const std::string& field = text(row, column);
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0') {
      throw std::runtime_error("row " + std::to_string(row) + ", column " + column + ": '" + field +
                               "' is not a number");
    }
    return v;
  }

  // The first row whose column has the given value.
  std::optional<std::size_t> find_first(const std::string& column, const std::string& value) const {
    for (std::size_t r = 0; r < rows(); ++r) {
      if (text(r, column) == value) return r;
    }
    return std::nullopt;
  }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) return fields;
      start = comma + 1;
    }
  }

  std::size_t index(const std::string& column) const {
    const auto it = std::find(header_.begin(), header_.end(), column);
    if (it == header_.end()) throw std::runtime_error("no column '" + column + "'");
    return static_cast<std::size_t>(it - header_.begin());
  }

  std::string header_line_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// ---- Reading the one-line JSON summary ----

// "KEY": followed by a value matching value_pattern.
std::regex key_pattern(const std::string& key, const std::string& value_pattern) {
  std::string pattern(1, '"');  // appended: GCC 12 warns falsely about "\"" + key
  return std::regex(pattern.append(key).append(R"("\s*:\s*)").append(value_pattern));
}

// The value text of a key: a number, true/false/null, or a flat {...} object.
std::optional<std::string> json_field(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, key_pattern(key, R"((\{[^{}]*\}|[^,{}]+))"))) return std::nullopt;
  std::string value = m[1].str();
  while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) value.pop_back();
  return value;
}

bool is_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(v);
}

// ---- The fixture: one temporary directory per test ----

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = "/tmp/mmsim-run-command-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr) << "mkdtemp: " << std::strerror(errno);
    dir_ = pattern;
  }

  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The names in the temporary directory.
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  // Runs `args --trace NAME` and reads the trace.
  Csv trace(std::vector<std::string> args, const std::string& name) const {
    args.push_back("--trace");
    args.push_back(path(name));
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << describe(args, r);
    return Csv(path(name));
  }

  fs::path dir_;
};

// ---- 1. Summaries ----

TEST_F(RunCommandTest, DefaultRunPrintsTextSummary) {
  const std::vector<std::string> args = {"run"};
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_NE(r.out.find("Paper example, section V"), std::string::npos) << describe(args, r);
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"((^|\n)converged\s+yes)"))) << describe(args, r);
}

TEST_F(RunCommandTest, JsonSummaryIsOneObjectWithEveryKey) {
  const std::vector<std::string> args = {"run", "--summary", "json"};
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);

  // One line holding one object: the braces close only at the very end.
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.out.back(), '\n') << r.out;
  const std::string json = r.out.substr(0, r.out.find_last_not_of(" \n") + 1);
  ASSERT_FALSE(json.empty());
  EXPECT_EQ(json.front(), '{') << json;
  EXPECT_EQ(json.back(), '}') << json;
  int depth = 0;
  for (std::size_t i = 0; i < json.size(); ++i) {
    depth += json[i] == '{' ? 1 : json[i] == '}' ? -1 : 0;
    if (i + 1 < json.size()) {
      EXPECT_GT(depth, 0) << "the object closes at character " << i << ": " << json;
    }
  }
  EXPECT_EQ(depth, 0) << json;

  EXPECT_EQ(json_field(json, "converged"), "true") << json;
  EXPECT_EQ(json_field(json, "steps"), "20000") << json;  // 20 s at dt = 1 ms
  for (const char* key : {"t_converged", "final_error", "max_jpinv_e", "min_d_feas", "max_ee_drift_mp", "wall_s"}) {
    const std::optional<std::string> value = json_field(json, key);
    ASSERT_TRUE(value.has_value()) << "no key '" << key << "' in " << json;
    EXPECT_TRUE(is_number(*value)) << key << " = " << *value;
  }
  const std::optional<std::string> intervals = json_field(json, "intervals");
  ASSERT_TRUE(intervals.has_value()) << "no key 'intervals' in " << json;
  ASSERT_EQ(intervals->front(), '{') << *intervals;
  for (const char* mode : {"e", "m", "p", "t"}) {
    EXPECT_TRUE(std::regex_search(*intervals, key_pattern(mode, R"(\d+)")))
        << "intervals has no count for '" << mode << "': " << *intervals;
  }
}

// The guarantee fields: ok, guarantees_kept and an empty violations list
// on the paper's run; converged alone is not success.
TEST_F(RunCommandTest, JsonSummarySaysEveryGuaranteeWasKept) {
  const std::vector<std::string> args = {"run", "--summary", "json"};
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_EQ(json_field(r.out, "ok"), "true") << r.out;
  EXPECT_EQ(json_field(r.out, "guarantees_kept"), "true") << r.out;
  EXPECT_NE(r.out.find("\"violations\": []"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << describe(args, r);
}

// A warning (an unreachable delta^p) is printed once on stderr, naming the
// key and the rule, and the run goes on; --strict refuses it with exit 2.
TEST_F(RunCommandTest, WarningsArePrintedOnceAndStrictRefusesThem) {
  const std::vector<std::string> args = {"run", "--set", "controller.delta_p=5", "--summary", "json"};
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_NE(r.err.find("mmsim-headless: warning: --set controller.delta_p=5: key 'controller.delta_p': "
                       "delta^p < ||f(q*)|| (p exit reachable)"),
            std::string::npos)
      << describe(args, r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(args, r);
  std::vector<std::string> strict = args;
  strict.push_back("--strict");
  const RunResult s = run(strict);
  EXPECT_EQ(s.exit_code, 2) << describe(strict, s);
  EXPECT_NE(s.err.find("refused under --strict"), std::string::npos) << describe(strict, s);
  EXPECT_TRUE(s.out.empty()) << describe(strict, s);
}

// Absurd transitions are refused with the rule, naming the key the user set.
TEST_F(RunCommandTest, AbsurdTransitionsAreRefusedNamingTheKey) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"run", "--set", "controller.dtau_t=1000"},
                                               std::vector<std::string>{"run", "--set", "sim.dt=0.2"},
                                               std::vector<std::string>{"run", "--set", "controller.eps_m=0.2"}}) {
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << describe(args, r);
    const std::string key = args[2].substr(0, args[2].find('='));
    EXPECT_NE(r.err.find("key '" + key + "'"), std::string::npos) << describe(args, r);
  }
}

// ---- 2. Traces ----

TEST_F(RunCommandTest, TraceHasHeaderAndOneRowPerStep) {
  const Csv csv = trace({"run", "--duration", "2"}, "trace.csv");
  EXPECT_EQ(csv.header_line(), kTraceHeader);
  ASSERT_EQ(csv.rows(), 2001u);  // the initial state, then one row per step
  EXPECT_NEAR(csv.number(0, "t"), 0.0, 1e-9);
  EXPECT_NEAR(csv.number(csv.rows() - 1, "t"), 2.0, 1e-9);
  for (std::size_t r = 1; r < csv.rows(); ++r) {
    ASSERT_NEAR(csv.number(r, "t") - csv.number(r - 1, "t"), 0.001, 1e-9) << "row " << r;
  }
}

TEST_F(RunCommandTest, TraceEveryKeepsEveryNthStepAndTheLast) {
  const Csv csv = trace({"run", "--duration", "1", "--trace-every", "7"}, "trace.csv");
  EXPECT_EQ(csv.header_line(), kTraceHeader);
  // Steps 0, 7, ..., 994 (143 rows), then the last step, 1000.
  ASSERT_EQ(csv.rows(), 144u);
  EXPECT_NEAR(csv.number(0, "t"), 0.0, 1e-9);
  EXPECT_NEAR(csv.number(csv.rows() - 1, "t"), 1.0, 1e-9);
  for (std::size_t r = 0; r + 1 < csv.rows(); ++r) {
    EXPECT_NEAR(csv.number(r, "t"), 0.007 * static_cast<double>(r), 1e-9) << "row " << r;
  }
}

TEST_F(RunCommandTest, TraceModeColumnsAreConsistent) {
  const Csv csv = trace({"run"}, "trace.csv");
  ASSERT_GT(csv.rows(), 0u);
  const std::set<std::string> modes = {"e", "m", "p", "t"};
  std::set<std::string> seen;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const std::string& mode = csv.text(r, "mode");
    const std::string& from = csv.text(r, "from");
    const std::string& to = csv.text(r, "to");
    ASSERT_EQ(modes.count(mode), 1u) << "row " << r << ": mode '" << mode << "'";
    seen.insert(mode);
    if (mode != "t") {
      ASSERT_EQ(from, mode) << "row " << r;
      ASSERT_EQ(to, mode) << "row " << r;
    } else {
      ASSERT_TRUE(from != "t" && modes.count(from) == 1) << "row " << r << ": from " << from;
      ASSERT_TRUE(to != "t" && modes.count(to) == 1) << "row " << r << ": to " << to;
      ASSERT_NE(from, to) << "row " << r;
    }
  }
  // The paper's example passes through every mode.
  EXPECT_EQ(seen, modes);
}

// ---- 3. Determinism ----

TEST_F(RunCommandTest, SameScenarioGivesByteIdenticalTraces) {
  for (const std::string& scenario : {std::string("paper_3r"), kPrismaticPath}) {
    SCOPED_TRACE(scenario);
    const Csv first = trace({"run", scenario}, "first.csv");
    const Csv second = trace({"run", scenario}, "second.csv");
    EXPECT_GT(first.rows(), 1000u);
    const std::string a = read_file(path("first.csv"));
    const std::string b = read_file(path("second.csv"));
    EXPECT_EQ(a.size(), b.size());
    EXPECT_TRUE(a == b) << "the traces differ";
  }
}

// ---- 4. Naming the scenario ----

TEST_F(RunCommandTest, ScenarioByName) {
  const std::vector<std::string> args = {"run", "paper_3r"};
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_NE(r.out.find("Paper example, section V"), std::string::npos) << describe(args, r);
}

// The Box2D world runs along when the scenario has walls; the arm sweeps
// through the short wall of props_walls, and the summary counts it.
TEST_F(RunCommandTest, SummaryCountsRobotWallOverlaps) {
  const std::vector<std::string> with = {"run", "props_walls", "--summary", "json"};
  const RunResult r = run(with);
  ASSERT_EQ(r.exit_code, 0) << describe(with, r);
  const size_t at = r.out.find("\"wall_overlap_steps\": ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_GT(std::stol(r.out.substr(at + 22)), 100) << r.out;
  // Moving that wall out of the way leaves nothing to count.
  const std::vector<std::string> away = {
      "run", "props_walls", "--summary", "json", "--set", "walls.0.from=[5.0, 5.0]", "--set", "walls.0.to=[5.0, 6.0]"};
  const RunResult r2 = run(away);
  ASSERT_EQ(r2.exit_code, 0) << describe(away, r2);
  EXPECT_NE(r2.out.find("\"wall_overlap_steps\": 0,"), std::string::npos) << r2.out;
}

TEST_F(RunCommandTest, ScenarioByPath) {
  const std::vector<std::string> args = {"run", kPrismaticPath};
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_NE(r.out.find("RPRR arm"), std::string::npos) << describe(args, r);
  EXPECT_NE(r.out.find(kPrismaticPath), std::string::npos) << describe(args, r);
}

// The malformed files below are edits of this one, so it must load as it is.
TEST_F(RunCommandTest, UneditedCopyOfPaperScenarioRuns) {
  write_file(path("copy.toml"), read_file(kPaperPath));
  const std::vector<std::string> args = {"run", path("copy.toml"), "--duration", "0.5"};
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 0) << describe(args, r);
}

// ---- 5. Malformed input ----

using Edit = std::function<std::string(const std::string&)>;

Edit replace_first(const std::string& from, const std::string& to) {
  return [from, to](const std::string& text) {
    const std::size_t pos = text.find(from);
    if (pos == std::string::npos) {
      ADD_FAILURE() << "'" << from << "' is not in paper_3r.toml";
      return text;
    }
    return text.substr(0, pos) + to + text.substr(pos + from.size());
  };
}

Edit remove_all_joints() {
  return [](const std::string& text) {
    const std::size_t begin = text.find("[[joints]]");
    const std::size_t end = text.find("[target]");
    if (begin == std::string::npos || end == std::string::npos || end < begin) {
      ADD_FAILURE() << "no [[joints]] ... [target] in paper_3r.toml";
      return text;
    }
    return text.substr(0, begin) + text.substr(end);
  };
}

Edit add_joints(int count) {
  std::string joints;
  for (int i = 0; i < count; ++i) joints += "[[joints]]\ntype = \"revolute\"\nlength = 0.1\n\n";
  return replace_first("[target]", joints + "[target]");
}

// 1-based number of the first line where edited differs from base.
int first_changed_line(const std::string& base, const std::string& edited) {
  const auto diff = std::mismatch(base.begin(), base.end(), edited.begin(), edited.end()).first;
  return 1 + static_cast<int>(std::count(base.begin(), diff, '\n'));
}

std::string substitute(std::string text, const std::map<std::string, std::string>& vars) {
  for (const auto& [name, value] : vars) {
    for (std::size_t pos = text.find(name); pos != std::string::npos; pos = text.find(name, pos + value.size())) {
      text.replace(pos, name.size(), value);
    }
  }
  return text;
}

// In args and expected, {dir} is the temporary directory and {file} the
// edited scenario; in expected, {line} is the line of the edit.
struct BadInput {
  std::string name;
  Edit edit;  // of paper_3r.toml; none for a pure command-line error
  std::vector<std::string> args;
  std::vector<std::string> expected;  // substrings of stderr
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

BadInput bad_file(const std::string& name, Edit edit, std::vector<std::string> expected) {
  return {name, std::move(edit), {"run", "{file}"}, std::move(expected)};
}

BadInput bad_args(const std::string& name, std::vector<std::string> args, std::vector<std::string> expected) {
  return {name, nullptr, std::move(args), std::move(expected)};
}

std::vector<BadInput> bad_inputs() {
  return {
      // The scenario file.
      bad_file("toml_syntax_error", replace_first("\nrho = 5.0", "\nrho = = 5.0"), {"{file}:{line}", "syntax"}),
      bad_file("unknown_key", replace_first("\nrho = 5.0", "\nrhoo = 5.0"),
               {"{file}:{line}", "controller.rhoo", "did you mean", "'rho'"}),
      bad_file("wrong_type_number", replace_first("\nrho = 5.0", "\nrho = \"five\""),
               {"{file}:{line}", "controller.rho"}),
      bad_file("wrong_type_bool", replace_first("platform_assist = false", "platform_assist = \"no\""),
               {"{file}:{line}", "controller.platform_assist"}),
      bad_file("nan_value", replace_first("\nrho = 5.0", "\nrho = nan"), {"{file}:{line}", "controller.rho"}),
      bad_file("inf_value", replace_first("\ndt = 0.001", "\ndt = inf"), {"{file}:{line}", "sim.dt"}),
      bad_file("dt_zero", replace_first("\ndt = 0.001", "\ndt = 0"), {"{file}:{line}", "sim.dt"}),
      bad_file("dt_negative", replace_first("\ndt = 0.001", "\ndt = -1"), {"{file}:{line}", "sim.dt"}),
      bad_file("rho_switch_equal_to_rho", replace_first("rho_switch = 4.0", "rho_switch = 5.0"),
               {"{file}:{line}", "controller.rho_switch"}),
      bad_file("rho_switch_above_rho", replace_first("rho_switch = 4.0", "rho_switch = 6.0"),
               {"{file}:{line}", "controller.rho_switch"}),
      bad_file("min_above_max", replace_first("min = -2.0944", "min = 2.5"), {"{file}:{line}", "joints.2.min"}),
      bad_file("q0_outside_limits", replace_first("q0 = 1.5", "q0 = 3.0"), {"{file}:{line}", "joints.2.q0"}),
      bad_file("q_star_outside_limits", replace_first("q_star = 1.5", "q_star = 3.0"),
               {"{file}:{line}", "joints.2.q_star"}),
      bad_file("prismatic_first_joint", replace_first("type = \"revolute\"", "type = \"prismatic\""),
               {"{file}:{line}", "joints.1.type"}),
      bad_file("limits_on_first_joint", replace_first("length = 0.7\nq0 = 0.8", "length = 0.7\nmin = -1.0\nq0 = 0.8"),
               {"{file}:{line}", "joints.1.min"}),
      bad_file("no_joints", remove_all_joints(), {"{file}", "joints"}),
      bad_file("nine_joints", add_joints(6), {"{file}", "joints", "9"}),
      // Which scenario.
      bad_args("unknown_scenario_name", {"run", "no_such_scenario"}, {"no_such_scenario"}),
      bad_args("nonexistent_file", {"run", "{dir}/missing.toml"}, {"{dir}/missing.toml"}),
      // --set.
      bad_args("set_without_equals", {"run", "--set", "controller.rho"}, {"--set", "controller.rho"}),
      bad_args("set_unknown_key", {"run", "--set", "controller.rhoo=3"}, {"controller.rhoo"}),
      bad_args("set_not_a_number", {"run", "--set", "controller.rho=abc"}, {"controller.rho", "abc"}),
      // An e interval after m as short as 7 ms: the predicted distance rule
      // can end e almost at once (docs/controller.md, "Dwell time in e").
      bad_args("dwell_by_the_predicted_distance_rule",
               {"run", "--set", "joints.2.min=1.05", "--set", "joints.2.max=1.95", "--set", "controller.dtau_t=0.2",
                "--set", "target.x=-4", "--set", "target.y=3", "--set", "sim.duration=4", "--duration", "40"},
               {"controller.dtau_t", "dwell time in e", "max(eps^e', eps^e + dtau^t U_i)"}),
      // Options.
      bad_args("duration_negative", {"run", "--duration", "-3"}, {"--duration", "-3"}),
      bad_args("duration_not_a_number", {"run", "--duration", "abc"}, {"--duration", "abc"}),
      bad_args("trace_every_zero", {"run", "--trace-every", "0"}, {"--trace-every"}),
      bad_args("summary_xml", {"run", "--summary", "xml"}, {"--summary", "xml"}),
      bad_args("trace_into_a_directory", {"run", "--trace", "/tmp"}, {"/tmp", "not a regular file"}),
      bad_args("trace_over_a_device", {"run", "--trace", "/dev/null"}, {"/dev/null", "not a regular file"}),
      bad_args("run_too_long", {"run", "--duration", "1e12"}, {"--duration", "1e10"}),
      bad_args("unknown_option", {"run", "--bogus"}, {"--bogus"}),
      bad_args("unknown_command", {"frobnicate"}, {"frobnicate"}),
  };
}

class BadInputTest : public RunCommandTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(BadInputTest, ExitsWithCode2AndNamesTheProblem) {
  const BadInput& c = GetParam();
  std::map<std::string, std::string> vars = {{"{dir}", dir_.string()}};
  if (c.edit) {
    const std::string base = read_file(kPaperPath);
    const std::string edited = c.edit(base);
    ASSERT_NE(edited, base) << "the edit changed nothing";
    const std::string file = path(c.name + ".toml");
    write_file(file, edited);
    vars["{file}"] = file;
    vars["{line}"] = std::to_string(first_changed_line(base, edited));
  }
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(substitute(a, vars));

  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_EQ(r.out, "") << describe(args, r);
  for (const std::string& e : c.expected) {
    const std::string wanted = substitute(e, vars);
    EXPECT_NE(r.err.find(wanted), std::string::npos) << "stderr does not contain '" << wanted << "'\n"
                                                     << describe(args, r);
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, BadInputTest, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

// ---- 6. No half-written output ----

bool has_temporary_of(const std::set<std::string>& names, const std::string& file) {
  return std::any_of(names.begin(), names.end(),
                     [&](const std::string& name) { return name.rfind(file + ".tmp.", 0) == 0; });
}

TEST_F(RunCommandTest, TraceIntoMissingDirectoryFailsAndCreatesNothing) {
  const std::string target = path("no_such_dir/out.csv");
  const std::vector<std::string> args = {"run", "--trace", target};
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_EQ(r.out, "") << describe(args, r);
  EXPECT_NE(r.err.find(target), std::string::npos) << describe(args, r);
  EXPECT_FALSE(fs::exists(path("no_such_dir")));
  EXPECT_TRUE(entries().empty());
}

// --plot draws the chart straight from the run: a PNG of the chart's size,
// the same bytes as render --plot draws for the same run, and nothing else
// written (no frames). An unwritable or empty name is refused before the run.
TEST_F(RunCommandTest, PlotIsRenderPlotsChartWithoutFrames) {
  const std::vector<std::string> args = {"run", "paper_3r", "--duration", "6", "--plot", path("run.png")};
  const RunResult r = run(args);
  ASSERT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_EQ(entries(), std::set<std::string>{"run.png"});
  const std::string png = read_file(path("run.png"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 1200u);  // offscreen/plot.hpp's kPlotWidth

  const std::vector<std::string> render = {"render", "paper_3r", "--duration", "6",      "--fps",
                                           "1",      "--frames", path("f"),    "--plot", path("render.png")};
  const RunResult rr = run(render);
  ASSERT_EQ(rr.exit_code, 0) << describe(render, rr);
  EXPECT_TRUE(read_file(path("render.png")) == png) << "run --plot and render --plot drew different charts";

  for (const std::string& bad : {path("no_such_dir/run.png"), std::string()}) {
    const std::vector<std::string> refused = {"run", "paper_3r", "--plot", bad};
    const RunResult b = run(refused);
    EXPECT_EQ(b.exit_code, 2) << describe(refused, b);
    EXPECT_EQ(b.out, "") << describe(refused, b);
    EXPECT_NE(b.err.find(bad.empty() ? "--plot" : bad), std::string::npos) << describe(refused, b);
  }
  EXPECT_FALSE(fs::exists(path("no_such_dir")));
}

TEST_F(RunCommandTest, BadInputWithTraceLeavesNoTraceBehind) {
  const std::string bad = path("bad.toml");
  write_file(bad, replace_first("\nrho = 5.0", "\nrho = = 5.0")(read_file(kPaperPath)));
  const std::string out = path("OUT.csv");
  const std::vector<std::vector<std::string>> failures = {
      {"run", bad, "--trace", out},
      {"run", "--set", "controller.rho=abc", "--trace", out},
      {"run", "--trace", out, "--duration", "-3"},
      {"run", "--trace", out, "--trace-every", "0"},
      {"run", "--trace", out, "--summary", "xml"},
  };
  for (const std::vector<std::string>& args : failures) {
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << describe(args, r);
    EXPECT_EQ(r.out, "") << describe(args, r);
    const std::set<std::string> names = entries();
    EXPECT_FALSE(fs::exists(out)) << command_line(args);
    EXPECT_FALSE(has_temporary_of(names, "OUT.csv")) << command_line(args);
    EXPECT_EQ(names, std::set<std::string>{"bad.toml"}) << command_line(args);
  }
}

// The trace is written in full, but the final name is taken by a directory:
// the run fails at the very end and the temporary must still go.
TEST_F(RunCommandTest, TraceThatCannotBeMovedIntoPlaceLeavesNoTemporary) {
  const std::string out = path("OUT.csv");
  fs::create_directory(out);
  const std::vector<std::string> args = {"run", "--duration", "0.5", "--trace", out};
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 2) << describe(args, r);
  EXPECT_EQ(r.out, "") << describe(args, r);
  EXPECT_NE(r.err.find(out), std::string::npos) << describe(args, r);
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_empty(out));
  EXPECT_EQ(entries(), std::set<std::string>{"OUT.csv"});
}

// ---- 7. --set changes the behaviour ----

TEST_F(RunCommandTest, LowerRhoSwitchMakesTheFirstSwitchEarlier) {
  const Csv base = trace({"run", "--duration", "3"}, "default.csv");
  const Csv lowered = trace({"run", "--duration", "3", "--set", "controller.rho_switch=3.5"}, "lowered.csv");
  const std::optional<std::size_t> base_row = base.find_first("mode", "t");
  const std::optional<std::size_t> row = lowered.find_first("mode", "t");
  ASSERT_TRUE(base_row.has_value()) << "no switch in the default run";
  ASSERT_TRUE(row.has_value()) << "no switch with rho_switch = 3.5";

  const double jpinv = lowered.number(*row, "jpinv");
  EXPECT_GE(jpinv, 3.5 - 0.1);
  EXPECT_LT(jpinv, 4.0 - 1e-9);
  // Compared with the default: the switch comes earlier, at a smaller ||J^+||.
  EXPECT_LT(lowered.number(*row, "t"), base.number(*base_row, "t"));
  EXPECT_LT(jpinv, base.number(*base_row, "jpinv"));
}

// ---- 8. Help ----

// Each command's --help gives two examples of itself and its own exit
// statuses only (4, a broken guarantee, is run's alone), and the examples
// that need no file of the user's run as they are written, from an empty
// folder.
TEST_F(RunCommandTest, EachHelpHasItsExamplesAndItsOwnExitStatuses) {
  const std::vector<std::string> commands = {"run",           "render", "sweep", "sweep-merge",
                                             "sweep-compare", "keys",   "check", "results"};
  for (const std::string& c : commands) {
    const RunResult r = run({c, "--help"});
    ASSERT_EQ(r.exit_code, 0) << c;
    const std::size_t at = r.out.find("\nexamples:\n");
    ASSERT_NE(at, std::string::npos) << r.out;
    std::istringstream lines(r.out.substr(at + 11));
    std::vector<std::string> examples;
    for (std::string line; std::getline(lines, line) && !line.empty();) examples.push_back(line);
    ASSERT_EQ(examples.size(), 2u) << r.out;
    const std::size_t exit_at = r.out.find("\nexit status: ");
    ASSERT_NE(exit_at, std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("4 run:"), std::string::npos) << c << ": the overview's exit statuses\n" << r.out;
    EXPECT_EQ(r.out.substr(exit_at).find("4 a guarantee") != std::string::npos, c == "run") << r.out;
    if (c == "sweep-merge" || c == "sweep-compare") continue;  // they need the user's files
    for (const std::string& e : examples) {
      ASSERT_EQ((e + " ").rfind("  mmsim-headless " + c + " ", 0), 0u) << e;
      std::vector<std::string> words;
      std::istringstream in(e);
      for (std::string w; in >> w;) words.push_back(w);
      if (std::find(words.begin(), words.end(), ">") != words.end())
        words.resize(std::find(words.begin(), words.end(), ">") - words.begin());
      words.erase(words.begin());  // mmsim-headless
      if (c == "render" && std::find(words.begin(), words.end(), "--video") != words.end() &&
          mm::test::run_binary("/bin/sh", {"-c", "command -v ffmpeg"}).exit_code != 0) {
        continue;
      }
      const RunResult x = mm::test::run_binary(kBin, words, {}, dir_.string());
      const std::set<int> allowed = c == "check" ? std::set<int>{0, 2} : std::set<int>{0};
      EXPECT_TRUE(allowed.count(x.exit_code)) << e << ": exit " << x.exit_code << "\n" << x.err;
    }
  }
}

// What `run ARGS` prints on stderr when stderr is a terminal (a
// pseudo-terminal here), stdout discarded.
std::string stderr_on_a_terminal(const std::vector<std::string>& args) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) return "no pseudo-terminal";
  const std::string slave = ptsname(master);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, slave.c_str(), O_RDWR | O_NOCTTY, 0);
  std::vector<std::string> text = {kBin, "run"};
  text.insert(text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, kBin.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  std::string out;
  if (spawned == 0) {
    // The slave end stays open in the child only: reading gives EIO once it exits.
    char buffer[4096];
    for (;;) {
      const ssize_t n = read(master, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      out.append(buffer, static_cast<std::size_t>(n));
    }
    waitpid(pid, nullptr, 0);
  }
  close(master);
  return out;
}

// On a terminal a run longer than 2 s shows its progress, and a short one
// prints nothing (elsewhere, as every other test sees it, never).
TEST_F(RunCommandTest, ALongRunShowsItsProgressOnATerminal) {
  const std::string long_run = stderr_on_a_terminal({"paper_3r", "--duration", "40000"});
  EXPECT_NE(long_run.find("run ["), std::string::npos) << long_run;
  EXPECT_NE(long_run.find("40000000/40000000  100%"), std::string::npos) << long_run;
  EXPECT_EQ(stderr_on_a_terminal({"paper_3r", "--duration", "5"}), "");
}

TEST_F(RunCommandTest, HelpListsRun) {
  const std::vector<std::string> args = {"--help"};
  const RunResult r = run(args);
  EXPECT_EQ(r.exit_code, 0) << describe(args, r);
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"((^|\n)\s+run\s)"))) << describe(args, r);
}

// A far target with q2 held to 1.5 +- 0.3 rad, which an earlier interval
// budget refused: it runs, converges in e-m cycles, and says so.
TEST(RunCommand, AnInchwormRunsAndSaysSo) {
  const auto r = mm::test::run_binary(kBin, {"run", "--set", "joints.2.min=1.2", "--set", "joints.2.max=1.8", "--set",
                                             "target.x=-4", "--set", "target.y=3", "--set", "sim.duration=60"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* e : {"result           ok: converged", "inchworm         ", " e-m cycles, ", " m per cycle",
                        "controller.platform_assist = true would carry the arm instead", "shortest e       "}) {
    EXPECT_NE(r.out.find(e), std::string::npos) << "missing '" << e << "' in: " << r.out;
  }
}

}  // namespace
