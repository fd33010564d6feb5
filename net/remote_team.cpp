#include "net/remote_team.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <utility>

namespace lockstep::net {

using core::RobotId;
using core::coord::ActResult;
using core::coord::AgentStatus;
using core::coord::Message;
using Clock = std::chrono::steady_clock;

/// The executor's handle on one remote agent: calls become requests, queries answer from the
/// agent's last report.
class RemoteAgent final : public core::coord::AgentLink {
 public:
  RemoteAgent(RemoteTeam& team, RobotId r) : team_(team), r_(r) {}

  void plan() override { team_.call(r_, "plan"); }
  void announce(std::uint32_t epoch, const std::vector<RobotId>& members) override {
    team_.call(r_, "announce",
               ",\"epoch\":" + std::to_string(epoch) + ",\"members\":" + team_.robotList(members));
  }
  void sendPairCosts() override { team_.call(r_, "pair_costs"); }
  void lead() override { team_.call(r_, "lead"); }
  void coordinate() override { team_.call(r_, "coordinate"); }
  void clearReorder() override { team_.call(r_, "clear_reorder"); }
  // A settled agent's solicit and step would only set what it waits for: not called, the
  // agent is told at its next request (see RobotAgent::settled).
  void solicit() override {
    if (!settledNow()) team_.call(r_, "solicit");
  }
  bool step(const core::coord::ActFn& act) override {
    if (settledNow()) {
      report_.waiting = *report_.settled;
      owesSettle_ = true;
      return false;
    }
    team_.act_ = &act;
    const Json reply = team_.call(r_, "step");
    team_.act_ = nullptr;
    return flagAt(reply, "result");
  }
  void leave() override {
    if (!gone_.empty()) {
      // Its process is gone: the team hears it left (what the agent would have said).
      Message m;
      m.kind = Message::Kind::Left;
      m.from = r_;
      team_.bus_.publish(std::move(m));
      report_.status = AgentStatus::Gone;
      return;
    }
    team_.call(r_, "leave");
  }
  void completed(const core::Event& e) override {
    team_.call(r_, "completed", ",\"event\":" + encodeEvent(team_.names_, e));
  }
  void aborted(const std::string& why, core::RegionId avoid) override {
    team_.call(r_, "aborted",
               ",\"why\":" + jsonQuote(why) + ",\"avoid\":" + team_.names_.region(avoid));
  }
  void dropCooperation() override { team_.call(r_, "drop_cooperation"); }
  bool acceptsDetour(core::RegionId to) override {
    return flagAt(team_.call(r_, "accepts_detour", ",\"region\":" + team_.names_.region(to)),
                  "result");
  }

  AgentStatus status() const override {
    return gone_.empty() || report_.status == AgentStatus::Gone ? report_.status
                                                                : AgentStatus::Failed;
  }
  bool satisfied() const override { return report_.satisfied; }
  bool wantsReorder() const override { return gone_.empty() && report_.wantsReorder; }
  bool busy() const override { return gone_.empty() && report_.busy; }
  const std::optional<core::Event>& inFlight() const override { return report_.inFlight; }
  const std::string& failure() const override { return gone_.empty() ? report_.failure : gone_; }
  const std::string& waiting() const override { return report_.waiting; }
  std::size_t statesExpanded() const override { return report_.statesExpanded; }
  core::plan::RobotPlan::Order planOrder() const override { return report_.planOrder; }

  AgentReport report_;
  std::string gone_;         // why its process left the team, when it did
  bool owesSettle_ = false;  // a step was skipped: the next request says so

  [[nodiscard]] bool settledNow() const { return gone_.empty() && report_.settled.has_value(); }
  [[nodiscard]] bool quietNow() const { return gone_.empty() && report_.quiet; }
  [[nodiscard]] RobotId robot() const { return r_; }

