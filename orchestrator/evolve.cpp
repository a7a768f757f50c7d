// GA operators, fitness over placements, the generation loop and its termination.
#include "orchestrator/evolve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "orchestrator/batch.hpp"

namespace swarm::orchestrator {

const std::array<Gene, kGenes>& genes() {
  // Table 5.1: U(0,1), U(0,1), U(0,pi), Exp(0.2), U(0,20), U(0,20), Exp(0.1) (read as means).
  // The exponential genes' D (their domain's top, for clamping and the mutation sd) is 10 means.
  static const std::array<Gene, kGenes> g{{
      {"probability_of_switching_to_search", 1.0, 0},
      {"probability_of_giving_up_search", 1.0, 0},
      {"uninformed_search_variation_rad", kPi, 0},
      {"rate_of_informed_search_decay", 2.0, 0.2},
      {"rate_of_site_fidelity", 20.0, 0},
      {"rate_of_laying_pheromone", 20.0, 0},
      {"rate_of_pheromone_decay", 1.0, 0.1},
  }};
  return g;
}

ForagingParams to_params(const Genome& g) {
  return {g[0], g[1], g[2], g[3], g[4], g[5], g[6]};
}

Genome from_params(const ForagingParams& p) {
  return {p.p_switch_to_search, p.p_give_up, p.sigma,    p.lambda_id,
          p.lambda_sf,          p.lambda_lp, p.lambda_pd};
}

void set_parameters(Scenario& s, const Genome& g) {
  auto* f = s.mutable_parameters();
  f->set_probability_of_switching_to_search(g[0]);
  f->set_probability_of_giving_up_search(g[1]);
  f->set_uninformed_search_variation_rad(g[2]);
  f->set_rate_of_informed_search_decay(g[3]);
  f->set_rate_of_site_fidelity(g[4]);
  f->set_rate_of_laying_pheromone(g[5]);
  f->set_rate_of_pheromone_decay(g[6]);
}

Genome random_genome(Rng& rng) {
  Genome g{};
  for (std::size_t i = 0; i < kGenes; ++i) {
    const Gene& gene = genes()[i];
    g[i] = gene.exp_mean > 0 ? std::min(gene.max, rng.exponential(1.0 / gene.exp_mean))
                             : rng.uniform(0.0, gene.max);
  }
  return g;
}

Genome crossover(const Genome& a, const Genome& b, double rate, Rng& rng) {
  if (rng.uniform() >= rate) return a;
  Genome c{};
  for (std::size_t i = 0; i < kGenes; ++i) c[i] = rng.uniform() < 0.5 ? a[i] : b[i];
  return c;
}

void mutate(Genome& g, double rate, double sd, Rng& rng) {
  for (std::size_t i = 0; i < kGenes; ++i) {
    if (rng.uniform() >= rate) continue;
    const double d = genes()[i].max;
    g[i] = std::clamp(g[i] + rng.normal(0.0, sd) * d, 0.0, d);  // v_m = v_c + alpha D
  }
}

std::size_t select(const std::vector<double>& fitness, Rng& rng) {
  const double total = std::accumulate(fitness.begin(), fitness.end(), 0.0);
  if (!(total > 0)) return static_cast<std::size_t>(rng.below(fitness.size()));
  const double u = rng.uniform() * total;
  double acc = 0;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    acc += std::max(0.0, fitness[i]);
    if (u < acc) return i;
  }
  return fitness.size() - 1;
}

double diversity(const std::vector<Genome>& population) {
  if (population.size() < 2) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < kGenes; ++i) {
    double mean = 0;
    for (const auto& g : population) mean += g[i];
    mean /= population.size();
    double var = 0;
    for (const auto& g : population) var += (g[i] - mean) * (g[i] - mean);
    sum += std::sqrt(var / population.size()) / genes()[i].max;
  }
  return sum / kGenes;
}

namespace {

// Deliveries per minute whatever metrics.collected says: the shipped sets were evolved on it.
double fitness_of(const RunResult& r) {
  return r.metrics.sim_seconds > 0 ? 60.0 * r.metrics.resources_collected / r.metrics.sim_seconds
                                   : 0;
}

// The placements of generation g: every genome meets the same ones (common random numbers).
std::uint64_t placement_seed(std::uint64_t seed, std::uint32_t generation, std::uint32_t k) {
  Rng r(seed, Stream::kEvolution, 1 + (std::uint64_t(generation) << 16) + k);
  return r.next_u64() >> 11;  // positive and exactly representable in YAML and JSON
}

}  // namespace

