// Every command's command line (src/app/cli.h): a help generated from its options, with
// their defaults, and a single-valued option given twice refused.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_binary.h"

namespace {

using app_test::run;

// the commands `bucketdem --help` lists
std::vector<std::string> listed_commands() {
  std::istringstream help(run("--help").output);
  std::vector<std::string> names;
  bool in_table = false;
  for (std::string line; std::getline(help, line);) {
    if (line == "commands:") in_table = true;
    else if (line.empty()) in_table = false;
    else if (in_table) names.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return names;
}

// per command, a single-valued option and a valid value of it
const std::map<std::string, std::string> kScalarOption = {
    {"run", "--threads 1"},         {"campaign", "--jobs 1"},         {"calibrate-repose", "--max-trials 2"},
    {"bench", "--steps 1"},         {"render", "--out x"},            {"imgdiff", "--tolerance 3"},
    {"compare", "--out x"},         {"synthesize", "--seed 1"},       {"diagnose", "--max-effects 1"},
    {"calibrate", "--max-runs 1"},  {"diagnose-campaign", "--max-effects 1"}, {"shear", "--threads 1"},
    {"step-check", "--steps 1"},
};

TEST(CommandLine, TheCommandTableListsEveryCommand) {
  const std::vector<std::string> names = listed_commands();
  EXPECT_EQ(names.size(), kScalarOption.size() + 1) << "keys has no options; every other command has one here";
  for (const std::string& name : names)
    EXPECT_TRUE(kScalarOption.contains(name) || name == "keys") << name << ": add it to kScalarOption";
}

TEST(CommandLine, EveryHelpShowsTheUsageTheOptionsAndTheirDefaults) {
  for (const std::string& name : listed_commands()) {
    const app_test::Result r = run(name + " --help");
    EXPECT_EQ(r.code, 0) << name;
    EXPECT_NE(r.output.find("usage: bucketdem " + name), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Exit codes"), std::string::npos) << r.output;
    if (name != "keys") {  // keys takes scene files only
      EXPECT_NE(r.output.find("default "), std::string::npos) << name << ":\n" << r.output;
      const std::string option = kScalarOption.at(name);
      EXPECT_NE(r.output.find(option.substr(0, option.find(' '))), std::string::npos) << name;
    }
  }
}

TEST(CommandLine, HelpShowsDefaultsAndRangesFromTheDeclaredOptions) {
  const std::string help = run("diagnose --help").output;
  EXPECT_NE(help.find("in [1, 100]; default 3)"), std::string::npos) << "--probe-piles:\n" << help;
  const std::string repose = run("calibrate-repose --help").output;
  EXPECT_NE(repose.find("in (0, 90); default 31)"), std::string::npos) << "--target-deg:\n" << repose;
}

TEST(CommandLine, ASingleValuedOptionGivenTwiceIsRefused) {
  for (const auto& [name, option] : kScalarOption) {
    const app_test::Result r = run(name + " " + option + " " + option);
    EXPECT_EQ(r.code, 2) << name << ": " << r.output;
    const std::string first_line = r.output.substr(0, r.output.find('\n'));
    EXPECT_EQ(first_line, "bucketdem " + name + ": option '" + option.substr(0, option.find(' ')) + "' given twice")
        << r.output;
  }
}

TEST(CommandLine, RepeatableOptionsTakeOneValueEachTime) {
  // two --measured and one RUN_DIR: had --measured taken the run too, RUN_DIR would be missing (exit 2)
  const app_test::Result r = run("compare --measured /nowhere/a.csv --measured /nowhere/b.csv /nowhere/run");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("/nowhere/a.csv"), std::string::npos) << r.output;
}

TEST(CommandLine, AnIntegerIsReadInDecimalOnly) {
  const std::string png = std::string(BUCKETDEM_SOURCE_DIR) + "/docs/render_snapshot.png";
  const std::string same = "imgdiff " + png + " " + png + " --tolerance ";
  const app_test::Result leading_zero = run(same + "010");
  EXPECT_EQ(leading_zero.code, 0) << leading_zero.output;
  EXPECT_NE(leading_zero.output.find("(tolerance 10)"), std::string::npos) << "not octal 8:\n" << leading_zero.output;
  for (const char* value : {"0x10", "1e1", "+5", "5.0", "' 5'"}) {
    const app_test::Result r = run(same + value);
    EXPECT_EQ(r.code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find("bucketdem imgdiff: --tolerance: expects an integer in [0, 255], got '"), std::string::npos)
        << r.output;
  }
}

TEST(CommandLine, ANumberMustBeFiniteAndInItsRange) {
  for (const char* value : {"nan", "inf", "-1", "1e999", "x", "''"}) {
    const app_test::Result r = run(std::string("calibrate-repose scene.yaml --tolerance-deg ") + value);
    EXPECT_EQ(r.code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find("--tolerance-deg: expects a number > 0, got '"), std::string::npos) << r.output;
  }
}

}  // namespace
