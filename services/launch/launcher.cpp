#include "launcher.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <thread>

#include "executable_path.hpp"
#include "grindid/app/stop_signal.hpp"
#include "grindid/process/process.hpp"
#include "line_prefixer.hpp"

namespace grindid::launch {

using Clock = std::chrono::steady_clock;

struct Launcher::Child {
  ProcessSpec spec;
  std::string path;  // resolved executable
  LinePrefixer out;
  LinePrefixer err;
  std::unique_ptr<process::Process> process;
  bool exit_reported = false;
  bool expected_to_stop = false;                // we sent SIGTERM as part of a normal shutdown
  int restarts = 0;                             // done so far
  std::optional<Clock::time_point> restart_at;  // a restart is scheduled (restart: on-failure)

  bool started() const { return process != nullptr; }
  // A child waiting for its restart has not exited for good.
  bool exited() const { return exit_reported && !restart_at; }
};

namespace {

// What is stopped before the recorders, so that they record all of it.
constexpr std::initializer_list<Role> kAllButRecorders = {Role::kSource, Role::kWorker,
                                                          Role::kService};

bool has_role(std::initializer_list<Role> roles, Role role) {
  return std::find(roles.begin(), roles.end(), role) != roles.end();
}

// A worker or service that fails is reported; the cell runs on without it.
bool runs_on_without(Role role) {
  return role == Role::kWorker || role == Role::kService;
}

std::size_t name_width(const LaunchSpec& spec) {
  std::size_t width = 0;
  for (const auto& p : spec.processes) width = std::max(width, p.name.size());
  for (const auto& p : spec.after) width = std::max(width, p.name.size());
  return width;
}

// Reads what is there (the fds are drained until EOF, also after the child exited).
void read_into(process::Process& process, bool from_stdout, LinePrefixer& prefixer) {
  const int fd = from_stdout ? process.stdout_fd() : process.stderr_fd();
  char buffer[65536];
  const ssize_t got = ::read(fd, buffer, sizeof buffer);
  if (got > 0) {
    prefixer.feed(std::string_view(buffer, static_cast<std::size_t>(got)));
    return;
  }
  if (got < 0 && (errno == EINTR || errno == EAGAIN)) return;
  prefixer.finish();
  if (from_stdout) {
    process.close_stdout();
  } else {
    process.close_stderr();
  }
}

}  // namespace

Launcher::Launcher(LaunchSpec spec, LauncherOptions options)
    : spec_(std::move(spec)), options_(std::move(options)) {
  domain_id_ = options_.domain_id ? options_.domain_id : spec_.domain_id;
  const auto width = name_width(spec_);
  std::size_t colour_index = 0;
  auto make_child = [&](const ProcessSpec& process) {
    const auto prefix = make_prefix(process.name, width, options_.colour, colour_index++);
    return std::unique_ptr<Child>(
        new Child{process, resolve_executable(process.executable, options_.bin_dir),
                  LinePrefixer(prefix, stdout), LinePrefixer(prefix, stderr), nullptr, false, false,
                  0, std::nullopt});
  };
  for (const auto& process : spec_.processes) children_.push_back(make_child(process));
  for (const auto& process : spec_.after) after_.push_back(make_child(process));
}

Launcher::~Launcher() = default;  // process::Process kills and reaps anything still running

std::vector<std::string> Launcher::command_line(const ProcessSpec& spec) const {
  std::vector<std::string> argv{spec.executable};
  argv.insert(argv.end(), spec.args.begin(), spec.args.end());
  if (spec.pass_domain && domain_id_) {
    argv.push_back("--domain");
    argv.push_back(std::to_string(*domain_id_));
  }
  return argv;
}

void Launcher::start(Child& child, const char* kind) {
  auto argv = command_line(child.spec);
  argv[0] = child.path;
  // Own process group: a terminal's Ctrl-C reaches only the launcher, which stops the children
  // in order; and SIGTERM to each child should the launcher die.
  process::SpawnOptions options;
  options.output = process::Output::kPipes;
  options.own_process_group = true;
  options.terminate_with_parent = true;
  child.process = std::make_unique<process::Process>(argv, options);
  std::string shown;
  for (const auto& arg : argv) shown += (shown.empty() ? "" : " ") + arg;
  spdlog::info("started {} ({}, pid {}): {}", child.spec.name, kind, child.process->pid(), shown);
}

void Launcher::pump(std::chrono::milliseconds timeout) {
  std::vector<pollfd> fds;
  std::vector<std::pair<Child*, bool>> owners;  // child, is-stdout
  auto collect = [&](std::vector<std::unique_ptr<Child>>& list) {
    for (auto& child : list) {
      if (!child->started()) continue;
      if (child->process->stdout_fd() >= 0) {
        fds.push_back({child->process->stdout_fd(), POLLIN, 0});
        owners.emplace_back(child.get(), true);
      }
      if (child->process->stderr_fd() >= 0) {
        fds.push_back({child->process->stderr_fd(), POLLIN, 0});
        owners.emplace_back(child.get(), false);
      }
    }
  };
  collect(children_);
  collect(after_);
  if (fds.empty()) {
    std::this_thread::sleep_for(timeout);
    return;
  }
  const int ready = ::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));
  if (ready <= 0) return;
  for (std::size_t i = 0; i < fds.size(); ++i) {
    if (fds[i].revents == 0) continue;
    auto& [child, is_stdout] = owners[i];
    read_into(*child->process, is_stdout, is_stdout ? child->out : child->err);
  }
}

