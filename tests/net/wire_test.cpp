// The wire format: every message a run sends reads back as itself; anything else is refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/coord/decentralized.hpp"
#include "maps/scenario_loader.hpp"
#include "net/json.hpp"
#include "net/mqtt_client.hpp"
#include "net/wire.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::testing {
namespace {

using core::coord::Message;

std::optional<Message> readBack(const net::WireNames& n, const std::string& text,
                                std::string* why = nullptr) {
  const auto v = net::Json::parse(text);
  if (!v) return std::nullopt;
  return net::decodeMessage(n, *v, why);
}

// Every message of a decentralized run of `file`, as published.
std::vector<Message> messagesOf(const core::Problem& p) {
  std::vector<Message> all;
  core::coord::DecentralizedOptions opt;
  opt.team = [&all](const core::Problem& problem, const core::coord::AgentConfig& config,
                    std::function<void(const Message&)>) {
    return core::coord::makeLocalTeam(problem, config,
                                      [&all](const Message& m) { all.push_back(m); });
  };
  EXPECT_TRUE(core::coord::planDecentralized(p, opt).satisfied);
  return all;
}

TEST(Wire, EveryMessageOfRealRunsReadsBackAsItself) {
  std::set<Message::Kind> kinds;
  for (const char* f : {"example-2.yaml", "warehouse-small.yaml", "stall-in-aisle.yaml"}) {
    const core::Problem p = maps::loadScenario(libraryFile(f).string());
    const net::WireNames n(p);
    const std::vector<Message> all = messagesOf(p);
    ASSERT_FALSE(all.empty());
    for (const Message& m : all) {
      const std::string text = net::encodeMessage(n, m);
      std::string why;
      const auto back = readBack(n, text, &why);
      ASSERT_TRUE(back.has_value()) << why << ": " << text;
      EXPECT_EQ(net::encodeMessage(n, *back), text);
      EXPECT_EQ(back->kind, m.kind);
      EXPECT_EQ(back->from, m.from);
      EXPECT_EQ(back->to, m.to);
      EXPECT_EQ(back->event, m.event);
      EXPECT_EQ(back->cost, m.cost);  // exactly: decisions compare costs
      kinds.insert(m.kind);
    }
  }
  // The runs use most of the protocol.
  EXPECT_GE(kinds.size(), 8u);
}

TEST(Wire, CostsReadBackToTheLastBit) {
  const core::Problem p = maps::loadScenario(libraryFile("example-2.yaml").string());
  const net::WireNames n(p);
  Message m;
  m.kind = Message::Kind::HelpOffer;
  m.from = core::RobotId::fromIndex(0);
  m.object = core::ObjectId::fromIndex(0);
  m.region = core::RegionId::fromIndex(1);
  m.cost = 0.1 + 0.2;
  m.extra = -1e-9;
  const auto back = readBack(n, net::encodeMessage(n, m));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->cost, 0.1 + 0.2);
  EXPECT_EQ(back->extra, -1e-9);
  EXPECT_EQ(net::jsonExact(std::numeric_limits<double>::infinity()), "1e999");
  EXPECT_EQ(net::Json::parse("1e999")->number(), std::numeric_limits<double>::infinity());
}

TEST(Wire, MessagesNamingWhatTheProblemLacksOrMissingFieldsAreRefused) {
  const core::Problem p = maps::loadScenario(libraryFile("example-2.yaml").string());
  const net::WireNames n(p);
  const std::string good = R"({"type":"locks","from":"r1","to":"*","epoch":3,"objects":["o1"]})";
  ASSERT_TRUE(readBack(n, good).has_value());
  for (
      const char* bad : {
          R"({"type":"locks","from":"r9","to":"*","epoch":3,"objects":["o1"]})",
          R"({"type":"locks","from":"r1","to":"*","epoch":3,"objects":["o9"]})",
          R"({"type":"locks","from":"r1","to":"*","epoch":-3,"objects":["o1"]})",
          R"({"type":"locks","from":"r1","to":"*","epoch":3.5,"objects":["o1"]})",
          R"({"type":"locks","from":"r1","to":"*","epoch":3})",
          R"({"type":"locks","from":"r1","to":"*","epoch":3,"objects":"o1"})",
          R"({"type":"lock","from":"r1","to":"*","epoch":3,"objects":["o1"]})",
          R"({"from":"r1","to":"*","epoch":3,"objects":["o1"]})",
          R"({"type":"locks","from":1,"to":"*","epoch":3,"objects":["o1"]})",
          R"({"type":"transition","from":"r1","to":"*","epoch":0,"event":{"robot":"r1"}})",
          R"({"type":"transition","from":"r1","to":"*","epoch":0,"event":{"robot":"r1","action":"fly","from":"p1","to":"p2","object":null}})",
          R"({"type":"action_done","from":"r1","to":"*","epoch":0,"object":"o1","index":1e20})",
          R"(["type","locks"])",
      }) {
    std::string why;
    EXPECT_FALSE(readBack(n, bad, &why).has_value()) << bad;
    EXPECT_FALSE(why.empty() && net::Json::parse(bad)) << bad;
  }
}

