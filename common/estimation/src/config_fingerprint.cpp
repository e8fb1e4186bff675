// The fingerprint of a tuning: FNV-1a (64 bit) over the algorithm name and the exact bits of
// every field. The instance id is left out: it names the estimator, it changes nothing it
// computes.
#include <cstdint>
#include <cstring>
#include <string_view>

#include "grindid/estimation/estimator.hpp"
#include "grindid/estimation/fnv1a.hpp"
#include "grindid/estimation/tuning_fields.hpp"

namespace grindid::estimation {
namespace {

// Each field under its name, so that a renamed or reordered field cannot collide with an old one.
class FieldHash {
 public:
  explicit FieldHash(std::string_view algorithm) { hash_.add(algorithm); }
  void add(const char* name, double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    field(name, bits);
  }
  void add(const char* name, int value) { field(name, static_cast<std::uint64_t>(value)); }
  void add(const char* name, bool value) { field(name, value ? 1u : 0u); }
  std::uint64_t value() const { return hash_.value(); }

 private:
  void field(const char* name, std::uint64_t bits) {
    hash_.add(name);
    hash_.add("=");
    hash_.add(std::string_view(reinterpret_cast<const char*>(&bits), sizeof bits));
  }

  Fnv1a hash_;
};

}  // namespace

std::uint64_t config_fingerprint(const EstimatorConfig& config) {
#if defined(__x86_64__) && defined(__GLIBCXX__)
  // A tripwire: a field added to EstimatorConfig must be added to for_each_tuning_field too, or
  // neither the config reader nor the fingerprint sees it. 320 bytes: two strings, 29 doubles,
  // two ints and a bool (each padded to 8).
  static_assert(sizeof(EstimatorConfig) == 320,
                "EstimatorConfig changed: add the new field to for_each_tuning_field");
#endif
  FieldHash hash(config.algorithm);
  for_each_tuning_field(config,
                        [&hash](const char* name, const auto& value) { hash.add(name, value); });
  return hash.value();
}

}  // namespace grindid::estimation
