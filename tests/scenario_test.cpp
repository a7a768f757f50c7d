// core/scenario: parsing, presets, overrides and errors that name the field.
#include "core/scenario.hpp"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarm {
namespace {

std::string errors_of(const std::string& yaml) {
  try {
    Scenario s = parse_scenario_yaml(yaml, "test.yaml");
    check(s);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ShippedScenariosAreValid) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(SWARM_SOURCE_DIR "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario_file(e.path().string());
    EXPECT_TRUE(validate(s).empty()) << e.path();
    EXPECT_EQ(s.name(), e.path().stem().string());
    ++n;
  }
  EXPECT_GE(n, 15);
}

TEST(Scenario, Chapter5Set1IsTable52Set1) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  EXPECT_EQ(s.robots().count(), 24u);
  EXPECT_EQ(s.arena().width_m(), 10);
  EXPECT_EQ(s.resources().count(), 384u);
  EXPECT_EQ(s.depots().count(), 4u);
  EXPECT_EQ(s.stop().collected_fraction(), 0.88);
  const auto tiers = effective_clusters(s);
  ASSERT_EQ(tiers.size(), 3u);  // 8 x 16, 32 x 4, 128 x 1 (ch. 5.6)
  EXPECT_EQ(tiers[0].count * tiers[0].size, 128u);
  EXPECT_EQ(tiers[1].count, 32u);
  EXPECT_EQ(tiers[2].count, 128u);
  // Each cell takes the research code's set for it (params/ch5-set1/): static zones on
  // partially clustered resources, Static_MPFA/experiments/Powerlaw_static_MPFA_10by10.xml.
  ASSERT_EQ(s.parameter_sets_size(), 15);
  const ForagingParams p = foraging_params(s);
  EXPECT_DOUBLE_EQ(p.p_switch_to_search, 0.789084171088);
  EXPECT_DOUBLE_EQ(p.lambda_pd, 0.266650859406);
  EXPECT_NEAR(p.sigma, 10.5223357671 * kPi / 180, 1e-11);  // degrees in the XML
  Scenario cpfa = s;
  cpfa.set_algorithm(scenario::CPFA);
  cpfa.mutable_resources()->set_distribution(scenario::RANDOM);
  EXPECT_DOUBLE_EQ(foraging_params(cpfa).p_switch_to_search, 0.878073599953);
  // The file's own values win over the table; a cell without a set takes the shipped one.
  cpfa.mutable_parameters()->set_rate_of_pheromone_decay(0.5);
  EXPECT_DOUBLE_EQ(foraging_params(cpfa).lambda_pd, 0.5);
  EXPECT_DOUBLE_EQ(foraging_params(cpfa).lambda_sf, 8.74013239164);
  cpfa.set_algorithm(scenario::MPFA_CENTRAL);
  EXPECT_DOUBLE_EQ(foraging_params(cpfa).p_switch_to_search, kDynamicMpfaSet.p_switch_to_search);
}

TEST(Scenario, ParameterTablesNameTheirSourceAndCoverTheirCells) {
  for (const char* table : {"ch5-set1", "ch5-set2", "ch5-set3", "ch5-set4"}) {
    Scenario s = default_scenario();
    load_parameter_table(s, std::string(SWARM_SOURCE_DIR "/scenarios/params/") + table);
    EXPECT_GE(s.parameter_sets_size(), 6) << table;
    for (const auto& set : s.parameter_sets()) {
      EXPECT_NE(set.source().find("@1af9bc0:"), std::string::npos) << table;
      EXPECT_TRUE(set.parameters().has_rate_of_pheromone_decay()) << table;
      EXPECT_LT(set.parameters().uninformed_search_variation_rad(), kPi / 2) << table;  // radians
    }
  }
  Scenario s = default_scenario();
  EXPECT_THROW(load_parameter_table(s, "/nonexistent"), ScenarioError);
}

