// DDS Security end to end with real processes: `icosa security init` writes the files, secured
// containers authenticate and exchange data, an unauthenticated participant discovers nothing,
// an authenticated one without permission cannot command the real robots' partition, and bad
// certificates stop the start with one line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

namespace fs = std::filesystem;

class CliSecurity : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto init = run_icosa({"security", "init", keys().string(), "--participants",
                                 "robot,commander,intruder,observer", "--commanders", "commander",
                                 "--days", "2"});
    ASSERT_EQ(init.exit_code, 0) << describe(init);
  }

  fs::path keys() const { return dir_.path() / "keys"; }

  // A container in `partition` secured as `identity` (none: unsecured) hosting `components`.
  std::string container(const std::string& name, const std::string& identity,
                        const std::string& partition, const std::string& components) const {
    std::string text = "partitions: [" + partition + "]\n";
    if (!identity.empty()) text += "security: {dir: keys, identity: " + identity + "}\n";
    return write_file(dir_.path() / (name + ".yaml"), text + "components:\n" + components);
  }

  // The robot side: counts every muscle_command it gets, per robot id, into flow.json.
  std::string robot_container() const {
    return container("robot", "robot", "real_robots",
                     "  - type: flow_monitor\n    params: {report_period_s: 0, summary_file: " +
                         (dir_.path() / "flow.json").string() + "}\n");
  }
  std::string commander_container(const std::string& name, const std::string& identity,
                                  int robot_id,
                                  const std::string& partition = "real_robots") const {
    return container(name, identity, partition,
                     "  - type: demo_commander\n    params: {robot_ids: [" +
                         std::to_string(robot_id) + "], rate_hz: 20}\n");
  }
  nlohmann::json commands_per_robot() const {
    std::ifstream in(dir_.path() / "flow.json");
    return nlohmann::json::parse(in)["topics"]["muscle_command"]["per_robot"];
  }

  TemporaryDirectory dir_;
};