void Launcher::reap() {
  auto check = [&](Child& child) {
    if (!child.started() || child.exit_reported) return;
    const auto& status = child.process->poll();
    if (!status) return;
    child.exit_reported = true;
    const bool ok = status->success();
    if (ok) {
      spdlog::info("{} ended ({})", child.spec.name, status->describe());
    } else if (!child.expected_to_stop && schedule_restart(child, status->describe())) {
      return;
    } else {
      if (child.restarts > 0) {
        spdlog::error("{} failed ({}) after {} restart(s): giving up", child.spec.name,
                      status->describe(), child.restarts);
      } else {
        spdlog::error("{} failed ({})", child.spec.name, status->describe());
      }
      // A worker's or service's failure is reported and fails the run, but the cell goes on
      // without it; a source or recorder that fails leaves nothing worth running for.
      fail(!runs_on_without(child.spec.role) || child.expected_to_stop);
    }
    // A recorder that ends by itself while the run goes on records nothing any more.
    if (ok && child.spec.role == Role::kRecorder && !child.expected_to_stop &&
        phase_ != Phase::kDone && stop_signal_ == 0) {
      spdlog::error("{} (recorder) ended before the run did", child.spec.name);
      fail(true);
    }
  };
  for (auto& child : children_) check(*child);
  for (auto& child : after_) check(*child);
}

void Launcher::fail(bool stop_the_cell) {
  failed_ = true;
  if (stop_the_cell) abort_ = true;
}

bool Launcher::schedule_restart(Child& child, const std::string& how) {
  const auto& restart = child.spec.restart;
  if (restart.policy != RestartPolicy::kOnFailure || child.restarts >= restart.limit) return false;
  const bool cell_running =
      phase_ == Phase::kStarting || phase_ == Phase::kRunning || phase_ == Phase::kFinishing;
  if (!cell_running || abort_ || stop_signal_ != 0) return false;
  const auto delay = restart_delay(restart, child.restarts + 1);
  child.restart_at = Clock::now() + delay;
  spdlog::warn("{} failed ({}): restart {} of {} in {:.1f} s", child.spec.name, how,
               child.restarts + 1, restart.limit, static_cast<double>(delay.count()) / 1000.0);
  return true;
}

