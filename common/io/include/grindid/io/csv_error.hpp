#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace grindid::io {

// A CSV problem at a known place; what() is "FILE:LINE: reason".
class CsvError : public std::runtime_error {
 public:
  CsvError(const std::string& file, std::size_t line, const std::string& reason)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + reason), line_(line) {}
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

}  // namespace grindid::io
