#include "scene/config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <ctime>

#include "scene/input_error.h"
#include "error_message.h"
#include "temp_dir.h"

namespace {

using scene::Config;
using scene::InputError;
using scene::Range;
using scene_test::TempDir;

using scene_test::error_of;

TEST(Config, ReadsTypedValuesAndDefaults) {
  const Config cfg = Config::parse(
      "bucket:\n"
      "  friction_deg: 30\n"
      "  width_m: 0.31\n"
      "  enabled: true\n"
      "  name: front\n"
      "  offset_m: [0.1, 0.0, -0.2]\n"
      "seed: 42\n"
      "sizes_m: [0.01, 0.02]\n",
      "demo.yaml");
  EXPECT_EQ(cfg.get<double>("bucket.friction_deg", 35.0, Range{0, 60}, "deg"), 30.0);
  EXPECT_EQ(cfg.get<double>("bucket.width_m", 1.0), 0.31);
  EXPECT_EQ(cfg.get<double>("bucket.missing_m", 1.5), 1.5);
  EXPECT_TRUE(cfg.get<bool>("bucket.enabled", false));
  EXPECT_EQ(cfg.get<std::string>("bucket.name", ""), "front");
  EXPECT_EQ(cfg.get<dem::Vec3>("bucket.offset_m", dem::Vec3::Zero()), dem::Vec3(0.1, 0.0, -0.2));
  EXPECT_EQ(cfg.get<std::uint64_t>("seed", 1), 42u);
  EXPECT_EQ(cfg.get<std::vector<double>>("sizes_m", {}), (std::vector<double>{0.01, 0.02}));
  EXPECT_EQ(cfg.section("bucket").get<double>("width_m", 0.0), 0.31);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(Config, WrongTypeNamesFileLineColumnAndPath) {
  const Config cfg = Config::parse("bucket:\n  friction_deg: abc\n", "scenes/demo.yaml");
  EXPECT_EQ(error_of([&] { cfg.get<double>("bucket.friction_deg", 35.0, Range{0, 60}, "deg"); }),
            "scenes/demo.yaml:2:17: bucket.friction_deg: expected a number in [0, 60], got \"abc\"");
}

TEST(Config, OutOfRangeIsAnError) {
  const Config cfg = Config::parse("bucket:\n  friction_deg: 75\n  dt_s: 0\n", "demo.yaml");
  EXPECT_EQ(error_of([&] { cfg.get<double>("bucket.friction_deg", 35.0, Range{0, 60}); }),
            "demo.yaml:2:17: bucket.friction_deg: expected a number in [0, 60], got \"75\"");
  EXPECT_EQ(error_of([&] { cfg.get<double>("bucket.dt_s", 1e-4, Range::positive()); }),
            "demo.yaml:3:9: bucket.dt_s: expected a number in (0, inf), got \"0\"");
}

TEST(Config, IntegersBooleansAndQuotedNumbersAreStrict) {
  const Config cfg = Config::parse("threads: 2.5\nflag: maybe\nmass_kg: \"12\"\ncount: -3\n", "a.yaml");
  EXPECT_NE(error_of([&] { cfg.get<int>("threads", 1); }).find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of([&] { cfg.get<bool>("flag", false); }).find("expected true or false"), std::string::npos);
  EXPECT_NE(error_of([&] { cfg.get<double>("mass_kg", 1.0); }).find("the string \"12\""), std::string::npos);
  EXPECT_NE(error_of([&] { cfg.get<std::uint64_t>("count", 1); }).find("a.yaml:4:8: count"), std::string::npos);
  EXPECT_EQ(cfg.get<int>("count", 1), -3);
}

TEST(Config, ListElementErrorsNameTheIndex) {
  const Config cfg = Config::parse("sizes_m: [0.01, x, 0.03]\n", "a.yaml");
  EXPECT_EQ(error_of([&] { cfg.get<std::vector<double>>("sizes_m", {}, Range::positive()); }),
            "a.yaml:1:17: sizes_m[1]: expected a number in (0, inf), got \"x\"");
}

TEST(Config, MissingRequiredKeyNamesTheEnclosingMap) {
  const Config cfg = Config::parse("pile:\n  height_m: 0.3\n", "pile.yaml");
  EXPECT_EQ(error_of([&] { cfg.require<double>("pile.width_m", Range::positive(), "m"); }),
            "pile.yaml:2:3: pile.width_m: missing required key (a number in (0, inf))");
  EXPECT_EQ(cfg.require<double>("pile.height_m"), 0.3);
}

TEST(Config, UnknownKeySuggestsTheClosestKnownKey) {
  const Config cfg = Config::parse("bucket:\n  friction_deg: 30\n  widht_m: 0.3\nbuckt_extra: 1\n", "demo.yaml");
  cfg.get<double>("bucket.friction_deg", 35.0);
  cfg.get<double>("bucket.width_m", 0.31);
  cfg.get<double>("bucket_extra", 0.0);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }),
            "demo.yaml:3:3: bucket.widht_m: unknown key (did you mean bucket.width_m?)\n"
            "demo.yaml:4:1: buckt_extra: unknown key (did you mean bucket_extra?)");
}

