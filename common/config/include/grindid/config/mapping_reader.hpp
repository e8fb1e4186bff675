// Reads one YAML mapping key by key and remembers which keys the parser asked about, so anything
// left over is reported as an unknown key (typos must not be silently ignored).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "grindid/config/config_error.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::config {

class MappingReader {
 public:
  // path names this mapping in errors: "" for the root, "input.columns", "estimators[1]".
  // Throws ConfigError when node is not a mapping.
  MappingReader(const YamlDocument& doc, YAML::Node node, std::string path);

  // Value of key converted to T (double, integers, bool, std::string). ConfigError when the key
  // is missing or the value has the wrong type; doubles must be finite.
  template <class T>
  T required(const std::string& key) const;
  template <class T>
  T optional(const std::string& key, T fallback) const;
  // optional() for numbers that must be > 0 / >= 0: a ConfigError at the key otherwise.
  template <class T>
  T optional_positive(const std::string& key, T fallback) const;
  template <class T>
  T optional_non_negative(const std::string& key, T fallback) const;
  bool has(const std::string& key) const;

  // A nested mapping (required / optional).
  MappingReader child(const std::string& key) const;
  std::optional<MappingReader> optional_child(const std::string& key) const;
  // A sequence of mappings, paths "key[0]", "key[1]", ...
  std::vector<MappingReader> sequence(const std::string& key) const;

  // ConfigError naming the first key (in file order) the parser never asked about, here or in
  // any child/sequence reader obtained from this one.
  void reject_unknown_keys() const;

  // ConfigError at the key's line (the mapping's line when the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // ConfigError at this mapping.
  [[noreturn]] void fail_here(const std::string& message) const;

  std::string key_path(const std::string& key) const;
  int key_line(const std::string& key) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  YAML::Node node() const { return node_; }

 private:
  struct State;

  MappingReader(std::string file, YAML::Node node, std::string path);

  // Marks key as known and returns its value node (undefined when absent).
  YAML::Node lookup(const std::string& key) const;
  YAML::Node lookup_required(const std::string& key) const;
  template <class T>
  T convert(const std::string& key, const YAML::Node& value) const;
  [[noreturn]] void fail_value(const std::string& key, const YAML::Node& value,
                               const std::string& message) const;
  static std::string describe(const YAML::Node& value);

  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<State> state_;
};

// ----- implementation of the templates -----

namespace detail {
template <class T>
const char* expected_type() {
  if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_integral_v<T>) {
    return std::is_unsigned_v<T> ? "a non-negative integer" : "an integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "a finite number";
  } else {
    return "a string";
  }
}
}  // namespace detail

template <class T>
T MappingReader::convert(const std::string& key, const YAML::Node& value) const {
  const std::string expected = detail::expected_type<T>();
  if (!value.IsScalar())
    fail_value(key, value, "expected " + expected + ", got " + describe(value));
  if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T> && !std::is_same_v<T, bool>) {
    if (!value.Scalar().empty() && value.Scalar()[0] == '-') {
      fail_value(key, value, "expected " + expected + ", got '" + value.Scalar() + "'");
    }
  }
  T result{};
  try {
    result = value.as<T>();
  } catch (const YAML::Exception&) {
    fail_value(key, value, "expected " + expected + ", got '" + value.Scalar() + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(result)) {
      fail_value(key, value, "expected " + expected + ", got '" + value.Scalar() + "'");
    }
  }
  return result;
}

template <class T>
T MappingReader::required(const std::string& key) const {
  return convert<T>(key, lookup_required(key));
}

template <class T>
T MappingReader::optional(const std::string& key, T fallback) const {
  const YAML::Node value = lookup(key);
  if (!value.IsDefined()) return fallback;
  return convert<T>(key, value);
}

template <class T>
T MappingReader::optional_positive(const std::string& key, T fallback) const {
  const T value = optional<T>(key, fallback);
  if (!(value > T{0})) fail(key, "must be > 0");
  return value;
}

template <class T>
T MappingReader::optional_non_negative(const std::string& key, T fallback) const {
  const T value = optional<T>(key, fallback);
  if (value < T{0}) fail(key, "must be >= 0");
  return value;
}

}  // namespace grindid::config
