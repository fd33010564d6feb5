// The team over a real mosquitto broker survives what networks and robots do: lost,
// duplicated and late messages, an agent process killed mid-run (and restarted: it rejoins),
// the broker restarted, messages that do not belong to the run.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "net/mqtt_client.hpp"
#include "tests/net/broker.hpp"
#include "tests/net/net_run.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::testing {
namespace {

std::uint64_t counter(const std::string& err, const std::string& what) {
  std::smatch m;
  if (!std::regex_search(err, m, std::regex("([0-9]+) " + what))) return 0;
  return std::stoull(m[1]);
}

// vector-02 without r2's agent: the other robots' specs hold; r2's does not.
void expectOnlyR2Unsatisfied(const std::string& json) {
  EXPECT_TRUE(std::regex_search(json, std::regex("\"name\": \"r1\"[^}]*\"satisfied\": true")))
      << json;
  EXPECT_TRUE(std::regex_search(json, std::regex("\"name\": \"r3\"[^}]*\"satisfied\": true")))
      << json;
  EXPECT_TRUE(std::regex_search(json, std::regex("\"name\": \"r2\"[^}]*\"satisfied\": false")))
      << json;
}

TEST(MqttFaults, LostDuplicatedAndLateMessagesGiveTheFaultFreePlanAndCost) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const auto dir = std::filesystem::temp_directory_path();
  const std::string local = (dir / ("faults-local-" + std::to_string(getpid()))).string();
  const std::string remote = (dir / ("faults-bus-" + std::to_string(getpid()))).string();
  std::uint64_t resent = 0;
  for (const auto& s :
       {libraryFile("example-2.yaml"), dataDir() / "testvectors" / "vector-02.yaml"}) {
    SCOPED_TRACE(s.string());
    const NetRun a = runLockstep("plan " + s.string() + " --json --trace " + local);
    const NetRun b =
        runLockstep("plan " + s.string() + " --json --trace " + remote + " --bus " + broker.url() +
                    " --bus-faults drop=0.05,dup=0.05,delay=0-50ms,seed=3");
    EXPECT_EQ(a.status, b.status) << b.err;
    EXPECT_EQ(withoutTimes(a.out), withoutTimes(b.out));
    EXPECT_EQ(slurp(local), slurp(remote));
    resent += counter(b.err, "sent again");
  }
  // The faults did happen: requests were lost and sent again.
  EXPECT_GT(resent, 0u);
  std::filesystem::remove(local);
  std::filesystem::remove(remote);
}

TEST(MqttFaults, AKilledAgentLeavesTheTeamByItsLastWillAndTheOthersFinish) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = (dataDir() / "testvectors" / "vector-02.yaml").string();
  const NetRun r = runLockstep("plan " + scenario + " --json --bus " + broker.url() +
                               " --bus-faults kill=r2@12");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("the agent of r2 left the team (its last will"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"reason\": \"the agent of r2 left the team"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"r1\", \"cost\""), std::string::npos);
  expectOnlyR2Unsatisfied(r.out);
}

TEST(MqttFaults, AHungAgentIsTakenAsHavingLeftAfterTheReplyTimeout) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = (dataDir() / "testvectors" / "vector-02.yaml").string();
  // r2's agent stops (SIGSTOP) instead of answering its 12th request: its process and its
  // connection stay, so no last will comes before the broker's keep-alive (15 s) runs out.
  const auto start = std::chrono::steady_clock::now();
  const NetRun r = runLockstep("plan " + scenario + " --json --bus " + broker.url() +
                               " --bus-faults stop=r2@12 --reply-timeout 2");
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("the agent of r2 left the team (no answer for 2 s: taken as hung)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("its last will"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"reason\": \"the agent of r2 left the team (no answer"), std::string::npos)
      << r.out;
  expectOnlyR2Unsatisfied(r.out);
  // The stopped process was reaped at once, not after the 5 s grace of agents that exit.
  EXPECT_LT(took, std::chrono::seconds(14));
}

// One entry of the JSON's "noticed" list: the robot's region and event count.
struct NoticedEntry {
  bool found = false;
  std::string region;
  std::size_t after = 0;
};

NoticedEntry noticed(const std::string& json, const std::string& kind, const std::string& robot) {
  std::smatch m;
  NoticedEntry e;
  if (!std::regex_search(json, m,
                         std::regex("\\{\"kind\": \"" + kind + "\", \"robot\": \"" + robot +
                                    "\", \"region\": \"([^\"]+)\", \"after\": ([0-9]+)\\}")))
    return e;
  e.found = true;
  e.region = m[1];
  e.after = std::stoul(m[2]);
  return e;
}

// The event of the JSON with step `step`, as its line begins, or "".
std::string eventAt(const std::string& json, std::size_t step) {
  std::smatch m;
  if (!std::regex_search(
          json, m, std::regex("\\{\"robot\": [^\\n]*\"step\": " + std::to_string(step) + "[,}]")))
    return {};
  return m[0];
}

