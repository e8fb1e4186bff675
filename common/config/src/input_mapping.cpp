#include "grindid/config/input_mapping.hpp"

namespace grindid::config {
namespace {

ColumnSpec parse_column(const MappingReader& column, bool scalable) {
  ColumnSpec spec;
  spec.name = column.required<std::string>("name");
  if (spec.name.empty()) column.fail("name", "must not be empty");
  if (scalable) {
    spec.scale = column.optional<double>("scale", 1.0);
    if (spec.scale == 0.0) column.fail("scale", "must not be zero");
  }
  return spec;
}

std::optional<ColumnSpec> parse_optional_column(const MappingReader& columns,
                                                const std::string& role, bool scalable = true) {
  const auto column = columns.optional_child(role);
  if (!column) return std::nullopt;
  return parse_column(*column, scalable);
}

}  // namespace

InputMapping simulator_input_mapping() {
  InputMapping m;
  m.time = {"t", 1.0};
  m.penetration = {"x_m", 1.0};
  m.velocity = ColumnSpec{"xdot", 1.0};
  m.force = {"F_N", 1.0};
  m.power = ColumnSpec{"P_W", 1.0};
  m.in_contact = ColumnSpec{"contact", 1.0};
  m.true_stiffness = ColumnSpec{"h_true", 1.0};
  m.true_damping = ColumnSpec{"b_true", 1.0};
  m.true_exponent = ColumnSpec{"n_true", 1.0};
  return m;
}

InputMapping parse_input_mapping(const MappingReader& input) {
  InputMapping m;
  const MappingReader columns = input.child("columns");
  m.time = parse_column(columns.child("time"), true);
  m.penetration = parse_column(columns.child("penetration"), true);
  m.force = parse_column(columns.child("force"), true);
  m.velocity = parse_optional_column(columns, "velocity");
  m.power = parse_optional_column(columns, "power");
  m.in_contact = parse_optional_column(columns, "in_contact", /*scalable=*/false);
  m.true_stiffness = parse_optional_column(columns, "true_stiffness");
  m.true_damping = parse_optional_column(columns, "true_damping");
  m.true_exponent = parse_optional_column(columns, "true_exponent");

  const std::string policy = input.optional<std::string>("on_malformed", "skip");
  if (policy == "skip") {
    m.on_malformed = InputMapping::OnMalformed::kSkip;
  } else if (policy == "fail") {
    m.on_malformed = InputMapping::OnMalformed::kFail;
  } else {
    input.fail("on_malformed", "expected skip or fail, got '" + policy + "'");
  }
  m.velocity_filter_cutoff_hz =
      input.optional_positive<double>("velocity_filter_cutoff_hz", m.velocity_filter_cutoff_hz);
  m.contact_min_penetration_m =
      input.optional<double>("contact_min_penetration_m", m.contact_min_penetration_m);
  m.contact_min_force_n = input.optional<double>("contact_min_force_n", m.contact_min_force_n);
  input.reject_unknown_keys();
  return m;
}

}  // namespace grindid::config
