// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The experiment's command line (inhand_sim/cli.hpp): the classes of bad
// input it refuses, the ranges it shares with validate(), and a seeded fuzz
// of random and adversarial argument vectors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "inhand_sim/cli.hpp"

namespace {

using inhand_sim::ExperimentOptions;
using inhand_sim::ParsedArgs;
using inhand_sim::parseExperimentArgs;

ParsedArgs parse(const std::vector<std::string>& args) {
  ExperimentOptions config;
  return parseExperimentArgs(args, config);
}

/// The refusal of @p args names @p option and @p value.
::testing::AssertionResult refusedNaming(const std::vector<std::string>& args, const std::string& option,
                                         const std::string& value) {
  const ParsedArgs r = parse(args);
  if (r.ok) return ::testing::AssertionFailure() << "accepted";
  if (r.error.find(option) == std::string::npos || r.error.find(value) == std::string::npos)
    return ::testing::AssertionFailure() << "message without " << option << " or " << value << ": " << r.error;
  return ::testing::AssertionSuccess() << r.error;
}

// Integer options take integers only: 1.5 is not truncated to 1, 1e30 does
// not wrap to 0.
TEST(ExperimentCli, IntegerOptionsRefuseNonIntegers) {
  EXPECT_TRUE(refusedNaming({"--seed", "1.5"}, "--seed", "1.5"));
  EXPECT_TRUE(refusedNaming({"--seed", "1e30"}, "--seed", "1e30"));
  EXPECT_TRUE(refusedNaming({"--seed", "-1"}, "--seed", "-1"));
  EXPECT_TRUE(refusedNaming({"--dropout", "0.1,2.5"}, "--dropout", "2.5"));
  EXPECT_TRUE(refusedNaming({"--stale", "0.5,1e3.5"}, "--stale", "1e3.5"));
  EXPECT_TRUE(refusedNaming({"--stuck", "1.5,0.2,0.5"}, "--stuck", "1.5"));
  ExperimentOptions config;
  ASSERT_TRUE(parseExperimentArgs({"--seed", "1000132", "--dropout", "0.002,5"}, config).ok);
  EXPECT_EQ(config.sensing.noise.seed, 1000132u);
  EXPECT_EQ(config.sensing.camera.seed, 1000132u);
  EXPECT_EQ(config.sensing.noise.dropout_cycles, 5);
}

// An option of another shape or task is refused, not ignored.
TEST(ExperimentCli, OptionsThatDoNotApplyAreRefused) {
  EXPECT_TRUE(refusedNaming({"--box", "0.1,0.1,0.1", "--object", "sphere"}, "--box", "sphere"));
  EXPECT_TRUE(refusedNaming({"--object", "sphere", "--box", "0.1,0.1,0.1"}, "--box", "sphere"));
  EXPECT_TRUE(refusedNaming({"--height", "0.1", "--object", "box"}, "--height", "box"));
  EXPECT_TRUE(refusedNaming({"--semi-axes", "0.02,0.02,0.02"}, "--semi-axes", "cylinder"));
  EXPECT_TRUE(refusedNaming({"--radius", "0.02", "--object", "ellipsoid"}, "--radius", "ellipsoid"));
  EXPECT_TRUE(refusedNaming({"--mesh-edge", "0.001", "--object", "sphere"}, "--mesh-edge", "sphere"));
  EXPECT_TRUE(refusedNaming({"--amplitude", "0.01", "--task", "rotate"}, "--amplitude", "rotate"));
  EXPECT_TRUE(refusedNaming({"--angle", "0.1", "--task", "translate"}, "--angle", "translate"));
  EXPECT_TRUE(refusedNaming({"--duration", "1"}, "--duration", "translate+rotate"));
  EXPECT_TRUE(refusedNaming({"--move-time", "1", "--task", "hold"}, "--move-time", "hold"));
  EXPECT_TRUE(refusedNaming({"--waypoints", "0,0,0,0,0,0,1", "--task", "hold"}, "--waypoints", "hold"));
  EXPECT_TRUE(refusedNaming({"--planner", "paper", "--balance-weight", "10"}, "--balance-weight", "general"));
  EXPECT_TRUE(refusedNaming({"--uniform-squeeze", "--squeeze-ends", "0.3"}, "--squeeze-ends", "--uniform-squeeze"));
  // What applies is accepted, in any order.
  for (const std::vector<std::string>& ok : std::vector<std::vector<std::string>>{
           {"--object", "sphere", "--radius", "0.02"},
           {"--radius", "0.02", "--object", "sphere"},
           {"--box", "0.05,0.04,0.2", "--object", "box", "--mesh-edge", "0.001"},
           {"--task", "hold", "--duration", "0.5"},
           {"--task", "rotate", "--angle", "0.1", "--move-time", "2"},
           {"--task", "waypoints", "--waypoints", "0.001,0,0,0,0,0.1,1;0,0,0,0,0,0,1"},
           {"--soft-finger", "1", "--object", "box"}})
    EXPECT_TRUE(parse(ok).ok) << ok[0] << " " << ok[1] << ": " << parse(ok).error;
}

// Values no real rig has are refused with the option, the value and the range.
TEST(ExperimentCli, PhysicallyExtremeValuesAreRefusedWithTheirRange) {
  EXPECT_TRUE(refusedNaming({"--mass", "1e-9"}, "--mass", "[0.001, 2] kg"));
  EXPECT_TRUE(refusedNaming({"--mass", "1e-9"}, "--mass", "1e-9"));
  EXPECT_TRUE(refusedNaming({"--servo", "1e7,0"}, "--servo", "1e7"));
  EXPECT_TRUE(refusedNaming({"--servo", "1e7,0"}, "--servo", "[0.05, 50] N m/rad"));
  EXPECT_TRUE(refusedNaming({"--mass", "5"}, "--mass", "5"));
  EXPECT_TRUE(refusedNaming({"--friction", "10,8"}, "--friction", "10"));
  EXPECT_TRUE(refusedNaming({"--friction", "0.5,0.8"}, "--friction", "MD <= MS"));
  EXPECT_TRUE(refusedNaming({"--object", "sphere", "--radius", "1"}, "--radius", "[0.005, 0.06] m"));
  EXPECT_TRUE(refusedNaming({"--grip", "1000"}, "--grip", "1000"));
  EXPECT_TRUE(refusedNaming({"--servo", "2,-0.03"}, "--servo", "-0.03"));
  // The campaign's rated servo and the demo's are in range.
  EXPECT_TRUE(parse({"--servo", "8,0.06", "--grip", "2.5"}).ok);
}

// --allow-extreme lifts the rig ranges, not the form, the sign or the hard ranges.
TEST(ExperimentCli, AllowExtremeLiftsTheRigRangesOnly) {
  ExperimentOptions config;
  const ParsedArgs r = parseExperimentArgs({"--servo", "1e7,0", "--mass", "1e-9", "--allow-extreme"}, config);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.extreme);
  EXPECT_EQ(config.sim.servo.kp, 1e7);
  EXPECT_EQ(config.sim.object.mass, 1e-9);
  EXPECT_FALSE(inhand_sim::validate(config).empty());
  EXPECT_TRUE(inhand_sim::validate(config, inhand_sim::OptionBounds::kDomain).empty());
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{{"--mass", "0"},
                                                                                   {"--mass", "-1"},
                                                                                   {"--mass", "nan"},
                                                                                   {"--seed", "1.5"},
                                                                                   {"--stuck", "7,0.2,0.5"},
                                                                                   {"--period", "1"},
                                                                                   {"--box", "0.1,0.1,0.1"}}) {
    std::vector<std::string> args = bad;
    args.push_back("--allow-extreme");
    EXPECT_FALSE(parse(args).ok) << bad[0] << " " << bad[1];
  }
}

