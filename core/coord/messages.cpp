#include "core/coord/messages.hpp"

#include <cmath>

#include "core/io/json_writer.hpp"

namespace lockstep::core::coord {
namespace {

std::string quote(const std::string& s) {
  return JsonWriter::quote(s);
}
std::string number(double v) {
  return JsonWriter::number(v);
}
// A number that reads back as the same double; infinities as 1e999 / -1e999 (JSON has none).
std::string exactNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "1e999" : "-1e999";
  return JsonWriter::number(v);
}

const char* stepKind(plan::StepKind k) {
  switch (k) {
    case plan::StepKind::Go:
      return "go";
    case plan::StepKind::Deliver:
      return "deliver";
    case plan::StepKind::Pick:
      return "pick";
  }
  return "?";
}

}  // namespace

const char* kindName(Message::Kind k) {
  using K = Message::Kind;
  switch (k) {
    case K::Transition:
      return "transition";
    case K::Requests:
      return "requests";
    case K::PairCosts:
      return "pair_costs";
    case K::Sequence:
      return "sequence";
    case K::Order:
      return "order";
    case K::Deadlock:
      return "deadlock";
    case K::Locks:
      return "locks";
    case K::ActionDone:
      return "action_done";
    case K::HelpRequest:
      return "help_request";
    case K::HelpOffer:
      return "help_offer";
    case K::HelpAccept:
      return "help_accept";
    case K::HelpDone:
      return "help_done";
    case K::Joined:
      return "joined";
    case K::Left:
      return "left";
    case K::Displaced:
      return "displaced";
  }
  return "?";
}

namespace {

// Names of a problem's robots, objects and regions as JSON values (null when invalid).
struct JsonNames {
  const Problem& p;
  bool wire = false;  // the bus' JSON: everything a receiver needs, numbers exact

  [[nodiscard]] std::string num(double v) const { return wire ? exactNumber(v) : number(v); }

  [[nodiscard]] std::string robot(RobotId r) const {
    return r.valid() ? quote(p.robot(r).name) : std::string("null");
  }
  [[nodiscard]] std::string object(ObjectId o) const {
    return o.valid() ? quote(p.object(o).name) : std::string("null");
  }
  [[nodiscard]] std::string region(RegionId r) const {
    return r.valid() ? quote(p.workspace.regionName(r)) : std::string("null");
  }
  [[nodiscard]] std::string objects(const std::vector<ObjectId>& v) const {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + object(v[i]);
    return s + "]";
  }
  [[nodiscard]] std::string order(const std::vector<std::pair<RobotId, std::uint32_t>>& v) const {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s += std::string(i ? "," : "") + "{\"robot\":" + robot(v[i].first) +
           ",\"index\":" + std::to_string(v[i].second) + "}";
    return s + "]";
  }
};

// The fields of the ordering round messages: Requests, PairCosts, Sequence, Order.
std::string roundFields(const JsonNames& n, const Message& m) {
  using K = Message::Kind;
  std::string s;
  switch (m.kind) {
    case K::Requests: {
      s += ",\"requests\":[";
      for (std::size_t i = 0; i < m.requests.size(); ++i) {
        const RequestInfo& r = m.requests[i];
        s += std::string(i ? "," : "") + "{\"index\":" + std::to_string(r.action.index) +
             ",\"kind\":\"" + stepKind(r.action.kind) +
             "\",\"object\":" + n.object(r.action.object) +
             ",\"region\":" + n.region(r.action.region) + ",\"cost0\":" + n.num(r.cost0) +
             ",\"locks_after\":" + n.objects(r.locksAfter);
        if (n.wire)
          s += ",\"robot\":" + n.robot(r.action.robot) + ",\"robot_at\":" + n.region(r.robotAt) +
               ",\"carrying\":" + n.object(r.carrying) +
               ",\"object_after\":" + n.region(r.objectAfter);
        s += "}";
      }
      s += "],\"locks\":" + n.objects(m.objects);
      break;
    }
    case K::PairCosts: {
      s += ",\"object\":" + n.object(m.object) + ",\"costs\":[";
      for (std::size_t i = 0; i < m.costs.size(); ++i) {
        const auto& c = m.costs[i];
        s += std::string(i ? "," : "") + "{\"after\":" + n.robot(c.before) +
             ",\"after_index\":" + std::to_string(c.beforeIndex) +
             ",\"index\":" + std::to_string(c.index) + ",\"cost\":" + n.num(c.cost) +
             (n.wire ? ",\"robot\":" + n.robot(c.robot) : std::string()) + "}";
      }
      s += "]";
      break;
    }
    case K::Sequence:
      s += ",\"object\":" + n.object(m.object) + ",\"order\":" + n.order(m.order) +
           ",\"cost\":" + n.num(m.cost);
      break;
    case K::Order: {
      s += ",\"orders\":[";
      for (std::size_t i = 0; i < m.orders.size(); ++i)
        s += std::string(i ? "," : "") + "{\"object\":" + n.object(m.orders[i].first) +
             ",\"order\":" + n.order(m.orders[i].second) + "}";
      s += "]";
      break;
    }
    default:
      break;
  }
  return s;
}

// The fields of HelpRequest, HelpOffer, HelpAccept and HelpDone.
std::string helpFields(const JsonNames& n, const Message& m) {
  using K = Message::Kind;
  std::string s = ",\"object\":" + n.object(m.object) + ",\"region\":" + n.region(m.region);
  if (n.wire)
    return s + ",\"cost\":" + n.num(m.cost) + ",\"extra\":" + n.num(m.extra) +
           ",\"after_own\":" + (m.afterOwn ? "true" : "false") +
           ",\"swap_object\":" + n.object(m.swapObject) +
           ",\"swap_region\":" + n.region(m.swapRegion);
  if (m.kind == K::HelpRequest || m.kind == K::HelpOffer) s += ",\"cost\":" + number(m.cost);
  if (m.kind == K::HelpOffer) s += ",\"extra\":" + number(m.extra);
  if (m.kind == K::HelpRequest) s += ",\"gain\":" + number(m.extra);
  if (m.afterOwn) s += ",\"after_own\":true";
  if (m.swapObject.valid())
    s +=
        ",\"swap_object\":" + n.object(m.swapObject) + ",\"swap_region\":" + n.region(m.swapRegion);
  return s;
}

}  // namespace