TEST(Config, UnknownSectionIsReportedOnceWithSuggestion) {
  const Config cfg = Config::parse("buckt:\n  friction_deg: 30\n", "demo.yaml");
  cfg.get<double>("bucket.friction_deg", 35.0);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }), "demo.yaml:1:1: buckt: unknown key (did you mean bucket?)");
}

TEST(Config, KeyInTheWrongSectionSuggestsWhereItBelongs) {
  const Config cfg = Config::parse("friction_deg: 30\n", "demo.yaml");
  cfg.get<double>("bucket.friction_deg", 35.0);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }),
            "demo.yaml:1:1: friction_deg: unknown key (did you mean bucket.friction_deg?)");
}

TEST(Config, DuplicateKeyIsAnError) {
  EXPECT_EQ(error_of([] { Config::parse("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3:1: a: duplicate key (first written at d.yaml:1:1)");
}

TEST(Config, ChoiceSuggestsNearMiss) {
  const Config cfg = Config::parse("kind: operater\n", "t.yaml");
  const std::array<std::string, 2> kinds{"operator", "csv"};
  EXPECT_EQ(error_of([&] { cfg.get_choice("kind", "operator", kinds); }),
            "t.yaml:1:7: kind: expected one of operator | csv, got \"operater\" (did you mean operator?)");
}

TEST(Config, ListOfMapsChecksEachItem) {
  const Config cfg = Config::parse(
      "walls:\n"
      "  - friction_deg: 20\n"
      "  - friction_deg: 25\n"
      "    frictoin_deg: 1\n",
      "w.yaml");
  const auto walls = cfg.list("walls");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[1].get<double>("friction_deg", 0.0), 25.0);
  walls[0].get<double>("friction_deg", 0.0);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }),
            "w.yaml:4:5: walls[1].frictoin_deg: unknown key (did you mean walls[1].friction_deg?)");
}

TEST(Config, RecordsTheSchemaForDocumentation) {
  const Config cfg = Config::parse("{}", "x.yaml");
  cfg.get<double>("bucket.friction_deg", 35.0, Range{0, 60}, "deg", "bucket-particle friction angle");
  EXPECT_THROW(cfg.require<int>("threads", Range::at_least(1)), InputError);
  const auto docs = cfg.documented_keys();
  ASSERT_EQ(docs.size(), 2u);
  EXPECT_EQ(docs[0].path, "bucket.friction_deg");
  EXPECT_EQ(docs[0].default_value, "35");
  EXPECT_EQ(docs[0].range, "[0, 60]");
  EXPECT_EQ(docs[0].unit, "deg");
  EXPECT_FALSE(docs[0].required);
  EXPECT_TRUE(docs[1].required);
  EXPECT_EQ(docs[1].range, "[1, inf)");
}