// The parser's order: a later option overrides an earlier one.
TEST(ExperimentCli, LaterOptionsOverrideEarlierOnes) {
  ExperimentOptions config;
  ASSERT_TRUE(parseExperimentArgs({"--kpp", "0.2", "--paper-law"}, config).ok);
  EXPECT_EQ(config.controller.kPp, 0.3);
  ExperimentOptions twice;
  ASSERT_TRUE(parseExperimentArgs({"--grip", "2", "--mass", "0.1", "--grip", "3"}, twice).ok);
  EXPECT_EQ(twice.grasp.options.grip_force, 3.0);
  ExperimentOptions limits;
  ASSERT_TRUE(parseExperimentArgs({"--joint-limit", "THJ5=-1,1.5", "--joint-limit", "THJ4=0,1"}, limits).ok);
  ASSERT_EQ(limits.hand.joint_limits.size(), 2u) << "--joint-limit is repeatable";
  EXPECT_EQ(limits.hand.joint_limits[1].joint, "THJ4");
}

// validate() checks a config built in code against the same table: the
// defaults pass, a value out of range is named with its option.
TEST(ExperimentCli, ValidateChecksConfigsBuiltInCode) {
  EXPECT_TRUE(inhand_sim::validate(ExperimentOptions{}).empty());
  ExperimentOptions config;
  config.sim.object.mass = 1e-9;
  config.sim.servo.kd = -1;
  config.sensing.noise.dropout_cycles = 0;
  const std::vector<std::string> problems = inhand_sim::validate(config);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("--mass"), std::string::npos) << problems[0];
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  EXPECT_NE(all.find("--servo"), std::string::npos) << all;
  EXPECT_NE(all.find("--dropout"), std::string::npos) << all;
  ExperimentOptions waypoints;
  waypoints.task.kind = inhand_sim::Task::kWaypoints;
  EXPECT_FALSE(inhand_sim::validate(waypoints).empty()) << "a waypoints task without waypoints";
  ExperimentOptions nan;
  nan.controller.kPp = std::nan("");
  EXPECT_FALSE(inhand_sim::validate(nan, inhand_sim::OptionBounds::kDomain).empty());
}

