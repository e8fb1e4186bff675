// A private PostgreSQL server for the tests that need one: initdb into a mkdtemp folder (owned
// by the postgres user when the tests run as root: PostgreSQL refuses to run as root), a free
// TCP port on 127.0.0.1, the socket inside the folder, trust authentication for user postgres.
// One server per test binary (shared_pg_server()), stopped and removed when the process ends,
// also after failed tests, and by a watchdog process when the test binary crashes or is killed.
// Tests skip with a clear message when the server binaries are absent.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/scratch_dir.hpp"

namespace grindid::test {

class PgTestServer {
 public:
  // The folder of initdb and pg_ctl: $GRINDID_PG_BIN, else PostgreSQL 15's Debian folder.
  static std::string bin_dir() {
    const char* configured = std::getenv("GRINDID_PG_BIN");
    return configured ? configured : "/usr/lib/postgresql/15/bin";
  }

  // Why no server can be started here, or empty when one can.
  static std::string unavailable_reason() {
    if (!std::filesystem::exists(bin_dir() + "/initdb") ||
        !std::filesystem::exists(bin_dir() + "/pg_ctl")) {
      return "PostgreSQL server binaries not found in " + bin_dir() +
             " (install postgresql, or set GRINDID_PG_BIN)";
    }
    if (::geteuid() == 0 && ::getpwnam("postgres") == nullptr) {
      return "running as root, and there is no postgres user to run the server as";
    }
    return {};
  }

  // durable: fsync as a production server does (benchmarks); tests run without, as nothing of
  // theirs has to survive a crash of the machine.
  explicit PgTestServer(bool durable = false)
      : dir_("pg"), port_(free_port()), fsync_(durable ? "on" : "off") {
    if (::geteuid() == 0) {
      const passwd* postgres = ::getpwnam("postgres");
      if (!postgres || ::chown(dir_.path().c_str(), postgres->pw_uid, postgres->pw_gid) != 0) {
        throw std::runtime_error("cannot hand " + dir_.path().string() + " to user postgres");
      }
      as_user_ = "runuser -u postgres -- ";
    }
    run(as_user_ + bin_dir() + "/initdb -D " + data_dir() +
            " -A trust -U postgres -E UTF8 --no-sync > " + dir_.file("initdb.log") + " 2>&1",
        "initdb");
    start_watchdog();
    start();
  }

  ~PgTestServer() {
    std::system(stop_command().c_str());
    ::close(watchdog_pipe_);  // the watchdog finds nothing left to do
  }

  PgTestServer(const PgTestServer&) = delete;
  PgTestServer& operator=(const PgTestServer&) = delete;

  void start() {
    run(as_user_ + bin_dir() + "/pg_ctl -D " + data_dir() + " -l " + dir_.file("server.log") +
            " -w -t 60 -o \"-p " + std::to_string(port_) + " -k " + dir_.path().string() +
            " -c listen_addresses=127.0.0.1 -c fsync=" + fsync_ +
            " -c max_connections=40\" start > /dev/null",
        "pg_ctl start");
  }

  // Fast shutdown: sessions are ended (as in a server restart), committed data is kept.
  void stop() {
    run(as_user_ + bin_dir() + "/pg_ctl -D " + data_dir() + " -m fast -w stop > /dev/null",
        "pg_ctl stop");
  }

  int port() const { return port_; }

  // A new, empty database; returns its URI.
  std::string create_database(const std::string& name) {
    run(as_user_ + bin_dir() + "/createdb -h 127.0.0.1 -p " + std::to_string(port_) +
            " -U postgres " + name,
        "createdb " + name);
    return uri(name);
  }

  std::string uri(const std::string& dbname) const {
    return "postgresql://postgres@127.0.0.1:" + std::to_string(port_) + "/" + dbname;
  }

  // Runs SQL in the database a URI of this server names (psql from $PATH), stopping at an error.
  void psql(const std::string& uri, const std::string& sql) const {
    const std::string file = dir_.file("statement.sql");
    std::ofstream(file) << sql;
    run("psql -q -v ON_ERROR_STOP=1 -d " + uri + " -f " + file + " > /dev/null", "psql");
  }

  // The server's log, for a failing test's message.
  std::string log() const {
    std::ifstream in(dir_.file("server.log"));
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::string data_dir() const { return dir_.file("data"); }

  // Immediate: nothing of a test database is worth a checkpoint.
  std::string stop_command() const {
    return as_user_ + bin_dir() + "/pg_ctl -D " + data_dir() +
           " -m immediate -w stop > /dev/null 2>&1";
  }

  // A test binary that crashes or is killed (a ctest timeout) runs no destructor: a child
  // process waits for the end of a pipe only this process holds open, then stops the server and
  // removes its folder. Everything it runs is prepared before the fork.
  void start_watchdog() {
    const std::string cleanup = stop_command() + "; rm -rf " + dir_.path().string();
    int fds[2];
    // Close-on-exec: the server and the tests' programs must not hold the pipe open.
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe for the PostgreSQL watchdog");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork for the PostgreSQL watchdog");
    if (pid == 0) {
      ::close(fds[1]);
      ::setsid();  // not killed with the test's process group
      char byte;
      while (::read(fds[0], &byte, 1) > 0) {
      }
      ::execl("/bin/sh", "sh", "-c", cleanup.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[0]);
    watchdog_pipe_ = fds[1];
  }

  static void run(const std::string& command, const std::string& what) {
    if (std::system(command.c_str()) != 0) throw std::runtime_error(what + " failed: " + command);
  }

  // A port nobody listens on now (the kernel's choice for an ephemeral bind).
  static int free_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      if (fd >= 0) ::close(fd);
      throw std::runtime_error("no free TCP port");
    }
    ::close(fd);
    return ntohs(address.sin_port);
  }

  ScratchDir dir_;
  int port_;
  std::string fsync_;
  std::string as_user_;
  int watchdog_pipe_ = -1;
};

// The test binary's server, started by the first test that asks; nullptr (after a skip message
// from GRINDID_REQUIRE_PG) when none can be started here.
inline PgTestServer* shared_pg_server() {
  static const std::unique_ptr<PgTestServer> server =
      PgTestServer::unavailable_reason().empty() ? std::make_unique<PgTestServer>() : nullptr;
  return server.get();
}

}  // namespace grindid::test

// Skips the test, saying why, when no PostgreSQL server can be started on this machine.
#define GRINDID_REQUIRE_PG()                                                     \
  do {                                                                           \
    if (const auto reason = ::grindid::test::PgTestServer::unavailable_reason(); \
        !reason.empty()) {                                                       \
      GTEST_SKIP() << "no PostgreSQL test server: " << reason;                   \
    }                                                                            \
  } while (false)
