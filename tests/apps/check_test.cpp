// `lockstep check`: regression scenarios with expect: blocks, their report, JUnit XML and
// golden physics records.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/apps/cli_run.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::testing {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A fresh folder for one test.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lockstep-check-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Example 2 of the library (its map given by absolute path) followed by `extra` YAML.
std::string example2(const std::string& extra) {
  return "name: example-2\nmap: " + libraryFile("corridor.yaml").string() +
         "\nrobots:\n  - {name: r1, start: p5, spec: 'F in(o1, p5)'}\n"
         "  - {name: r2, start: p1, spec: 'F in(o1, p4)'}\n"
         "objects:\n  - {name: o1, start: p3}\n" +
         extra;
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

TEST(Check, TheLibraryScenariosPassAndTheJunitFileSaysSo) {
  const fs::path xml = scratch("library") / "r.xml";
  const CliRun r = run("check " + libraryFile("").string() + " --junit " + xml.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("PASS " + libraryFile("example-2.yaml").string() + "\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("SKIP " + libraryFile("corridor.yaml").string() + ": no expect: block\n"),
            std::string::npos)
      << r.out;
  // Skipped: corridor.yaml, the map warehouse-small.map.yaml, and the full-LTL patrol.yaml and
  // keepout.yaml (lasso plans have no expect: block yet).
  EXPECT_NE(r.out.find("check: 10 passed, 0 failed, 0 bad input, 2 skipped (no expect: block)\n"),
            std::string::npos)
      << r.out;
  const std::string x = readText(xml);
  EXPECT_NE(x.find("<testsuites tests=\"12\" failures=\"0\" errors=\"0\" skipped=\"2\">"),
            std::string::npos)
      << x;
  EXPECT_EQ(x.find("<failure"), std::string::npos) << x;
}

TEST(Check, AWrongCostFailsWithExpectedAndGotInTheLineAndTheJunitFile) {
  const fs::path d = scratch("cost");
  const fs::path f = write(d / "wrong.yaml", example2("expect: {cost: 7}\n"));
  const CliRun r = run("check " + f.string() + " --junit " + (d / "r.xml").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("FAIL " + f.string() + ": cost: expected 7, got 8\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("check: 0 passed, 1 failed, 0 bad input, 0 skipped"), std::string::npos);
  const std::string x = readText(d / "r.xml");
  EXPECT_NE(x.find("<failure message=\"cost: expected 7, got 8\">"), std::string::npos) << x;
  EXPECT_NE(x.find("failures=\"1\""), std::string::npos) << x;
}

TEST(Check, ACostBoundAndTheSatisfiedFlagAreCompared) {
  const fs::path d = scratch("bound");
  write(d / "a.yaml", example2("expect: {cost: {max: 8}, satisfied: true}\n"));
  write(d / "b.yaml", example2("expect: {planner: selfish, cost: {max: 10}, satisfied: false}\n"));
  const CliRun r = run("check " + d.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("PASS " + (d / "a.yaml").string() + "\n"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("FAIL " + (d / "b.yaml").string() +
                 ": satisfied: expected false, got true; cost: expected at most 10, got 13\n"),
      std::string::npos)
      << r.out;
}

// max_accel is the gain of the robots' controller (how hard they speed up and brake): the same
// scenario with another value drives other trajectories, and the golden record catches it.
TEST(Check, AChangedControllerGainMakesThePhysicsRecordFail) {
  const fs::path d = scratch("gain");
  fs::copy_file(libraryFile("example-2.run"), d / "example-2.run");
  const std::string expect = "expect:\n  physics: {record: example-2.run, tolerance: 0.01}\n";
  const fs::path same = write(d / "same.yaml", example2(expect));
  const fs::path changed =
      write(d / "changed.yaml", example2("physics: {max_accel: 1.5}\n" + expect));
  const CliRun ok = run("check " + same.string());
  EXPECT_EQ(ok.status, 0) << ok.out;
  const CliRun r = run("check " + changed.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("FAIL " + changed.string() +
                       ": physics record example-2.run: the run differs (tolerance 0.01 m): "),
            std::string::npos)
      << r.out;
}

TEST(Check, UpdateWritesAMissingRecordThatTheNextRunMatches) {
  const fs::path d = scratch("update");
  const fs::path f = write(d / "s.yaml", example2("expect:\n  physics: {record: s.run}\n"));
  const CliRun missing = run("check " + f.string());
  EXPECT_EQ(missing.status, 1) << missing.out;
  EXPECT_NE(missing.out.find("FAIL " + f.string() +
                             ": physics record s.run: missing (write it with lockstep check "
                             "--update)\n"),
            std::string::npos)
      << missing.out;
  const CliRun update = run("check --update " + f.string());
  EXPECT_EQ(update.status, 0) << update.out;
  EXPECT_NE(update.out.find("  wrote " + (d / "s.run").string() + "\n"), std::string::npos)
      << update.out;
  EXPECT_EQ(readText(d / "s.run"), readText(libraryFile("example-2.run")))
      << "the same run as the library's record of Example 2";
  EXPECT_EQ(run("check " + f.string()).status, 0);
}

TEST(Check, PhysicalLimitsAreCheckedOnTheBox2dRun) {
  const fs::path d = scratch("limits");
  const fs::path slow = write(d / "a.yaml", example2("expect:\n  physics: {max_time: 2}\n"));
  const fs::path close =
      write(d / "b.yaml", example2("expect:\n  physics: {min_separation: 0.5}\n"));
  const fs::path fine =
      write(d / "c.yaml", example2("expect:\n  physics: {max_time: 10, min_separation: 0.4}\n"));
  const CliRun r = run("check " + d.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("FAIL " + slow.string() +
                       ": physics max_time: expected the run to end within 2 s, it was stopped "
                       "at 2.01667 s\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("FAIL " + close.string() +
                       ": physics min_separation: expected at least 0.5 m, got 0.45"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("PASS " + fine.string() + "\n"), std::string::npos) << r.out;
}

TEST(Check, ParallelRunsPrintTheSameLinesInTheSameOrder) {
  const std::string lib = libraryFile("").string();
  const CliRun one = run("check " + lib);
  const CliRun two = run("check -j 3 " + lib);
  EXPECT_EQ(one.status, 0) << one.out;
  EXPECT_EQ(two.status, 0) << two.out;
  EXPECT_EQ(two.out, one.out);
}

TEST(Check, ABadExpectBlockIsBadInputAtTheValue) {
  const fs::path d = scratch("bad");
  const fs::path f = write(d / "s.yaml", example2("expect:\n  cost: -1\n"));
  const CliRun r = run("check " + f.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("ERROR " + f.string() + "\n" + f.string() +
                       ":9:9: error: expect: cost -1 is out of range: at least 0\n"),
            std::string::npos)
      << r.out;
}

TEST(Check, APathThatDoesNotExistIsBadInput) {
  const CliRun r = run("check /nonexistent/scenarios");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(r.out, "lockstep: error: no such file or directory: /nonexistent/scenarios\n");
}

TEST(Check, HelpCheckShowsItsUsage) {
  const CliRun r = run("help check");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "usage: lockstep check PATH... [options]");
}

}  // namespace
}  // namespace lockstep::testing