namespace {

// The object of `m`; `head` comes first (the trace's seq and step).
std::string messageJson(const JsonNames& n, const Message& m, const std::string& head) {
  std::string s = "{" + head + "\"type\":\"" + kindName(m.kind) +
                  "\",\"from\":" + (m.from.valid() ? n.robot(m.from) : std::string("\"world\"")) +
                  ",\"to\":" + (m.to.valid() ? n.robot(m.to) : std::string("\"*\"")) +
                  ",\"epoch\":" + std::to_string(m.epoch);
  using K = Message::Kind;
  switch (m.kind) {
    case K::Transition: {
      const Event& e = m.event;
      const char* a = e.kind == ActionKind::Move   ? "move"
                      : e.kind == ActionKind::Pick ? "pick"
                                                   : "drop";
      s += std::string(",\"action\":\"") + a + "\"";
      if (e.kind == ActionKind::Move)
        s += ",\"from_region\":" + n.region(e.from) + ",\"to_region\":" + n.region(e.to);
      else
        s += ",\"object\":" + n.object(e.object) + ",\"region\":" + n.region(e.from);
      if (n.wire) s += ",\"event\":" + eventJson(n.p, e);
      break;
    }
    case K::Requests:
    case K::PairCosts:
    case K::Sequence:
    case K::Order:
      s += roundFields(n, m);
      break;
    case K::Deadlock:
      s += ",\"reason\":" + quote(m.text);
      break;
    case K::Locks:
      s += ",\"objects\":" + n.objects(m.objects);
      break;
    case K::ActionDone:
      s += ",\"object\":" + n.object(m.object) + ",\"index\":" + std::to_string(m.index);
      break;
    case K::HelpRequest:
    case K::HelpOffer:
    case K::HelpAccept:
    case K::HelpDone:
      s += helpFields(n, m);
      break;
    case K::Joined:
      s += ",\"region\":" + n.region(m.region);
      break;
    case K::Left:
      break;
    case K::Displaced:
      s += ",\"object\":" + n.object(m.object) + ",\"region\":" + n.region(m.region);
      break;
  }
  return s + "}";
}

}  // namespace

std::string toJson(const Problem& p, const Message& m, std::size_t seq, std::size_t step) {
  return messageJson(JsonNames{p}, m,
                     "\"seq\":" + std::to_string(seq) + ",\"step\":" + std::to_string(step) + ",");
}

std::string toWireJson(const Problem& p, const Message& m) {
  return messageJson(JsonNames{p, true}, m, "");
}

std::string eventJson(const Problem& p, const Event& e) {
  const JsonNames n{p};
  const char* a = e.kind == ActionKind::Move   ? "move"
                  : e.kind == ActionKind::Pick ? "pick"
                                               : "drop";
  return "{\"robot\":" + n.robot(e.robot) + ",\"action\":\"" + a +
         "\",\"from\":" + n.region(e.from) + ",\"to\":" + n.region(e.to) +
         ",\"object\":" + n.object(e.object) + "}";
}

}  // namespace lockstep::core::coord