 private:
  RemoteTeam& team_;
  RobotId r_;
};

void RemoteTeam::RoutingBus::publish(Message m) {
  if (m.kind == Message::Kind::Transition) ++team_.traffic_.transitions;
  if (team_.trace_) team_.trace_(m);
  team_.queue_.push_back(std::move(m));
}

void RemoteTeam::RoutingBus::flush() {
  team_.flushQueue();
}

RemoteTeam::RemoteTeam(const core::Problem& problem, const core::coord::AgentConfig& config,
                       std::function<void(const Message&)> trace,
                       std::unique_ptr<MqttClient> client, RemoteTeamOptions options)
    : problem_(problem),
      config_(config),
      trace_(std::move(trace)),
      client_(std::move(client)),
      options_(std::move(options)),
      topics_(options_.runId),
      names_(problem),
      bus_(*this),
      agents_(problem.robots.size()),
      joined_(problem.robots.size(), 0),
      hung_(problem.robots.size(), 0),
      current_(problem.robots.size()),
      latest_(problem.robots.size()),
      left_(problem.robots.size(), 0),
      expected_(problem.robots.size(), 0),
      waitingSince_(problem.robots.size()),
      lateFrom_(problem.robots.size(), std::string::npos),
      nested_(problem.robots.size()),
      unannounced_(problem.robots.size()) {
  if (!options_.log)
    options_.log = [](const std::string& s) { std::cerr << "lockstep: bus: " << s << "\n"; };
  roundTrip_ = RoundTrip(options_.retransmit);
  client_->subscribe(topics_.executor());
  client_->subscribe(topics_.members());
  // The run is on (an "ended" of an earlier run with this id no longer holds).
  client_->publish(
      topics_.member("executor"),
      envelope(options_.runId, "member") + ",\"robot\":\"executor\",\"state\":\"running\"}", true,
      true);
}

RemoteTeam::~RemoteTeam() {
  finish();
}

void RemoteTeam::finish() {
  if (finished_) return;
  finished_ = true;
  const std::string stop = envelope(options_.runId, "stop") + "}";
  for (int k = 0; k < 2; ++k) client_->publish(topics_.team(), stop, false, true);
  // Quiet agents listen only on their own topics.
  for (const auto& a : agents_)
    if (a && a->report_.quiet)
      client_->publish(topics_.agent(problem_.robot(a->robot()).name), stop, false, true);
  // Retained: an agent that starts (or comes back) after the run learns it is over.
  client_->publish(
      topics_.member("executor"),
      envelope(options_.runId, "member") + ",\"robot\":\"executor\",\"state\":\"ended\"}", true,
      true);
  client_->disconnect();
}

bool RemoteTeam::awaitMembers(std::chrono::milliseconds timeout, std::string* why) {
  const auto until = Clock::now() + timeout;
  auto missing = [this] {
    std::string s;
    for (std::size_t r = 0; r < joined_.size(); ++r)
      if (!joined_[r]) s += (s.empty() ? "" : ", ") + problem_.robots[r].name;
    return s;
  };
  while (!missing().empty()) {
    const auto now = Clock::now();
    if (now >= until) {
      if (why) *why = "no agent joined for " + missing();
      return false;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - now);
    if (auto in = client_->poll(std::min(left, std::chrono::milliseconds(100)))) handle(*in);
  }
  return true;
}

std::string RemoteTeam::robotList(const std::vector<RobotId>& robots) const {
  std::string s = "[";
  for (std::size_t i = 0; i < robots.size(); ++i) s += (i ? "," : "") + names_.robot(robots[i]);
  return s + "]";
}

bool RemoteTeam::alive(RobotId r) const {
  return r.index() < agents_.size() && agents_[r.index()] && agents_[r.index()]->gone_.empty();
}

void RemoteTeam::send(const std::string& topic, const std::string& payload) {
  ++traffic_.sent;
  traffic_.sentBytes += payload.size();
  client_->publish(topic, payload);
}

void RemoteTeam::ignore(const std::string& why) {
  ++traffic_.ignored;
  options_.log("ignored " + why);
}

std::map<RobotId, Json> RemoteTeam::exchange(const std::string& topic, std::string body,
                                             const std::vector<RobotId>& robots) {
  if (!catchingUp_) {
    std::vector<RobotId> behind;
    for (RobotId r : robots)
      if (alive(r) && lateFrom_[r.index()] != std::string::npos) behind.push_back(r);
    if (!behind.empty()) catchUp(behind);
  }
  Exchange ex;
  ex.seq = ++seq_;
  for (RobotId r : robots)
    if (alive(r)) ex.missing.insert(r);
  if (ex.missing.empty()) return {};
  std::string settle;
  for (RobotId r : ex.missing)
    if (std::exchange(agents_[r.index()]->owesSettle_, false))
      settle += (settle.empty() ? "" : ",") + names_.robot(r);
  if (!settle.empty()) body += ",\"settle\":[" + settle + "]";
  const std::string payload = body + ",\"seq\":" + std::to_string(ex.seq) + "}";
  open_.push_back(&ex);
  if (!topic.empty()) send(topic, payload);
  // Quiet agents listen only on their own topics.
  for (RobotId r : ex.missing)
    if (topic.empty() || agents_[r.index()]->report_.quiet)
      send(topics_.agent(problem_.robot(r).name), payload);
  const auto first = Clock::now();
  for (RobotId r : ex.missing) waitingSince_[r.index()] = first;
  auto last = first;
  int repeats = 0;
  while (!ex.missing.empty()) {
    const auto wait = roundTrip_.timeout(repeats) - (Clock::now() - last);
    if (auto in =
            client_->poll(std::max(std::chrono::milliseconds(1),
                                   std::chrono::duration_cast<std::chrono::milliseconds>(wait))))
      handle(*in);
    giveUpSilent(ex);
    for (auto it = ex.missing.begin(); it != ex.missing.end();)
      it = alive(*it) ? std::next(it) : ex.missing.erase(it);
    if (!ex.missing.empty() && Clock::now() - last >= roundTrip_.timeout(repeats)) {
      // Again, to each robot still missing on its own topic (the others have answered).
      for (RobotId r : ex.missing) {
        ++traffic_.retransmitted;
        send(topics_.agent(problem_.robot(r).name), payload);
      }
      ++repeats;
      last = Clock::now();
    }
  }
  if (repeats == 0) roundTrip_.sample(Clock::now() - first);
  open_.pop_back();
  return std::move(ex.replies);
}

Json RemoteTeam::call(RobotId r, const std::string& op, const std::string& args) {
  std::string body = envelope(options_.runId, "call") + ",\"op\":\"" + op +
                     "\",\"robots\":" + robotList({r}) + args;
  auto replies = exchange(topics_.agent(problem_.robot(r).name), std::move(body), {r});
  const auto it = replies.find(r);
  if (it == replies.end()) return {};
  publishOutputs(r, it->second.find("out"));
  takeReply(r, it->second);
  return it->second;
}

void RemoteTeam::takeReply(RobotId from, const Json& reply) {
  RemoteAgent* a = agents_[from.index()].get();
  if (a == nullptr) return;
  if (const Json* rep = reply.find("report")) {
    if (auto r = decodeReport(names_, *rep))
      a->report_ = std::move(*r);
    else
      ignore("a bad report from " + problem_.robot(from).name);
  }
}

void RemoteTeam::publishOutputs(RobotId from, const Json* out) {
  if (out == nullptr) return;
  for (const Json& item : out->items()) {
    std::string why;
    auto m = decodeMessage(names_, item, &why);
    if (!m || m->from != from) {
      ignore("a message of " + problem_.robot(from).name + ": " +
             (m ? std::string("it names another sender") : why));
      continue;
    }
    if (m->kind == Message::Kind::Transition && unannounced_[from.index()] == m->event)
      unannounced_[from.index()].reset();
    bus_.publish(std::move(*m));
  }
}

void RemoteTeam::markGone(RobotId r, const std::string& why) {
  RemoteAgent* a = agents_[r.index()].get();
  if (a == nullptr || !a->gone_.empty()) return;
  a->gone_ = why;
  left_[r.index()] = 1;
  options_.log(why);
  // An event it did that the team has not heard of yet: the executor committed it, so the
  // team hears it now, as the agent would have told it.
  if (auto& e = unannounced_[r.index()]) {
    Message m;
    m.kind = Message::Kind::Transition;
    m.from = r;
    m.event = *e;
    e.reset();
    bus_.publish(std::move(m));
  }
  if (options_.restart && options_.restart(r)) {
    expected_[r.index()] = 1;
    options_.log("started a new agent process for " + problem_.robot(r).name);
  }
}

void RemoteTeam::giveUpSilent(const Exchange& ex) {
  if (options_.replyTimeout.count() <= 0) return;
  const auto now = Clock::now();
  for (RobotId r : ex.missing) {
    // Waiting in a nested exchange for the executor's answer is not silence.
    if (!alive(r) || nested_[r.index()].busy ||
        now - waitingSince_[r.index()] < options_.replyTimeout)
      continue;
    hung_[r.index()] = 1;
    const std::string& name = problem_.robot(r).name;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g",
                  std::chrono::duration<double>(options_.replyTimeout).count());
    markGone(r, "the agent of " + name + " left the team (no answer for " + seconds +
                    " s: taken as hung)");
    // Should it wake up, it stops instead of acting on a run that went on without it; the
    // stop names its process, so that another process of the robot (one that is to take over)
    // stays.
    const std::string& process = current_[r.index()];
    client_->publish(topics_.agent(name),
                     envelope(options_.runId, "stop") +
                         (process.empty() ? std::string() : ",\"agent\":" + jsonQuote(process)) +
                         "}",
                     false, true);
  }
}

