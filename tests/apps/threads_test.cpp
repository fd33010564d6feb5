// `--threads N`: the agents' plan searches run on N threads and the plan is the same for any N.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "tests/apps/cli_run.hpp"

namespace lockstep::testing {
namespace {

// The JSON without its wall-time line (the only field that may differ between runs).
std::string withoutSeconds(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("\"seconds\"") == std::string::npos) out += line + "\n";
  return out;
}

TEST(Threads, OneAndFourThreadsGiveTheSameJsonOnWarehouseTeams) {
  const std::string map = (dataDir() / "movingai" / "warehouse-10-20-10-2-1.map").string();
  for (const char* seed : {"1", "2"}) {
    const auto f = std::filesystem::temp_directory_path() /
                   (std::string("lockstep-threads-warehouse-") + seed + ".yaml");
    const CliRun g = run("generate --map " + map + " --robots 12 --objects 12 --mix --seed " +
                         seed + " --out " + f.string());
    ASSERT_EQ(g.status, 0) << g.out;
    const CliRun one = run("plan " + f.string() + " --json --threads 1");
    const CliRun four = run("plan " + f.string() + " --json --threads 4");
    ASSERT_EQ(one.status, 0) << one.out;
    EXPECT_EQ(four.status, one.status);
    EXPECT_NE(one.out.find("\"satisfied\": true"), std::string::npos) << one.out;
    EXPECT_EQ(withoutSeconds(four.out), withoutSeconds(one.out)) << "seed " << seed;
    std::filesystem::remove(f);
  }
}

TEST(Threads, ThreadCountMustBeAPositiveWholeNumber) {
  const CliRun r = run("plan " + lib("example-1.yaml") + " --threads 0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--threads"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace lockstep::testing
