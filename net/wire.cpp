#include "net/wire.hpp"

#include <chrono>
#include <cmath>
#include <functional>

namespace lockstep::net {

using core::ObjectId;
using core::RegionId;
using core::RobotId;
using core::coord::Message;
using core::coord::RequestInfo;

namespace {

template <class Id>
std::optional<Id> lookup(const std::unordered_map<std::string, std::uint32_t>& names,
                         const Json* v) {
  if (v == nullptr) return std::nullopt;
  if (v->isNull()) return Id();
  const auto s = v->string();
  if (!s) return std::nullopt;
  const auto it = names.find(std::string(*s));
  if (it == names.end()) return std::nullopt;
  return Id::fromIndex(it->second);
}

std::optional<core::plan::StepKind> stepKind(std::string_view s) {
  if (s == "go") return core::plan::StepKind::Go;
  if (s == "deliver") return core::plan::StepKind::Deliver;
  if (s == "pick") return core::plan::StepKind::Pick;
  return std::nullopt;
}

std::optional<Message::Kind> messageKind(std::string_view s) {
  for (int k = 0; k <= static_cast<int>(Message::Kind::Displaced); ++k) {
    const auto kind = static_cast<Message::Kind>(k);
    if (s == core::coord::kindName(kind)) return kind;
  }
  return std::nullopt;
}

std::optional<std::vector<ObjectId>> objectsAt(const WireNames& n, const Json& v,
                                               std::string_view key) {
  const Json* a = v.find(key);
  if (a == nullptr || a->type() != Json::Type::Array) return std::nullopt;
  std::vector<ObjectId> out;
  for (const Json& item : a->items()) {
    const auto o = n.object(&item);
    if (!o || !o->valid()) return std::nullopt;
    out.push_back(*o);
  }
  return out;
}

using Order = std::vector<std::pair<RobotId, std::uint32_t>>;

std::optional<std::uint32_t> index32(const Json& v, std::string_view key) {
  const auto c = countAt(v, key);
  if (!c || *c > 0xFFFFFFFFu) return std::nullopt;
  return static_cast<std::uint32_t>(*c);
}

std::optional<Order> orderAt(const WireNames& n, const Json* a) {
  if (a == nullptr || a->type() != Json::Type::Array) return std::nullopt;
  Order out;
  for (const Json& item : a->items()) {
    const auto r = n.robot(item.find("robot"));
    const auto k = index32(item, "index");
    if (!r || !r->valid() || !k) return std::nullopt;
    out.push_back({*r, *k});
  }
  return out;
}

std::optional<RequestInfo> requestOf(const WireNames& n, const Json& v) {
  RequestInfo r;
  const auto index = index32(v, "index");
  const auto kind = stringAt(v, "kind");
  const auto object = n.object(v.find("object"));
  const auto region = n.region(v.find("region"));
  const auto cost0 = numberAt(v, "cost0");
  const auto locks = objectsAt(n, v, "locks_after");
  const auto robot = n.robot(v.find("robot"));
  const auto robotAt = n.region(v.find("robot_at"));
  const auto carrying = n.object(v.find("carrying"));
  const auto after = n.region(v.find("object_after"));
  if (!index || !kind || !object || !region || !cost0 || !locks || !robot || !robotAt ||
      !carrying || !after)
    return std::nullopt;
  const auto k = stepKind(*kind);
  if (!k) return std::nullopt;
  r.action = {*robot, *k, *object, *region, *index};
  r.cost0 = *cost0;
  r.locksAfter = *locks;
  r.robotAt = *robotAt;
  r.carrying = *carrying;
  r.objectAfter = *after;
  return r;
}

bool decodeRound(const WireNames& n, const Json& v, Message& m) {
  using K = Message::Kind;
  switch (m.kind) {
    case K::Requests: {
      const Json* a = v.find("requests");
      const auto locks = objectsAt(n, v, "locks");
      if (a == nullptr || a->type() != Json::Type::Array || !locks) return false;
      for (const Json& item : a->items()) {
        auto r = requestOf(n, item);
        if (!r) return false;
        m.requests.push_back(std::move(*r));
      }
      m.objects = *locks;
      return true;
    }
    case K::PairCosts: {
      const auto o = n.object(v.find("object"));
      const Json* a = v.find("costs");
      if (!o || a == nullptr || a->type() != Json::Type::Array) return false;
      m.object = *o;
      for (const Json& item : a->items()) {
        const auto before = n.robot(item.find("after"));
        const auto bi = index32(item, "after_index");
        const auto i = index32(item, "index");
        const auto c = numberAt(item, "cost");
        const auto r = n.robot(item.find("robot"));
        if (!before || !bi || !i || !c || !r) return false;
        m.costs.push_back({*before, *bi, *r, *i, *c});
      }
      return true;
    }
    case K::Sequence: {
      const auto o = n.object(v.find("object"));
      const auto ord = orderAt(n, v.find("order"));
      const auto c = numberAt(v, "cost");
      if (!o || !ord || !c) return false;
      m.object = *o;
      m.order = *ord;
      m.cost = *c;
      return true;
    }
    case K::Order: {
      const Json* a = v.find("orders");
      if (a == nullptr || a->type() != Json::Type::Array) return false;
      for (const Json& item : a->items()) {
        const auto o = n.object(item.find("object"));
        const auto ord = orderAt(n, item.find("order"));
        if (!o || !o->valid() || !ord) return false;
        m.orders.push_back({*o, *ord});
      }
      return true;
    }
    default:
      return false;
  }
}

bool decodeFields(const WireNames& n, const Json& v, Message& m) {
  using K = Message::Kind;
  switch (m.kind) {
    case K::Transition: {
      const Json* e = v.find("event");
      if (e == nullptr) return false;
      const auto ev = decodeEvent(n, *e);
      if (!ev) return false;
      m.event = *ev;
      return true;
    }
    case K::Requests:
    case K::PairCosts:
    case K::Sequence:
    case K::Order:
      return decodeRound(n, v, m);
    case K::Deadlock: {
      const auto t = stringAt(v, "reason");
      if (!t) return false;
      m.text = *t;
      return true;
    }
    case K::Locks: {
      const auto o = objectsAt(n, v, "objects");
      if (!o) return false;
      m.objects = *o;
      return true;
    }
    case K::ActionDone: {
      const auto o = n.object(v.find("object"));
      const auto i = index32(v, "index");
      if (!o || !i) return false;
      m.object = *o;
      m.index = *i;
      return true;
    }
    case K::HelpRequest:
    case K::HelpOffer:
    case K::HelpAccept:
    case K::HelpDone: {
      const auto o = n.object(v.find("object"));
      const auto r = n.region(v.find("region"));
      const auto c = numberAt(v, "cost");
      const auto x = numberAt(v, "extra");
      const auto so = n.object(v.find("swap_object"));
      const auto sr = n.region(v.find("swap_region"));
      if (!o || !r || !c || !x || !so || !sr) return false;
      m.object = *o;
      m.region = *r;
      m.cost = *c;
      m.extra = *x;
      m.afterOwn = flagAt(v, "after_own");
      m.swapObject = *so;
      m.swapRegion = *sr;
      return true;
    }
    case K::Joined: {
      const auto r = n.region(v.find("region"));
      if (!r) return false;
      m.region = *r;
      return true;
    }
    case K::Left:
      return true;
    case K::Displaced: {
      const auto o = n.object(v.find("object"));
      const auto r = n.region(v.find("region"));
      if (!o || !o->valid() || !r) return false;
      m.object = *o;
      m.region = *r;
      return true;
    }
  }
  return false;
}

}  // namespace

WireNames::WireNames(const core::Problem& problem) : p_(problem) {
  for (std::size_t r = 0; r < p_.robots.size(); ++r)
    robots_.emplace(p_.robots[r].name, static_cast<std::uint32_t>(r));
  for (std::size_t o = 0; o < p_.objects.size(); ++o)
    objects_.emplace(p_.objects[o].name, static_cast<std::uint32_t>(o));
  for (std::size_t g = 0; g < p_.workspace.regionCount(); ++g)
    regions_.emplace(p_.workspace.regionName(RegionId::fromIndex(g)),
                     static_cast<std::uint32_t>(g));
}

std::string WireNames::robot(RobotId r) const {
  return r.valid() && r.index() < p_.robots.size() ? jsonQuote(p_.robot(r).name) : "null";
}
std::string WireNames::object(ObjectId o) const {
  return o.valid() && o.index() < p_.objects.size() ? jsonQuote(p_.object(o).name) : "null";
}
std::string WireNames::region(RegionId r) const {
  return r.valid() && r.index() < p_.workspace.regionCount() ? jsonQuote(p_.workspace.regionName(r))
                                                             : "null";
}
std::optional<RobotId> WireNames::robot(const Json* v) const {
  return lookup<RobotId>(robots_, v);
}
std::optional<ObjectId> WireNames::object(const Json* v) const {
  return lookup<ObjectId>(objects_, v);
}
std::optional<RegionId> WireNames::region(const Json* v) const {
  return lookup<RegionId>(regions_, v);
}

std::string encodeMessage(const WireNames& n, const Message& m) {
  return core::coord::toWireJson(n.problem(), m);
}

std::optional<Message> decodeMessage(const WireNames& n, const Json& v, std::string* why) {
  auto bad = [why](const char* what) -> std::optional<Message> {
    if (why) *why = what;
    return std::nullopt;
  };
  if (v.type() != Json::Type::Object) return bad("a message is a JSON object");
  Message m;
  const auto type = stringAt(v, "type");
  if (!type) return bad("no type");
  const auto kind = messageKind(*type);
  if (!kind) return bad("unknown type");
  m.kind = *kind;
  const Json* from = v.find("from");
  if (from && from->string() == std::optional<std::string_view>("world")) {
    m.from = RobotId();
  } else {
    const auto r = n.robot(from);
    if (!r || !r->valid()) return bad("unknown sender");
    m.from = *r;
  }
  const Json* to = v.find("to");
  if (to && to->string() == std::optional<std::string_view>("*")) {
    m.to = RobotId();
  } else {
    const auto r = n.robot(to);
    if (!r || !r->valid()) return bad("unknown receiver");
    m.to = *r;
  }
  const auto epoch = index32(v, "epoch");
  if (!epoch) return bad("no epoch");
  m.epoch = *epoch;
  if (!decodeFields(n, v, m)) return bad("missing or bad fields for its type");
  return m;
}

std::string encodeEvent(const WireNames& n, const core::Event& e) {
  return core::coord::eventJson(n.problem(), e);
}

std::optional<core::Event> decodeEvent(const WireNames& n, const Json& v) {
  const auto r = n.robot(v.find("robot"));
  const auto a = stringAt(v, "action");
  const auto from = n.region(v.find("from"));
  const auto to = n.region(v.find("to"));
  const auto o = n.object(v.find("object"));
  if (!r || !r->valid() || !a || !from || !to || !o) return std::nullopt;
  core::Event e;
  e.robot = *r;
  if (*a == "move")
    e.kind = core::ActionKind::Move;
  else if (*a == "pick")
    e.kind = core::ActionKind::Pick;
  else if (*a == "drop")
    e.kind = core::ActionKind::Drop;
  else
    return std::nullopt;
  e.from = *from;
  e.to = *to;
  e.object = *o;
  return e;
}

std::string encodeState(const WireNames& n, const core::TeamState& s) {
  std::string out = "{\"robots\":[";
  for (std::size_t r = 0; r < s.robotAt.size(); ++r)
    out += std::string(r ? "," : "") + "{\"at\":" + n.region(s.robotAt[r]) +
           ",\"carrying\":" + n.object(s.carrying[r]) +
           ",\"present\":" + std::to_string(s.present[r]) + "}";
  out += "],\"objects\":[";
  for (std::size_t o = 0; o < s.objectAt.size(); ++o)
    out += (o ? "," : "") + n.region(s.objectAt[o]);
  return out + "]}";
}

std::optional<core::TeamState> decodeState(const WireNames& n, const Json& v) {
  const Json* robots = v.find("robots");
  const Json* objs = v.find("objects");
  const core::Problem& p = n.problem();
  if (robots == nullptr || objs == nullptr || robots->items().size() != p.robots.size() ||
      objs->items().size() != p.objects.size())
    return std::nullopt;
  core::TeamState s;
  for (const Json& r : robots->items()) {
    const auto at = n.region(r.find("at"));
    const auto c = n.object(r.find("carrying"));
    const auto present = countAt(r, "present");
    if (!at || !c || !present || *present > 2) return std::nullopt;
    s.robotAt.push_back(*at);
    s.carrying.push_back(*c);
    s.present.push_back(static_cast<std::uint8_t>(*present));
  }
  for (const Json& o : objs->items()) {
    const auto at = n.region(&o);
    if (!at) return std::nullopt;
    s.objectAt.push_back(*at);
  }
  return s;
}

namespace {

const char* statusName(core::coord::AgentStatus s) {
  using S = core::coord::AgentStatus;
  switch (s) {
    case S::Active:
      return "active";
    case S::Idle:
      return "idle";
    case S::ShutDown:
      return "shut_down";
    case S::Failed:
      return "failed";
    case S::Gone:
      return "gone";
  }
  return "?";
}

const char* orderName(core::plan::RobotPlan::Order o) {
  using O = core::plan::RobotPlan::Order;
  return o == O::Searched ? "searched" : o == O::Subsets ? "subsets" : "heuristic";
}

}  // namespace

std::string encodeReport(const WireNames& n, const AgentReport& r) {
  return std::string("{\"status\":\"") + statusName(r.status) +
         "\",\"satisfied\":" + (r.satisfied ? "true" : "false") +
         ",\"reorder\":" + (r.wantsReorder ? "true" : "false") +
         ",\"busy\":" + (r.busy ? "true" : "false") +
         ",\"in_flight\":" + (r.inFlight ? encodeEvent(n, *r.inFlight) : "null") +
         ",\"failure\":" + jsonQuote(r.failure) + ",\"waiting\":" + jsonQuote(r.waiting) +
         ",\"expanded\":" + std::to_string(r.statesExpanded) + ",\"plan_order\":\"" +
         orderName(r.planOrder) + "\"" +
         (r.settled ? ",\"settled\":" + jsonQuote(*r.settled) : std::string()) +
         (r.quiet ? ",\"quiet\":true" : "") + "}";
}

std::optional<AgentReport> decodeReport(const WireNames& n, const Json& v) {
  AgentReport r;
  const auto status = stringAt(v, "status");
  const auto failure = stringAt(v, "failure");
  const auto waiting = stringAt(v, "waiting");
  const auto expanded = countAt(v, "expanded");
  const auto order = stringAt(v, "plan_order");
  const Json* flight = v.find("in_flight");
  if (!status || !failure || !waiting || !expanded || !order || flight == nullptr)
    return std::nullopt;
  bool known = false;
  for (int s = 0; s <= static_cast<int>(core::coord::AgentStatus::Gone); ++s)
    if (*status == statusName(static_cast<core::coord::AgentStatus>(s))) {
      r.status = static_cast<core::coord::AgentStatus>(s);
      known = true;
    }
  if (!known) return std::nullopt;
  known = false;
  for (int o = 0; o <= static_cast<int>(core::plan::RobotPlan::Order::Heuristic); ++o)
    if (*order == orderName(static_cast<core::plan::RobotPlan::Order>(o))) {
      r.planOrder = static_cast<core::plan::RobotPlan::Order>(o);
      known = true;
    }
  if (!known) return std::nullopt;
  r.satisfied = flagAt(v, "satisfied");
  r.wantsReorder = flagAt(v, "reorder");
  r.busy = flagAt(v, "busy");
  r.quiet = flagAt(v, "quiet");
  if (v.find("settled")) {
    r.settled = stringAt(v, "settled");
    if (!r.settled) return std::nullopt;
  }
  if (!flight->isNull()) {
    r.inFlight = decodeEvent(n, *flight);
    if (!r.inFlight) return std::nullopt;
  }
  r.failure = *failure;
  r.waiting = *waiting;
  r.statesExpanded = *expanded;
  return r;
}

std::string encodeConfig(const core::coord::AgentConfig& c) {
  std::string s = std::string("{\"strict_thesis\":") + (c.strictThesis ? "true" : "false") +
                  ",\"helping\":" + (c.helping ? "true" : "false") +
                  ",\"horizon\":" + std::to_string(c.horizon) +
                  ",\"seed\":" + std::to_string(c.seed) +
                  ",\"help_candidates\":" + std::to_string(c.helpCandidates) +
                  ",\"max_states\":" + std::to_string(c.search.maxStates) +
                  ",\"max_bytes\":" + std::to_string(c.search.maxBytes) +
                  ",\"heuristic\":" + (c.search.useHeuristic ? "true" : "false") +
                  ",\"spec_search_states\":" + std::to_string(c.specSearchStates);
  if (c.search.deadline != std::chrono::steady_clock::time_point::max()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        c.search.deadline - std::chrono::steady_clock::now());
    s += ",\"deadline_ms\":" + std::to_string(std::max<long long>(0, left.count()));
  }
  return s + "}";
}

