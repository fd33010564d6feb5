#include "maps/scenario_faults.hpp"

#include <cmath>

namespace lockstep::maps::detail {
namespace {

// The largest impulse a push may have (N s): a 10 kg robot thrown at 10 m/s, ten times its
// usual top speed. Beyond it the push is a crash, not a disturbance a controller recovers from.
constexpr double kMaxImpulse = 100.0;

}  // namespace

bool isFault(const YAML::Node& entry) {
  return entry.IsMap() && YamlSource::get(entry, "time").IsDefined() &&
         !YamlSource::get(entry, "after").IsDefined();
}

core::Fault readFault(const YamlSource& src, const YAML::Node& entry, const core::Problem& p) {
  src.checkMapping(entry, "a physical fault", {"time", "stall", "slip", "push", "impulse"});
  core::Fault f;
  const YAML::Node time = YamlSource::get(entry, "time");
  f.timeSeconds = src.number(time, "a time in seconds");
  if (!(f.timeSeconds >= 0.0) || !std::isfinite(f.timeSeconds))
    src.fail(time, "'time' must be a finite number of seconds, 0 or more");
  const YAML::Node stall = YamlSource::get(entry, "stall");
  const YAML::Node slip = YamlSource::get(entry, "slip");
  const YAML::Node push = YamlSource::get(entry, "push");
  const int kinds = stall.IsDefined() + slip.IsDefined() + push.IsDefined();
  if (kinds != 1) src.fail(entry, "a physical fault needs exactly one of 'stall', 'slip', 'push'");
  const YAML::Node who = stall.IsDefined() ? stall : slip.IsDefined() ? slip : push;
  f.kind = stall.IsDefined()  ? core::Fault::Kind::Stall
           : slip.IsDefined() ? core::Fault::Kind::Slip
                              : core::Fault::Kind::Push;
  const std::string rn = src.scalar(who, "a robot name");
  const auto r = p.findRobot(rn);
  if (!r) src.fail(who, std::string("unknown robot '") + rn + "' to " + core::faultName(f.kind));
  f.robot = *r;
  const YAML::Node impulse = YamlSource::get(entry, "impulse");
  if (f.kind != core::Fault::Kind::Push) {
    if (impulse.IsDefined()) src.fail(impulse, "'impulse' belongs to a 'push'");
    return f;
  }
  if (!impulse.IsDefined()) src.fail(entry, "a 'push' needs 'impulse: [X, Y]' (N s)");
  if (!impulse.IsSequence() || impulse.size() != 2)
    src.fail(impulse, "'impulse' must be a list of two numbers [X, Y] (N s)");
  const double x = src.number(impulse[0], "an impulse in N s");
  const double y = src.number(impulse[1], "an impulse in N s");
  if (!std::isfinite(x) || !std::isfinite(y) || std::hypot(x, y) > kMaxImpulse)
    src.fail(impulse, "'impulse' must be finite and at most 100 N s long");
  f.impulse = {x, y};
  return f;
}

}  // namespace lockstep::maps::detail
