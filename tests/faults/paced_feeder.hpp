// A sensor's DAQ program for a live `stream` source: writes a contact CSV into a FIFO that the
// acquisition reads as its standard input, the header at once and then the rows at a fixed rate,
// on its own thread. It stops at the end of the file (closing the FIFO: the source's end of
// stream), when the reader is gone (the acquisition killed) or when stopped.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <thread>

namespace grindid::faults_test {

class PacedFeeder {
 public:
  // Creates the FIFO at fifo_path (mkfifo) and starts writing csv_path into it once a reader
  // opens it. SIGPIPE is ignored from then on in this process: a write to a FIFO whose reader
  // died must fail with EPIPE, not end the test.
  PacedFeeder(std::string fifo_path, std::string csv_path, double rows_per_s);
  ~PacedFeeder();  // stops and joins
  PacedFeeder(const PacedFeeder&) = delete;
  PacedFeeder& operator=(const PacedFeeder&) = delete;

  // Rows (after the header) handed to the FIFO so far: an upper bound of what the reader can
  // have read.
  std::size_t rows_written() const { return rows_written_.load(); }
  // Whether it stopped because the reader went away.
  bool reader_gone() const { return reader_gone_.load(); }
  // Stops writing, joins the thread, closes the FIFO.
  void stop();

 private:
  void run();
  bool write_all(int fd, const std::string& text);

  std::string fifo_path_;
  std::string csv_path_;
  double rows_per_s_;
  std::atomic<std::size_t> rows_written_{0};
  std::atomic<bool> reader_gone_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace grindid::faults_test
