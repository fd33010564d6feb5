#include "core/coord/messages.hpp"

#include "core/io/json_writer.hpp"

namespace lockstep::core::coord {
namespace {

std::string quote(const std::string& s) {
  return JsonWriter::quote(s);
}
std::string number(double v) {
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

std::string toJson(const Problem& p, const Message& m, std::size_t seq, std::size_t step) {
  auto robot = [&](RobotId r) { return r.valid() ? quote(p.robot(r).name) : std::string("null"); };
  auto object = [&](ObjectId o) {
    return o.valid() ? quote(p.object(o).name) : std::string("null");
  };
  auto region = [&](RegionId r) {
    return r.valid() ? quote(p.workspace.regionName(r)) : std::string("null");
  };
  auto objects = [&](const std::vector<ObjectId>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + object(v[i]);
    return s + "]";
  };
  auto order = [&](const std::vector<std::pair<RobotId, std::uint32_t>>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      s += std::string(i ? "," : "") + "{\"robot\":" + robot(v[i].first) +
           ",\"index\":" + std::to_string(v[i].second) + "}";
    return s + "]";
  };
  std::string s = "{\"seq\":" + std::to_string(seq) + ",\"step\":" + std::to_string(step) +
                  ",\"type\":\"" + kindName(m.kind) +
                  "\",\"from\":" + (m.from.valid() ? robot(m.from) : std::string("\"world\"")) +
                  ",\"to\":" + (m.to.valid() ? robot(m.to) : std::string("\"*\"")) +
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
        s += ",\"from_region\":" + region(e.from) + ",\"to_region\":" + region(e.to);
      else
        s += ",\"object\":" + object(e.object) + ",\"region\":" + region(e.from);
      break;
    }
    case K::Requests: {
      s += ",\"requests\":[";
      for (std::size_t i = 0; i < m.requests.size(); ++i) {
        const RequestInfo& r = m.requests[i];
        s += std::string(i ? "," : "") + "{\"index\":" + std::to_string(r.action.index) +
             ",\"kind\":\"" + stepKind(r.action.kind) + "\",\"object\":" + object(r.action.object) +
             ",\"region\":" + region(r.action.region) + ",\"cost0\":" + number(r.cost0) +
             ",\"locks_after\":" + objects(r.locksAfter) + "}";
      }
      s += "],\"locks\":" + objects(m.objects);
      break;
    }
    case K::PairCosts: {
      s += ",\"object\":" + object(m.object) + ",\"costs\":[";
      for (std::size_t i = 0; i < m.costs.size(); ++i) {
        const auto& c = m.costs[i];
        s += std::string(i ? "," : "") + "{\"after\":" + robot(c.before) +
             ",\"after_index\":" + std::to_string(c.beforeIndex) +
             ",\"index\":" + std::to_string(c.index) + ",\"cost\":" + number(c.cost) + "}";
      }
      s += "]";
      break;
    }
    case K::Sequence:
      s += ",\"object\":" + object(m.object) + ",\"order\":" + order(m.order) +
           ",\"cost\":" + number(m.cost);
      break;
    case K::Order: {
      s += ",\"orders\":[";
      for (std::size_t i = 0; i < m.orders.size(); ++i)
        s += std::string(i ? "," : "") + "{\"object\":" + object(m.orders[i].first) +
             ",\"order\":" + order(m.orders[i].second) + "}";
      s += "]";
      break;
    }
    case K::Deadlock:
      s += ",\"reason\":" + quote(m.text);
      break;
    case K::Locks:
      s += ",\"objects\":" + objects(m.objects);
      break;
    case K::ActionDone:
      s += ",\"object\":" + object(m.object) + ",\"index\":" + std::to_string(m.index);
      break;
    case K::HelpRequest:
    case K::HelpOffer:
    case K::HelpAccept:
    case K::HelpDone:
      s += ",\"object\":" + object(m.object) + ",\"region\":" + region(m.region);
      if (m.kind == K::HelpRequest || m.kind == K::HelpOffer) s += ",\"cost\":" + number(m.cost);
      if (m.kind == K::HelpOffer) s += ",\"extra\":" + number(m.extra);
      if (m.kind == K::HelpRequest) s += ",\"gain\":" + number(m.extra);
      if (m.afterOwn) s += ",\"after_own\":true";
      if (m.swapObject.valid())
        s +=
            ",\"swap_object\":" + object(m.swapObject) + ",\"swap_region\":" + region(m.swapRegion);
      break;
    case K::Joined:
      s += ",\"region\":" + region(m.region);
      break;
    case K::Left:
      break;
    case K::Displaced:
      s += ",\"object\":" + object(m.object) + ",\"region\":" + region(m.region);
      break;
  }
  return s + "}";
}

}  // namespace lockstep::core::coord
