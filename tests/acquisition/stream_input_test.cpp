// The stream input through a pipe (as `--input -` reads standard input), over TCP and over UDP:
// the lines give exactly the records ContactCsvReader gives for the same lines in a file (one
// parser), malformed rows are counted and never published, a TCP peer that goes away ends the
// stream (on_disconnect: stop) or is waited for (on_disconnect: wait).
#include "stream_input.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "grindid/config/input_mapping.hpp"
#include "grindid/io/contact_csv_reader.hpp"
#include "live_source.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

// The simulator's columns (config::simulator_input_mapping): t, x_m, xdot, F_N, P_W, contact.
std::string csv_lines(int rows, int malformed_at = -1) {
  std::ostringstream out;
  out << "t,x_m,xdot,F_N,P_W,contact\n";
  for (int i = 0; i < rows; ++i) {
    const double t = i * 0.002;
    if (i == malformed_at) {
      out << t << ",nan,0,1,500,1\n";  // not finite: never published
      continue;
    }
    out.precision(17);
    out << t << "," << 1.0e-4 * std::sin(i * 0.1) << "," << 0.01 * std::cos(i * 0.1) << ","
        << 10.0 + 0.37 * i << ",500," << (i % 3 != 0 ? 1 : 0) << "\n";
  }
  return out.str();
}

// What the same lines give from a file, through ContactCsvReader.
std::vector<io::ContactRecord> from_file(const std::string& text) {
  test::ScratchDir dir("stream-file");
  const auto path = dir.file("lines.csv");
  std::ofstream(path) << text;
  return io::read_contact_csv(path, config::simulator_input_mapping());
}

struct Run {
  std::vector<SourceSample> samples;
  dds::SourceCounters counters;
  std::string failure;
};

// Reads until the source ends, max_samples arrived, or the deadline.
Run run_source(std::unique_ptr<StreamInput> input, std::size_t max_samples,
               std::chrono::milliseconds timeout) {
  std::vector<std::unique_ptr<LiveInput>> inputs;
  inputs.push_back(std::move(input));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  LiveSource source(std::move(inputs), 0, AlignerConfig{}, "stream", "stream-test",
                    [&] { return std::chrono::steady_clock::now() > deadline; });
  source.start();
  Run run;
  while (run.samples.size() < max_samples) {
    auto sample = source.next();
    if (!sample) break;
    run.samples.push_back(*sample);
  }
  run.counters = source.counters();
  run.failure = source.failure();
  return run;
}

void expect_same_records(const std::vector<SourceSample>& live,
                         const std::vector<io::ContactRecord>& file) {
  ASSERT_EQ(live.size(), file.size());
  for (std::size_t i = 0; i < live.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(live[i].time_s, file[i].time_s);
    EXPECT_EQ(live[i].penetration_m, file[i].penetration_m);
    EXPECT_EQ(live[i].velocity_mps, file[i].velocity_mps);
    EXPECT_EQ(live[i].force_n, file[i].force_n);
    EXPECT_EQ(live[i].power_w, file[i].power_w);
    EXPECT_EQ(live[i].in_contact, file[i].in_contact);
    EXPECT_TRUE(std::isfinite(live[i].utc_s));
  }
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    ASSERT_GT(n, 0);
    done += static_cast<std::size_t>(n);
  }
}

