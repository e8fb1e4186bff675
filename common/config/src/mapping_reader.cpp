#include "grindid/config/mapping_reader.hpp"

#include <set>
#include <utility>

namespace grindid::config {

// Shared by copies of one reader, so a copy's reads count for the original.
struct MappingReader::State {
  std::set<std::string> known;
  std::vector<MappingReader> children;
};

MappingReader::MappingReader(const YamlDocument& doc, YAML::Node node, std::string path)
    : MappingReader(doc.file(), std::move(node), std::move(path)) {}

MappingReader::MappingReader(std::string file, YAML::Node node, std::string path)
    : file_(std::move(file)),
      node_(std::move(node)),
      path_(std::move(path)),
      state_(std::make_shared<State>()) {
  if (!node_.IsMap()) {
    throw ConfigError(file_, line_of(node_), path_,
                      "expected a mapping (key: value lines), got " + describe(node_));
  }
}

std::string MappingReader::describe(const YAML::Node& value) {
  if (!value.IsDefined() || value.IsNull()) return "nothing";
  if (value.IsSequence()) return "a sequence";
  if (value.IsMap()) return "a mapping";
  return "'" + value.Scalar() + "'";
}

std::string MappingReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int MappingReader::key_line(const std::string& key) const {
  for (const auto& item : node_) {
    if (item.first.IsScalar() && item.first.Scalar() == key) return line_of(item.first);
  }
  return line_of(node_);
}

YAML::Node MappingReader::lookup(const std::string& key) const {
  state_->known.insert(key);
  const YAML::Node& node = node_;  // const: operator[] must not insert the key
  return node[key];
}

YAML::Node MappingReader::lookup_required(const std::string& key) const {
  const YAML::Node value = lookup(key);
  if (!value.IsDefined()) fail(key, "missing required key");
  return value;
}

bool MappingReader::has(const std::string& key) const {
  return lookup(key).IsDefined();
}

MappingReader MappingReader::child(const std::string& key) const {
  const YAML::Node value = lookup_required(key);
  if (!value.IsMap()) fail_value(key, value, "expected a mapping, got " + describe(value));
  MappingReader reader(file_, value, key_path(key));
  state_->children.push_back(reader);
  return reader;
}

std::optional<MappingReader> MappingReader::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<MappingReader> MappingReader::sequence(const std::string& key) const {
  const YAML::Node value = lookup_required(key);
  if (!value.IsSequence()) fail_value(key, value, "expected a sequence, got " + describe(value));
  std::vector<MappingReader> readers;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string path = key_path(key) + "[" + std::to_string(i) + "]";
    const YAML::Node element = value[i];
    if (!element.IsMap()) {
      throw ConfigError(file_, line_of(element), path,
                        "expected a mapping, got " + describe(element));
    }
    readers.push_back(MappingReader(file_, element, path));
    state_->children.push_back(readers.back());
  }
  return readers;
}

void MappingReader::reject_unknown_keys() const {
  for (const auto& item : node_) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : "?";
    if (state_->known.count(key) != 0) continue;
    std::string expected;
    for (const auto& k : state_->known) expected += (expected.empty() ? "" : ", ") + k;
    throw ConfigError(file_, line_of(item.first), key_path(key),
                      "unknown key" + (expected.empty() ? std::string(" (none expected here)")
                                                        : " (expected one of: " + expected + ")"));
  }
  for (const auto& child : state_->children) child.reject_unknown_keys();
}

void MappingReader::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(file_, key_line(key), key_path(key), message);
}

void MappingReader::fail_here(const std::string& message) const {
  throw ConfigError(file_, line_of(node_), path_, message);
}

void MappingReader::fail_value(const std::string& key, const YAML::Node& value,
                               const std::string& message) const {
  const int line = line_of(value);
  throw ConfigError(file_, line > 0 ? line : key_line(key), key_path(key), message);
}

}  // namespace grindid::config
