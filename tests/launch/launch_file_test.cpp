#include "launch_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "grindid/config/config_error.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::launch {
namespace {

LaunchSpec parse(const std::string& text, const std::map<std::string, std::string>& set = {}) {
  return parse_launch_spec(config::YamlDocument::parse(text, "/cfg/demo.yaml"), "/opt/bin", set);
}

// The message of the ConfigError that parsing text throws.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "(no error)";
}

constexpr const char* kDemo = R"(domain: 7
stop_timeout_s: 2
finish_timeout_s: 30
vars:
  db: run.db
processes:
  - name: logger
    executable: grindid-logger
    args: [--db, "${db}", --config, "${CONFIG_DIR}/logger.yaml"]
    role: recorder
  - name: sim
    executable: ${BIN_DIR}/grindid-acquisition
    role: source
    start_delay_s: 0.5
  - name: advisor
    executable: grindid-advisor
    role: service
after:
  - name: summary
    executable: grindid-summary
    args: [--db, "${db}", "cost: $$5"]
    pass_domain: false
)";

TEST(LaunchFile, ReadsProcessesRolesAndVariables) {
  const auto spec = parse(kDemo);
  EXPECT_EQ(spec.domain_id, 7);
  EXPECT_EQ(spec.stop_timeout.count(), 2000);
  EXPECT_EQ(spec.finish_timeout.count(), 30000);
  ASSERT_EQ(spec.processes.size(), 3u);
  EXPECT_EQ(spec.processes[0].role, Role::kRecorder);
  EXPECT_EQ(spec.processes[2].role, Role::kService);
  EXPECT_EQ(spec.processes[0].args,
            (std::vector<std::string>{"--db", "run.db", "--config", "/cfg/logger.yaml"}));
  EXPECT_EQ(spec.processes[1].executable, "/opt/bin/grindid-acquisition");
  EXPECT_EQ(spec.processes[1].role, Role::kSource);
  EXPECT_EQ(spec.processes[1].start_delay.count(), 500);
  EXPECT_TRUE(spec.processes[1].pass_domain);
  ASSERT_EQ(spec.after.size(), 1u);
  EXPECT_FALSE(spec.after[0].pass_domain);
  EXPECT_EQ(spec.after[0].args[2], "cost: $5");
}

TEST(LaunchFile, SetOverridesVariables) {
  const auto spec = parse(kDemo, {{"db", "/tmp/other.db"}});
  EXPECT_EQ(spec.processes[0].args[1], "/tmp/other.db");
  EXPECT_EQ(spec.after[0].args[1], "/tmp/other.db");
}

TEST(LaunchFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("processes:\n  - name: a\n    executable: x\n    role: sauce\n"),
            "/cfg/demo.yaml:4: processes[0].role: unknown role 'sauce' (expected source, worker, "
            "service or recorder)");
  const auto unknown = error_of("processes:\n  - name: a\n    executable: x\n    rol: source\n");
  EXPECT_NE(unknown.find("/cfg/demo.yaml:4: processes[0].rol"), std::string::npos) << unknown;
  const auto undefined = error_of(
      "processes:\n  - name: a\n    executable: x\n    role: source\n"
      "    args: [ok, \"${nope}\"]\n");
  EXPECT_NE(undefined.find("/cfg/demo.yaml:5: processes[0].args[1]: undefined variable ${nope}"),
            std::string::npos)
      << undefined;
}

TEST(LaunchFile, NeedsASourceAndUniqueNames) {
  EXPECT_NE(error_of("processes:\n  - name: a\n    executable: x\n").find("role: source"),
            std::string::npos);
  const auto duplicate = error_of(
      "processes:\n  - name: a\n    executable: x\n    role: source\n"
      "  - name: a\n    executable: y\n");
  EXPECT_NE(duplicate.find(":5: processes[1].name: duplicate process name 'a'"), std::string::npos)
      << duplicate;
  EXPECT_NE(error_of("processes: []\nstop_timeout_s: 0\n").find("stop_timeout_s"),
            std::string::npos);
}

