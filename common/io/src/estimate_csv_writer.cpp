#include "grindid/io/estimate_csv_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace grindid::io {

const std::vector<std::string>& EstimateCsvWriter::columns() {
  static const std::vector<std::string> names = {
      "estimator_id", "seq",      "time_s",       "power_w",    "in_contact",  "stiffness",
      "damping",      "exponent", "stiffness_sd", "damping_sd", "exponent_sd", "predicted_force_n",
      "innovation_n", "nis",      "flags"};
  return names;
}

EstimateCsvWriter::EstimateCsvWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);  // big writes: this file can be large
  const auto& names = columns();
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::fprintf(file_, "%s%s", i ? "," : "", names[i].c_str());
  }
  std::fputc('\n', file_);
}

EstimateCsvWriter::~EstimateCsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

namespace {

// Shortest text that reads back as the same double, so a file of estimates loses no digit.
void append_number(std::string& line, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  line.append(text, result.ptr);
}

void append_integer(std::string& line, unsigned long long value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  line.append(text, result.ptr);
}

}  // namespace

void EstimateCsvWriter::write(const EstimateRow& row) {
  if (file_ == nullptr) throw std::runtime_error("'" + path_ + "' is already closed");
  const estimation::Estimate& e = row.estimate;
  line_.clear();
  line_.append(row.estimator_id);
  line_.push_back(',');
  append_integer(line_, row.seq);
  for (const double value : {row.time_s, row.power_w}) {
    line_.push_back(',');
    append_number(line_, value);
  }
  line_.append(row.in_contact ? ",1" : ",0");
  for (const double value : {e.stiffness, e.damping, e.exponent, e.stiffness_sd, e.damping_sd,
                             e.exponent_sd, e.predicted_force_n, e.innovation_n, e.nis}) {
    line_.push_back(',');
    append_number(line_, value);
  }
  line_.push_back(',');
  append_integer(line_, e.flags);
  line_.push_back('\n');
  std::fwrite(line_.data(), 1, line_.size(), file_);
  ++rows_;
}

void EstimateCsvWriter::close() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) throw std::runtime_error("error while writing '" + path_ + "'");
}

}  // namespace grindid::io
