// `isac rl pendulum`: the JSON contract and the bad-input exit code.
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

struct Run {
  int code;
  std::string out;
};

Run run(const std::string& args) {
  const std::string cmd = std::string(ISAC_BINARY) + " " + args + " 2>&1";
  Run r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST_CASE("isac rl pendulum --json prints one object with eval_mean_return") {
  // Per process, so that suites run side by side do not share the file.
  const auto h5 = std::filesystem::temp_directory_path() /
                  ("isac_test_rl_curve_" + std::to_string(getpid()) + ".h5");
  std::filesystem::remove(h5);
  for (const char* algo : {"ddpg", "a2c"}) {
    INFO(algo);
    const Run r = run(std::string("rl pendulum --algo ") + algo +
                      " --steps 400 --seed 2 --eval-episodes 2 --json --quiet -o " + h5.string());
    CHECK(r.code == 0);
    CHECK(r.out.front() == '{');
    CHECK(r.out.find("\"eval_mean_return\":-") != std::string::npos);
    CHECK(r.out.find('\n') == r.out.size() - 1);
    CHECK(std::filesystem::file_size(h5) > 0);
  }
  std::filesystem::remove(h5);
}

TEST_CASE("isac rl pendulum rejects bad flags with exit code 2") {
  for (const char* args :
       {"rl pendulum --steps 0", "rl pendulum --algo ppo", "rl pendulum --eval-episodes 0",
        "rl pendulum -o /nonexistent/dir/x.h5 --steps 10"}) {
    INFO(args);
    const Run r = run(args);
    CHECK(r.code == 2);
    CHECK(r.out.find("isac: error:") != std::string::npos);
  }
}
