// The genetic algorithm of ch. 3.5.1 / 5.5.2: evolve the 7 parameters of Table 5.1 for a
// scenario, fitness averaged over random placements, deterministic for a seed.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/rng.hpp"
#include "core/scenario.hpp"

namespace swarm::orchestrator {

inline constexpr std::size_t kGenes = 7;
using Genome =
    std::array<double, kGenes>;  // p_s, p_r, sigma, lambda_id, lambda_sf, lambda_lp, lambda_pd

// Table 5.1: the domain of each gene and how the first population draws it.
struct Gene {
  const char* name;  // the scenario field
  double max;        // D: the domain is [0, max]; mutation sd is 0.02 D
  double exp_mean;   // > 0: drawn from an exponential with this mean, else uniform on [0, max]
};
const std::array<Gene, kGenes>& genes();

ForagingParams to_params(const Genome& g);
Genome from_params(const ForagingParams& p);
void set_parameters(Scenario& s, const Genome& g);

// The GA's operators, each drawing only from the rng it is given.
Genome random_genome(Rng& rng);
// 50% uniform crossover: with probability `rate` each gene comes from either parent, else the
// child is a copy of the first.
Genome crossover(const Genome& a, const Genome& b, double rate, Rng& rng);
// 5% Gaussian mutation: each gene with probability `rate` moves by N(0, sd) x D, clamped.
void mutate(Genome& g, double rate, double sd, Rng& rng);
// Roulette wheel on fitness (GAlib's default selector); uniform when every fitness is 0.
std::size_t select(const std::vector<double>& fitness, Rng& rng);
// Mean over genes of the population's standard deviation / D: 0 when every genome is equal.
double diversity(const std::vector<Genome>& population);

struct EvolveOptions {
  std::uint64_t seed = 1;
  std::uint32_t population = 50;
  std::uint32_t max_generations = 100;
  std::uint32_t min_generations = 20;
  std::uint32_t placements = 10;  // fitness: mean over this many random resource placements
  unsigned threads = 1;
  double crossover_rate = 0.5;
  double mutation_rate = 0.05;
  double mutation_sd = 0.02;
  // Stop (after min_generations) when the best fitness of the last 5 generations is within
  // `convergence` of the 5 before, and diversity is below `low_diversity`.
  double convergence = 0.01;
  double low_diversity = 0.05;
  // Generation 0 holds the scenario's own parameter set in place of its first random genome:
  // the GA refines a known set (a shorter run then cannot end below it on its placements).
  bool from_scenario_set = false;
};

// Generation 0: `population` genomes drawn from Table 5.1, the first replaced by the scenario's
// set with `from_scenario_set`.
std::vector<Genome> first_generation(const Scenario& s, const EvolveOptions& options, Rng& rng);

struct GenerationStats {
  std::uint32_t generation = 0;
  double best = 0, mean = 0, worst = 0;
  double diversity = 0;
  Genome best_genome{};
  double wall_s = 0;
};

struct EvolveResult {
  std::vector<GenerationStats> generations;
  Genome best{};
  double best_fitness = 0;
  std::string stop_reason;  // "converged" or "max_generations"
};

// Fitness of one run: resources delivered per simulated minute (with a fraction stop this is
// the inverse of the foraging time; with a time limit, the count collected).
double run_fitness(const Scenario& s, std::uint64_t seed);

// Evolves the parameters of `s` (its algorithm, distribution and sizes as given). Placements of
// generation g use seeds derived from (seed, g, k), the same for every genome of that
// generation. `on_generation` is called after each generation (progress, CSV).
EvolveResult evolve(const Scenario& s, const EvolveOptions& options,
                    const std::function<void(const GenerationStats&)>& on_generation = {});

// The best parameters as a scenario fragment (`parameters_file:` in a scenario includes it).
std::string parameters_yaml(const Genome& g, const std::string& comment);
std::string generations_csv_header();
std::string generations_csv_row(const GenerationStats& g);

}  // namespace swarm::orchestrator
