// `isac rl pendulum --algo ddpg|a2c --steps S --seed K [--json] [-o out.h5]`:
// trains one learner on Pendulum-v1 and reports its learning curve, so anyone
// can compare our DDPG and A2C with published results (docs/rl.md).
#include <hdf5.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/cli/commands.hpp"
#include "rl/a2c/a2c_trainer.hpp"
#include "rl/ddpg/ddpg_trainer.hpp"
#include "rl/envs/pendulum.hpp"

namespace isac::cli {
namespace {

struct RlOptions {
  std::string algo = "ddpg";
  long steps = 20000;
  std::uint64_t seed = 0;
  long eval_every = 0;  // 0: the algorithm's default
  int eval_episodes = 10;
  bool json = false;
  bool quiet = false;
  std::string output;
  bool output_given = false;
};

class RlOutputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Owns one HDF5 identifier and closes it with the matching H5*close.
class H5Id {
 public:
  H5Id(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw RlOutputError(what);
  }
  ~H5Id() { close_(id_); }
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

template <class T>
void write_vector(hid_t file, const std::string& name, const std::vector<T>& v, hid_t type,
                  const std::string& path) {
  const hsize_t dims[1] = {static_cast<hsize_t>(v.size())};
  H5Id space(H5Screate_simple(1, dims, nullptr), H5Sclose, path + ": cannot create dataspace");
  H5Id set(H5Dcreate2(file, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
           H5Dclose, path + ": cannot create dataset " + name);
  if (!v.empty() && H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw RlOutputError(path + ": cannot write dataset " + name);
}

void write_double_attribute(hid_t file, const std::string& name, double value,
                            const std::string& path) {
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose, path + ": cannot create dataspace");
  H5Id attr(
      H5Acreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, path + ": cannot create attribute " + name);
  if (H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    throw RlOutputError(path + ": cannot write attribute " + name);
}

void write_string_attribute(hid_t file, const std::string& name, const std::string& value,
                            const std::string& path) {
  H5Id type(H5Tcopy(H5T_C_S1), H5Tclose, path + ": cannot create string type");
  H5Tset_size(type.get(), value.size() + 1);
  H5Id space(H5Screate(H5S_SCALAR), H5Sclose, path + ": cannot create dataspace");
  H5Id attr(H5Acreate2(file, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, path + ": cannot create attribute " + name);
  if (H5Awrite(attr.get(), type.get(), value.c_str()) < 0)
    throw RlOutputError(path + ": cannot write attribute " + name);
}

// Layout: root attributes algorithm, environment, seed, steps,
// eval_mean_return, eval_std_return, seconds; datasets episode_end_step,
// episode_return, eval_step, eval_mean_return, eval_std_return.
// The file is created before training so that a bad path fails at once.
class CurveFile {
 public:
  explicit CurveFile(const std::string& path)
      : path_(path), file_(create(path), H5Fclose, path + ": cannot create file") {}

  void write(const rl::LearningCurve& c, std::uint64_t seed) {
    const hid_t f = file_.get();
    write_string_attribute(f, "algorithm", c.algorithm, path_);
    write_string_attribute(f, "environment", "Pendulum-v1", path_);
    write_double_attribute(f, "seed", static_cast<double>(seed), path_);
    write_double_attribute(f, "steps", static_cast<double>(c.environment_steps), path_);
    write_double_attribute(f, "eval_mean_return", c.final_eval.mean_return, path_);
    write_double_attribute(f, "eval_std_return", c.final_eval.std_return, path_);
    write_double_attribute(f, "seconds", c.seconds, path_);
    write_vector(f, "episode_end_step", c.episode_end_step, H5T_NATIVE_LONG, path_);
    write_vector(f, "episode_return", c.episode_return, H5T_NATIVE_DOUBLE, path_);
    write_vector(f, "eval_step", c.eval_step, H5T_NATIVE_LONG, path_);
    write_vector(f, "eval_mean_return", c.eval_mean_return, H5T_NATIVE_DOUBLE, path_);
    write_vector(f, "eval_std_return", c.eval_std_return, H5T_NATIVE_DOUBLE, path_);
  }

 private:
  static hid_t create(const std::string& path) {
    // Failures are reported by our one-line error, not HDF5's stack dump.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  }
  std::string path_;
  H5Id file_;
};

void print_json(const rl::LearningCurve& c, const RlOptions& o) {
  nlohmann::json j;
  j["environment"] = "Pendulum-v1";
  j["algorithm"] = c.algorithm;
  j["seed"] = o.seed;
  j["steps"] = c.environment_steps;
  j["updates"] = c.updates;
  j["seconds"] = c.seconds;
  j["eval_mean_return"] = c.final_eval.mean_return;
  j["eval_std_return"] = c.final_eval.std_return;
  j["eval_episodes"] = c.final_eval.episodes;
  j["curve"] = {{"episode_end_step", c.episode_end_step},
                {"episode_return", c.episode_return},
                {"eval_step", c.eval_step},
                {"eval_mean_return", c.eval_mean_return},
                {"eval_std_return", c.eval_std_return}};
  std::cout << j.dump() << "\n";
}

void print_text(const rl::LearningCurve& c, const RlOptions& o) {
  std::cout << "# isac rl pendulum: algorithm " << c.algorithm << ", seed " << o.seed << ", "
            << c.environment_steps << " steps, " << c.updates << " updates, " << c.seconds
            << " s\n";
  std::cout << "# eval_step eval_mean_return eval_std_return (greedy, " << c.final_eval.episodes
            << " episodes)\n";
  for (std::size_t i = 0; i < c.eval_step.size(); ++i)
    std::cout << c.eval_step[i] << " " << c.eval_mean_return[i] << " " << c.eval_std_return[i]
              << "\n";
  std::cout << "eval_mean_return " << c.final_eval.mean_return << " +/- " << c.final_eval.std_return
            << "\n";
}

void run_pendulum(const RlOptions& o) {
  if (o.steps <= 0) throw RlOutputError("--steps: must be positive");
  if (o.eval_every < 0) throw RlOutputError("--eval-every: must be non-negative");
  if (o.eval_episodes <= 0) throw RlOutputError("--eval-episodes: must be positive");
  if (o.output_given && o.output.empty())
    throw RlOutputError("-o '': is not a file name (the output path is empty)");
  std::unique_ptr<CurveFile> file;
  if (!o.output.empty()) file = std::make_unique<CurveFile>(o.output);
  // Training takes minutes at the default steps: say so, unless --quiet.
  if (!o.quiet)
    std::cerr << "isac rl: training " << o.algo << " on Pendulum-v1 for " << o.steps
              << " steps (seed " << o.seed << ")\n";
  rl::LearningCurve curve;
  if (o.algo == "ddpg") {
    rl::Pendulum env, eval_env;
    rl::TrainSettings s;
    s.steps = o.steps;
    s.seed = o.seed;
    s.eval_episodes = o.eval_episodes;
    s.warmup_steps = std::min<long>(s.warmup_steps, o.steps / 2);
    if (o.eval_every > 0) s.eval_every = o.eval_every;
    curve = rl::train_ddpg(env, eval_env, rl::pendulum_ddpg_config(), s);
  } else {
    rl::A2cConfig cfg = rl::pendulum_a2c_config();
    rl::A2cTrainSettings s;
    s.steps = o.steps;
    s.seed = o.seed;
    s.eval_episodes = o.eval_episodes;
    if (o.eval_every > 0) s.eval_every = o.eval_every;
    std::vector<std::unique_ptr<rl::Environment>> envs;
    for (int i = 0; i < cfg.environments; ++i) envs.push_back(std::make_unique<rl::Pendulum>());
    rl::Pendulum eval_env;
    curve = rl::train_a2c(envs, eval_env, cfg, s);
  }
  if (file) file->write(curve, o.seed);
  if (!o.quiet)
    std::cerr << "isac rl: done in " << curve.seconds << " s"
              << (file ? "; curve in " + o.output : std::string()) << "\n";
  if (o.json)
    print_json(curve, o);
  else
    print_text(curve, o);
}

}  // namespace

void add_rl_command(CLI::App& app) {
  auto* rl = app.add_subcommand("rl", "Validate the reinforcement learners");
  rl->require_subcommand(1);
  auto* pendulum = rl->add_subcommand("pendulum", "Train on Pendulum-v1 and print the curve");
  auto o = std::make_shared<RlOptions>();
  pendulum->add_option("--algo", o->algo, "Learner")
      ->check(CLI::IsMember({"ddpg", "a2c"}))
      ->capture_default_str();
  pendulum->add_option("--steps", o->steps, "Environment steps")->capture_default_str();
  pendulum->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  pendulum->add_option("--eval-every", o->eval_every,
                       "Greedy evaluation interval in steps (default: the learner's)");
  pendulum->add_option("--eval-episodes", o->eval_episodes, "Episodes per evaluation")
      ->capture_default_str();
  pendulum->add_flag("--json", o->json, "Print one JSON object (key eval_mean_return)");
  pendulum->add_flag("-q,--quiet", o->quiet, "Nothing on stderr");
  CLI::Option* output =
      pendulum->add_option("-o,--output", o->output, "Write the curve to this HDF5 file");
  pendulum->callback([o, output] {
    o->output_given = output->count() > 0;
    run_pendulum(*o);
  });
}

}  // namespace isac::cli
