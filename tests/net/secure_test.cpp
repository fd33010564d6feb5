// A broker that wants a user name and password, and one that speaks TLS: the password comes
// from a file or the environment (never the command line), `mqtts://` checks the broker's
// certificate against --bus-ca. Certificates are made by the test with openssl.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/net/broker.hpp"
#include "tests/net/net_run.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::testing {
namespace {

namespace fs = std::filesystem;

// Runs a shell command of the test's set-up; its output goes to `log`.
bool shell(const std::string& cmd, const fs::path& log) {
  return std::system((cmd + " >> " + log.string() + " 2>&1").c_str()) == 0;
}

// A password file of user "fleet" with password `password` (mosquitto_passwd).
std::string passwordListener(const fs::path& dir, const std::string& password) {
  const fs::path file = dir / "passwords";
  if (!shell("mosquitto_passwd -b -c " + file.string() + " fleet '" + password + "'",
             dir / "setup.log"))
    return "# mosquitto_passwd failed\n";
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                            fs::perms::others_read);
  return "allow_anonymous false\npassword_file " + file.string() + "\n";
}

// A CA named `name` and, when `server`, a certificate it signs for 127.0.0.1 and localhost.
bool makeCertificates(const fs::path& dir, const std::string& name, bool server) {
  const fs::path log = dir / "setup.log";
  const std::string d = dir.string() + "/";
  bool ok = shell("openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj /CN=" + name +
                      " -keyout " + d + name + ".key -out " + d + name + ".crt",
                  log);
  if (!ok || !server) return ok;
  std::ofstream(dir / "san.cnf") << "subjectAltName=IP:127.0.0.1,DNS:localhost\n";
  ok = shell("openssl req -newkey rsa:2048 -nodes -subj /CN=127.0.0.1 -keyout " + d +
                 "server.key -out " + d + "server.csr",
             log) &&
       shell("openssl x509 -req -days 2 -in " + d + "server.csr -CA " + d + name + ".crt -CAkey " +
                 d + name + ".key -CAcreateserial -extfile " + d + "san.cnf -out " + d +
                 "server.crt",
             log);
  for (const char* f : {"server.key", "server.crt"})
    if (fs::exists(dir / f))
      fs::permissions(dir / f, fs::perms::owner_read | fs::perms::owner_write |
                                   fs::perms::group_read | fs::perms::others_read);
  return ok;
}

std::string withUser(const TestBroker& b, const char* scheme) {
  return std::string(scheme) + "://fleet@127.0.0.1:" + std::to_string(b.port());
}

TEST(MqttAuth, ThePasswordFromAFileOrTheEnvironmentIsTakenAndAWrongOneRefused) {
  TestBroker broker([](const fs::path& dir) { return passwordListener(dir, "s3cret pass"); });
  ASSERT_TRUE(broker.running()) << slurp(broker.dir() / "setup.log");
  const std::string scenario = libraryFile("example-2.yaml").string();
  const NetRun local = runLockstep("plan " + scenario + " --json");
  const fs::path right = broker.dir() / "right", wrong = broker.dir() / "wrong";
  std::ofstream(right) << "s3cret pass\n";
  std::ofstream(wrong) << "guess\n";

  const NetRun fromFile =
      runLockstep("plan " + scenario + " --json --bus " + withUser(broker, "mqtt") +
                  " --bus-password-file " + right.string());
  EXPECT_EQ(fromFile.status, 0) << fromFile.err;
  EXPECT_EQ(withoutTimes(local.out), withoutTimes(fromFile.out));

  ASSERT_EQ(setenv("LOCKSTEP_BUS_PASSWORD", "s3cret pass", 1), 0);
  const NetRun fromEnv =
      runLockstep("plan " + scenario + " --json --bus " + withUser(broker, "mqtt"));
  unsetenv("LOCKSTEP_BUS_PASSWORD");
  EXPECT_EQ(fromEnv.status, 0) << fromEnv.err;
  EXPECT_EQ(withoutTimes(local.out), withoutTimes(fromEnv.out));

  const NetRun refused =
      runLockstep("plan " + scenario + " --json --bus " + withUser(broker, "mqtt") +
                  " --bus-password-file " + wrong.string());
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("the broker refused the connection"), std::string::npos)
      << refused.err;
  const NetRun anonymous = runLockstep("plan " + scenario + " --json --bus " + broker.url());
  EXPECT_EQ(anonymous.status, 2) << anonymous.err;
  EXPECT_NE(anonymous.err.find("the broker refused the connection"), std::string::npos)
      << anonymous.err;
}

TEST(MqttTls, MqttsWithTheBrokersCaAndAPasswordGivesTheInProcessRunAndAnotherCaIsRefused) {
  ASSERT_EQ(std::system("command -v openssl > /dev/null"), 0)
      << "openssl is a test dependency (scripts/install-deps)";
  TestBroker broker([](const fs::path& dir) {
    if (!makeCertificates(dir, "fleet-ca", true) || !makeCertificates(dir, "other-ca", false))
      return std::string("# openssl failed\n");
    const std::string d = dir.string() + "/";
    return passwordListener(dir, "tls-pass") + "cafile " + d + "fleet-ca.crt\ncertfile " + d +
           "server.crt\nkeyfile " + d + "server.key\n";
  });
  ASSERT_TRUE(broker.running()) << slurp(broker.dir() / "setup.log")
                                << slurp(broker.dir() / "broker.log");
  const std::string scenario = libraryFile("example-2.yaml").string();
  const NetRun local = runLockstep("plan " + scenario + " --json");
  const fs::path pass = broker.dir() / "pass";
  std::ofstream(pass) << "tls-pass\n";
  const std::string common = "plan " + scenario + " --json --bus " + withUser(broker, "mqtts") +
                             " --bus-password-file " + pass.string() + " --bus-ca ";

  const NetRun tls = runLockstep(common + (broker.dir() / "fleet-ca.crt").string());
  EXPECT_EQ(tls.status, 0) << tls.err << slurp(broker.dir() / "broker.log");
  EXPECT_EQ(withoutTimes(local.out), withoutTimes(tls.out));

  // A certificate the given CA did not sign: no connection.
  const NetRun other = runLockstep(common + (broker.dir() / "other-ca.crt").string(), 60);
  EXPECT_EQ(other.status, 2) << other.err;
  EXPECT_NE(other.err.find("no connection to the broker"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("TLS"), std::string::npos) << other.err;
  EXPECT_EQ(other.out.find("\"cost\""), std::string::npos) << other.out;
  // Plain MQTT to the TLS listener gets nowhere either.
  const NetRun plain =
      runLockstep("plan " + scenario + " --json --bus " + withUser(broker, "mqtt") +
                      " --bus-password-file " + pass.string(),
                  60);
  EXPECT_EQ(plain.status, 2) << plain.err;
  EXPECT_NE(plain.err.find("no connection to the broker"), std::string::npos) << plain.err;
}

}  // namespace
}  // namespace lockstep::testing