std::optional<core::coord::AgentConfig> decodeConfig(const Json& v) {
  core::coord::AgentConfig c;
  const auto horizon = countAt(v, "horizon");
  const auto seed = countAt(v, "seed");
  const auto cand = countAt(v, "help_candidates");
  const auto maxStates = countAt(v, "max_states");
  const auto maxBytes = countAt(v, "max_bytes");
  const auto spec = countAt(v, "spec_search_states");
  if (!horizon || *horizon == 0 || !seed || !cand || !maxStates || !maxBytes || !spec)
    return std::nullopt;
  c.strictThesis = flagAt(v, "strict_thesis");
  c.helping = flagAt(v, "helping");
  c.horizon = *horizon;
  c.seed = *seed;
  c.helpCandidates = *cand;
  c.search.maxStates = *maxStates;
  c.search.maxBytes = *maxBytes;
  c.search.useHeuristic = flagAt(v, "heuristic");
  c.specSearchStates = *spec;
  if (const auto ms = countAt(v, "deadline_ms"))
    c.search.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(*ms);
  return c;
}

std::string problemFingerprint(const core::Problem& p) {
  std::string all;
  for (const auto& r : p.robots) all += r.name + "\n" + r.specText + "\n";
  for (const auto& o : p.objects) all += o.name + "\n";
  all += std::to_string(p.workspace.regionCount());
  // FNV-1a, 64 bits: a check against loading another scenario, not a security measure.
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : all) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return std::to_string(p.robots.size()) + "r" + std::to_string(p.objects.size()) + "o" +
         std::to_string(p.workspace.regionCount()) + "g-" + std::to_string(h);
}

std::optional<double> numberAt(const Json& v, std::string_view key) {
  const Json* m = v.find(key);
  return m ? m->number() : std::nullopt;
}

std::optional<std::uint64_t> countAt(const Json& v, std::string_view key) {
  const auto d = numberAt(v, key);
  if (!d || *d < 0 || *d > 9.0e15 || std::floor(*d) != *d) return std::nullopt;
  return static_cast<std::uint64_t>(*d);
}

std::optional<std::string> stringAt(const Json& v, std::string_view key) {
  const Json* m = v.find(key);
  if (!m) return std::nullopt;
  const auto s = m->string();
  if (!s) return std::nullopt;
  return std::string(*s);
}

bool flagAt(const Json& v, std::string_view key) {
  const Json* m = v.find(key);
  return m && m->boolean() == std::optional<bool>(true);
}

}  // namespace lockstep::net
