#include "raylab/process.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <catch2/catch.hpp>

using raylab::ProcessOptions;
using raylab::run_process;

TEST_CASE("run_process captures output and the exit code", "[autograder][process]") {
  const auto echoed = run_process({"/bin/sh", "-c", "echo out; echo err >&2; exit 3"});
  CHECK(echoed.exit_code == 3);
  CHECK(echoed.out == "out\n");
  CHECK(echoed.err == "err\n");
  CHECK_FALSE(echoed.succeeded());
  CHECK(echoed.describe() == "exit 3");
  CHECK(run_process({"/bin/true"}).succeeded());
}

TEST_CASE("run_process reports a signal", "[autograder][process]") {
  const auto crashed = run_process({"/bin/sh", "-c", "kill -SEGV $$"});
  REQUIRE(crashed.signal);
  CHECK(*crashed.signal == SIGSEGV);
  CHECK_FALSE(crashed.exit_code);
  CHECK(crashed.describe().find("signal 11") != std::string::npos);
}

TEST_CASE("run_process kills a program that runs past its limit, and its children", "[autograder][process]") {
  const std::filesystem::path marker = std::filesystem::current_path() / "child-survived";
  std::filesystem::remove(marker);
  ProcessOptions options;
  options.timeout_seconds = 0.3;
  const auto start = std::chrono::steady_clock::now();
  const auto slow = run_process(
      {"/bin/sh", "-c", "(sleep 1; touch '" + marker.string() + "') & sleep 30"}, options);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(slow.timed_out);
  CHECK(waited < 5.0);
  CHECK(slow.describe().find("timed out") != std::string::npos);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  CHECK_FALSE(std::filesystem::exists(marker));  // the background child died with the group
}

TEST_CASE("run_process keeps at most the cap of a flood of output", "[autograder][process]") {
  ProcessOptions options;
  options.max_captured_bytes = 1000;
  const auto flood = run_process({"/bin/sh", "-c", "head -c 300000 /dev/zero | tr '\\0' x"}, options);
  CHECK(flood.succeeded());
  CHECK(flood.out.size() == 1000);
  CHECK(flood.out_truncated);
  CHECK_FALSE(flood.err_truncated);
}

TEST_CASE("run_process refuses a program that does not exist", "[autograder][process]") {
  CHECK_THROWS_WITH(run_process({"/no/such/program"}), Catch::Contains("/no/such/program"));
}
