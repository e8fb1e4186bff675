#include "pipeline_fixture.hpp"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/simulation_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/store/queries.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::pipeline_test {

void PipelineTest::SetUp() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  // A parameterized test's name ("Case/seed1") is not a file name.
  std::string label = std::string("pipeline-") + info->name();
  std::replace(label.begin(), label.end(), '/', '-');
  dir_ = grindid::test::make_scratch_dir(label);
}

void PipelineTest::TearDown() {
  const bool failed = HasFailure();
  for (auto& process : processes_) {
    if (process->running()) {
      std::cerr << "killing " << process->name() << " (still running)\n";
      process->send(SIGKILL);
      process->wait(5s);
    }
  }
  if (failed) {
    for (auto& process : processes_) {
      std::cerr << "----- " << process->name() << ": " << process->command() << "\n"
                << process->log() << "\n";
    }
  }
  processes_.clear();
  // Killed participants leave shared-memory segments behind; this removes unused ones only.
  if (std::system("fastdds shm clean > /dev/null 2>&1") != 0) {
    std::cerr << "fastdds shm clean failed\n";
  }
  if (failed) {
    std::cerr << "scratch folder kept: " << dir_ << "\n";
  } else {
    std::filesystem::remove_all(dir_);
  }
}

namespace {

std::vector<std::string> command_line(const std::string& executable,
                                      const std::vector<std::string>& args, int domain) {
  std::vector<std::string> argv{executable};
  argv.insert(argv.end(), args.begin(), args.end());
  if (domain >= 0) {
    argv.push_back("--domain");
    argv.push_back(std::to_string(domain));
  }
  return argv;
}

}  // namespace

Process& PipelineTest::start(const std::string& name, const std::string& executable,
                             std::vector<std::string> args, int domain) {
  processes_.push_back(std::make_unique<Process>(command_line(bin(executable), args, domain),
                                                 scratch(name + ".log"), Process::Log::kAppend,
                                                 name));
  return *processes_.back();
}

Process& PipelineTest::start_with_stdin(const std::string& name, const std::string& stdin_path,
                                        const std::string& executable,
                                        std::vector<std::string> args, int domain) {
  // exec: the process the test signals is the executable itself, not a shell around it.
  std::vector<std::string> argv{"/bin/sh", "-c", "f=$1; shift; exec \"$@\" < \"$f\"", "sh",
                                stdin_path};
  const auto command = command_line(bin(executable), args, domain);
  argv.insert(argv.end(), command.begin(), command.end());
  processes_.push_back(
      std::make_unique<Process>(argv, scratch(name + ".log"), Process::Log::kAppend, name));
  return *processes_.back();
}

Process& PipelineTest::start_logger(int domain, const std::string& db,
                                    std::vector<std::string> extra) {
  std::vector<std::string> args{"--config", test_config("logger_fast.yaml"), "--db", db};
  args.insert(args.end(), extra.begin(), extra.end());
  return start("logger", "grindid-logger", args, domain);
}

Process& PipelineTest::start_estimator(int domain, const std::string& config_file,
                                       std::vector<std::string> extra, const std::string& name) {
  // Checkpoints in the test's own folder, never the working directory's.
  std::vector<std::string> args{"--config", test_config(config_file), "--checkpoint-dir",
                                scratch("checkpoints")};
  args.insert(args.end(), extra.begin(), extra.end());
  return start(name.empty() ? std::filesystem::path(config_file).stem().string() : name,
               "grindid-estimator", args, domain);
}

Process& PipelineTest::start_sim(int domain, int wait_readers, const std::string& speed,
                                 const std::string& config_path) {
  return start("acquisition", "grindid-acquisition",
               {"--config", config_path, "--source", "sim", "--speed", speed, "--wait-readers",
                std::to_string(wait_readers), "--wait-timeout", "30"},
               domain);
}

int PipelineTest::run_to_end(const std::string& name, const std::string& executable,
                             std::vector<std::string> args, std::chrono::milliseconds timeout) {
  return start(name, executable, std::move(args), -1).wait_or_kill(timeout);
}

std::string PipelineTest::write_simulation_csv(const std::string& config_path) {
  const auto csv = scratch(std::filesystem::path(config_path).stem().string() + ".csv");
  EXPECT_EQ(
      run_to_end("write-sim", "grindid-offline", {"--write-sim", csv, "--sim-config", config_path}),
      0);
  return csv;
}

std::string PipelineTest::test_config(const std::string& file) {
  return std::string(GRINDID_PIPELINE_CONFIG_DIR) + "/" + file;
}

std::string PipelineTest::bin(const std::string& executable) {
  return std::string(GRINDID_BIN_DIR) + "/" + executable;
}

std::uint64_t PipelineTest::short_sim_samples() {
  return simulated_samples(test_config("short_sim.yaml"));
}

std::uint64_t PipelineTest::simulated_samples(const std::string& config_path) {
  const auto document = config::YamlDocument::load(config_path);
  const config::MappingReader root(document, document.root(), "");
  return sim::GrindingSimulator(config::parse_simulation(root.child("simulation"))).total_samples();
}

bool PipelineTest::wait_for_recorded(const std::string& db_path, std::int64_t samples,
                                     std::int64_t answers, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      store::Database db(db_path, store::Database::Mode::kReadOnly);
      if (store::count_samples(db) >= samples &&
          (answers == 0 || store::count_answered(db) >= answers)) {
        return true;
      }
    } catch (const store::StoreError&) {
      // Not created yet, or the schema is still being written.
    }
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

long long number_after(const std::string& text, const std::string& prefix) {
  const auto at = text.rfind(prefix);
  if (at == std::string::npos) return -1;
  std::size_t end = at + prefix.size();
  std::string digits;
  while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) {
    digits.push_back(text[end++]);
  }
  return digits.empty() ? -1 : std::stoll(digits);
}

}  // namespace grindid::pipeline_test