double run_fitness(const Scenario& s, std::uint64_t seed) {
  Scenario t = s;
  t.set_seed(seed);
  return fitness_of(run_in_process(t));
}

std::vector<Genome> first_generation(const Scenario& s, const EvolveOptions& o, Rng& rng) {
  std::vector<Genome> population;
  for (std::uint32_t i = 0; i < o.population; ++i) population.push_back(random_genome(rng));
  if (o.from_scenario_set && !population.empty()) population[0] = from_params(foraging_params(s));
  return population;
}

EvolveResult evolve(const Scenario& s, const EvolveOptions& o,
                    const std::function<void(const GenerationStats&)>& on_generation) {
  check(s);
  if (o.population < 2) throw std::invalid_argument("--population: must be at least 2");
  if (o.placements < 1) throw std::invalid_argument("--placements: must be at least 1");
  if (o.max_generations < 1) throw std::invalid_argument("--generations: must be at least 1");
  Rng rng(o.seed, Stream::kEvolution, 0);
  std::vector<Genome> population = first_generation(s, o, rng);
  BatchOptions bo;
  bo.threads = std::max(1u, o.threads);
  EvolveResult result;
  const std::uint32_t min_generations = std::min(o.min_generations, o.max_generations);
  for (std::uint32_t gen = 0; gen < o.max_generations; ++gen) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Scenario> runs;
    for (const auto& g : population) {
      for (std::uint32_t k = 0; k < o.placements; ++k) {
        Scenario t = s;
        set_parameters(t, g);
        t.set_seed(placement_seed(o.seed, gen, k));
        t.set_replicates(1);
        runs.push_back(std::move(t));
      }
    }
    std::vector<double> fitness(population.size(), 0.0);
    run_batch(runs, bo,
              [&](std::size_t i, RunResult& r) { fitness[i / o.placements] += fitness_of(r); });
    for (auto& f : fitness) f /= o.placements;

    const std::size_t best = static_cast<std::size_t>(
        std::max_element(fitness.begin(), fitness.end()) - fitness.begin());  // first of equals
    GenerationStats st;
    st.generation = gen;
    st.best = fitness[best];
    st.worst = *std::min_element(fitness.begin(), fitness.end());
    st.mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / fitness.size();
    st.diversity = diversity(population);
    st.best_genome = population[best];
    st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.generations.push_back(st);
    if (on_generation) on_generation(st);
    // The elite of the latest generation, judged on that generation's placements.
    result.best = population[best];
    result.best_fitness = fitness[best];

    const auto& h = result.generations;
    if (h.size() >= 10 && gen + 1 >= min_generations) {
      double recent = 0, before = 0;
      for (std::size_t i = h.size() - 5; i < h.size(); ++i) recent += h[i].best;
      for (std::size_t i = h.size() - 10; i < h.size() - 5; ++i) before += h[i].best;
      const bool converged = before > 0 && std::abs(recent - before) / before <= o.convergence;
      if (converged && st.diversity < o.low_diversity) {
        result.stop_reason = "converged";
        return result;
      }
    }
    if (gen + 1 == o.max_generations) break;
    // Elitism keeps the best; the rest are children of roulette-selected parents.
    std::vector<Genome> next{population[best]};
    while (next.size() < population.size()) {
      const Genome& a = population[select(fitness, rng)];
      const Genome& b = population[select(fitness, rng)];
      Genome child = crossover(a, b, o.crossover_rate, rng);
      mutate(child, o.mutation_rate, o.mutation_sd, rng);
      next.push_back(child);
    }
    population = std::move(next);
  }
  result.stop_reason = "max_generations";
  return result;
}

std::string parameters_yaml(const Genome& g, const std::string& comment) {
  std::ostringstream out;
  out.precision(17);
  out << "# " << comment << "\nparameters:\n";
  for (std::size_t i = 0; i < kGenes; ++i) out << "  " << genes()[i].name << ": " << g[i] << "\n";
  return out.str();
}

std::string generations_csv_header() {
  std::string h = "generation,best,mean,worst,diversity,wall_s";
  for (const auto& gene : genes()) h += std::string(",") + gene.name;
  return h + "\n";
}

std::string generations_csv_row(const GenerationStats& g) {
  std::ostringstream out;
  out.precision(10);
  out << g.generation << "," << g.best << "," << g.mean << "," << g.worst << "," << g.diversity
      << "," << g.wall_s;
  for (double v : g.best_genome) out << "," << v;
  return out.str() + "\n";
}

}  // namespace swarm::orchestrator