void Launcher::restart_due() {
  const auto now = Clock::now();
  for (auto& child : children_) {
    if (!child->restart_at || now < *child->restart_at) continue;
    child->restart_at.reset();
    drain_output(*child);
    ++child->restarts;
    child->exit_reported = false;
    child->expected_to_stop = false;
    const std::string kind = std::string(role_name(child->spec.role)) + ", restart " +
                             std::to_string(child->restarts) + " of " +
                             std::to_string(child->spec.restart.limit);
    try {
      start(*child, kind.c_str());
    } catch (const std::exception& error) {
      spdlog::error("{}: {}", child->spec.name, error.what());
      child->exit_reported = true;
      fail(!runs_on_without(child->spec.role));
    }
  }
}

void Launcher::cancel_restarts() {
  for (auto& child : children_) {
    if (!child->restart_at) continue;
    child->restart_at.reset();
    spdlog::warn("{}: restart cancelled, the cell is stopping", child->spec.name);
  }
}

void Launcher::drain_output(Child& child) {
  // The old process has exited; what is left in its pipes belongs before the new one's output.
  const auto until = Clock::now() + std::chrono::milliseconds(200);
  while (Clock::now() < until &&
         (child.process->stdout_fd() >= 0 || child.process->stderr_fd() >= 0)) {
    pump(std::chrono::milliseconds(20));
  }
}

bool Launcher::stop_wanted(const app::StopSignal* signal) {
  if (stop_signal_ != 0) return false;  // already handling it
  if (signal && signal->requested()) {
    stop_signal_ = signal->signal_number() ? signal->signal_number() : SIGTERM;
  } else if (stop_requested_.load()) {
    stop_signal_ = SIGINT;
  } else {
    return false;
  }
  spdlog::warn("stop requested: stopping every process");
  return true;
}

bool Launcher::all_exited(Roles roles) const {
  for (const auto& child : children_) {
    if (!has_role(roles, child->spec.role)) continue;
    if (child->started() && !child->exited()) return false;
  }
  return true;
}

void Launcher::signal_all(int signal, Roles roles) {
  for (auto& child : children_) {
    if (!has_role(roles, child->spec.role)) continue;
    if (!child->started() || child->exited()) continue;
    if (signal == SIGKILL) spdlog::error("{} did not stop in time: SIGKILL", child->spec.name);
    child->expected_to_stop = true;
    child->process->send(signal);
  }
}

void Launcher::begin_abort() {
  if (phase_ == Phase::kStoppingOthers || phase_ == Phase::kStoppingRecorders) return;
  cancel_restarts();
  phase_ = Phase::kStoppingOthers;
  signal_all(SIGTERM, kAllButRecorders);
  deadline_ = Clock::now() + spec_.stop_timeout;
}

void Launcher::step_phase() {
  const auto now = Clock::now();
  switch (phase_) {
    case Phase::kStarting:
    case Phase::kRunning:
      if (abort_) {
        begin_abort();
      } else if (all_exited({Role::kSource})) {
        spdlog::info("the sources ended; waiting for the workers to finish");
        phase_ = Phase::kFinishing;
        deadline_ = now + spec_.finish_timeout;
      }
      break;
    case Phase::kFinishing:
      if (abort_) {
        begin_abort();
      } else if (all_exited({Role::kSource, Role::kWorker})) {
        if (all_exited({Role::kService})) {
          spdlog::info("the workers finished; stopping the recorders");
          phase_ = Phase::kStoppingRecorders;
          signal_all(SIGTERM, {Role::kRecorder});
        } else {
          spdlog::info("the workers finished; stopping the services");
          phase_ = Phase::kStoppingServices;
          signal_all(SIGTERM, {Role::kService});
        }
        deadline_ = now + spec_.stop_timeout;
      } else if (now >= deadline_) {
        spdlog::error("the workers did not finish within {} ms of the sources' end",
                      spec_.finish_timeout.count());
        fail(true);
        begin_abort();
      }
      break;
    case Phase::kStoppingServices:
    case Phase::kStoppingOthers:
      if (all_exited(kAllButRecorders)) {
        if (phase_ == Phase::kStoppingServices) {
          spdlog::info("the services stopped; stopping the recorders");
        }
        phase_ = Phase::kStoppingRecorders;
        signal_all(SIGTERM, {Role::kRecorder});
        deadline_ = now + spec_.stop_timeout;
      } else if (now >= deadline_) {
        failed_ = true;
        signal_all(SIGKILL, kAllButRecorders);
        deadline_ = now + spec_.stop_timeout;
      }
      break;
    case Phase::kStoppingRecorders:
      if (all_exited({Role::kSource, Role::kWorker, Role::kService, Role::kRecorder})) {
        phase_ = Phase::kDone;
      } else if (now >= deadline_) {
        failed_ = true;
        signal_all(SIGKILL, {Role::kRecorder});
        deadline_ = now + spec_.stop_timeout;
      }
      break;
    case Phase::kDone:
      break;
  }
}