TEST(LaunchFile, ReadsTheRestartPolicy) {
  const auto spec = parse(R"(processes:
  - name: ukf
    executable: grindid-estimator
    restart: on-failure
    restart_backoff_s: 0.5
    restart_limit: 5
  - name: rls
    executable: grindid-estimator
    restart: no
  - name: sim
    executable: grindid-acquisition
    role: source
)");
  ASSERT_EQ(spec.processes.size(), 3u);
  EXPECT_EQ(spec.processes[0].restart.policy, RestartPolicy::kOnFailure);
  EXPECT_EQ(spec.processes[0].restart.backoff.count(), 500);
  EXPECT_EQ(spec.processes[0].restart.limit, 5);
  EXPECT_EQ(spec.processes[1].restart.policy, RestartPolicy::kNo);
  EXPECT_EQ(spec.processes[2].restart.policy, RestartPolicy::kNo);  // the default
  EXPECT_EQ(spec.processes[2].restart.limit, 3);
}

TEST(LaunchFile, RejectsABadRestartPolicyWithItsLine) {
  const std::string head = "processes:\n  - name: sim\n    executable: x\n    role: source\n";
  const auto bad_policy = error_of(head + "    restart: always\n");
  EXPECT_NE(bad_policy.find("/cfg/demo.yaml:5"), std::string::npos) << bad_policy;
  EXPECT_NE(bad_policy.find("restart"), std::string::npos) << bad_policy;
  EXPECT_NE(bad_policy.find("on-failure"), std::string::npos) << bad_policy;
  const auto bad_limit = error_of(head + "    restart: on-failure\n    restart_limit: -1\n");
  EXPECT_NE(bad_limit.find("restart_limit"), std::string::npos) << bad_limit;
  const auto bad_backoff = error_of(head + "    restart_backoff_s: 0\n");
  EXPECT_NE(bad_backoff.find("restart_backoff_s"), std::string::npos) << bad_backoff;
}

TEST(LaunchFile, TheDemoFileParses) {
  const auto spec = parse_launch_spec(
      config::YamlDocument::load(std::string(GRINDID_CONFIG_DIR) + "/demo.yaml"), "/opt/bin", {});
  ASSERT_GE(spec.processes.size(), 2u);
  for (const auto& process : spec.processes) {
    EXPECT_EQ(process.restart.policy, RestartPolicy::kNo) << process.name;
  }
  // The acquisition waits for every reader of its samples: the logger, each estimator and the
  // advisor, which runs as a service so that it stops before the logger records its last word.
  int sample_readers = 0;
  std::string wait_readers;
  for (const auto& process : spec.processes) {
    if (process.executable == "grindid-logger" || process.executable == "grindid-estimator" ||
        process.executable == "grindid-advisor") {
      ++sample_readers;
    }
    if (process.executable == "grindid-advisor") {
      EXPECT_EQ(process.role, Role::kService);
    }
    const auto& args = process.args;
    const auto at = std::find(args.begin(), args.end(), "--wait-readers");
    if (at != args.end() && at + 1 != args.end()) wait_readers = *(at + 1);
  }
  EXPECT_EQ(wait_readers, std::to_string(sample_readers));
}

TEST(ExpandVariables, ReplacesKnownNamesOnly) {
  const std::map<std::string, std::string> vars{{"a", "1"}, {"long_name", "xyz"}};
  EXPECT_EQ(expand_variables("x${a}y${long_name}", vars), "x1yxyz");
  EXPECT_EQ(expand_variables("$a $$ ${a}", vars), "$a $ 1");
  std::string undefined;
  EXPECT_FALSE(expand_variables("${b}", vars, &undefined));
  EXPECT_EQ(undefined, "b");
  EXPECT_FALSE(expand_variables("${a", vars));
}

}  // namespace
}  // namespace grindid::launch
