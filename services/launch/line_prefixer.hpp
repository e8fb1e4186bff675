// Splits a child's output stream into lines and writes each with the child's name in front,
// so the interleaved output of several processes stays readable.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace grindid::launch {

class LinePrefixer {
 public:
  // prefix is written before every line as is (it may carry colour escapes).
  LinePrefixer(std::string prefix, std::FILE* out);

  // Writes every complete line in data; keeps a trailing partial line for the next call.
  void feed(std::string_view data);
  // Writes a pending partial line (the stream ended without a newline).
  void finish();

 private:
  void write_line(std::string_view line);

  std::string prefix_;
  std::FILE* out_;
  std::string partial_;
};

// "name   | " padded to width, coloured (ANSI) when colour is on; colour_index picks the colour.
std::string make_prefix(const std::string& name, std::size_t width, bool colour,
                        std::size_t colour_index);

}  // namespace grindid::launch
