#include "net/agent_host.hpp"

#include <csignal>
#include <iostream>

namespace lockstep::net {

using core::RobotId;
using core::coord::ActResult;
using core::coord::Message;
using Clock = std::chrono::steady_clock;

void AgentHost::HostBus::flush() {
  host_.ask("flush", "");
}

AgentHost::AgentHost(std::vector<core::Problem> candidates, std::unique_ptr<MqttClient> client,
                     AgentHostOptions options)
    : candidates_(std::move(candidates)),
      client_(std::move(client)),
      options_(std::move(options)),
      topics_(options_.runId),
      bus_(*this),
      roundTrip_(options_.retransmit) {
  if (!options_.log)
    options_.log = [name = options_.robot](const std::string& s) {
      std::cerr << "lockstep: agent " << name << ": " << s << "\n";
    };
}

AgentHost::~AgentHost() = default;

void AgentHost::send(const std::string& payload) {
  client_->publish(topics_.executor(), payload);
}

void AgentHost::publishMembership(const char* state) {
  client_->publish(topics_.member(options_.robot),
                   membershipMessage(options_.runId, options_.robot, options_.process, state), true,
                   true);
}

int AgentHost::run() {
  client_->subscribe(topics_.team());
  client_->subscribe(topics_.agent(options_.robot));
  client_->subscribe(topics_.member("executor"));
  publishMembership("joined");
  const auto start = Clock::now();
  while (!stop_ && !executorGone_) {
    if (auto in = client_->poll(std::chrono::milliseconds(500))) handle(*in);
    if (!problem_ && options_.joinTimeout.count() > 0 &&
        Clock::now() - start > options_.joinTimeout) {
      options_.log("no executor created this agent in time; leaving");
      executorGone_ = true;
    }
  }
  if (executorGone_) {
    if (!ended_) options_.log("the executor left the run");
    publishMembership("left");
  } else {
    // Gone for good: no retained membership of this run stays behind.
    client_->publish(topics_.member(options_.robot), "", true, true);
  }
  client_->disconnect();
  return executorGone_ ? 1 : 0;
}

void AgentHost::handle(const Incoming& in) {
  if (in.topic == topics_.member("executor")) {
    const auto v = Json::parse(in.payload);
    const auto state = v ? stringAt(*v, "state") : std::nullopt;
    if (state == std::optional<std::string>("left")) executorGone_ = true;
    if (state == std::optional<std::string>("ended") && !agent_ && !problem_) {
      // Started (or restarted) after the run: nothing to join.
      options_.log("ignored: run " + options_.runId + " has ended already");
      executorGone_ = true;
      ended_ = true;
    }
    return;
  }
  std::string err;
  const auto v = Json::parse(in.payload, &err);
  if (!v || v->type() != Json::Type::Object) {
    options_.log("ignored malformed JSON (" + (v ? std::string("not an object") : err) + ")");
    return;
  }
  if (countAt(*v, "v") != std::optional<std::uint64_t>(kWireVersion) ||
      stringAt(*v, "run") != options_.runId) {
    options_.log("ignored a message of another run or wire version");
    return;
  }
  const auto type = stringAt(*v, "type");
  if (type == std::optional<std::string>("stop")) {
    // A stop naming another process of this robot (the one given up) is not for this one.
    const auto to = stringAt(*v, "agent");
    if (!to || *to == options_.process) stop_ = true;
  } else if (type == std::optional<std::string>("answer")) {
    if (stringAt(*v, "to") == options_.robot && countAt(*v, "aseq") == aseq_) answer_ = *v;
  } else if (type == std::optional<std::string>("call") ||
             type == std::optional<std::string>("deliver")) {
    request(*v);
  } else {
    options_.log("ignored a message of unknown type");
  }
}

void AgentHost::request(const Json& v) {
  const Json* robots = v.find("robots");
  bool mine = false;
  if (robots)
    for (const Json& r : robots->items()) mine = mine || r.string() == options_.robot;
  const auto seq = countAt(v, "seq");
  if (!mine || !seq) return;
  if (const auto it = answered_.find(*seq); it != answered_.end()) {
    send(it->second);  // the executor did not get it
    return;
  }
  if (*seq <= maxSeen_) return;  // being answered, or older than what was answered
  // Until the executor creates this agent, the requests it hears are another process's (of
  // this robot, which is in the team) or another robot's: only a create for it counts.
  if (!problem_) {
    const auto to = stringAt(v, "agent");
    if (stringAt(v, "op") != std::optional<std::string>("create") ||
        (to && *to != options_.process))
      return;
  }
  maxSeen_ = *seq;
  settle(v);
  const std::string type = *stringAt(v, "type");
  const std::string op = stringAt(v, "op").value_or("");
  std::string reply = serve(v, type, op);
  reply = envelope(options_.runId, "reply") + ",\"from\":" + jsonQuote(options_.robot) +
          ",\"seq\":" + std::to_string(*seq) + reply + "}";
  ++served_;
  if (options_.dieAfter != 0 && served_ >= options_.dieAfter) std::raise(SIGKILL);
  if (options_.hangAfter != 0 && served_ == options_.hangAfter) std::raise(SIGSTOP);
  answered_[*seq] = reply;
  while (answered_.size() > 64) answered_.erase(answered_.begin());
  send(reply);
}

void AgentHost::settle(const Json& v) {
  // The executor skipped solicit and step calls while this agent was settled: their effect
  // comes first, where they would have been made (its copy of the report has it already).
  // Its state has not changed since its last report (only requests change it), so what that
  // report said settled() gives is what it gives now.
  const Json* names = v.find("settle");
  if (names == nullptr || !agent_ || !lastReport_ || !lastReport_->settled) return;
  for (const Json& r : names->items())
    if (r.string() == options_.robot) {
      agent_->settle(*lastReport_->settled);
      lastReport_->waiting = agent_->waiting();
    }
}

std::string AgentHost::takeOutbox() {
  std::string s = "[";
  for (std::size_t i = 0; i < outbox_.size(); ++i)
    s += (i ? "," : "") + encodeMessage(*names_, outbox_[i]);
  outbox_.clear();
  return s + "]";
}

std::string AgentHost::report() {
  if (!agent_) return {};
  AgentReport r;
  r.status = agent_->status();
  r.satisfied = agent_->satisfied();
  r.wantsReorder = agent_->wantsReorder();
  r.busy = agent_->busy();
  r.inFlight = agent_->inFlight();
  r.failure = agent_->failure();
  r.waiting = agent_->waiting();
  r.statesExpanded = agent_->statesExpanded();
  r.planOrder = agent_->planOrder();
  r.settled = agent_->settled();
  r.quiet = agent_->hearsTransitionsQuietly();
  if (lastReport_ == r) return {};
  if (r.quiet != quiet_) {
    // Before the reply that says so (the broker keeps a client's order): from now on the
    // executor sends what is for this agent to its own topic.
    quiet_ = r.quiet;
    if (quiet_)
      client_->unsubscribe(topics_.team());
    else
      client_->subscribe(topics_.team());
  }
  lastReport_ = r;
  return ",\"report\":" + encodeReport(*names_, r);
}

std::string AgentHost::serve(const Json& v, const std::string& type, const std::string& op) {
  if (type == "call") return callOp(v, op);
  // A delivery: each message to this agent in order, its answers kept apart per message.
  std::string out = ",\"out\":[";
  const Json* messages = v.find("messages");
  const std::size_t n = messages ? messages->items().size() : 0;
  // Transitions held back for quiet agents: each hears them from where it was left.
  const Json* skip = v.find("skip");
  const std::size_t from = skip ? countAt(*skip, options_.robot).value_or(0) : 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (agent_ && i >= from) {
      std::string why;
      const auto m = decodeMessage(*names_, messages->items()[i], &why);
      if (!m)
        options_.log("ignored a delivered message: " + why);
      else if (m->to == self_ || (!m->to.valid() && m->from != self_))
        agent_->onMessage(*m);
    }
    out += std::string(i ? "," : "") + (agent_ ? takeOutbox() : "[]");
  }
  return out + "]" + report();
}

