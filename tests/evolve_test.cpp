// The GA: its operators on hand-made genomes, determinism of a whole evolution for a seed and
// any thread count, evolved parameters against random ones, and the parameters file.
#include "orchestrator/evolve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace swarm::orchestrator {
namespace {

Scenario tiny() {
  Scenario s = load_scenario_file(SWARM_SOURCE_DIR "/scenarios/ch5-small.yaml");
  s.mutable_stop()->set_duration_s(60);
  return s;
}

TEST(Ga, CrossoverTakesEachGeneFromAParentOrCopiesTheFirst) {
  Rng rng(7);
  const Genome a{0.1, 0.1, 0.1, 0.1, 1, 1, 0.1}, b{0.9, 0.9, 0.9, 0.9, 9, 9, 0.9};
  EXPECT_EQ(crossover(a, b, 0.0, rng), a);
  bool from_a = false, from_b = false;
  for (int k = 0; k < 50; ++k) {
    const Genome c = crossover(a, b, 1.0, rng);
    for (std::size_t i = 0; i < kGenes; ++i) {
      EXPECT_TRUE(c[i] == a[i] || c[i] == b[i]);
      from_a |= c[i] == a[i];
      from_b |= c[i] == b[i];
    }
  }
  EXPECT_TRUE(from_a && from_b);
}

TEST(Ga, MutationMovesBySdTimesTheDomainAndStaysInIt) {
  Rng rng(3);
  Genome g{1.0, 0.0, kPi, 0, 20, 0, 1.0};  // at the domain edges
  const Genome before = g;
  mutate(g, 0.0, 0.02, rng);
  EXPECT_EQ(g, before);  // rate 0: untouched
  double moved = 0;
  for (int k = 0; k < 200; ++k) {
    Genome h = before;
    mutate(h, 1.0, 0.02, rng);
    for (std::size_t i = 0; i < kGenes; ++i) {
      EXPECT_GE(h[i], 0.0);
      EXPECT_LE(h[i], genes()[i].max);
      moved = std::max(moved, std::abs(h[i] - before[i]) / genes()[i].max);
    }
  }
  EXPECT_GT(moved, 0.02);  // sd 0.02 D: some moves beyond one sd
  EXPECT_LT(moved, 0.2);   // but not ten
}

TEST(Ga, RouletteFavoursTheFitAndIsUniformWithoutFitness) {
  Rng rng(11);
  std::vector<int> hits(3, 0);
  for (int k = 0; k < 3000; ++k) ++hits[select({1.0, 0.0, 3.0}, rng)];
  EXPECT_EQ(hits[1], 0);
  EXPECT_NEAR(hits[2] / double(hits[0]), 3.0, 0.5);
  std::vector<int> flat(3, 0);
  for (int k = 0; k < 3000; ++k) ++flat[select({0.0, 0.0, 0.0}, rng)];
  for (int h : flat) EXPECT_NEAR(h, 1000, 150);
}

TEST(Ga, FirstGenerationFollowsTable51AndDiversityIsZeroForClones) {
  Rng rng(5);
  std::vector<Genome> pop;
  double mean_id = 0;
  for (int k = 0; k < 2000; ++k) {
    pop.push_back(random_genome(rng));
    for (std::size_t i = 0; i < kGenes; ++i) {
      EXPECT_GE(pop.back()[i], 0.0);
      EXPECT_LE(pop.back()[i], genes()[i].max);
    }
    mean_id += pop.back()[3];
  }
  EXPECT_NEAR(mean_id / 2000, 0.2, 0.02);  // lambda_id ~ Exp(mean 0.2)
  EXPECT_GT(diversity(pop), 0.1);
  EXPECT_EQ(diversity(std::vector<Genome>(5, pop[0])), 0.0);
}

TEST(Ga, FirstGenerationCanHoldTheScenariosOwnSet) {
  const Scenario s = tiny();
  EvolveOptions o;
  o.population = 4;
  Rng a(7, Stream::kEvolution, 0), b(7, Stream::kEvolution, 0);
  const auto drawn = first_generation(s, o, a);
  o.from_scenario_set = true;
  const auto seeded = first_generation(s, o, b);
  ASSERT_EQ(seeded.size(), 4u);
  EXPECT_EQ(seeded[0], from_params(foraging_params(s)));
  EXPECT_NE(drawn[0], seeded[0]);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(seeded[i], drawn[i]);  // the rest as without it
  EXPECT_EQ(a.next_u64(), b.next_u64());  // and the GA's stream goes on as without it
}

TEST(Evolve, SameSeedSameEvolutionWhateverTheThreads) {
  EvolveOptions o;
  o.population = 6;
  o.max_generations = 3;
  o.min_generations = 3;
  o.placements = 2;
  o.threads = 1;
  const auto a = evolve(tiny(), o);
  o.threads = 2;
  const auto b = evolve(tiny(), o);
  ASSERT_EQ(a.generations.size(), 3u);
  ASSERT_EQ(b.generations.size(), 3u);
  for (std::size_t g = 0; g < 3; ++g) {
    EXPECT_EQ(a.generations[g].best, b.generations[g].best);
    EXPECT_EQ(a.generations[g].mean, b.generations[g].mean);
    EXPECT_EQ(a.generations[g].best_genome, b.generations[g].best_genome);
  }
  EXPECT_EQ(parameters_yaml(a.best, "x"), parameters_yaml(b.best, "x"));
  o.seed = 2;
  EXPECT_NE(evolve(tiny(), o).generations[0].best_genome, a.generations[0].best_genome);
}

TEST(Evolve, EvolvedParametersBeatRandomOnesOnTheirScenario) {
  EvolveOptions o;
  o.population = 10;
  o.max_generations = 5;
  o.min_generations = 5;
  o.placements = 2;
  o.threads = 2;
  const Scenario s = tiny();
  const auto r = evolve(s, o);
  // Fresh placements, never seen by the GA.
  auto score = [&](const Genome& g) {
    Scenario t = s;
    set_parameters(t, g);
    double f = 0;
    for (std::uint64_t seed = 1000; seed < 1004; ++seed) f += run_fitness(t, seed);
    return f / 4;
  };
  const double evolved = score(r.best);
  Rng rng(99);
  std::vector<double> random;
  for (int k = 0; k < 9; ++k) random.push_back(score(random_genome(rng)));
  std::sort(random.begin(), random.end());
  std::printf("evolved %.3f per minute; random genomes: median %.3f, best %.3f\n", evolved,
              random[4], random.back());
  EXPECT_GT(evolved, random[4]);
}

TEST(Evolve, ParametersFileFillsWhatTheScenarioLeavesUnset) {
  const auto dir = std::filesystem::temp_directory_path() / "swarm-evolve-test";
  std::filesystem::create_directories(dir);
  const Genome g{0.5, 0.02, 0.3, 0.25, 3.5, 7.25, 0.05};
  std::ofstream(dir / "best.yaml") << parameters_yaml(g, "test");
  std::ofstream(dir / "s.yaml") << "algorithm: mpfa_static\nparameters_file: best.yaml\n"
                                   "parameters: {rate_of_site_fidelity: 1.5}\n";
  const Scenario s = load_scenario_file((dir / "s.yaml").string());
  const ForagingParams p = foraging_params(s);
  EXPECT_DOUBLE_EQ(p.p_switch_to_search, 0.5);
  EXPECT_DOUBLE_EQ(p.lambda_lp, 7.25);
  EXPECT_DOUBLE_EQ(p.lambda_sf, 1.5);  // the scenario's own value wins
  EXPECT_TRUE(s.parameters_file().empty());
  std::ofstream(dir / "bad.yaml") << "parameters_file: missing.yaml\n";
  EXPECT_THROW(load_scenario_file((dir / "bad.yaml").string()), ScenarioError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::orchestrator