TEST_F(CliSecurity, InitWritesSignedDocumentsAndOneIdentityPerParticipant) {
  for (const char* name : {"robot", "commander", "intruder", "observer"}) {
    EXPECT_TRUE(fs::exists(keys() / "identities" / (std::string(name) + ".pem"))) << name;
    EXPECT_TRUE(fs::exists(keys() / "permissions" / (std::string(name) + ".p7s"))) << name;
    const auto check = run_icosa({"security", "check", keys().string(), "--identity", name});
    EXPECT_EQ(check.exit_code, 0) << describe(check);
  }
  // Private keys are for their owner only.
  const auto perms = fs::status(keys() / "identities" / "robot.key").permissions();
  EXPECT_EQ(perms & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
  // openssl itself accepts the signatures (Fast DDS reads them the same way).
  const auto verify = icosa::testing::run_command(
      {"/usr/bin/openssl", "smime", "-verify", "-in", (keys() / "governance.p7s").string(),
       "-CAfile", (keys() / "permissions_ca.pem").string(), "-text", "-out", "/dev/null"});
  EXPECT_EQ(verify.exit_code, 0) << describe(verify);
  const auto summary = nlohmann::json::parse(icosa::testing::read_text(keys() / "security.json"));
  EXPECT_EQ(summary["real_robot_partition"], "real_robots");
  EXPECT_EQ(summary["participants"].size(), 4u);
  // A second init would replace the CAs every robot trusts: refused without --force.
  expect_user_error(run_icosa({"security", "init", keys().string(), "--participants", "x"}),
                    {"already holds", "--force"});
}

TEST_F(CliSecurity, PermittedCommanderReachesTheRobotOthersDoNot) {
  BackgroundContainer robot(robot_container());
  ASSERT_TRUE(robot.wait_until_running()) << robot.describe();
  // Permitted: robot 1's commands arrive.
  BackgroundContainer commander(commander_container("commander", "commander", 1));
  ASSERT_TRUE(commander.wait_until_running()) << commander.describe();
  // Unauthenticated: it runs, but nothing of it reaches the secured domain (robot 2).
  BackgroundContainer plain(commander_container("plain", "", 2));
  ASSERT_TRUE(plain.wait_until_running()) << plain.describe();
  // Authenticated without the permission: its muscle_command writer is refused at start.
  const auto intruder =
      run_icosa({"run", commander_container("intruder", "intruder", 3), "--duration", "2"});
  EXPECT_NE(intruder.exit_code, 0) << describe(intruder);
  EXPECT_TRUE(contains(intruder.err, "cannot create a writer on topic 'muscle_command'"))
      << intruder.err;
  EXPECT_TRUE(contains(intruder.err, "permissions of 'intruder'")) << intruder.err;

  std::this_thread::sleep_for(3s);
  commander.stop(SIGINT);
  plain.stop(SIGINT);
  ASSERT_EQ(robot.stop(SIGINT), 0) << robot.describe();
  const auto per_robot = commands_per_robot();
  EXPECT_GT(per_robot.value("1", 0), 10) << per_robot.dump();
  EXPECT_EQ(per_robot.value("2", 0), 0) << per_robot.dump();
  EXPECT_EQ(per_robot.value("3", 0), 0) << per_robot.dump();
}

TEST_F(CliSecurity, TheRuleCoversOnlyTheRealRobotsPartition) {
  // The intruder may command robots of another partition (simulated ones, say).
  const auto sim = container("sim", "robot", "sim_robots",
                             "  - type: flow_monitor\n    params: {report_period_s: 0, "
                             "summary_file: " +
                                 (dir_.path() / "flow.json").string() + "}\n");
  BackgroundContainer robot(sim);
  ASSERT_TRUE(robot.wait_until_running()) << robot.describe();
  BackgroundContainer intruder(commander_container("intruder", "intruder", 4, "sim_robots"));
  ASSERT_TRUE(intruder.wait_until_running()) << intruder.describe();
  std::this_thread::sleep_for(3s);
  intruder.stop(SIGINT);
  ASSERT_EQ(robot.stop(SIGINT), 0) << robot.describe();
  EXPECT_GT(commands_per_robot().value("4", 0), 10) << commands_per_robot().dump();
}

TEST_F(CliSecurity, AuthenticatedToolsSeeTheSecuredDomainOthersSeeNothing) {
  BackgroundContainer robot(robot_container());
  ASSERT_TRUE(robot.wait_until_running()) << robot.describe();
  const std::vector<std::string> observer{"ICOSA_SECURITY_DIR=" + keys().string(),
                                          "ICOSA_SECURITY_IDENTITY=observer",
                                          "ICOSA_PARTITIONS=real_robots"};
  const auto secured = run_icosa({"node", "list", "--json", "--wait", "3"}, observer);
  ASSERT_EQ(secured.exit_code, 0) << describe(secured);
  bool seen = false;
  for (const auto& record : nlohmann::json::parse(secured.out)) {
    seen = seen || record["pid"] == robot.pid();
  }
  EXPECT_TRUE(seen) << secured.out;

  const auto unsecured =
      run_icosa({"topic", "list", "--json", "--wait", "2"}, {"ICOSA_PARTITIONS=real_robots"});
  ASSERT_EQ(unsecured.exit_code, 0) << describe(unsecured);
  EXPECT_EQ(nlohmann::json::parse(unsecured.out).size(), 0u) << unsecured.out;
}

TEST_F(CliSecurity, ExpiredCorruptOrForgedFilesStopTheStartWithOneLine) {
  const auto old_keys = dir_.path() / "old";
  ASSERT_EQ(run_icosa({"security", "init", old_keys.string(), "--participants", "robot",
                       "--valid-from", "2020-01-01", "--valid-until", "2020-01-02"})
                .exit_code,
            0);
  const auto expired = write_file(dir_.path() / "expired.yaml",
                                  "security: {dir: old, identity: robot}\n"
                                  "components:\n  - type: demo_robot\n");
  expect_user_error(run_icosa({"run", expired, "--duration", "5"}, {}, 10s),
                    {"expired on", "2020", "identity_ca.pem"});

  fs::copy_file(keys() / "identities" / "robot.pem", dir_.path() / "robot.pem.good");
  write_file(keys() / "identities" / "robot.pem", "-----BEGIN CERTIFICATE-----\ngarbage\n");
  expect_user_error(run_icosa({"run", robot_container(), "--duration", "5"}, {}, 10s),
                    {"robot.pem", "not a PEM certificate"});
  fs::copy_file(dir_.path() / "robot.pem.good", keys() / "identities" / "robot.pem",
                fs::copy_options::overwrite_existing);

  // A permissions document edited after signing (the intruder grants itself commander rights).
  std::string signed_text = icosa::testing::read_text(keys() / "permissions" / "intruder.p7s");
  const std::string restricted = "<topic>muscle_command</topic>";
  const auto first = signed_text.find(restricted);
  ASSERT_NE(first, std::string::npos);
  signed_text.replace(first, restricted.size(), "<topic>nothing</topic>");
  write_file(keys() / "permissions" / "intruder.p7s", signed_text);
  expect_user_error(run_icosa({"security", "check", keys().string(), "--identity", "intruder"}),
                    {"intruder.p7s", "not signed by the permissions CA"});

  expect_user_error(
      run_icosa({"run", container("nobody", "nobody", "real_robots", "  - type: demo_robot\n"),
                 "--duration", "5"},
                {}, 10s),
      {"nobody.pem", "icosa security init"});
}

TEST_F(CliSecurity, AnotherParticipantsPermissionsStopTheCheckAndTheStartWithOneLine) {
  // Signed by the right CA, so only the grant's subject tells they are the commander's.
  fs::copy_file(keys() / "permissions" / "commander.p7s", keys() / "permissions" / "robot.p7s",
                fs::copy_options::overwrite_existing);
  expect_user_error(run_icosa({"security", "check", keys().string(), "--identity", "robot"}),
                    {"robot.p7s", "grants the subject 'CN=commander'", "not 'CN=robot'"});
  expect_user_error(run_icosa({"run", robot_container(), "--duration", "5"}, {}, 10s),
                    {"robot.p7s", "'CN=commander'", "'CN=robot'"});
  const auto untouched =
      run_icosa({"security", "check", keys().string(), "--identity", "commander"});
  EXPECT_EQ(untouched.exit_code, 0) << describe(untouched);
}

TEST_F(CliSecurity, AStartFastDdsRefusesSaysWhyInOneLine) {
  // The robot's grant re-signed with the permissions CA's key, its allow rules made deny
  // rules: every file passes our checks, but Fast DDS refuses a participant that may do
  // nothing. (Fast DDS 2.9 does not refuse one whose rules name other domains only, and gives
  // no reason for the refusals our checks catch first.)
  std::string grant = icosa::testing::read_text(keys() / "permissions" / "robot.xml");
  for (const std::string tag : {"<allow_rule>", "</allow_rule>"}) {
    for (auto at = grant.find(tag); at != std::string::npos; at = grant.find(tag)) {
      grant.replace(at, tag.size(), tag[1] == '/' ? "</deny_rule>" : "<deny_rule>");
    }
  }
  const auto xml = write_file(dir_.path() / "robot_denied.xml", grant);
  const auto sign =
      icosa::testing::run_command({"/usr/bin/openssl", "smime", "-sign", "-text", "-in", xml,
                                   "-signer", (keys() / "permissions_ca.pem").string(), "-inkey",
                                   (keys() / "ca" / "permissions_ca.key").string(), "-out",
                                   (keys() / "permissions" / "robot.p7s").string()});
  ASSERT_EQ(sign.exit_code, 0) << describe(sign);
  const auto check = run_icosa({"security", "check", keys().string(), "--identity", "robot"});
  ASSERT_EQ(check.exit_code, 0) << describe(check);

  const auto refused = run_icosa({"run", robot_container(), "--duration", "5"}, {}, 10s);
  expect_user_error(refused, {"could not create a participant on domain", "identity 'robot'",
                              "Not found a rule allowing to use the domain_id"});
  EXPECT_FALSE(contains(refused.err, "see Fast DDS's messages above")) << refused.err;
  EXPECT_FALSE(contains(refused.err, ".cpp:")) << "Fast DDS's source location: " << refused.err;
}

}  // namespace
}  // namespace icosa::cli_testing