// warehouse-small: r1 carries tote_1 to the packing station (r2 has nothing of it to do). Its
// agent dies while it carries the tote in an aisle. `json`: plan --json or simulate's
// events.json; `err`: the executor's stderr.
void expectR1LeftDroppedAndRejoined(const std::string& json, const std::string& err) {
  EXPECT_NE(json.find("\"satisfied\": true,\n  \"cost\""), std::string::npos) << json;
  EXPECT_TRUE(std::regex_search(json, std::regex("\"name\": \"r1\"[^}]*\"satisfied\": true")));
  EXPECT_EQ(json.find("\"reason\""), std::string::npos) << json;
  const NoticedEntry left = noticed(json, "left", "r1");
  const NoticedEntry joined = noticed(json, "joined", "r1");
  ASSERT_TRUE(left.found) << json;
  ASSERT_TRUE(joined.found) << json;
  // It put the tote down where it stood (the event right after it left), and came back there.
  const std::string drop =
      "{\"robot\": \"r1\", \"action\": \"drop\", \"object\": \"tote_1\", "
      "\"region\": \"" +
      left.region + "\", \"step\": " + std::to_string(left.after + 1);
  EXPECT_EQ(eventAt(json, left.after + 1).find(drop), 0u) << json;
  EXPECT_EQ(joined.region, left.region);
  EXPECT_EQ(joined.after, left.after + 1);
  // Back in the team, it picks the tote up again and finishes.
  EXPECT_EQ(eventAt(json, joined.after + 1).find("{\"robot\": \"r1\""), 0u) << json;
  EXPECT_NE(json.find("\"action\": \"pick\", \"object\": \"tote_1\", \"region\": \"" + left.region +
                      "\""),
            std::string::npos)
      << json;
  EXPECT_NE(err.find("lockstep: bus: started a new agent process for r1"), std::string::npos)
      << err;
  EXPECT_NE(err.find("lockstep: bus: the agent of r1 joined the team again"), std::string::npos)
      << err;
}

void expectR1LeftDroppedAndRejoined(const NetRun& r) {
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  expectR1LeftDroppedAndRejoined(r.out, r.err);
}

TEST(MqttFaults, AKilledAgentRestartedRejoinsWhereItStoodAndEverySpecHolds) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("warehouse-small.yaml").string();
  const auto dir = std::filesystem::temp_directory_path();
  std::vector<std::string> outs, traces;
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE("repetition " + std::to_string(k));
    const std::string trace =
        (dir / ("rejoin-" + std::to_string(getpid()) + "-" + std::to_string(k))).string();
    const NetRun r = runLockstep("plan " + scenario + " --json --trace " + trace + " --bus " +
                                 broker.url() + " --bus-faults kill=r1@29 --respawn 1");
    EXPECT_NE(r.err.find("the agent of r1 left the team (its last will"), std::string::npos)
        << r.err;
    expectR1LeftDroppedAndRejoined(r);
    outs.push_back(withoutTimes(r.out));
    traces.push_back(slurp(trace));
    std::filesystem::remove(trace);
  }
  // It rejoins at the first round after it left, whenever its process comes back: the same
  // run every time, message for message.
  for (std::size_t k = 1; k < outs.size(); ++k) {
    EXPECT_EQ(outs[0], outs[k]);
    EXPECT_EQ(traces[0], traces[k]);
  }
  EXPECT_FALSE(traces[0].empty());
}

TEST(MqttFaults, AHungAgentGivenUpAndRestartedRejoins) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("warehouse-small.yaml").string();
  const NetRun r = runLockstep("plan " + scenario + " --json --bus " + broker.url() +
                               " --bus-faults stop=r1@29 --reply-timeout 2 --respawn 1");
  EXPECT_NE(r.err.find("the agent of r1 left the team (no answer for 2 s: taken as hung)"),
            std::string::npos)
      << r.err;
  expectR1LeftDroppedAndRejoined(r);
}

TEST(MqttFaults, AKilledAgentRestartedRejoinsInClosedLoop) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("warehouse-small.yaml").string();
  const auto out =
      std::filesystem::temp_directory_path() / ("rejoin-sim-" + std::to_string(getpid()));
  const NetRun r = runLockstep("simulate " + scenario + " --out " + out.string() + " --bus " +
                               broker.url() + " --bus-faults kill=r1@40 --respawn 1");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  expectR1LeftDroppedAndRejoined(slurp(out / "events.json"), r.err);
  std::filesystem::remove_all(out);
}

