#include "field_error.hpp"

#include <cctype>

namespace grindid::config::detail {
namespace {

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Position of key in message as a whole word, or npos.
std::size_t find_word(const std::string& message, const std::string& key) {
  for (std::size_t pos = message.find(key); pos != std::string::npos;
       pos = message.find(key, pos + 1)) {
    const bool starts = pos == 0 || !is_word_char(message[pos - 1]);
    const std::size_t end = pos + key.size();
    const bool ends = end == message.size() || !is_word_char(message[end]);
    if (starts && ends) return pos;
  }
  return std::string::npos;
}

}  // namespace

std::string first_named_key(const std::string& message, const std::vector<std::string>& keys) {
  std::string best;
  std::size_t best_pos = std::string::npos;
  for (const auto& key : keys) {
    const std::size_t pos = find_word(message, key);
    if (pos == std::string::npos) continue;
    if (pos < best_pos || (pos == best_pos && key.size() > best.size())) {
      best = key;
      best_pos = pos;
    }
  }
  return best;
}

void fail_at_named_key(const MappingReader& entry, const std::string& message,
                       const std::vector<std::string>& keys) {
  const std::string key = first_named_key(message, keys);
  if (key.empty()) entry.fail_here(message);
  // Drop a leading "key: " the library already put there; the error adds the full path.
  const std::string prefix = key + ": ";
  entry.fail(key, message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
}

}  // namespace grindid::config::detail