void RemoteTeam::handleMember(const std::string& robot, const std::string& payload) {
  if (robot == "executor") return;
  const Json name = *Json::parse(jsonQuote(robot));
  const std::optional<RobotId> r = names_.robot(&name);
  if (!r || !r->valid()) {
    ignore("membership of unknown robot '" + robot + "'");
    return;
  }
  if (payload.empty()) return;  // cleared at the end of a run
  const auto v = Json::parse(payload);
  const auto state = v ? stringAt(*v, "state") : std::nullopt;
  if (!state || stringAt(*v, "run") != options_.runId) {
    ignore("a malformed membership message of " + robot);
    return;
  }
  // Which process: a restarted agent is another client than the one that left.
  const std::string process = stringAt(*v, "agent").value_or("");
  const std::size_t i = r->index();
  if (*state == "joined") {
    joined_[i] = 1;
    if (process == latest_[i] && !latest_[i].empty()) return;  // heard again (a reconnection)
    latest_[i] = process;
    if (current_[i].empty() && !left_[i]) return;  // before it is in the team
    if (left_[i]) {
      expected_[i] = 0;
      options_.log("a new agent process of " + robot +
                   " joined; it rejoins the team at the start of the next round");
    } else if (alive(*r)) {
      options_.log("a new agent process of " + robot +
                   " joined while its agent is in the team: it is taken only if that one leaves");
    } else {
      options_.log("ignored a new agent process of " + robot + ": " + robot +
                   " left the team for good");
    }
    return;
  }
  if (*state == "left") {
    if (!process.empty() && process != current_[i]) {
      // A process the team does not use: one that came back and went again before it was
      // taken, or the last will of one replaced already.
      if (process == latest_[i]) latest_[i] = current_[i];
      return;
    }
    joined_[i] = 0;
    markGone(*r, "the agent of " + robot + " left the team (its last will: connection lost)");
  }
}

