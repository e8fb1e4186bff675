#include "grindid/process/process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>
#include <utility>

extern char** environ;

namespace grindid::process {
namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

std::string error_text(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

// The parent's environment with the additions: built before fork, since the child may only make
// async-signal-safe calls until exec.
std::vector<std::string> environment_with(const std::map<std::string, std::string>& additions) {
  std::vector<std::string> entries;
  for (char** entry = environ; entry && *entry; ++entry) {
    const std::string text = *entry;
    const auto name = text.substr(0, text.find('='));
    if (additions.count(name) == 0) entries.push_back(text);
  }
  for (const auto& [name, value] : additions) entries.push_back(name + "=" + value);
  return entries;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Where the child's stdout and stderr go, opened by the parent (close-on-exec; dup2 in the
// child clears that on the copies).
struct OutputFds {
  int out_read = -1, out_write = -1;
  int err_read = -1, err_write = -1;

  ~OutputFds() {
    for (int* fd : {&out_read, &out_write, &err_read, &err_write}) close_fd(*fd);
  }
};

void open_output(const SpawnOptions& options, OutputFds& fds) {
  switch (options.output) {
    case Output::kInherit:
      return;
    case Output::kPipes: {
      int out[2];
      int err[2];
      if (pipe2(out, O_CLOEXEC) != 0) throw SpawnError(error_text("pipe"));
      fds.out_read = out[0];
      fds.out_write = out[1];
      if (pipe2(err, O_CLOEXEC) != 0) throw SpawnError(error_text("pipe"));
      fds.err_read = err[0];
      fds.err_write = err[1];
      return;
    }
    case Output::kFile:
    case Output::kDiscard: {
      const bool file = options.output == Output::kFile;
      const std::string path = file ? options.output_file : "/dev/null";
      const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (options.append ? O_APPEND : O_TRUNC);
      fds.out_write = open(path.c_str(), flags, 0644);
      if (fds.out_write < 0) throw SpawnError(error_text("cannot open " + path));
      return;
    }
  }
}

}  // namespace

Process::Process(const std::vector<std::string>& argv, const SpawnOptions& options) : argv_(argv) {
  if (argv_.empty()) throw SpawnError("empty command line");
  OutputFds output;
  open_output(options, output);
  // Closed by a successful exec (close-on-exec), or receives errno when exec fails.
  int exec_status[2];
  if (pipe2(exec_status, O_CLOEXEC) != 0) throw SpawnError(error_text("pipe"));
  std::vector<std::string> args = argv_;
  std::vector<char*> arg_pointers = pointers(args);
  const bool own_environment = !options.environment.empty();
  std::vector<std::string> env =
      own_environment ? environment_with(options.environment) : std::vector<std::string>{};
  std::vector<char*> env_pointers = pointers(env);
  const pid_t parent = getpid();

  pid_ = fork();
  if (pid_ < 0) {
    close_fd(exec_status[0]);
    close_fd(exec_status[1]);
    throw SpawnError(error_text("fork"));
  }
  if (pid_ == 0) {
    // Child: only async-signal-safe calls from here to exec.
    if (options.terminate_with_parent) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    }
    if (options.own_process_group) setpgid(0, 0);
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigaction(SIGINT, &default_action, nullptr);
    sigaction(SIGTERM, &default_action, nullptr);
    sigaction(SIGPIPE, &default_action, nullptr);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
    if (output.out_write >= 0) dup2(output.out_write, STDOUT_FILENO);
    if (output.err_write >= 0) {
      dup2(output.err_write, STDERR_FILENO);
    } else if (output.out_write >= 0) {
      dup2(output.out_write, STDERR_FILENO);
    }
    if (own_environment) {
      execvpe(arg_pointers[0], arg_pointers.data(), env_pointers.data());
    } else {
      execvp(arg_pointers[0], arg_pointers.data());
    }
    const int error = errno;
    ssize_t ignored = write(exec_status[1], &error, sizeof error);
    (void)ignored;
    _exit(127);
  }

  close_fd(exec_status[1]);
  int exec_errno = 0;
  ssize_t got;
  do {
    got = read(exec_status[0], &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);
  close_fd(exec_status[0]);
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    throw SpawnError("cannot start '" + argv_[0] + "': " + std::strerror(exec_errno));
  }
  stdout_fd_ = std::exchange(output.out_read, -1);
  stderr_fd_ = std::exchange(output.err_read, -1);
}

Process::~Process() {
  if (pid_ > 0 && !status_) kill();
  close_fd(stdout_fd_);
  close_fd(stderr_fd_);
}

void Process::close_stdout() {
  close_fd(stdout_fd_);
}

void Process::close_stderr() {
  close_fd(stderr_fd_);
}

void Process::send(int signal) {
  if (pid_ > 0 && !poll()) ::kill(pid_, signal);
}

const std::optional<ExitStatus>& Process::poll() {
  if (status_ || pid_ <= 0) return status_;
  int raw = 0;
  pid_t reaped;
  do {
    reaped = waitpid(pid_, &raw, WNOHANG);
  } while (reaped < 0 && errno == EINTR);
  if (reaped == pid_) status_ = ExitStatus::from_wait_status(raw);
  return status_;
}

std::optional<ExitStatus> Process::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!poll()) {
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

ExitStatus Process::wait() {
  if (status_ || pid_ <= 0) return status_.value_or(ExitStatus{});
  int raw = 0;
  pid_t reaped;
  do {
    reaped = waitpid(pid_, &raw, 0);
  } while (reaped < 0 && errno == EINTR);
  status_ = reaped == pid_ ? ExitStatus::from_wait_status(raw) : ExitStatus{};
  return *status_;
}

ExitStatus Process::terminate(std::chrono::milliseconds grace) {
  send(SIGTERM);
  if (const auto status = wait(grace)) return *status;
  return kill();
}

ExitStatus Process::kill() {
  if (poll()) return *status_;
  if (pid_ <= 0) return ExitStatus{};
  ::kill(pid_, SIGKILL);
  killed_ = true;
  return wait();
}

}  // namespace grindid::process