TEST(ConfigFiles, ExtendsChainDeepMergesWithChildWinning) {
  TempDir dir;
  dir.write("common/soil.yaml", "soil:\n  friction_deg: 35\n  density_kg_m3: 2400\nbin:\n  width_m: 0.6\n");
  dir.write("base.yaml", "extends: common/soil.yaml\nsoil:\n  friction_deg: 33\n");
  const auto scene = dir.write("scenes/run.yaml", "extends: ../base.yaml\nsoil:\n  friction_deg: 31\n");
  const Config cfg = Config::load(scene);
  EXPECT_EQ(cfg.get<double>("soil.friction_deg", 0.0), 31.0);
  EXPECT_EQ(cfg.get<double>("soil.density_kg_m3", 0.0), 2400.0);
  EXPECT_EQ(cfg.get<double>("bin.width_m", 0.0), 0.6);
  EXPECT_EQ(cfg.files().size(), 3u);
  // each value keeps the file it came from
  EXPECT_EQ(cfg.origin("soil.friction_deg").file, scene.lexically_normal().string());
  EXPECT_EQ(cfg.origin("bin.width_m").file, (dir.path() / "common/soil.yaml").lexically_normal().string());
  EXPECT_EQ(cfg.origin("bin.width_m").line, 5);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(ConfigFiles, ErrorsInABaseFileNameTheBaseFile) {
  TempDir dir;
  const auto base = dir.write("base.yaml", "soil:\n  friction_deg: steep\n");
  const auto scene = dir.write("run.yaml", "extends: base.yaml\n");
  const Config cfg = Config::load(scene);
  EXPECT_EQ(error_of([&] { cfg.get<double>("soil.friction_deg", 35.0, Range{0, 60}); }),
            base.lexically_normal().string() + ":2:17: soil.friction_deg: expected a number in [0, 60], got \"steep\"");
}

TEST(ConfigFiles, MissingIncludeNamesTheIncludingFileAndLine) {
  TempDir dir;
  const auto scene = dir.write("run.yaml", "soil:\n  friction_deg: 31\nextends: nowhere.yaml\n");
  const std::string message = error_of([&] { Config::load(scene); });
  EXPECT_EQ(message.rfind(scene.lexically_normal().string() + ":3:10: extends: cannot open 'nowhere.yaml'", 0), 0u)
      << message;
}

TEST(ConfigFiles, IncludeCycleIsDetected) {
  TempDir dir;
  dir.write("a.yaml", "extends: b.yaml\n");
  dir.write("b.yaml", "extends: c.yaml\n");
  dir.write("c.yaml", "extends: a.yaml\n");
  const std::string message = error_of([&] { Config::load(dir.path() / "a.yaml"); });
  EXPECT_NE(message.find("cycle of included files: a.yaml -> b.yaml -> c.yaml -> a.yaml"), std::string::npos)
      << message;
  EXPECT_NE(message.find("c.yaml:1:10: extends"), std::string::npos) << message;
}

TEST(ConfigFiles, MissingSceneAndSyntaxErrors) {
  TempDir dir;
  EXPECT_NE(error_of([&] { Config::load(dir.path() / "absent.yaml"); }).find("absent.yaml: cannot open"),
            std::string::npos);
  const auto bad = dir.write("bad.yaml", "a: [1, 2\n");
  EXPECT_NE(error_of([&] { Config::load(bad); }).find("YAML syntax error"), std::string::npos);
}

TEST(ConfigFiles, SetOverridesWinAndNameTheCommandLine) {
  TempDir dir;
  const auto scene = dir.write("run.yaml", "bucket:\n  friction_deg: 31\n");
  const std::vector<std::string> sets{"bucket.friction_deg=25", "pile.sizes_m=[0.01, 0.02]", "bucket.lip_m=oops"};
  const Config cfg = Config::load(scene, sets);
  EXPECT_EQ(cfg.get<double>("bucket.friction_deg", 35.0), 25.0);
  EXPECT_EQ(cfg.get<std::vector<double>>("pile.sizes_m", {}), (std::vector<double>{0.01, 0.02}));
  EXPECT_EQ(error_of([&] { cfg.get<double>("bucket.lip_m", 0.1); }),
            "command line --set bucket.lip_m: bucket.lip_m: expected a number, got \"oops\"");
}

TEST(ConfigFiles, BadSetArguments) {
  TempDir dir;
  const auto scene = dir.write("run.yaml", "bucket:\n  friction_deg: 31\n");
  const std::vector<std::string> no_equals{"bucket.friction_deg"};
  EXPECT_NE(error_of([&] { Config::load(scene, no_equals); }).find("expected key.path=value"), std::string::npos);
  const std::vector<std::string> through_scalar{"bucket.friction_deg.x=1"};
  EXPECT_NE(error_of([&] { Config::load(scene, through_scalar); }).find("not a map"), std::string::npos);
  const std::vector<std::string> unknown{"bucket.frictin_deg=20"};
  const Config cfg = Config::load(scene, unknown);
  cfg.get<double>("bucket.friction_deg", 35.0);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }),
            "command line --set bucket.frictin_deg: bucket.frictin_deg: unknown key (did you mean "
            "bucket.friction_deg?)");
}