// --help is generated: every group, and the defaults as the structs hold them.
TEST(ExperimentCli, HelpListsTheGroupsAndTheDefaults) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  inhand_sim::printExperimentUsage(f);
  std::rewind(f);
  std::string help;
  for (int c; (c = std::fgetc(f)) != EOF;) help += char(c);
  std::fclose(f);
  for (const char* group : {"object:", "task:", "sensing:", "controller:", "faults:", "output:"})
    EXPECT_NE(help.find(group), std::string::npos) << group;
  const ExperimentOptions defaults;
  std::ostringstream mass;
  mass << "default " << defaults.sim.object.mass;
  EXPECT_NE(help.find(mass.str()), std::string::npos) << help;
  EXPECT_NE(help.find("--allow-extreme"), std::string::npos);
  const ParsedArgs h = parse({"--mass", "0.1", "--help"});
  EXPECT_TRUE(h.help);
  EXPECT_TRUE(parse({"--help-markdown"}).markdown);
}

/// The option names of the table (from the Markdown reference's rows).
std::vector<std::string> optionNames() {
  std::vector<std::string> names;
  std::istringstream md(inhand_sim::experimentOptionsMarkdown());
  for (std::string line; std::getline(md, line);)
    if (line.rfind("| `--", 0) == 0) names.push_back(line.substr(3, line.find('`', 3) - 3));
  return names;
}