// Chapter 4 has no research code: its sets per swarm size come from this project's GA, each
// with the command that made it and every generation beside it.
TEST(Scenario, Chapter7ConfigurationsTakeTheCpfaSetsEvolvedForThem) {
  for (int c = 1; c <= 4; ++c) {
    const std::string name = "ch7-config" + std::to_string(c);
    Scenario s = load_scenario_file(std::string(SWARM_SOURCE_DIR "/scenarios/") + name + ".yaml");
    ASSERT_EQ(s.parameter_sets_size(), 1) << name;
    const auto& set = s.parameter_sets(0);
    EXPECT_EQ(set.algorithm(), scenario::CPFA);
    EXPECT_EQ(set.distribution(), s.resources().distribution()) << name;
    EXPECT_NE(set.source().find("swarm evolve scenarios/" + name + ".yaml --algorithm cpfa"),
              std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(std::string(SWARM_SOURCE_DIR "/scenarios/params/") + name +
                                        "/cpfa-generations.csv"));
    Scenario cell = s;
    cell.set_algorithm(scenario::CPFA);
    EXPECT_EQ(foraging_params(cell).lambda_sf, set.parameters().rate_of_site_fidelity()) << name;
  }
}

// Each swarm size (4 to 64 robots) and each target count (128 to 2048) of chapter 4 takes the
// two sets this project's GA evolved for it.
TEST(Scenario, Chapter4SizesAndTargetCountsTakeTheSetsEvolvedForThem) {
  int tables = 0;
  for (const auto& e : std::filesystem::directory_iterator(SWARM_SOURCE_DIR "/scenarios/params")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("ch4-scalability-r", 0) != 0 && name.rfind("ch4-adaptation-t", 0) != 0) continue;
    ++tables;
    Scenario s = load_scenario_file(std::string(SWARM_SOURCE_DIR "/scenarios/") + name + ".yaml");
    ASSERT_EQ(s.parameter_sets_size(), 2) << name;
    // ours: the ch. 5 code's steps let a crowd of 64 hold searching robots for good
    EXPECT_EQ(s.robots().search_step_patience(), 3) << name;
    for (const auto& set : s.parameter_sets()) {
      const std::string alg = algorithm_name(set.algorithm());
      EXPECT_NE(set.source().find("swarm evolve scenarios/" + name + ".yaml --algorithm " + alg),
                std::string::npos);
      EXPECT_TRUE(std::filesystem::exists(e.path() / (alg + "-generations.csv")))
          << name << " " << alg;
      Scenario cell = s;
      cell.set_algorithm(set.algorithm());
      EXPECT_EQ(foraging_params(cell).lambda_lp, set.parameters().rate_of_laying_pheromone())
          << name << " " << alg;
      EXPECT_EQ(foraging_params(cell).sigma, set.parameters().uninformed_search_variation_rad())
          << name << " " << alg;
    }
  }
  EXPECT_EQ(tables, 10);
}

// "Collected" as each chapter's code counted it: chapters 3 and 4 came from iAnt-ARGoS
// lukey_development, whose PostExperiment counts every target off the ground; the chapter 5-6
// code's score rises at a delivery, and so does the text's count.
TEST(Scenario, ChaptersThreeAndFourCountPickupsTheOthersDeliveries) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(SWARM_SOURCE_DIR "/scenarios")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const Scenario s = load_scenario_file(e.path().string());
    const bool iant = name.rfind("ch3-", 0) == 0 || name.rfind("ch4-", 0) == 0;
    EXPECT_EQ(s.metrics().collected(), iant ? scenario::PICKED_UP : scenario::DELIVERED) << name;
  }
  EXPECT_GT(files, 20);
  EXPECT_EQ(default_scenario().metrics().collected(), scenario::DELIVERED);
  EXPECT_NE(errors_of("metrics: {collected: carried}").find("metrics.collected: unknown value"),
            std::string::npos)
      << errors_of("metrics: {collected: carried}");
}

TEST(Scenario, PowerLawPresetForChapter3) {
  Scenario s = default_scenario();
  s.mutable_resources()->set_count(256);
  const auto tiers = effective_clusters(s);  // 1 x 64, 4 x 16, 16 x 4, 64 x 1
  ASSERT_EQ(tiers.size(), 4u);
  for (const auto& t : tiers) EXPECT_EQ(t.count * t.size, 64u);
  EXPECT_EQ(tiers[0].size, 64u);
  EXPECT_EQ(tiers[0].columns, 8u);
  s.mutable_resources()->set_distribution(scenario::CLUSTERED);
  s.mutable_resources()->set_count(384);
  const auto piles = effective_clusters(s);  // ch. 5: 6 x 64
  ASSERT_EQ(piles.size(), 1u);
  EXPECT_EQ(piles[0].count, 6u);
}