TEST(ConfigFiles, FilesResolveRelativeToTheFileThatNamesThem) {
  TempDir dir;
  dir.write("assets/bucket.obj", "o x\n");
  dir.write("base.yaml", "bucket:\n  mesh: assets/bucket.obj\n  missing: assets/nothing.obj\n");
  const auto scene = dir.write("scenes/run.yaml", "extends: ../base.yaml\n");
  const Config cfg = Config::load(scene);
  EXPECT_EQ(cfg.require_file("bucket.mesh"), (dir.path() / "assets/bucket.obj").lexically_normal());
  const std::string message = error_of([&] { cfg.get_file("bucket.missing"); });
  EXPECT_EQ(message.rfind((dir.path() / "base.yaml").lexically_normal().string() +
                              ":3:12: bucket.missing: cannot find the file 'assets/nothing.obj'",
                          0),
            0u)
      << message;
  EXPECT_FALSE(cfg.get_file("bucket.none").has_value());
}

TEST(ConfigFiles, CanonicalTextIgnoresOriginAndOrder) {
  const Config a = Config::parse("b: 1\na:\n  y: [1, 2]\n  x: \"s\"\n", "a.yaml");
  const Config b = Config::parse("a: {x: \"s\", y: [1, 2]}\nb: 1\n", "b.yaml");
  const Config c = Config::parse("a: {x: \"s\", y: [1, 3]}\nb: 1\n", "c.yaml");
  EXPECT_EQ(a.canonical_text(), b.canonical_text());
  EXPECT_NE(a.canonical_text(), c.canonical_text());
}

}  // namespace

namespace {

// Aliases let a few bytes name a cycle or an exponential tree: both overflowed the stack
// or the memory while the tree was built, before any reader ran
TEST(ConfigFiles, ASelfReferencingAliasIsRefusedWithItsPlace) {
  TempDir dir;
  const auto scene = dir.write("loop.yaml", "render:\n  snapshot_times_s: &a [1, *a]\n");
  const std::string message = error_of([&] { Config::load(scene); });
  EXPECT_EQ(message.rfind(scene.string() + ":", 0), 0u) << message;
  EXPECT_NE(message.find("nested deeper than"), std::string::npos) << message;
  const std::vector<std::string> sets{"render.snapshot_times_s=&a [1, *a]"};
  const auto plain = dir.write("plain.yaml", "seed: 1\n");
  EXPECT_NE(error_of([&] { Config::load(plain, sets); }).find("command line --set render.snapshot_times_s"),
            std::string::npos);
}

TEST(ConfigFiles, AnExponentialAliasExpansionIsRefused) {
  TempDir dir;
  std::string yaml = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string name = std::to_string(i), prev = std::to_string(i - 1);
    yaml.append("a").append(name).append(": &a").append(name).append(" [");
    for (int k = 0; k < 10; ++k) yaml.append(k ? ", *a" : "*a").append(prev);
    yaml.append("]\n");
  }
  const auto scene = dir.write("laughs.yaml", yaml);  // 10^10 values once expanded
  const std::string message = error_of([&] { Config::load(scene); });
  EXPECT_NE(message.find("values once aliases are expanded"), std::string::npos) << message;
  EXPECT_EQ(message.rfind(scene.string() + ":", 0), 0u) << message;
}

TEST(ConfigFiles, ASecondYamlDocumentIsRefused) {
  TempDir dir;
  const auto scene = dir.write("two.yaml", "seed: 1\n---\nseed: 2\n");
  EXPECT_NE(error_of([&] { Config::load(scene); }).find(scene.string() + ":3: a second YAML document"),
            std::string::npos)
      << error_of([&] { Config::load(scene); });
}

// The tree was quadratic in the keys of a map (80 000 keys: 28 s) and named every
// unknown key on its own line
TEST(ConfigFiles, ManyUnknownKeysAreReadInLinearTimeAndReportedInBrief) {
  TempDir dir;
  std::string yaml = "seed: 1\n";
  for (int i = 0; i < 80000; ++i) yaml.append("unknown_").append(std::to_string(i)).append(": 1\n");
  const auto scene = dir.write("many.yaml", yaml);
  const std::clock_t t0 = std::clock();  // processor time: a loaded machine does not make it fail
  const std::string message = error_of([&] {
    const Config cfg = Config::load(scene);
    cfg.get<int>("seed", 0);
    cfg.reject_unused();
  });
  const double seconds = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  EXPECT_LT(seconds, 5.0) << "yaml-cpp alone parses it in about 0.4 s; the quadratic tree took 28 s";
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 20) << message.substr(0, 2000);
  EXPECT_NE(message.find("unknown_0: unknown key"), std::string::npos) << message.substr(0, 500);
  EXPECT_NE(message.find("... and 79980 more unknown keys"), std::string::npos) << message.substr(message.size() - 200);
}

}  // namespace