int connect_tcp(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(port);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

TEST(StreamInput, LinesThroughAPipeGiveTheFileRecordsAndCountTheMalformedRow) {
  const std::string text = csv_lines(2000, 700);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  // A writer that pushes the lines in odd-sized pieces, so lines are split across reads.
  std::thread writer([&] {
    for (std::size_t at = 0; at < text.size(); at += 333) {
      write_all(fds[1], text.substr(at, 333));
    }
    ::close(fds[1]);  // end of input: the stream ends normally
  });
  auto input =
      std::make_unique<StreamInput>(StreamConfig{"-", fds[0]}, config::simulator_input_mapping(),
                                    InputPolicy{}, LiveClock::now());
  const auto run = run_source(std::move(input), 1000000, 20s);
  writer.join();
  ::close(fds[0]);
  EXPECT_EQ(run.failure, "");
  expect_same_records(run.samples, from_file(text));
  EXPECT_EQ(run.samples.size(), 1999u);
  EXPECT_EQ(run.counters.malformed, 1u);
  EXPECT_EQ(run.counters.received, 2001u);  // header + rows
}

TEST(StreamInput, UnderOnBadInputStopAMalformedRowEndsTheStreamWithItsReason) {
  const std::string text = csv_lines(100, 40);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  write_all(fds[1], text);  // fits the pipe's buffer
  ::close(fds[1]);
  InputPolicy policy;
  policy.stop_on_bad_input = true;
  auto input = std::make_unique<StreamInput>(
      StreamConfig{"-", fds[0]}, config::simulator_input_mapping(), policy, LiveClock::now());
  const auto run = run_source(std::move(input), 1000000, 20s);
  ::close(fds[0]);
  EXPECT_EQ(run.samples.size(), 40u);  // rows before the bad one; nothing after it
  EXPECT_NE(run.failure.find("on_bad_input: stop"), std::string::npos) << run.failure;
  EXPECT_EQ(run.counters.malformed, 1u);
}

TEST(StreamInput, LinesOverTcpEndWithThePeerUnderOnDisconnectStop) {
  const std::string text = csv_lines(3000, 10);
  auto input = std::make_unique<StreamInput>(StreamConfig{"tcp://127.0.0.1:0"},
                                             config::simulator_input_mapping(), InputPolicy{},
                                             LiveClock::now());
  const std::uint16_t port = input->port();
  ASSERT_NE(port, 0);
  std::thread client([&] {
    const int fd = connect_tcp(port);
    ASSERT_GE(fd, 0);
    for (std::size_t at = 0; at < text.size(); at += 4097) write_all(fd, text.substr(at, 4097));
    ::close(fd);
  });
  const auto run = run_source(std::move(input), 1000000, 20s);
  client.join();
  EXPECT_EQ(run.failure, "");
  expect_same_records(run.samples, from_file(text));
  EXPECT_EQ(run.counters.malformed, 1u);
  EXPECT_EQ(run.counters.disconnects, 1u);
}

TEST(StreamInput, UnderOnDisconnectWaitTheNextPeerStartsWithItsOwnHeader) {
  InputPolicy policy;
  policy.stop_on_disconnect = false;
  auto input =
      std::make_unique<StreamInput>(StreamConfig{"tcp://127.0.0.1:0"},
                                    config::simulator_input_mapping(), policy, LiveClock::now());
  const std::uint16_t port = input->port();
  // The second feed continues in time: the output clock must keep increasing.
  std::string first = csv_lines(100);
  std::string second = "t,x_m,xdot,F_N,P_W,contact\n1.0,0.001,0,5,500,1\n1.002,0.001,0,6,500,1\n";
  std::thread client([&] {
    for (const auto* feed : {&first, &second}) {
      const int fd = connect_tcp(port);
      ASSERT_GE(fd, 0);
      // A last line without its newline: the peer vanished mid-line (counted, dropped).
      write_all(fd, *feed + "1.5,0.001");
      ::close(fd);
      std::this_thread::sleep_for(100ms);  // one peer at a time
    }
  });
  const auto run = run_source(std::move(input), 102, 20s);
  client.join();
  ASSERT_EQ(run.samples.size(), 102u);
  EXPECT_EQ(run.samples[100].force_n, 5.0);
  EXPECT_EQ(run.samples[101].force_n, 6.0);
  EXPECT_GE(run.counters.disconnects, 1u);
  EXPECT_GE(run.counters.malformed, 1u);
}

TEST(StreamInput, DatagramsOverUdpCarryWholeLines) {
  const std::string text = csv_lines(1000, 500);
  auto input = std::make_unique<StreamInput>(StreamConfig{"udp://127.0.0.1:0"},
                                             config::simulator_input_mapping(), InputPolicy{},
                                             LiveClock::now());
  const std::uint16_t port = input->port();
  ASSERT_NE(port, 0);
  std::thread client([&] {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(port);
    // Ten lines per datagram, the last one without its newline (a datagram ends its line).
    std::istringstream lines(text);
    std::string line, datagram;
    int in_datagram = 0;
    const auto flush = [&] {
      if (datagram.empty()) return;
      datagram.pop_back();
      ::sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&to),
               sizeof to);
      datagram.clear();
      in_datagram = 0;
      std::this_thread::sleep_for(200us);  // loopback UDP drops what the buffer cannot hold
    };
    while (std::getline(lines, line)) {
      datagram += line + "\n";
      if (++in_datagram == 10) flush();
    }
    flush();
    ::close(fd);
  });
  // UDP has no end of stream: read until every record is in (or the deadline).
  const auto run = run_source(std::move(input), 999, 20s);
  client.join();
  expect_same_records(run.samples, from_file(text));
  EXPECT_EQ(run.counters.malformed, 1u);
}

}  // namespace
}  // namespace grindid::acquisition
