// Longer learning checks on Pendulum-v1 (label "slow"). The full benchmarks
// (DDPG 20k steps, A2C 1M steps, 3 seeds) are documented in docs/rl.md.
#include <catch2/catch.hpp>

#include "rl/a2c/a2c_trainer.hpp"
#include "rl/envs/pendulum.hpp"
#include "rl/evaluate.hpp"

TEST_CASE("A2C on Pendulum beats the random policy clearly within 1M steps") {
  const isac::rl::A2cConfig c = isac::rl::pendulum_a2c_config();
  std::vector<std::unique_ptr<isac::rl::Environment>> envs;
  for (int i = 0; i < c.environments; ++i) envs.push_back(std::make_unique<isac::rl::Pendulum>());
  isac::rl::Pendulum eval_env;
  isac::rl::A2cTrainSettings s;
  s.steps = 1000000;
  s.eval_every = 0;
  s.seed = 1;
  const auto curve = isac::rl::train_a2c(envs, eval_env, c, s);
  INFO("a2c eval mean return " << curve.final_eval.mean_return);
  // The uniformly random policy scores about -1200.
  CHECK(curve.final_eval.mean_return > -700);
}
