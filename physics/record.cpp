#include "physics/record.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace lockstep::physics {
namespace {
constexpr const char* kHeader = "lockstep-run 1";
}  // namespace

std::string recordRun(const core::Problem& p, const SimulationResult& run) {
  std::ostringstream os;
  os << kHeader << " " << p.name << "\n";
  char line[256];
  for (std::size_t k = 0; k < run.events.size(); ++k) {
    const core::Event& e = run.events[k];
    if (e.kind == core::ActionKind::Move)
      std::snprintf(line, sizeof line, "event %zu %.6f %s move %s %s\n", k + 1, run.eventTimes[k],
                    p.robot(e.robot).name.c_str(), p.workspace.regionName(e.from).c_str(),
                    p.workspace.regionName(e.to).c_str());
    else
      std::snprintf(line, sizeof line, "event %zu %.6f %s %s %s %s\n", k + 1, run.eventTimes[k],
                    p.robot(e.robot).name.c_str(), core::actionName(e.kind),
                    p.object(e.object).name.c_str(), p.workspace.regionName(e.from).c_str());
    os << line;
  }
  for (const Sample& s : run.samples) {
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      if (!s.present[r]) continue;
      std::snprintf(line, sizeof line, "pose %.6f robot %s %.6f %.6f -\n", s.t,
                    p.robots[r].name.c_str(), s.robots[r].x(), s.robots[r].y());
      os << line;
    }
    for (std::size_t o = 0; o < s.objects.size(); ++o) {
      const int h = s.holder[o];
      std::snprintf(line, sizeof line, "pose %.6f object %s %.6f %.6f %s\n", s.t,
                    p.objects[o].name.c_str(), s.objects[o].x(), s.objects[o].y(),
                    h >= 0 ? p.robots[static_cast<std::size_t>(h)].name.c_str() : "-");
      os << line;
    }
  }
  return os.str();
}

std::optional<std::string> compareRuns(const std::string& recorded, const std::string& now,
                                       double tolerance) {
  std::istringstream a(recorded), b(now);
  std::string la, lb;
  std::size_t n = 0;
  auto words = [](const std::string& s) {
    std::istringstream is(s);
    std::vector<std::string> w;
    for (std::string x; is >> x;) w.push_back(x);
    return w;
  };
  while (true) {
    const bool ha = static_cast<bool>(std::getline(a, la));
    const bool hb = static_cast<bool>(std::getline(b, lb));
    ++n;
    if (!ha && !hb) return std::nullopt;
    if (!ha) return "line " + std::to_string(n) + ": the new run goes on: " + lb;
    if (!hb) return "line " + std::to_string(n) + ": the new run ends before: " + la;
    if (n == 1) {
      if (la.rfind(kHeader, 0) != 0) return std::string("the recorded file is not a lockstep run");
      continue;
    }
    const auto wa = words(la), wb = words(lb);
    const bool pose = !wa.empty() && wa[0] == "pose";
    bool same = wa.size() == wb.size() && !wa.empty() && wa[0] == wb[0];
    for (std::size_t i = 0; same && i < wa.size(); ++i) {
      const bool numeric = pose ? (i == 1 || i == 4 || i == 5) : i == 2;
      if (!numeric) {
        same = wa[i] == wb[i];
        continue;
      }
      const double tol = pose && i >= 4 ? tolerance : 1e-6;
      same = std::fabs(std::stod(wa[i]) - std::stod(wb[i])) <= tol;
    }
    if (!same) return "line " + std::to_string(n) + ": recorded '" + la + "', now '" + lb + "'";
  }
}

}  // namespace lockstep::physics