int Launcher::run(const app::StopSignal* signal) {
  // Start in file order; a start-up failure stops what already runs.
  for (auto& child : children_) {
    const auto start_at = Clock::now() + child->spec.start_delay;
    while (Clock::now() < start_at && !abort_ && stop_signal_ == 0) {
      pump(std::chrono::milliseconds(20));
      reap();
      restart_due();
      stop_wanted(signal);
    }
    if (abort_ || stop_signal_ != 0) break;
    try {
      start(*child, role_name(child->spec.role));
    } catch (const std::exception& error) {
      spdlog::error("{}: {}", child->spec.name, error.what());
      fail(true);
      break;
    }
  }
  phase_ = Phase::kRunning;
  if (stop_signal_ != 0) begin_abort();
  while (phase_ != Phase::kDone) {
    pump(std::chrono::milliseconds(50));
    reap();
    restart_due();
    if (stop_wanted(signal)) begin_abort();
    step_phase();
  }
  finish_output();

  if (stop_signal_ != 0) return 128 + stop_signal_;
  if (abort_) {
    if (!after_.empty()) spdlog::error("the cell was stopped: the after-commands are skipped");
    return 1;
  }
  if (failed_) spdlog::error("a worker failed; the cell ran on without it");
  run_after_commands(signal);
  if (stop_signal_ != 0) return 128 + stop_signal_;
  return failed_ ? 1 : 0;
}

void Launcher::run_after_commands(const app::StopSignal* signal) {
  for (auto& child : after_) {
    try {
      start(*child, "after");
    } catch (const std::exception& error) {
      spdlog::error("{}: {}", child->spec.name, error.what());
      fail(true);
      return;
    }
    auto kill_at = Clock::time_point::max();
    while (!child->exited()) {
      pump(std::chrono::milliseconds(50));
      reap();
      if (stop_wanted(signal)) {
        child->process->send(SIGTERM);
        kill_at = Clock::now() + spec_.stop_timeout;
      }
      if (Clock::now() >= kill_at) child->process->send(SIGKILL);
    }
    finish_output();
    if (abort_ || stop_signal_ != 0) return;
  }
}

void Launcher::finish_output() {
  // The children are gone; read what their pipes still hold, briefly.
  const auto until = Clock::now() + std::chrono::milliseconds(500);
  auto open_fds = [&] {
    for (const auto* list : {&children_, &after_}) {
      for (const auto& child : *list) {
        if (child->started() &&
            (child->process->stdout_fd() >= 0 || child->process->stderr_fd() >= 0)) {
          return true;
        }
      }
    }
    return false;
  };
  while (open_fds() && Clock::now() < until) pump(std::chrono::milliseconds(20));
}

void Launcher::stop() {
  stop_requested_.store(true);
}

}  // namespace grindid::launch