TEST(MqttFaults, ASecondAgentOfARobotStillInTheTeamIsLoggedAndChangesNothing) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("warehouse-small.yaml").string();
  const std::string run = "second-agent";
  const NetRun a = runLockstep("plan " + scenario + " --json");
  // Late messages stretch the run to several seconds; a second r1 agent starts in the middle.
  NetRun b;
  std::thread planner([&] {
    b = runLockstep("plan " + scenario + " --json --run-id " + run + " --bus " + broker.url() +
                    " --bus-faults delay=20-40ms");
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const NetRun second = runLockstep("agent " + scenario + " --robot r1 --bus " + broker.url() +
                                    " --run-id " + run + " --join-timeout 60");
  planner.join();
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(withoutTimes(a.out), withoutTimes(b.out));
  EXPECT_NE(b.err.find("a new agent process of r1 joined while its agent is in the team"),
            std::string::npos)
      << b.err;
  EXPECT_EQ(b.err.find("joined the team again"), std::string::npos) << b.err;
  // It was never taken: it ends with the run (its stop), having answered nothing.
  EXPECT_EQ(second.status, 0) << second.err;
}

TEST(MqttFaults, AnAgentStartedAfterTheRunEndedIsToldSoAndLeaves) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("example-2.yaml").string();
  const NetRun r = runLockstep("plan " + scenario + " --json --run-id ended --bus " + broker.url());
  EXPECT_EQ(r.status, 0) << r.err;
  const auto start = std::chrono::steady_clock::now();
  const NetRun late = runLockstep(
      "agent " + scenario + " --robot r2 --bus " + broker.url() + " --run-id ended", 30);
  EXPECT_EQ(late.status, 1) << late.err;
  EXPECT_NE(late.err.find("lockstep: agent r2: ignored: run ended has ended already"),
            std::string::npos)
      << late.err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(MqttFaults, BrokerRestartedMidRunLosesNoTransitionAndAppliesNoneTwice) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const auto dir = std::filesystem::temp_directory_path();
  const std::string local = (dir / ("restart-local-" + std::to_string(getpid()))).string();
  const std::string remote = (dir / ("restart-bus-" + std::to_string(getpid()))).string();
  const std::string scenario = libraryFile("example-2.yaml").string();
  const NetRun a = runLockstep("plan " + scenario + " --json --trace " + local);
  // Late messages stretch the run to several seconds; the broker dies in the middle of it.
  NetRun b;
  std::thread run([&] {
    b = runLockstep("plan " + scenario + " --json --trace " + remote + " --bus " + broker.url() +
                    " --bus-faults delay=20-40ms");
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  broker.stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_TRUE(broker.start());
  run.join();
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(withoutTimes(a.out), withoutTimes(b.out));
  // Every message of the run once, in order: nothing lost, nothing twice.
  EXPECT_EQ(slurp(local), slurp(remote));
  std::filesystem::remove(local);
  std::filesystem::remove(remote);
}

TEST(MqttFaults, MessagesOfOtherRunsUnknownRobotsAndMalformedJsonAreLoggedAndIgnored) {
  TestBroker broker;
  ASSERT_TRUE(broker.running());
  const std::string scenario = libraryFile("example-2.yaml").string();
  const std::string run = "junk-test";
  net::BusSettings settings;
  settings.url = *net::parseBusUrl(broker.url(), nullptr);
  net::MqttClient junk(settings, "junk-sender");
  ASSERT_TRUE(junk.connect(std::chrono::seconds(5), nullptr));
  std::atomic<bool> done{false};
  std::thread sender([&] {
    const std::string root = "lockstep/" + run;
    while (!done) {
      for (const std::string& topic : {root + "/executor", root + "/team", root + "/to/r1"}) {
        junk.publish(topic, "{not json");
        junk.publish(topic, R"({"v":1,"run":"another-run","type":"reply","from":"r1","seq":1})");
        junk.publish(topic, R"({"v":1,"run":"junk-test","type":"reply","from":"r9","seq":1})");
        junk.publish(topic, R"({"v":7,"run":"junk-test","type":"call","robots":["r1"],"seq":1})");
        junk.publish(topic, R"([1,2,3])");
      }
      junk.poll(std::chrono::milliseconds(5));
    }
  });
  const NetRun a = runLockstep("plan " + scenario + " --json");
  // Late messages stretch the run to a second or more, so that junk reaches every process while
  // it listens (an undelayed run can exchange all its messages between two batches of junk).
  const NetRun b = runLockstep("plan " + scenario + " --json --run-id " + run + " --bus " +
                               broker.url() + " --bus-faults delay=10-20ms");
  done = true;
  sender.join();
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(withoutTimes(a.out), withoutTimes(b.out));
  EXPECT_NE(b.err.find("ignored malformed JSON"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("ignored a message of another run"), std::string::npos);
  EXPECT_NE(b.err.find("ignored a message from an unknown robot"), std::string::npos);
  EXPECT_GT(counter(b.err, "ignored"), 0u);
}

}  // namespace
}  // namespace lockstep::testing
