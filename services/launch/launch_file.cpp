#include "launch_file.hpp"

#include <filesystem>
#include <set>

#include "grindid/app/domain_id.hpp"
#include "grindid/config/duration.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::launch {
namespace {

using config::ConfigError;
using config::MappingReader;

std::string expand_or_fail(const MappingReader& reader, const std::string& key, int line,
                           const std::string& key_path, const std::string& text,
                           const std::map<std::string, std::string>& vars) {
  std::string undefined;
  const auto expanded = expand_variables(text, vars, &undefined);
  if (!expanded) {
    throw ConfigError(reader.file(), line > 0 ? line : reader.key_line(key), key_path,
                      "undefined variable ${" + undefined +
                          "} (define it under vars: or with "
                          "--set " +
                          undefined + "=VALUE)");
  }
  return *expanded;
}

Role parse_role(const MappingReader& entry) {
  const auto text = entry.optional<std::string>("role", "worker");
  if (text == "source") return Role::kSource;
  if (text == "worker") return Role::kWorker;
  if (text == "service") return Role::kService;
  if (text == "recorder") return Role::kRecorder;
  entry.fail("role", "unknown role '" + text + "' (expected source, worker, service or recorder)");
}

RestartSpec parse_restart(const MappingReader& entry) {
  RestartSpec restart;
  if (entry.has("restart")) {
    // yaml-cpp reads an unquoted `no` as the string "no", which is what we want here.
    const auto text = entry.required<std::string>("restart");
    if (text == "no") {
      restart.policy = RestartPolicy::kNo;
    } else if (text == "on-failure") {
      restart.policy = RestartPolicy::kOnFailure;
    } else {
      entry.fail("restart", "unknown policy '" + text + "' (expected no or on-failure)");
    }
  }
  restart.backoff = config::optional_duration(entry, "restart_backoff_s", restart.backoff);
  if (entry.has("restart_limit")) {
    restart.limit = entry.required<int>("restart_limit");
    if (restart.limit < 0) entry.fail("restart_limit", "must be 0 or more");
  }
  return restart;
}

ProcessSpec parse_process(const MappingReader& entry,
                          const std::map<std::string, std::string>& vars, bool with_role) {
  ProcessSpec process;
  process.name = entry.required<std::string>("name");
  if (process.name.empty()) entry.fail("name", "must not be empty");
  process.executable = expand_or_fail(entry, "executable", 0, entry.key_path("executable"),
                                      entry.required<std::string>("executable"), vars);
  if (entry.has("args")) {
    const YAML::Node args = entry.node()["args"];
    if (!args.IsSequence()) entry.fail("args", "expected a list of strings");
    for (std::size_t i = 0; i < args.size(); ++i) {
      const auto path = entry.key_path("args") + "[" + std::to_string(i) + "]";
      if (!args[i].IsScalar()) {
        throw ConfigError(entry.file(), config::line_of(args[i]), path, "expected a string");
      }
      process.args.push_back(
          expand_or_fail(entry, "args", config::line_of(args[i]), path, args[i].Scalar(), vars));
    }
  }
  if (with_role) {
    process.role = parse_role(entry);
    process.restart = parse_restart(entry);
  }
  process.start_delay = config::optional_duration(entry, "start_delay_s", process.start_delay,
                                                  config::DurationBound::non_negative);
  process.pass_domain = entry.optional<bool>("pass_domain", process.pass_domain);
  entry.reject_unknown_keys();
  return process;
}

std::map<std::string, std::string> parse_vars(const MappingReader& root, const std::string& dir,
                                              const std::string& bin_dir,
                                              const std::map<std::string, std::string>& overrides) {
  std::map<std::string, std::string> vars{{"CONFIG_DIR", dir}, {"BIN_DIR", bin_dir}};
  if (const auto node = root.optional_child("vars")) {
    for (const auto& item : node->node()) {
      const auto name = item.first.as<std::string>();
      vars[name] = node->required<std::string>(name);
    }
    node->reject_unknown_keys();
  }
  for (const auto& [name, value] : overrides) vars[name] = value;
  return vars;
}

}  // namespace

LaunchSpec parse_launch_spec(const config::YamlDocument& document, const std::string& bin_dir,
                             const std::map<std::string, std::string>& overrides) {
  const MappingReader root(document, document.root(), "");
  const auto dir = std::filesystem::absolute(document.file()).parent_path().lexically_normal();
  const auto vars = parse_vars(root, dir.string(), bin_dir, overrides);

  LaunchSpec spec;
  if (root.has("domain")) {
    const int domain = root.required<int>("domain");
    if (const auto problem = app::domain_id_problem(domain)) root.fail("domain", *problem);
    spec.domain_id = domain;
  }
  spec.stop_timeout = config::optional_duration(root, "stop_timeout_s", spec.stop_timeout);
  spec.finish_timeout = config::optional_duration(root, "finish_timeout_s", spec.finish_timeout);

  std::set<std::string> names;
  const auto entries = root.sequence("processes");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    auto process = parse_process(entries[i], vars, true);
    if (!names.insert(process.name).second) {
      entries[i].fail("name", "duplicate process name '" + process.name + "'");
    }
    spec.processes.push_back(std::move(process));
  }
  if (root.has("after")) {
    const auto after = root.sequence("after");
    for (const auto& entry : after) {
      auto process = parse_process(entry, vars, false);
      if (!names.insert(process.name).second) {
        entry.fail("name", "duplicate process name '" + process.name + "'");
      }
      spec.after.push_back(std::move(process));
    }
  }
  root.reject_unknown_keys();

  bool has_source = false;
  for (const auto& process : spec.processes) has_source |= process.role == Role::kSource;
  if (!has_source) root.fail("processes", "needs at least one process with role: source");
  return spec;
}

}  // namespace grindid::launch
