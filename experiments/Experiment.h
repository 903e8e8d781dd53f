// The study's six experiments as grids of runs (docs/experiments.md):
//   convergence, weights, complex  learning runs (runLearning), rho1* per run
//   heatmap, energy                trials (runEnergyTrial), outcome and energy per run
//   transfer                       `amos robot` against `amos emulate` over a pty
// An ExperimentConfig is read from data/experiments/NAME.json (or --experiment-file), its
// "quick" block applied with --quick, then command-line overrides. Every run has a key
// (unique in the experiment, e.g. "h=0.080/c=0.03/config=learned/rep=3") and a seed derived
// from the experiment seed and the key, so a shard, a resumed run and a full run agree.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace amos::app {

struct NamedObstacle {
  std::string name;              // key part, e.g. "step8"
  std::string spec;              // obstacle spec, may use {h} and {d}
  std::vector<double> omegas;    // energy: overrides the experiment's omegas (e.g. [1] for "none")
};

// What an experiment's runs are: learn | trial | transfer (also from a manifest's "experiment").
std::string experimentKind(const std::string& experiment);

struct ExperimentConfig {
  std::string experiment;                 // convergence | weights | complex | heatmap | transfer | energy
  std::uint64_t seed = 1;
  std::vector<double> heights_m;          // convergence, weights, heatmap, transfer
  std::vector<std::string> gaits;         // gait names or c values ("0.05")
  std::vector<std::string> configs;       // heatmap: learned | learned-x5 | off
  std::vector<NamedObstacle> obstacles;   // complex, energy
  std::vector<double> omegas;             // energy
  int trials = 1;                         // repetitions per cell
  double mu = 0.01;                       // ICO learning rate (learning runs)
  double time_limit_s = 180;              // trial: time limit; learning run: simulated budget
  double episode_limit_s = 300;           // learning: one approach
  double convergence_time_s = 900;        // learning: rho1 unchanged this long
  double distance_m = 1.0;                // trial goal / learning success distance
  std::string obstacle;                   // grid experiments: spec template with {h} and {d}
  double obstacle_face_m = 0.5;           // {d} = this - the robot's front offset (trunk length / 2)
  bool autonomous = false;                // learning without resets
  double noise = 0.02;                    // uniform sensor noise amplitude
  double control_rate_hz = 10;
  double rho1 = -1;                       // >= 0: this fixed rho1 instead of the weights table
  bool reflex_ends_trial = true;          // heatmap: a reflex is a failure; energy: pushes on
  std::string series = "none";            // none | first (rep 0 of every cell) | all
  double duration_s = 60;                 // transfer: seconds of `amos robot`
  std::string energy_resolution = "step";  // trials: step (every physics step) | period (6x cheaper)
  // How trials and learning episodes start and end (control::Harness): "original" (the
  // original harness's, the experiment files' since issue 29) | "fresh" (amos before it; the
  // meaning of a manifest without the field).
  std::string harness = "fresh";
  // Not part of the configuration hash (where the table was found), but its content is:
  std::string weights_file;               // empty: --weights, else data/learned_weights.json
  std::string weights_fingerprint;        // FNV-1a of the table used (set when resolved)

  nlohmann::json toJson() const;          // every field (the manifest's "config"); harness only if not fresh
  static ExperimentConfig fromJson(const nlohmann::json& j, const std::string& where);  // strict
  std::string hash() const;               // of toJson() without weights_file
  std::string kind() const { return experimentKind(experiment); }
  bool needsWeights() const;              // heatmap, energy, transfer without a fixed rho1

 private:
  nlohmann::json toJsonBefore29() const;  // the fields every manifest has
};

const std::vector<std::string>& experimentNames();

// data/experiments/NAME.json (model::dataDir()).
std::string experimentFilePath(const std::string& name);

// Reads an experiment file; quick applies its "quick" block. Errors (std::runtime_error)
// name the file and the field.
ExperimentConfig loadExperiment(const std::string& path, bool quick);

// Checks every value; throws std::invalid_argument naming the field.
// Most runs one experiment may have (the product of its grid's dimensions), checked by
// validate before makeRuns builds anything: a million runs is months of CPU already.
inline constexpr double kMaxRuns = 1e6;
void validate(const ExperimentConfig& cfg);

// One run of the grid.
// The parameters of one run, typed; its record's "params" object is toJson() (the same
// fields, types and presence as ever: the optional ones only where the experiment has them),
// fromJson() reads that object back.
struct RunParams {
  double h_m = 0;                            // obstacle height [m] (0: none, or not a height)
  double c = 0;                              // CPG modulation of the gait
  std::optional<std::string> gait;           // the gait's name; null for a c without one
  std::string obstacle;                      // the resolved obstacle spec
  std::optional<std::string> obstacle_name;  // complex, energy
  std::optional<std::string> config;         // heatmap: learned | learned-x5 | off; energy: omega
  std::optional<double> omega;               // with config
  std::optional<double> mu;                  // learning runs
  std::uint64_t seed = 0;
  int rep = 0;

  nlohmann::json toJson() const;
  static RunParams fromJson(const nlohmann::json& j);  // throws nlohmann's errors on a bad object
};

struct RunSpec {
  std::string key;
  std::string kind;        // learn | trial | transfer
  RunParams params;
  std::uint64_t seed = 0;
  bool keep_series = false;
};

// All runs of the experiment in canonical order (front_offset_m: the robot's trunk
// length / 2, for {d}).
std::vector<RunSpec> makeRuns(const ExperimentConfig& cfg, double front_offset_m);

// Seed of a run: FNV-1a of "SEED/EXPERIMENT/KEY", mixed, in [1, 2^31 - 1].
std::uint64_t runSeed(std::uint64_t experimentSeed, const std::string& experiment, const std::string& key);

// Shard k of n (0 <= k < n): the runs whose canonical index i has i % n == k. Disjoint and
// complete over k = 0..n-1, and balanced (neighbouring cells go to different shards).
std::vector<RunSpec> shardOf(const std::vector<RunSpec>& runs, int k, int n);

// "K/N" -> (k, n); throws std::invalid_argument.
std::pair<int, int> parseShard(const std::string& text);

// c of a gait entry (name or number); throws std::invalid_argument.
double gaitC(const std::string& gait);

// "%.3f" of h, "%g" of c: the key parts.
std::string formatH(double h);
std::string formatNumber(double v);

}  // namespace amos::app
