// The transitions a RemoteTeam holds back for quiet agents, and their delivery (docs/bus.md,
// "Quiet agents hear transitions late").
#include <algorithm>
#include <string>
#include <vector>

#include "net/remote_team.hpp"

namespace lockstep::net {

using core::RobotId;
using core::coord::Message;

void RemoteTeam::holdBack(const std::vector<Message>& batch, const std::vector<RobotId>& held) {
  if (held.empty()) return;
  for (RobotId r : held)
    if (lateFrom_[r.index()] == std::string::npos) lateFrom_[r.index()] = late_.size();
  late_.insert(late_.end(), batch.begin(), batch.end());
  // Not too many at once: they go out in one message.
  constexpr std::size_t kMaxLate = 128;
  std::size_t first = late_.size();
  std::vector<RobotId> behind;
  for (std::size_t r = 0; r < lateFrom_.size(); ++r)
    if (lateFrom_[r] != std::string::npos) {
      first = std::min(first, lateFrom_[r]);
      behind.push_back(RobotId::fromIndex(r));
    }
  if (late_.size() - first >= kMaxLate) catchUp(behind);
}

void RemoteTeam::catchUp(const std::vector<RobotId>& robots) {
  std::size_t first = late_.size();
  std::vector<RobotId> to;
  std::string skip;
  for (RobotId r : robots)
    if (lateFrom_[r.index()] != std::string::npos) {
      if (alive(r)) to.push_back(r);
      first = std::min(first, lateFrom_[r.index()]);
    }
  for (RobotId r : to)
    skip += std::string(skip.empty() ? "" : ",") + names_.robot(r) + ":" +
            std::to_string(lateFrom_[r.index()] - first);
  for (RobotId r : robots) lateFrom_[r.index()] = std::string::npos;
  if (!to.empty()) {
    std::string body = envelope(options_.runId, "deliver") + ",\"robots\":" + robotList(to) +
                       ",\"skip\":{" + skip + "},\"messages\":[";
    for (std::size_t i = first; i < late_.size(); ++i)
      body += (i > first ? "," : "") + encodeMessage(names_, late_[i]);
    body += "]";
    catchingUp_ = true;
    const auto replies = exchange({}, std::move(body), to);
    catchingUp_ = false;
    // Quiet agents say nothing to transitions; what they said anyway is published as usual.
    for (RobotId r : to)
      if (const auto it = replies.find(r); it != replies.end()) {
        if (const Json* out = it->second.find("out"))
          for (const Json& said : out->items()) publishOutputs(r, &said);
        takeReply(r, it->second);
      }
  }
  // Forget what every robot has heard.
  std::size_t keep = late_.size();
  for (std::size_t f : lateFrom_)
    if (f != std::string::npos) keep = std::min(keep, f);
  late_.erase(late_.begin(), late_.begin() + static_cast<std::ptrdiff_t>(keep));
  for (std::size_t& f : lateFrom_)
    if (f != std::string::npos) f -= keep;
}

}  // namespace lockstep::net