// Seeded random and adversarial argument vectors: each one parses to a
// config that passes validate() or is refused with a message; none throws.
TEST(ExperimentCli, FuzzEveryVectorParsesToAValidConfigOrIsRefused) {
  const std::vector<std::string> names = optionNames();
  ASSERT_GT(names.size(), 50u);
  const std::vector<std::string> junk = {
      "",           "-",   "--",    "---", "-x",       "--bogus",  "--mass=",
      "--mass=0.1", "=",   "-1",    "x",   "\xff\xfe", "\xc3\xa9", "--\xe2\x80\x94mass",
      "--MASS",     "-h2", "--out", "\t",  " 1",       "1 ",       "--camera="};
  const std::vector<std::string> values = {"0",
                                           "1",
                                           "-1",
                                           "1.5",
                                           "0.05",
                                           "1e-9",
                                           "1e30",
                                           "1e308",
                                           "1e309",
                                           "-1e309",
                                           "nan",
                                           "NaN",
                                           "inf",
                                           "-inf",
                                           "",
                                           "0x10",
                                           "1,2",
                                           "1,0.8",
                                           "0.1,0.1",
                                           "1,2,3",
                                           "0.05,0.04,0.2",
                                           "0,0,0,0,0,0",
                                           ",",
                                           "1,,2",
                                           "1;2",
                                           "sphere",
                                           "box",
                                           "cylinder",
                                           "ellipsoid",
                                           "hold",
                                           "rotate",
                                           "waypoints",
                                           "paper",
                                           "none",
                                           "general",
                                           "carry",
                                           "THJ5=-1,1.5",
                                           "THJ5=1,-1",
                                           "FFJ9=0,1",
                                           "=1,2",
                                           "\xef\xbc\x91",
                                           "\xd9\xa3",
                                           "1e-400",
                                           "+2",
                                           "--",
                                           "0.002,5",
                                           "2,1,0.25",
                                           "30,0.05",
                                           "0.001,0,0,0,0,0.1,1;0,0,0,0,0,0,1",
                                           "9007199254740993",
                                           "18446744073709551616",
                                           "00001"};
  std::mt19937_64 rng(20260611);
  const auto pick = [&rng](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  const auto number = [&rng]() {
    std::ostringstream s;
    switch (rng() % 4) {
      case 0:
        s << std::uniform_real_distribution<double>(-1, 1)(rng);
        break;
      case 1:
        s << std::uniform_real_distribution<double>(0, 0.1)(rng);
        break;
      case 2:
        s << long(rng() % 2001) - 1000;
        break;
      default:
        s << std::ldexp(1.0, int(rng() % 2000) - 1000);
    }
    return s.str();
  };
  long accepted = 0, refused = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::vector<std::string> args;
    const int n = int(rng() % 12);
    for (int k = 0; k < n; ++k) {
      const unsigned what = unsigned(rng() % 10);
      if (what < 5) {
        args.push_back(pick(names));
      } else if (what < 6) {
        args.push_back(pick(junk));
      } else if (what < 8) {
        args.push_back(pick(values));
      } else {
        std::string v = number();
        for (int more = int(rng() % 7); more > 0; --more) v += "," + number();
        args.push_back(v);
      }
    }
    ExperimentOptions config;
    ParsedArgs r;
    std::string line;
    for (const auto& a : args) line += " '" + a + "'";
    ASSERT_NO_THROW(r = parseExperimentArgs(args, config)) << line;
    if (r.help || r.markdown) continue;
    if (r.ok) {
      ++accepted;
      const auto problems =
          inhand_sim::validate(config, r.extreme ? inhand_sim::OptionBounds::kDomain : inhand_sim::OptionBounds::kRig);
      EXPECT_TRUE(problems.empty()) << line << ": " << problems.front();
    } else {
      ++refused;
      EXPECT_FALSE(r.error.empty()) << line;
    }
  }
  RecordProperty("accepted", std::to_string(accepted));
  EXPECT_GT(accepted, 100) << "the fuzz reaches valid command lines too";
  EXPECT_GT(refused, 1000);
}

// Valid options in random orders and repeats (a campaign's trial with its
// --demo-args) parse, and the last of a repeated option wins.
TEST(ExperimentCli, FuzzValidOptionsInAnyOrderParse) {
  const std::vector<std::vector<std::string>> valid = {{"--mass", "0.167258"},
                                                       {"--friction", "0.438419,0.350735"},
                                                       {"--grip", "1.5"},
                                                       {"--noise", "0.005,0.3"},
                                                       {"--noise", "paper"},
                                                       {"--seed", "1000132"},
                                                       {"--kpp", "0.2"},
                                                       {"--servo", "8,0.06"},
                                                       {"--offset", "-0.0045,-0.0032,-0.0019,0.074,0.034,0.056"},
                                                       {"--dropout", "0.002,5"},
                                                       {"--camera"},
                                                       {"--camera", "60,0.033"},
                                                       {"--camera-noise", "0.002,0.01"},
                                                       {"--tactile"},
                                                       {"--paper-law"},
                                                       {"--feedforward"},
                                                       {"--release-grip", "2,1,0.25"},
                                                       {"--load-gains", "100,1000,5"},
                                                       {"--stale", "0.5,20"},
                                                       {"--impulse", "0.3,0.001,0,-0.002"},
                                                       {"--add-mass", "0.4,0.05"},
                                                       {"--stuck", "4,0.2,0.5"},
                                                       {"--joint-limit", "THJ5=-1.0472,1.5"},
                                                       {"--grasp-on-pose", "replan"},
                                                       {"--rigid-reject", "1"}};
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::string> args;
    double last_mass = ExperimentOptions{}.sim.object.mass;
    for (int k = int(rng() % 10); k >= 0; --k) {
      const auto& option = valid[rng() % valid.size()];
      args.insert(args.end(), option.begin(), option.end());
      if (rng() % 3 == 0) {
        last_mass = 0.001 + 0.5 * double(rng() % 1000) / 1000;
        std::ostringstream m;
        m.precision(17);
        m << last_mass;
        args.insert(args.end(), {"--mass", m.str()});
      } else if (option[0] == "--mass") {
        last_mass = 0.167258;
      }
    }
    ExperimentOptions config;
    const ParsedArgs r = parseExperimentArgs(args, config);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(config.sim.object.mass, last_mass);
    EXPECT_TRUE(inhand_sim::validate(config).empty());
  }
}

}  // namespace
