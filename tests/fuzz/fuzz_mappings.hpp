// The column mappings the CSV fuzzers parse with: each reaches another part of the decoder and
// the preprocessing behind it (measured velocity, differentiated velocity with the contact
// detector, depth-gauge + accelerometer fusion with a projected force vector, acceleration around a
// nominal depth with decimation). They are built from YAML through the real input: parser, so
// they are mappings a user could write. The first input byte picks one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grindid/config/input_mapping.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::fuzz {

inline config::InputMapping mapping_from_yaml(const std::string& text) {
  const auto doc = config::YamlDocument::parse(text, "fuzz-mapping.yaml");
  const config::MappingReader root(doc, doc.root(), "");
  return config::parse_input_mapping(root.child("input"));
}

inline const std::vector<config::InputMapping>& fuzz_mappings() {
  static const std::vector<config::InputMapping> mappings = [] {
    std::vector<config::InputMapping> m;
    // 0: the simulator's own columns (t,x_m,xdot,F_N,P_W,contact,h_true,b_true,n_true).
    m.push_back(config::simulator_input_mapping());
    // 1: penetration only (velocity differentiated), contact detector, malformed rows fatal.
    m.push_back(
        mapping_from_yaml("input:\n"
                          "  columns:\n"
                          "    time: {name: t, scale: 1.0e-3}\n"
                          "    penetration: {name: x_mm, scale: 1.0e-3}\n"
                          "    force: {name: F}\n"
                          "  on_malformed: fail\n"
                          "  force_offset: auto\n"
                          "  contact_min_duration_s: 0.01\n"));
    // 2: depth gauge + accelerometer fusion, force as a vector projected on the normal. The
    // fusion's kernels grow with rate / crossover, and designing them soon gets slow (at 10 kHz
    // and 2 Hz it takes minutes in this build): a high crossover keeps a mutated rate from
    // turning every input into a timeout.
    m.push_back(
        mapping_from_yaml("input:\n"
                          "  columns:\n"
                          "    time: {name: t}\n"
                          "    displacement: {name: d_um, scale: 1.0e-6, delay_s: 0.002}\n"
                          "    acceleration: {name: a_g, scale: 9.80665}\n"
                          "    force_x: {name: Fx}\n"
                          "    force_y: {name: Fy}\n"
                          "    force_z: {name: Fz}\n"
                          "    power: {name: P}\n"
                          "  normal: [0, 0.6, 0.8]\n"
                          "  crossover_hz: 20.0\n"
                          "  force_offset: 0.25\n"));
    // 3: acceleration around a nominal depth, decimated to 250 Hz, in_contact column.
    m.push_back(
        mapping_from_yaml("input:\n"
                          "  columns:\n"
                          "    time: {name: t}\n"
                          "    acceleration: {name: a}\n"
                          "    force: {name: F}\n"
                          "    in_contact: {name: c}\n"
                          "  nominal_depth_m: 1.0e-3\n"
                          "  output_rate_hz: 250\n"
                          "  force_offset: none\n"));
    return m;
  }();
  return mappings;
}

// The mapping the first byte selects, and the rest of the input as text.
struct FuzzCsvInput {
  const config::InputMapping& mapping;
  std::string text;
};

inline FuzzCsvInput split_fuzz_input(const std::uint8_t* data, std::size_t size) {
  const auto& mappings = fuzz_mappings();
  const std::size_t pick = size > 0 ? data[0] % mappings.size() : 0;
  const char* begin = reinterpret_cast<const char*>(data);
  return {mappings[pick], size > 0 ? std::string(begin + 1, size - 1) : std::string()};
}

}  // namespace grindid::fuzz