std::string AgentHost::callOp(const Json& v, const std::string& op) {
  if (op == "create") {
    const auto fp = stringAt(v, "fingerprint");
    const Json* cfg = v.find("config");
    const core::Problem* chosen = nullptr;
    for (const core::Problem& p : candidates_)
      if (fp == problemFingerprint(p)) chosen = &p;
    const auto config = cfg ? decodeConfig(*cfg) : std::nullopt;
    if (chosen == nullptr || !config) {
      options_.log("the executor plans another scenario than this agent loaded; leaving");
      publishMembership("left");
      stop_ = true;
      return {};
    }
    if (agent_ || problem_) {
      options_.log("ignored a second create request");
      return {};
    }
    problem_.emplace(*chosen);
    names_ = std::make_unique<WireNames>(*problem_);
    for (std::size_t r = 0; r < problem_->robots.size(); ++r)
      if (problem_->robots[r].name == options_.robot) self_ = RobotId::fromIndex(r);
    const Json* st = v.find("state");
    const auto state = st ? decodeState(*names_, *st) : std::nullopt;
    if (!self_.valid() || !state) {
      options_.log("a bad create request; leaving");
      publishMembership("left");
      stop_ = true;
      return {};
    }
    config_ = *config;
    dist_ = std::make_unique<core::DistanceCache>(problem_->workspace);
    config_.distances = dist_.get();
    agent_ = std::make_unique<core::coord::RobotAgent>(*problem_, self_, config_, bus_, *state);
    lastReport_.reset();
    return ",\"out\":" + takeOutbox() + report();
  }
  if (!agent_) return {};
  bool result = false;
  if (op == "plan") {
    agent_->plan();
  } else if (op == "announce") {
    std::vector<RobotId> members;
    if (const Json* m = v.find("members"))
      for (const Json& r : m->items())
        if (const auto id = names_->robot(&r); id && id->valid()) members.push_back(*id);
    agent_->announce(static_cast<std::uint32_t>(countAt(v, "epoch").value_or(0)), members);
  } else if (op == "pair_costs") {
    agent_->sendPairCosts();
  } else if (op == "lead") {
    agent_->lead();
  } else if (op == "coordinate") {
    agent_->coordinate();
  } else if (op == "clear_reorder") {
    agent_->clearReorder();
  } else if (op == "drop_cooperation") {
    agent_->dropCooperation();
  } else if (op == "solicit") {
    agent_->solicit();
  } else if (op == "step") {
    result = agent_->step([this](const core::Event& e) {
      const Json a = ask("act", ",\"event\":" + encodeEvent(*names_, e));
      const auto kind = stringAt(a, "result");
      if (kind == std::optional<std::string>("done")) return ActResult{};
      if (kind == std::optional<std::string>("started"))
        return ActResult{ActResult::Kind::Started, {}};
      return ActResult{ActResult::Kind::Refused, stringAt(a, "why").value_or("no answer")};
    });
  } else if (op == "leave") {
    agent_->leave();
  } else if (op == "completed" || op == "aborted") {
    const Json* ev = v.find("event");
    const auto e = ev ? decodeEvent(*names_, *ev) : std::nullopt;
    if (op == "completed" && e && e->robot == self_) agent_->completed(*e);
    if (op == "aborted")
      agent_->aborted(stringAt(v, "why").value_or(""),
                      names_->region(v.find("avoid")).value_or(core::RegionId()));
  } else if (op == "accepts_detour") {
    const auto to = names_->region(v.find("region"));
    result = to && to->valid() && agent_->acceptsDetour(*to);
  } else if (op == "close") {
    if (const auto b = names_->region(v.find("region")); b && b->valid()) {
      problem_->workspace.block(*b);
      *dist_ = core::DistanceCache(problem_->workspace);
    }
  } else if (op == "remove") {
    std::string out = ",\"out\":" + takeOutbox() + report();
    agent_.reset();
    return out;
  } else {
    options_.log("ignored unknown call '" + op + "'");
  }
  return ",\"out\":" + takeOutbox() + report() + ",\"result\":" + (result ? "true" : "false");
}

Json AgentHost::ask(const std::string& type, const std::string& extra) {
  ++aseq_;
  answer_.reset();
  const std::string payload =
      envelope(options_.runId, type.c_str()) + ",\"from\":" + jsonQuote(options_.robot) +
      ",\"aseq\":" + std::to_string(aseq_) + ",\"out\":" + takeOutbox() + extra + "}";
  send(payload);
  const auto first = Clock::now();
  auto last = first;
  int repeats = 0;
  while (!answer_ && !executorGone_ && !stop_) {
    const auto wait = roundTrip_.timeout(repeats) - (Clock::now() - last);
    if (auto in =
            client_->poll(std::max(std::chrono::milliseconds(1),
                                   std::chrono::duration_cast<std::chrono::milliseconds>(wait))))
      handle(*in);
    if (!answer_ && Clock::now() - last >= roundTrip_.timeout(repeats)) {
      send(payload);
      ++repeats;
      last = Clock::now();
    }
  }
  if (answer_ && repeats == 0) roundTrip_.sample(Clock::now() - first);
  return answer_ ? *answer_ : Json();
}

}  // namespace lockstep::net
