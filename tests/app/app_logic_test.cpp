// The window's logic that needs no display: the fixed-step clock, the
// command line, Save's file name and its overwrite question, and the key
// and mouse table.
#include <gtest/gtest.h>
#include <SDL_keycode.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "app/app_args.hpp"
#include "app/bindings.hpp"
#include "app/edit_history.hpp"
#include "app/scenario_file.hpp"
#include "app/sim_clock.hpp"
#include "core/io/scenario_loader.hpp"
#include "core/io/scenario_writer.hpp"
#include "core/util/atomic_file.hpp"
#include "core/spec/param_table.hpp"
#include "core/util/input_error.hpp"
#include "scene/markings.hpp"
#include "scene/notation.hpp"

namespace mm::app {
namespace {

TEST(SimClock, PaysWallTimeTimesSpeedInWholeSteps) {
  SimClock c(0.001);
  long total = 0;
  for (int i = 0; i < 60; ++i) total += c.advance(1.0 / 60.0, 1.0);
  EXPECT_NEAR(total, 1000, 1);  // one wall second at x1: one simulated second
  total = 0;
  for (int i = 0; i < 60; ++i) total += c.advance(1.0 / 60.0, 0.1);
  EXPECT_NEAR(total, 100, 1);
}

TEST(SimClock, CarriesFractionsOfAStep) {
  SimClock c(0.001);
  long total = 0;
  for (int i = 0; i < 1000; ++i) total += c.advance(0.0004, 1.0);  // 0.4 steps a frame
  EXPECT_NEAR(total, 400, 1);
}

TEST(SimClock, AStalledFrameCountsAsAtMostTheCap) {
  SimClock c(0.001);
  EXPECT_EQ(c.advance(5.0, 1.0), static_cast<long>(SimClock::kMaxFrameWall / 0.001 + 0.5));
}

TEST(SimClock, DroppedStepsFlagLaggingUntilASecondWithout) {
  SimClock c(0.001);
  const long due = c.advance(0.05, 10.0);
  c.settle(due, due / 2, 0.05);
  EXPECT_TRUE(c.lagging());
  for (int i = 0; i < 19; ++i) c.settle(10, 10, 0.05);
  EXPECT_TRUE(c.lagging());
  c.settle(10, 10, 0.05);
  EXPECT_FALSE(c.lagging());
}

// A running frame takes the steps due (20 ms at x1 with dt = 1 ms: 20), no
// more than the --exit-after limit, and stops when the sim halts.
TEST(SimClock, PayTakesTheDueStepsUpToTheLimitOrAHalt) {
  long steps = 0;
  SimClock all(0.001);
  all.pay(0.02, 1.0, -1, [&] { return ++steps, true; });
  EXPECT_EQ(steps, 20);
  EXPECT_FALSE(all.lagging());

  steps = 0;
  SimClock capped(0.001);
  capped.pay(0.02, 1.0, 5, [&] { return ++steps, true; });
  EXPECT_EQ(steps, 5);

  steps = 0;
  SimClock halted(0.001);
  halted.pay(0.02, 1.0, -1, [&] { return ++steps < 3; });  // halts (or pauses at T) on the third step
  EXPECT_EQ(steps, 3);
  // Stopped by the run, not behind it: no lag is reported, and the 17 steps
  // not taken are forgotten, not paid on the next frame.
  EXPECT_FALSE(halted.lagging());
  steps = 0;
  halted.pay(0.001, 1.0, -1, [&] { return ++steps, true; });
  EXPECT_EQ(steps, 1);
}

TEST(AppArgs, ReadsEveryOption) {
  const AppArgs a = parse_app_args({"paper_3r", "--set", "controller.rho=6", "--exit-after", "2.5", "--trace", "t.csv",
                                    "--size", "800x600", "--screenshot-on-exit", "s.png", "--paused",
                                    "--print-target-pixel", "--print-item", "controller.rho_switch"});
  EXPECT_EQ(a.scenario, "paper_3r");
  ASSERT_EQ(a.sets.size(), 1u);
  EXPECT_EQ(a.sets[0].key, "controller.rho");
  EXPECT_DOUBLE_EQ(a.exit_after, 2.5);
  EXPECT_EQ(a.trace_path, "t.csv");
  EXPECT_EQ(a.width, 800);
  EXPECT_EQ(a.height, 600);
  EXPECT_EQ(a.screenshot_path, "s.png");
  EXPECT_TRUE(a.paused);
  EXPECT_TRUE(a.print_target_pixel);
  EXPECT_EQ(a.print_item, std::vector<std::string>{"controller.rho_switch"});
}

TEST(AppArgs, PrintItemRepeatsInOrder) {
  const AppArgs a = parse_app_args({"--print-item", "controller.rho_switch", "paper_3r", "--print-item=joints.1.max",
                                    "--paused", "--print-item", "controller.eps_e_switch"});
  EXPECT_EQ(a.print_item,
            (std::vector<std::string>{"controller.rho_switch", "joints.1.max", "controller.eps_e_switch"}));
  EXPECT_EQ(a.scenario, "paper_3r");
  EXPECT_TRUE(a.paused);
  EXPECT_THROW(parse_app_args({"--print-item"}), InputError);
  EXPECT_THROW(parse_app_args({"--print-item", ""}), InputError);
}

TEST(AppArgs, ReadsDumpParamsOnExit) {
  EXPECT_EQ(parse_app_args({"--dump-params-on-exit", "p.toml"}).dump_params_path, "p.toml");
  EXPECT_EQ(parse_app_args({"--dump-params-on-exit=q.toml"}).dump_params_path, "q.toml");
  EXPECT_TRUE(parse_app_args({}).dump_params_path.empty());
  EXPECT_THROW(parse_app_args({"--dump-params-on-exit"}), InputError);
}

TEST(AppArgs, AnEmptyOutputNameIsRefusedNotIgnored) {
  for (const char* option : {"--trace=", "--screenshot-on-exit=", "--record=", "--dump-params-on-exit="}) {
    EXPECT_THROW(parse_app_args({option}), InputError) << option;
  }
}

TEST(AppArgs, TheUsageNamesEveryOption) {
  const std::string usage = app_usage();
  for (const char* option : {"--set", "--exit-after", "--trace", "--size", "--screenshot-on-exit", "--record",
                             "--dump-params-on-exit", "--paused", "--restore", "--strict", "--print-target-pixel",
                             "--print-item", "--echo-input", "--version", "--help"}) {
    EXPECT_NE(usage.find(option), std::string::npos) << option;
  }
}

TEST(AppArgs, Defaults) {
  const AppArgs a = parse_app_args({});
  EXPECT_TRUE(a.scenario.empty());
  EXPECT_LT(a.exit_after, 0.0);
  EXPECT_EQ(a.width, 1280);
  EXPECT_EQ(a.height, 720);
  EXPECT_FALSE(a.paused);
}

TEST(AppArgs, RejectsBadValues) {
  EXPECT_THROW(parse_app_args({"--size", "1280"}), InputError);
  EXPECT_THROW(parse_app_args({"--size", "10x10"}), InputError);
  EXPECT_THROW(parse_app_args({"--exit-after", "-1"}), InputError);
  EXPECT_THROW(parse_app_args({"--frobnicate"}), InputError);
  EXPECT_TRUE(parse_app_args({"--help"}).help);
}

TEST(AppArgs, VersionRunsNothingElse) {
  EXPECT_TRUE(parse_app_args({"--version"}).version);
  // Nothing else is read: a bad value beside it is not an error.
  EXPECT_TRUE(parse_app_args({"--size", "1", "--version"}).version);
  EXPECT_FALSE(parse_app_args({}).version);
}

namespace fs = std::filesystem;

// Runs a test in a fresh empty working directory.
class InTempDir : public testing::Test {
 protected:
  void SetUp() override {
    old_ = fs::current_path();
    dir_ = fs::path(testing::TempDir()) / ("app_logic_test." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }
  fs::path old_, dir_;
};

using ScenarioFileTest = InTempDir;

TEST_F(ScenarioFileTest, AlwaysWritesATomlFile) {
  EXPECT_EQ(plan_save("paper_3r").path, "paper_3r.toml");
  EXPECT_EQ(plan_save("runs/tuned").path, "runs/tuned.toml");
  EXPECT_EQ(plan_save("tuned.toml").path, "tuned.toml");
  EXPECT_EQ(plan_save("v1.2").path, "v1.2.toml");
  EXPECT_EQ(plan_save("").path, "mmsim-scenario.toml");
  EXPECT_EQ(plan_save("<built-in paper_3r>").path, "mmsim-scenario.toml");
  EXPECT_EQ(plan_save("runs/").path, "runs/mmsim-scenario.toml");
}

TEST_F(ScenarioFileTest, AsksOnlyBeforeOverwritingAFile) {
  EXPECT_FALSE(plan_save("paper_3r").confirm);
  std::ofstream("paper_3r") << "x";  // an extensionless file is not what Save writes
  EXPECT_FALSE(plan_save("paper_3r").confirm);
  std::ofstream("paper_3r.toml") << "x";
  EXPECT_TRUE(plan_save("paper_3r").confirm);
  EXPECT_TRUE(plan_save("paper_3r.toml").confirm);
  std::ofstream("mmsim-scenario.toml") << "x";
  EXPECT_TRUE(plan_save("<built-in paper_3r>").confirm);
  // A directory is not overwritten: the write fails with its own message.
  fs::create_directory("d.toml");
  EXPECT_FALSE(plan_save("d.toml").confirm);
}

TEST_F(ScenarioFileTest, TheWrittenFileLoadsBackToTheSameParameters) {
  Scenario s = load_scenario_arg("");
  s.controller.rho_switch = 3.25;
  const SavePlan plan = plan_save("tuned");
  write_scenario_file(scenario_to_toml(s), plan.path);
  EXPECT_DOUBLE_EQ(load_scenario_arg("tuned.toml").controller.rho_switch, 3.25);
  EXPECT_TRUE(plan_save("tuned").confirm);
  EXPECT_THROW(write_scenario_file(scenario_to_toml(s), "no/such/dir/x.toml"), IoError);
}

TEST_F(ScenarioFileTest, DumpOnExitWritesAndReportsFailure) {
  Scenario s = load_scenario_arg("");
  mm::Run run(s);
  // In force: a live edit of the running robot, not the loaded file's value.
  ControllerParams edited = run.robot(0).controller().params();
  edited.rho_switch = 3.5;
  run.robot(0).set_controller_params(edited);
  EXPECT_TRUE(dump_params_on_exit("", run));  // not asked: nothing written
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_TRUE(dump_params_on_exit("dump.toml", run));
  EXPECT_DOUBLE_EQ(load_scenario_arg("dump.toml").controller.rho_switch, 3.5);
  EXPECT_FALSE(dump_params_on_exit("no/such/dir/dump.toml", run));
}

TEST(DroppedFiles, OnlyTomlFilesAreOpened) {
  EXPECT_TRUE(is_scenario_file_name("/home/u/runs/tuned.toml"));
  EXPECT_TRUE(is_scenario_file_name("a.b.toml"));
  EXPECT_FALSE(is_scenario_file_name("/home/u/trace.csv"));
  EXPECT_FALSE(is_scenario_file_name("/home/u/paper_3r"));
  EXPECT_FALSE(is_scenario_file_name("/home/u/x.toml.bak"));
}

TEST(Bindings, KeysDispatchToTheirActions) {
  EXPECT_EQ(action_for_key(SDLK_SPACE), KeyAction::RunPause);
  EXPECT_EQ(action_for_key(SDLK_n), KeyAction::Step);
  EXPECT_EQ(action_for_key(SDLK_r), KeyAction::Reset);
  EXPECT_EQ(action_for_key(SDLK_PLUS), KeyAction::Faster);
  EXPECT_EQ(action_for_key(SDLK_EQUALS), KeyAction::Faster);
  EXPECT_EQ(action_for_key(SDLK_KP_PLUS), KeyAction::Faster);
  EXPECT_EQ(action_for_key(SDLK_MINUS), KeyAction::Slower);
  EXPECT_EQ(action_for_key(SDLK_KP_MINUS), KeyAction::Slower);
  EXPECT_EQ(action_for_key(SDLK_h), KeyAction::TogglePanel);
  EXPECT_EQ(action_for_key(SDLK_c), KeyAction::Centre);
  EXPECT_EQ(action_for_key(SDLK_f), KeyAction::Follow);
  EXPECT_EQ(action_for_key(SDLK_F1), KeyAction::Help);
  EXPECT_EQ(action_for_key(SDLK_F12), KeyAction::Screenshot);
  EXPECT_EQ(action_for_key(SDLK_ESCAPE), KeyAction::Quit);
  EXPECT_EQ(action_for_key(SDLK_q), KeyAction::Quit);
  EXPECT_EQ(action_for_key(SDLK_z), KeyAction::None);
  EXPECT_EQ(action_for_key(SDLK_F2), KeyAction::None);
}

TEST(Bindings, EachActionHasOneRowAndNoKeyTwoActions) {
  std::set<KeyAction> actions;
  std::set<std::pair<int, unsigned>> codes;  // a key with its modifiers
  for (const KeyBinding& b : key_bindings()) {
    EXPECT_TRUE(actions.insert(b.action).second) << b.keys << ": a second row for one action";
    EXPECT_NE(b.codes[0], 0) << b.keys << ": no key";
    for (const int code : b.codes) {
      if (code == 0) continue;
      EXPECT_TRUE(codes.insert({code, b.mods}).second) << b.keys << ": key " << code << " is bound twice";
    }
  }
  EXPECT_EQ(actions.size(), 13u);  // every KeyAction but None
}

TEST(Bindings, TheUsageListsEveryKeyAndMouseAction) {
  const std::string usage = app_usage();
  for (const KeyBinding& b : key_bindings()) {
    EXPECT_NE(usage.find(std::string(b.keys) + " "), std::string::npos) << b.keys;
    EXPECT_NE(usage.find(b.what), std::string::npos) << b.what;
  }
  for (const MouseBinding& b : mouse_bindings()) {
    if (b.scope == Scope::Coop) continue;
    EXPECT_NE(usage.find(b.input), std::string::npos) << b.input;
  }
}

// Undo puts back the set in force before the edit; redo the one after;
// a new edit drops what could be redone.
TEST(EditHistory, UndoAndRedoWalkTheAppliedSets) {
  std::vector<ParamSet> in_force(2);
  for (int i = 0; i < 2; ++i) in_force[static_cast<std::size_t>(i)].robot = i;
  const auto now = [&](int robot) { return in_force[static_cast<std::size_t>(robot)]; };
  EditHistory h;
  EXPECT_FALSE(h.undo(now).has_value());
  // Two edits of robot 1's rho': 4 -> 3.5 -> 3.
  in_force[1].params.rho_switch = 4.0;
  h.applied(now(1));
  in_force[1].params.rho_switch = 3.5;
  h.applied(now(1));
  in_force[1].params.rho_switch = 3.0;
  std::optional<ParamSet> back = h.undo(now);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->robot, 1);
  EXPECT_EQ(back->params.rho_switch, 3.5);
  in_force[1] = *back;
  back = h.undo(now);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->params.rho_switch, 4.0);
  in_force[1] = *back;
  EXPECT_FALSE(h.can_undo());
  std::optional<ParamSet> again = h.redo(now);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->params.rho_switch, 3.5);
  in_force[1] = *again;
  // A new edit: the 3.0 that was undone cannot come back.
  h.applied(now(1));
  EXPECT_FALSE(h.can_redo());
  EXPECT_FALSE(h.redo(now).has_value());
  h.clear();
  EXPECT_FALSE(h.can_undo());
}

