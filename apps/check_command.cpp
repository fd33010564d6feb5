// `lockstep check PATH... [--junit FILE] [--update] [-j N]`
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "apps/scenario_check.hpp"

namespace lockstep::apps {

const char* const kCheckHelp = R"(usage: lockstep check PATH... [options]

Runs regression scenarios: every scenario file (a directory: every *.yaml and *.yml file in it
and below, in path order) whose `expect:` block says what its run must give, e.g.

  expect:
    planner: decentralized    # default: the default planner
    satisfied: true
    cost: 8                   # or {max: 10}; of a lasso plan: its prefix
    cycle_cost: 8             # one lap of a lasso plan's cycle (0: none); or {max: N}
    robots:                   # per robot, the same two keys
      r1: {cost: 0, cycle_cost: 8}
    physics:                  # also run it on Box2D in closed loop (as lockstep simulate)
      max_time: 30            # simulated seconds, at most
      min_separation: 0.35    # metres between robot centres, at least
      record: example-2.run   # golden run next to the file (lockstep simulate --record)...
      tolerance: 0.01         # ...poses within this many metres (default 0.001)

A scenario with a spec that is not co-safe is planned as a lasso (expect planner: centralized);
its physics run carries out the prefix and 2 laps of the cycle (as lockstep simulate).

Files without `expect:` (maps, other scenarios) are skipped and counted. Prints one line per
file (PASS, FAIL with each expectation that failed, expected and got, SKIP, ERROR) and a
summary line. See docs/scenario-format.md.

options:
  --junit FILE   also write the results as JUnit XML to FILE
  --update       rewrite the golden records (physics: record:) from this run instead of
                 comparing; the other expectations are still checked
  -j, --jobs N   run N scenarios at once (default 1); the output order stays the path order
  -h, --help     show this help

Exit status: 0 every expectation holds, 1 one failed, 2 bad input (an argument, a path that
does not exist, a scenario or an expect: block that is invalid).
)";

namespace {

struct CheckArgs {
  std::vector<std::filesystem::path> paths;
  std::filesystem::path junit;
  bool update = false;
  long long jobs = 1;
};

OptionParser checkParser(CheckArgs& a) {
  auto jobs = [&a](const char* name) {
    return integerOption(name, 1, 256, "a number of jobs from 1 to 256", QuoteValue::Yes,
                         [&a](long long n) { a.jobs = n; });
  };
  return OptionParser(kCheckHelp,
                      {textOption("--junit", a.junit), flagOption("--update", a.update), jobs("-j"),
                       jobs("--jobs")},
                      [&a](const std::string& arg) -> std::string {
                        a.paths.emplace_back(arg);
                        return {};
                      });
}

bool isScenarioFile(const std::filesystem::path& p) {
  return p.extension() == ".yaml" || p.extension() == ".yml";
}

// The files named by `paths`, directories expanded (recursively, sorted); an error message for
// a path that does not exist.
std::string collect(const std::vector<std::filesystem::path>& paths,
                    std::vector<std::filesystem::path>& files) {
  for (const std::filesystem::path& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> found;
      for (auto it = std::filesystem::recursive_directory_iterator(p, ec);
           !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file() && isScenarioFile(it->path())) found.push_back(it->path());
      if (ec) return "cannot read the directory " + p.string() + ": " + ec.message();
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::exists(p, ec)) {
      files.push_back(p);
    } else {
      return "no such file or directory: " + p.string();
    }
  }
  return {};
}

// Every file checked by `jobs` threads; outcomes in the order of `files`.
std::vector<CheckOutcome> checkAll(const std::vector<std::filesystem::path>& files, bool update,
                                   std::size_t jobs) {
  std::vector<CheckOutcome> outcomes(files.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++)
      outcomes[i] = checkScenario(files[i], update);
  };
  std::vector<std::jthread> threads;
  for (std::size_t t = 1; t < std::min(jobs, files.size()); ++t) threads.emplace_back(work);
  work();
  return outcomes;  // the jthreads join first
}

void printOutcome(const CheckOutcome& o) {
  const std::string file = o.file.string();
  switch (o.status) {
    case CheckOutcome::Status::Passed:
      std::printf("PASS %s\n", file.c_str());
      break;
    case CheckOutcome::Status::Failed: {
      std::string why;
      for (const std::string& f : o.failures) why += (why.empty() ? "" : "; ") + f;
      std::printf("FAIL %s: %s\n", file.c_str(), why.c_str());
      break;
    }
    case CheckOutcome::Status::Skipped:
      std::printf("SKIP %s: %s\n", file.c_str(), o.message.c_str());
      break;
    case CheckOutcome::Status::BadInput:
      std::printf("ERROR %s\n", file.c_str());
      std::fflush(stdout);
      std::cerr << o.message << "\n";
      break;
  }
  for (const std::filesystem::path& r : o.updated) std::printf("  wrote %s\n", r.c_str());
}

}  // namespace

ExitCode runCheck(const std::vector<std::string>& args) {
  CheckArgs a;
  if (const auto stop = checkParser(a).parse(args)) return *stop;
  if (a.paths.empty()) return usageError("check needs a scenario file or directory", kCheckHelp);
  std::vector<std::filesystem::path> files;
  if (const std::string why = collect(a.paths, files); !why.empty()) return inputError(why);
  const std::vector<CheckOutcome> outcomes =
      checkAll(files, a.update, static_cast<std::size_t>(a.jobs));
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const CheckOutcome& o : outcomes) {
    printOutcome(o);
    ++counts[static_cast<int>(o.status)];
  }
  std::fflush(stdout);
  using S = CheckOutcome::Status;
  std::printf("check: %zu passed, %zu failed, %zu bad input, %zu skipped (no expect: block)\n",
              counts[static_cast<int>(S::Passed)], counts[static_cast<int>(S::Failed)],
              counts[static_cast<int>(S::BadInput)], counts[static_cast<int>(S::Skipped)]);
  if (!a.junit.empty()) {
    std::ofstream x(a.junit, std::ios::binary);
    x << junitXml(outcomes);
    if (!x) return inputError("cannot write " + a.junit.string());
  }
  if (counts[static_cast<int>(S::BadInput)] > 0) return ExitCode::BadInput;
  return successIf(counts[static_cast<int>(S::Failed)] == 0);
}

}  // namespace lockstep::apps
