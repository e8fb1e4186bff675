#include "launch_spec.hpp"

#include <algorithm>

namespace grindid::launch {

const char* role_name(Role role) {
  switch (role) {
    case Role::kSource:
      return "source";
    case Role::kWorker:
      return "worker";
    case Role::kService:
      return "service";
    case Role::kRecorder:
      return "recorder";
  }
  return "?";
}

std::chrono::milliseconds restart_delay(const RestartSpec& spec, int restart) {
  constexpr std::chrono::milliseconds kLongest{60000};
  auto delay = spec.backoff;
  for (int i = 1; i < restart && delay < kLongest; ++i) delay *= 2;
  return std::min(delay, kLongest);
}

std::optional<std::string> expand_variables(const std::string& text,
                                            const std::map<std::string, std::string>& vars,
                                            std::string* undefined) {
  std::string result;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$' || i + 1 >= text.size()) {
      result.push_back(text[i]);
    } else if (text[i + 1] == '$') {
      result.push_back('$');
      ++i;
    } else if (text[i + 1] == '{') {
      const auto close = text.find('}', i + 2);
      const auto name =
          text.substr(i + 2, close == std::string::npos ? std::string::npos : close - i - 2);
      const auto found = vars.find(name);
      if (close == std::string::npos || found == vars.end()) {
        if (undefined) *undefined = name;
        return std::nullopt;
      }
      result += found->second;
      i = close;
    } else {
      result.push_back('$');
    }
  }
  return result;
}

}  // namespace grindid::launch