// Undo and redo say what they changed: each parameter by its panel symbol,
// the limits by joint (counted from 1), at most three and then a count.
TEST(EditHistory, DescribeChangeNamesWhatChanged) {
  const Scenario sc = load_scenario_arg("");
  ParamSet a;
  a.params = sc.controller;
  a.limits = sc.robot;
  a.sim = sc.sim;
  EXPECT_EQ(describe_change(a, a), "nothing");
  ParamSet b = a;
  b.params.rho_switch = 3.5;
  EXPECT_EQ(describe_change(a, b), scene::param_symbol(*find_param("controller.rho_switch")) + " 4 -> 3.5");
  b.limits.joints[1].min = -1.5;
  b.params.platform_assist = true;
  EXPECT_EQ(describe_change(a, b), scene::param_symbol(*find_param("controller.rho_switch")) + " 4 -> 3.5, " +
                                       scene::param_symbol(*find_param("controller.platform_assist")) +
                                       " on, q2 min -2.094 -> -1.5");
  b.sim.duration = 30.0;
  b.params.q_star[2] = 0.25;
  const std::string five = describe_change(a, b);
  EXPECT_NE(five.find(" and 2 more"), std::string::npos) << five;
  EXPECT_EQ(describe_change(b, a).find(scene::param_symbol(*find_param("controller.rho_switch")) + " 3.5 -> 4"), 0u);
}

