#include <catch2/catch.hpp>

#include "rl/a2c/a2c_trainer.hpp"
#include "rl/evaluate.hpp"

namespace {

// A one-step contextual bandit: observation s ~ U[-1, 1], reward
// -(a - s/2)^2. The optimal Gaussian-policy mean is a = s/2, return 0.
class TrackingBandit final : public isac::rl::Environment {
 public:
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  void reset(isac::rl::Rng& rng, isac::rl::VectorRef<float> obs) override {
    s_ = rng.uniform(-1, 1);
    obs[0] = static_cast<float>(s_);
  }
  isac::rl::StepResult step(const isac::rl::ConstVectorRef<float>& a,
                            isac::rl::VectorRef<float> obs) override {
    isac::rl::StepResult r;
    r.reward = -std::pow(a[0] - 0.5 * s_, 2);
    r.terminal = true;
    obs[0] = static_cast<float>(s_);
    return r;
  }

 private:
  double s_ = 0;
};

}  // namespace

TEST_CASE("A2C learns the optimal mean action of a contextual bandit") {
  isac::rl::A2cConfig c;
  c.environments = 4;
  c.rollout_steps = 4;
  c.policy_hidden = {16};
  c.value_hidden = {16};
  c.policy_lr = 3e-3;
  c.value_lr = 3e-3;
  c.log_std_init = -1.0;
  std::vector<std::unique_ptr<isac::rl::Environment>> envs;
  for (int i = 0; i < c.environments; ++i) envs.push_back(std::make_unique<TrackingBandit>());
  TrackingBandit eval_env;
  isac::rl::A2cTrainSettings s;
  s.steps = 40000;
  s.eval_every = 0;
  s.eval_episodes = 200;
  const auto curve = isac::rl::train_a2c(envs, eval_env, c, s);
  // The zero policy scores -E[s^2/4] = -1/12.
  INFO("greedy mean return " << curve.final_eval.mean_return);
  CHECK(curve.final_eval.mean_return > -0.01);
  CHECK(curve.updates == 40000 / 16);
}

TEST_CASE("A2C configuration errors name the key") {
  isac::rl::A2cConfig c;
  c.gae_lambda = 1.5;
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("gae_lambda"));
  c = isac::rl::A2cConfig{};
  std::vector<std::unique_ptr<isac::rl::Environment>> envs;
  envs.push_back(std::make_unique<TrackingBandit>());
  TrackingBandit eval_env;
  CHECK_THROWS_AS(isac::rl::train_a2c(envs, eval_env, c, {}), std::invalid_argument);
}