std::vector<RobotId> RemoteTeam::returning() {
  std::vector<RobotId> back;
  if (finished_ || std::none_of(left_.begin(), left_.end(), [](std::uint8_t l) { return l != 0; }))
    return back;  // nobody's process left: nothing to hear
  // Memberships that came in meanwhile, then the restarted processes, which join soon.
  while (auto in = client_->poll(std::chrono::milliseconds(0))) handle(*in);
  const auto until = Clock::now() + options_.rejoinTimeout;
  auto expecting = [this] {
    return std::any_of(expected_.begin(), expected_.end(), [](std::uint8_t e) { return e != 0; });
  };
  while (expecting() && Clock::now() < until)
    if (auto in = client_->poll(std::chrono::milliseconds(100))) handle(*in);
  for (std::size_t r = 0; r < expected_.size(); ++r)
    if (std::exchange(expected_[r], 0))
      options_.log("the new agent process of " + problem_.robots[r].name +
                   " did not join in time; it rejoins when it does");
  for (std::size_t r = 0; r < left_.size(); ++r)
    if (left_[r] && !latest_[r].empty() && latest_[r] != current_[r])
      back.push_back(RobotId::fromIndex(r));
  return back;
}

void RemoteTeam::handle(const Incoming& in) {
  const std::string memberPrefix = topics_.root + "/members/";
  if (in.topic.starts_with(memberPrefix)) {
    handleMember(in.topic.substr(memberPrefix.size()), in.payload);
    return;
  }
  ++traffic_.received;
  traffic_.receivedBytes += in.payload.size();
  std::string err;
  const auto v = Json::parse(in.payload, &err);
  if (!v || v->type() != Json::Type::Object) {
    ignore("malformed JSON (" + (v ? std::string("not an object") : err) + ")");
    return;
  }
  if (countAt(*v, "v") != std::optional<std::uint64_t>(kWireVersion) ||
      stringAt(*v, "run") != options_.runId) {
    ignore("a message of another run or wire version");
    return;
  }
  const auto from = names_.robot(v->find("from"));
  const auto type = stringAt(*v, "type");
  if (!from || !from->valid() || !type || agents_[from->index()] == nullptr) {
    ignore("a message from an unknown robot or of no type");
    return;
  }
  if (!alive(*from)) {
    ignore("a message of " + problem_.robot(*from).name + ", which left the team");
    return;
  }
  waitingSince_[from->index()] = Clock::now();
  if (*type == "reply") {
    const auto seq = countAt(*v, "seq");
    for (Exchange* ex : open_)
      if (seq && *seq == ex->seq && ex->missing.erase(*from)) {
        ex->replies[*from] = *v;
        return;
      }
    return;  // a duplicate or a late answer
  }
  if (*type == "act" || *type == "flush") {
    handleNested(*from, *v, *type);
    return;
  }
  ignore("a message of unknown type '" + *type + "'");
}