// F1 explains every marking of the scene a new user asked about, and the
// overlay's two words that are not the paper's symbols.
TEST(HelpOverlay, ExplainsEveryMarkingOfTheScene) {
  for (const char* word : {"crosshair", "ellipse", "arcs", "ghost", "trail", "align", "overlap"}) {
    const bool found =
        std::any_of(std::begin(scene::kSceneMarkings), std::end(scene::kSceneMarkings),
                    [&](const scene::Marking& m) { return std::string(m.mark).find(word) != std::string::npos; });
    EXPECT_TRUE(found) << word;
  }
  for (const scene::Marking& m : scene::kSceneMarkings) EXPECT_GT(std::string(m.meaning).size(), 20u) << m.mark;
}

TEST(Bindings, CtrlZUndoesAndCtrlShiftZRedoes) {
  EXPECT_EQ(action_for_key(SDLK_z, kCtrl), KeyAction::Undo);
  EXPECT_EQ(action_for_key(SDLK_z, kCtrl | kShift), KeyAction::Redo);
  EXPECT_EQ(action_for_key(SDLK_z), KeyAction::None);
  // Ctrl takes a plain key away from its binding; Shift does not (+ is
  // Shift+= on a US layout).
  EXPECT_EQ(action_for_key(SDLK_r, kCtrl), KeyAction::None);
  EXPECT_EQ(action_for_key(SDLK_EQUALS, kShift), KeyAction::Faster);
}

}  // namespace
}  // namespace mm::app

namespace mm::app {
namespace {

// The scenario picker (src/ui/panel.cpp): the shipped names, and the files
// of the session, the latest first, each once.
TEST(ScenarioPicker, ListsTheShippedScenariosByName) {
  const std::vector<std::string> names = scenario_names();
  for (const char* n : {"paper_3r", "coop_bar", "coop_triangle", "obstacle_push"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}

TEST(ScenarioPicker, RecentFilesLatestFirstOnceAndAtMostEight) {
  std::vector<std::string> recent;
  remember_recent(recent, "a.toml");
  remember_recent(recent, "b.toml");
  remember_recent(recent, "<built-in paper_3r>");
  remember_recent(recent, "a.toml");
  EXPECT_EQ(recent, (std::vector<std::string>{"a.toml", "b.toml"}));
  for (int i = 0; i < 10; ++i) remember_recent(recent, "f" + std::to_string(i) + ".toml");
  ASSERT_EQ(recent.size(), 8u);
  EXPECT_EQ(recent.front(), "f9.toml");
  EXPECT_EQ(recent.back(), "f2.toml");
}

}  // namespace
}  // namespace mm::app