TEST(Scenario, UnknownFieldIsNamedWithItsLine) {
  const std::string e = errors_of("robots:\n  cuont: 3\n");
  EXPECT_NE(e.find("robots.cuont"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown field"), std::string::npos) << e;
  EXPECT_NE(e.find("test.yaml:2"), std::string::npos) << e;
}

TEST(Scenario, WrongTypesAreNamed) {
  EXPECT_NE(
      errors_of("robots: {count: many}").find("robots.count: expected a non-negative integer"),
      std::string::npos);
  EXPECT_NE(errors_of("arena: {width_m: wide}").find("arena.width_m: expected a finite number"),
            std::string::npos);
  EXPECT_NE(errors_of("resources: {replenish: perhaps}").find("resources.replenish"),
            std::string::npos);
  EXPECT_NE(errors_of("algorithm: ant_colony").find("algorithm: unknown value 'ant_colony'"),
            std::string::npos);
  EXPECT_NE(errors_of("robots: 12").find("robots: expected a mapping"), std::string::npos);
}

TEST(Scenario, ImpossibleValuesAreNamed) {
  EXPECT_NE(errors_of("robots: {count: -3}").find("robots.count"), std::string::npos);
  EXPECT_NE(errors_of("robots: {count: 0}").find("robots.count: must be at least 1"),
            std::string::npos);
  EXPECT_NE(errors_of("parameters: {probability_of_switching_to_search: 1.5}")
                .find("parameters.probability_of_switching_to_search"),
            std::string::npos);
  EXPECT_NE(errors_of("depots: {count: 1, placement: explicit, positions: [{x: 20, y: 0}]}")
                .find("depots.positions[0]"),
            std::string::npos);
  EXPECT_NE(errors_of("resources: {distribution: random, count: 100000}").find("resources.count"),
            std::string::npos);
  EXPECT_NE(errors_of("resources: {count: 100, clusters: [{count: 2, size: 16}]}")
                .find("resources.clusters: hold 32 resources but resources.count is 100"),
            std::string::npos);
  EXPECT_NE(errors_of("arena: {width_m: -10}").find("arena.width_m"), std::string::npos);
  EXPECT_NE(errors_of("timing: {tick_rate_hz: 0}").find("timing.tick_rate_hz"), std::string::npos);
}

TEST(Scenario, EveryProblemIsReportedAtOnce) {
  const std::string e = errors_of("robots: {count: 0}\nstop: {duration_s: -1}\n");
  EXPECT_NE(e.find("robots.count"), std::string::npos);
  EXPECT_NE(e.find("stop.duration_s"), std::string::npos);
}

// Issue 26's inputs, each once accepted, run with defaults, or failing after the run.
TEST(Scenario, NoScenarioDuplicateKeysAndDeepNestingAreNamed) {
  EXPECT_NE(errors_of("").find("holds no scenario"), std::string::npos);
  EXPECT_NE(errors_of("# only a comment\n").find("holds no scenario"), std::string::npos);
  EXPECT_NE(errors_of("name: a\nname: b\n").find("test.yaml:2: name: given twice"),
            std::string::npos);
  EXPECT_NE(errors_of("robots: {count: 3, count: 4}").find("robots.count: given twice"),
            std::string::npos);
  std::string deep = "a:\n";
  for (int i = 1; i <= 500; ++i) deep += std::string(2 * i, ' ') + "b:\n";
  EXPECT_NE(errors_of(deep).find("nested more than 32 levels"), std::string::npos)
      << errors_of(deep);
  EXPECT_NE(
      errors_of("a: " + std::string(500, '[') + std::string(500, ']')).find("nested more than 32"),
      std::string::npos);
  EXPECT_EQ(errors_of("name: \"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\"\n"),
            "");  // in a string: text
  EXPECT_NE(errors_of(std::string((1 << 20) + 1, '#')).find("a scenario may have"),
            std::string::npos);
}

TEST(Scenario, TheNameIsOnePlainUtf8Component) {
  EXPECT_NE(errors_of("name: \"a\xff\"").find("name: is not valid UTF-8"), std::string::npos);
  EXPECT_NE(errors_of("name: \"\xc0\xaf\"").find("name: is not valid UTF-8"),
            std::string::npos);  // overlong '/'
  EXPECT_NE(errors_of("name: ../../escaped/x").find("name: must not hold '/'"), std::string::npos);
  EXPECT_NE(errors_of("name: ..").find("name: must not be"), std::string::npos);
  EXPECT_NE(errors_of("name: \"a\\tb\"").find("control characters"), std::string::npos);
  EXPECT_NE(errors_of("description: \"\xed\xa0\x80\"").find("description: is not valid UTF-8"),
            std::string::npos);  // a surrogate
  EXPECT_EQ(errors_of("name: \"ch5-d\xc3\xa9p\xc3\xb4ts \xe2\x86\x92 \xf0\x9f\x90\x9c\"\n"), "");
}

TEST(Scenario, ZeroResourcesAndRobotsThatCannotFitAreNamed) {
  const std::string zero = errors_of("resources: {count: 0}");
  EXPECT_NE(zero.find("resources.count: must be at least 1"), std::string::npos) << zero;
  EXPECT_EQ(zero.find("clusters"), std::string::npos) << zero;  // a field the file does not have
  EXPECT_NE(errors_of("robots: {count: 5000}")
                .find("robots.count: 5000 robots of radius 0.085 m do not fit"),
            std::string::npos);
  EXPECT_EQ(errors_of("robots: {count: 64}\narena: {width_m: 15, height_m: 15}\n"), "");
}

TEST(Scenario, OnlyARegularFileOfBoundedSizeIsRead) {
  auto error = [](const std::string& path) -> std::string {
    try {
      load_scenario_file(path);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  };
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarm-scenario-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_NE(error(dir.string()).find("is not a regular file (it is a directory)"),
            std::string::npos);
  EXPECT_NE(error("/dev/zero").find("is not a regular file"),
            std::string::npos);  // once grew to 15 GB
  {
    std::ofstream big(dir / "big.yaml");
    big << "name: x\n" << std::string(2 << 20, '#') << "\n";
  }
  EXPECT_NE(error((dir / "big.yaml").string()).find("has more than 1048576 bytes"),
            std::string::npos);
  EXPECT_NE(error((dir / "none.yaml").string()).find("cannot open the scenario file"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Scenario, MalformedYamlIsAnError) {
  EXPECT_NE(errors_of("robots: {count: 3\n").find("malformed YAML"), std::string::npos);
}

TEST(Scenario, OverridesReplaceTheFile) {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  Overrides o;
  o.algorithm = "cpfa";
  o.distribution = "clustered";
  o.robots = 12;
  o.depots = 8;
  o.duration_s = 60;
  o.seed = 9;
  apply_overrides(s, o);
  EXPECT_EQ(s.algorithm(), scenario::CPFA);
  EXPECT_EQ(s.resources().distribution(), scenario::CLUSTERED);
  EXPECT_EQ(s.resources().clusters_size(), 0);  // the new distribution takes its preset
  EXPECT_EQ(s.robots().count(), 12u);
  EXPECT_EQ(s.depots().count(), 8u);
  EXPECT_EQ(s.stop().duration_s(), 60);
  EXPECT_EQ(s.seed(), 9u);
  EXPECT_TRUE(validate(s).empty());
  Overrides bad;
  bad.algorithm = "bogus";
  EXPECT_THROW(apply_overrides(s, bad), ScenarioError);
}

TEST(Scenario, YamlRoundTrip) {
  const Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-set1.yaml");
  const Scenario back = parse_scenario_yaml(to_yaml(s), "round-trip");
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(s, back)) << to_yaml(s);
}

}  // namespace
}  // namespace swarm

namespace swarm {
namespace {

// Inputs fuzz/scenario_fuzz found (fuzz/findings/): each is a clear error, never a crash, an
// escaping exception of another type or undefined behaviour.
TEST(ScenarioFuzzFindings, NonScalarKeysHugeAreasAndSubnormalsAreErrors) {
  EXPECT_THROW(parse_scenario_yaml("{[a]: 1}\n", "key.yaml"), ScenarioError);
  EXPECT_THROW(parse_scenario_yaml("robots: {? {x: 1} : 2}\n", "key.yaml"), ScenarioError);
  // 1e20 m: the "at most about N resources" message must not convert an out-of-range double.
  const Scenario wide =
      parse_scenario_yaml("arena: {width_m: 1e20, height_m: 1e20}\n", "wide.yaml");
  EXPECT_NO_THROW(validate(wide));
  // 0x1p-1074 parses without ERANGE, but what to_yaml writes for it (5e-324) would not parse.
  EXPECT_THROW(parse_scenario_yaml("arena: {width_m: 0x1p-1074}\n", "tiny.yaml"), ScenarioError);
}

}  // namespace
}  // namespace swarm