void RemoteTeam::handleNested(RobotId from, const Json& v, const std::string& type) {
  Nested& n = nested_[from.index()];
  const auto aseq = countAt(v, "aseq");
  if (!aseq) {
    ignore("a request without aseq");
    return;
  }
  const std::string to = topics_.agent(problem_.robot(from).name);
  if (*aseq == n.last) {
    if (!n.busy) send(to, n.answer);  // its answer was lost
    return;
  }
  if (*aseq < n.last) return;
  n.last = *aseq;
  n.busy = true;
  publishOutputs(from, v.find("out"));
  std::string answer = envelope(options_.runId, "answer") + ",\"to\":" + names_.robot(from) +
                       ",\"aseq\":" + std::to_string(*aseq);
  if (type == "act") {
    const Json* ev = v.find("event");
    const auto e = ev ? decodeEvent(names_, *ev) : std::nullopt;
    ActResult r{ActResult::Kind::Refused, "no event"};
    if (e && e->robot == from && act_ != nullptr) r = (*act_)(*e);
    if (r.kind == ActResult::Kind::Done) unannounced_[from.index()] = *e;
    const char* kind = r.kind == ActResult::Kind::Done      ? "done"
                       : r.kind == ActResult::Kind::Started ? "started"
                                                            : "refused";
    answer += std::string(",\"result\":\"") + kind + "\",\"why\":" + jsonQuote(r.why);
  } else {
    flushQueue();  // returns at once inside a flush, as the in-process bus does
  }
  answer += "}";
  n.answer = answer;
  n.busy = false;
  waitingSince_[from.index()] = Clock::now();
  send(to, answer);
}