TEST(Json, ParsesEscapesAndRefusesWhatIsNotJson) {
  const auto s =
      net::Json::parse(R"({"a":"\u00e9\ud83d\ude00\n","b":[true,false,null],"c":-1.5e2})");
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(*s->find("a")->string(), "\xc3\xa9\xf0\x9f\x98\x80\n");
  EXPECT_EQ(s->find("b")->items().size(), 3u);
  EXPECT_EQ(*s->find("c")->number(), -150.0);
  EXPECT_EQ(net::jsonQuote("a\"b\\c\x01"), "\"a\\\"b\\\\c\\u0001\"");
  for (const char* bad : {"", "{", "{\"a\":}", "[1,]", "{\"a\" 1}", "01x", "\"abc", "tru",
                          "{\"a\":1} x", "\"\\q\"", "\"\x01\"", "-", "1.", "1e"}) {
    std::string why;
    EXPECT_FALSE(net::Json::parse(bad, &why).has_value()) << bad;
    EXPECT_FALSE(why.empty());
  }
  const std::string deep(100, '[');
  EXPECT_FALSE(net::Json::parse(deep + std::string(100, ']')).has_value());
  EXPECT_TRUE(net::Json::parse(std::string(20, '[') + std::string(20, ']')).has_value());
}

TEST(BusUrl, TakesHostPortUserAndTlsButNoPassword) {
  std::string why;
  auto u = net::parseBusUrl("mqtt://broker.local:1884", &why);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->host, "broker.local");
  EXPECT_EQ(u->port, 1884);
  EXPECT_FALSE(u->tls);
  u = net::parseBusUrl("mqtts://fleet@10.0.0.2", &why);
  ASSERT_TRUE(u.has_value());
  EXPECT_TRUE(u->tls);
  EXPECT_EQ(u->port, 8883);
  EXPECT_EQ(u->user, "fleet");
  EXPECT_FALSE(net::parseBusUrl("mqtt://fleet:secret@host:1883", &why).has_value());
  EXPECT_NE(why.find("no password"), std::string::npos);
  EXPECT_FALSE(net::parseBusUrl("http://host:1883", &why).has_value());
  EXPECT_FALSE(net::parseBusUrl("mqtt://host:99999", &why).has_value());
  EXPECT_FALSE(net::parseBusUrl("mqtt://:1883", &why).has_value());
}

TEST(BusFaults, ParsesEveryFaultAndRefusesOthers) {
  std::string why;
  const auto f = net::parseBusFaults("drop=0.05,dup=0.1,delay=5-50ms,seed=9,kill=r2@12", &why);
  ASSERT_TRUE(f.has_value()) << why;
  EXPECT_EQ(f->drop, 0.05);
  EXPECT_EQ(f->dup, 0.1);
  EXPECT_EQ(f->delayMinMs, 5);
  EXPECT_EQ(f->delayMaxMs, 50);
  EXPECT_EQ(f->seed, 9u);
  EXPECT_EQ(f->killRobot, "r2");
  EXPECT_EQ(f->killAfter, 12u);
  const auto g = net::parseBusFaults("stop=r3@7", &why);
  ASSERT_TRUE(g.has_value()) << why;
  EXPECT_EQ(g->stopRobot, "r3");
  EXPECT_EQ(g->stopAfter, 7u);
  EXPECT_TRUE(g->killRobot.empty());
  for (const char* bad :
       {"drop=2", "delay=50-5ms", "loss=0.1", "drop", "kill=r2", "seed=-1", "stop=@3", "stop=r1@0"})
    EXPECT_FALSE(net::parseBusFaults(bad, &why).has_value()) << bad;
}

}  // namespace
}  // namespace lockstep::testing
