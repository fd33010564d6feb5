// The team over a real mosquitto broker, agents as processes, gives the in-process answers.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/net/broker.hpp"
#include "tests/net/net_run.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::testing {
namespace {

// Every test vector and library scenario the decentralized planner plans in a few seconds
// (warehouse-50, 50 agents, is the benchmark: scripts/bench-bus).
std::vector<std::filesystem::path> scenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& [file, optimum] : testVectorOptima())
    out.push_back(dataDir() / "testvectors" / file);
  for (const char* f : {"example-1.yaml", "example-2.yaml", "example-3.yaml", "stall-in-aisle.yaml",
                        "warehouse-small.yaml"})
    out.push_back(libraryFile(f));
  return out;
}

TEST(MqttTeam, EveryScenarioGivesTheInProcessEventsCostsAndTrace) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const auto dir = std::filesystem::temp_directory_path();
  const std::string local = (dir / ("trace-local-" + std::to_string(getpid()))).string();
  const std::string remote = (dir / ("trace-bus-" + std::to_string(getpid()))).string();
  const auto all = scenarios();
  ASSERT_GE(all.size(), 15u);
  for (const auto& s : all) {
    SCOPED_TRACE(s.string());
    const NetRun a = runLockstep("plan " + s.string() + " --json --trace " + local);
    const NetRun b =
        runLockstep("plan " + s.string() + " --json --trace " + remote + " --bus " + broker.url());
    EXPECT_EQ(a.status, b.status) << b.err;
    EXPECT_EQ(withoutTimes(a.out), withoutTimes(b.out));
    // Every message between the agents, in the same order, with the same contents.
    EXPECT_EQ(slurp(local), slurp(remote));
    EXPECT_NE(b.err.find("agents as processes"), std::string::npos) << b.err;
  }
  std::filesystem::remove(local);
  std::filesystem::remove(remote);
}

TEST(MqttTeam, ClosedLoopSimulationGivesTheInProcessRun) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const auto dir = std::filesystem::temp_directory_path() / ("sim-" + std::to_string(getpid()));
  const std::string scenario = libraryFile("example-2.yaml").string();
  const NetRun a = runLockstep("simulate " + scenario + " --out " + (dir / "local").string());
  const NetRun b = runLockstep("simulate " + scenario + " --out " + (dir / "bus").string() +
                               " --bus " + broker.url());
  EXPECT_EQ(a.status, 0) << a.out << a.err;
  EXPECT_EQ(b.status, 0) << b.out << b.err;
  EXPECT_EQ(withoutTimes(slurp(dir / "local" / "events.json")),
            withoutTimes(slurp(dir / "bus" / "events.json")));
  EXPECT_EQ(slurp(dir / "local" / "trajectory.csv"), slurp(dir / "bus" / "trajectory.csv"));
  std::filesystem::remove_all(dir);
}

TEST(MqttTeam, AgentsStartedElsewhereJoinTheRun) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("example-2.yaml").string();
  const std::string bus = " --bus " + broker.url() + " --run-id ext-test";
  const std::string wait = " --join-timeout 30";
  // The agents first (they wait for the executor), each a process of its own.
  const auto dir =
      std::filesystem::temp_directory_path() / ("lockstep-external-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string agents;
  for (const char* robot : {"r1", "r2"})
    agents += std::string("(") + LOCKSTEP_CLI + " agent " + scenario + " --robot " + robot + bus +
              wait + "; echo $? > " + (dir / robot).string() + ") & ";
  ASSERT_EQ(std::system(("(" + agents + "wait) > /dev/null 2>&1 &").c_str()), 0);
  const NetRun a = runLockstep("plan " + scenario + " --json");
  const NetRun b =
      runLockstep("plan " + scenario + " --json --agents external --join-timeout 20" + bus);
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(withoutTimes(a.out), withoutTimes(b.out));
  // The end of the run reaches every agent, those that listen only on their own topic too:
  // each exits by itself with status 0.
  for (const char* robot : {"r1", "r2"}) {
    for (int k = 0; k < 100 && slurp(dir / robot).empty(); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(slurp(dir / robot), "0\n") << robot;
  }
  std::filesystem::remove_all(dir);
}

TEST(MqttTeam, NoAgentJoiningInTimeIsABadSetUp) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const NetRun r = runLockstep("plan " + libraryFile("example-2.yaml").string() + " --bus " +
                               broker.url() + " --agents external --join-timeout 0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no agent joined for r1, r2"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lockstep::testing