void RemoteTeam::flushQueue() {
  if (flushing_) return;
  flushing_ = true;
  while (!queue_.empty()) {
    std::vector<Message> batch(std::make_move_iterator(queue_.begin()),
                               std::make_move_iterator(queue_.end()));
    queue_.clear();
    // Quiet robots that hear only transitions of this batch hear them later (catchUp). Who
    // hears what, in one pass over the batch: a message to one robot, or to all but its
    // sender; counted per robot, and for all (other: not a transition).
    const std::size_t n = agents_.size();
    std::vector<std::size_t> direct(n, 0), directOther(n, 0), ownToAll(n, 0), ownOther(n, 0);
    std::size_t toAll = 0, toAllOther = 0;
    for (const Message& m : batch) {
      const bool other = m.kind != Message::Kind::Transition;
      if (m.to.valid()) {
        if (m.to.index() >= n) continue;
        ++direct[m.to.index()];
        directOther[m.to.index()] += other;
        continue;
      }
      ++toAll;
      toAllOther += other;
      if (m.from.valid() && m.from.index() < n) {
        ++ownToAll[m.from.index()];
        ownOther[m.from.index()] += other;
      }
    }
    std::vector<RobotId> to, held;
    for (std::size_t r = 0; r < n; ++r) {
      const RobotId id = RobotId::fromIndex(r);
      if (!alive(id)) continue;
      const bool hears = direct[r] > 0 || toAll > ownToAll[r];
      const bool transitionsOnly = directOther[r] == 0 && toAllOther == ownOther[r];
      if (hears) (transitionsOnly && agents_[r]->quietNow() ? held : to).push_back(id);
    }
    if (to.empty()) {
      holdBack(batch, held);
      continue;
    }
    std::string body =
        envelope(options_.runId, "deliver") + ",\"robots\":" + robotList(to) + ",\"messages\":[";
    for (std::size_t i = 0; i < batch.size(); ++i)
      body += (i ? "," : "") + encodeMessage(names_, batch[i]);
    body += "]";
    const auto replies = exchange(topics_.team(), std::move(body), to);
    // The in-process order: per message, the receivers' answers in robot order.
    for (std::size_t i = 0; i < batch.size(); ++i)
      for (RobotId r : to) {
        const auto it = replies.find(r);
        if (it == replies.end()) continue;
        const Json* out = it->second.find("out");
        if (out && i < out->items().size()) publishOutputs(r, &out->items()[i]);
      }
    for (const auto& [r, reply] : replies) takeReply(r, reply);
    holdBack(batch, held);
  }
  flushing_ = false;
}

void RemoteTeam::add(RobotId r, const core::TeamState& world) {
  const std::size_t i = r.index();
  if (left_[i]) {
    // A new process of a robot that left: nothing of the old one carries over.
    options_.log("the agent of " + problem_.robot(r).name + " joined the team again");
    left_[i] = 0;
    hung_[i] = 0;
    nested_[i] = Nested{};
    unannounced_[i].reset();
    lateFrom_[i] = std::string::npos;
  }
  current_[i] = latest_[i];
  agents_[i] = std::make_unique<RemoteAgent>(*this, r);
  // To the process that joined last: another one of the robot (a second start) stays idle.
  call(r, "create",
       (current_[i].empty() ? std::string() : ",\"agent\":" + jsonQuote(current_[i])) +
           ",\"fingerprint\":" + jsonQuote(problemFingerprint(problem_)) +
           ",\"config\":" + encodeConfig(config_) + ",\"state\":" + encodeState(names_, world));
}

void RemoteTeam::remove(RobotId r) {
  if (alive(r)) call(r, "remove");
  agents_[r.index()].reset();
}

core::coord::AgentLink* RemoteTeam::agent(RobotId r) {
  return r.index() < agents_.size() ? agents_[r.index()].get() : nullptr;
}

void RemoteTeam::each(core::coord::Phase phase, const std::vector<RobotId>& robots,
                      std::uint32_t epoch, const std::vector<RobotId>& members) {
  static const char* const ops[] = {"plan",       "announce",      "pair_costs",      "lead",
                                    "coordinate", "clear_reorder", "drop_cooperation"};
  std::string body = envelope(options_.runId, "call") + ",\"op\":\"" +
                     ops[static_cast<int>(phase)] + "\",\"robots\":" + robotList(robots);
  if (phase == core::coord::Phase::Announce)
    body += ",\"epoch\":" + std::to_string(epoch) + ",\"members\":" + robotList(members);
  const auto replies = exchange(topics_.team(), std::move(body), robots);
  for (RobotId r : robots)
    if (const auto it = replies.find(r); it != replies.end()) {
      publishOutputs(r, it->second.find("out"));
      takeReply(r, it->second);
    }
  flushQueue();
}

void RemoteTeam::closed(core::RegionId b) {
  std::vector<RobotId> all;
  for (std::size_t r = 0; r < agents_.size(); ++r)
    if (alive(RobotId::fromIndex(r))) all.push_back(RobotId::fromIndex(r));
  const auto replies =
      exchange(topics_.team(),
               envelope(options_.runId, "call") + ",\"op\":\"close\",\"robots\":" + robotList(all) +
                   ",\"region\":" + names_.region(b),
               all);
  for (const auto& [r, reply] : replies) takeReply(r, reply);
}

}  // namespace lockstep::net
