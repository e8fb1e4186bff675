#include "line_prefixer.hpp"

#include <array>

namespace grindid::launch {

LinePrefixer::LinePrefixer(std::string prefix, std::FILE* out)
    : prefix_(std::move(prefix)), out_(out) {}

void LinePrefixer::feed(std::string_view data) {
  while (!data.empty()) {
    const auto newline = data.find('\n');
    if (newline == std::string_view::npos) {
      partial_.append(data);
      return;
    }
    if (partial_.empty()) {
      write_line(data.substr(0, newline));
    } else {
      partial_.append(data.substr(0, newline));
      write_line(partial_);
      partial_.clear();
    }
    data.remove_prefix(newline + 1);
  }
}

void LinePrefixer::finish() {
  if (partial_.empty()) return;
  write_line(partial_);
  partial_.clear();
}

void LinePrefixer::write_line(std::string_view line) {
  // One fwrite per line keeps lines from different children whole.
  std::string text;
  text.reserve(prefix_.size() + line.size() + 1);
  text.append(prefix_).append(line).push_back('\n');
  std::fwrite(text.data(), 1, text.size(), out_);
  std::fflush(out_);
}

std::string make_prefix(const std::string& name, std::size_t width, bool colour,
                        std::size_t colour_index) {
  std::string padded = name;
  if (padded.size() < width) padded.append(width - padded.size(), ' ');
  if (!colour) return padded + " | ";
  // Bright cyan, green, yellow, magenta, blue, red: distinct on dark and light terminals.
  static constexpr std::array<const char*, 6> kColours = {"96", "92", "93", "95", "94", "91"};
  return std::string("\033[") + kColours[colour_index % kColours.size()] + "m" + padded +
         " |\033[0m ";
}

}  // namespace grindid::launch
