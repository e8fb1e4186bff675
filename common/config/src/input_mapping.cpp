#include "grindid/config/input_mapping.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace grindid::config {
namespace {

ColumnSpec parse_column(const MappingReader& column, bool scalable) {
  ColumnSpec spec;
  spec.name = column.required<std::string>("name");
  if (spec.name.empty()) column.fail("name", "must not be empty");
  if (scalable) {
    spec.scale = column.optional<double>("scale", 1.0);
    if (spec.scale == 0.0) column.fail("scale", "must not be zero");
    spec.delay_s = column.optional_non_negative<double>("delay_s", 0.0);
    if (spec.delay_s > 1.0) column.fail("delay_s", "must be within [0, 1] s");
  }
  return spec;
}

std::optional<ColumnSpec> parse_optional_column(const MappingReader& columns,
                                                const std::string& role, bool scalable = true) {
  const auto column = columns.optional_child(role);
  if (!column) return std::nullopt;
  return parse_column(*column, scalable);
}

// The components of a vector role (force or acceleration): either the scalar role along the
// normal, or any of role_x/_y/_z with `normal`. Returns whether components are used.
bool check_vector_role(const MappingReader& columns, const std::string& role,
                       const std::optional<ColumnSpec>& scalar,
                       const std::optional<ColumnSpec>* components, bool has_normal) {
  const char* suffix[3] = {"_x", "_y", "_z"};
  const std::optional<ColumnSpec>* first = nullptr;
  std::string first_key;
  for (int axis = 0; axis < 3; ++axis) {
    if (!components[axis]) continue;
    const std::string key = role + suffix[axis];
    if (scalar) {
      columns.fail(key,
                   "'" + role + "' (along the normal) and '" + key + "' are alternatives: map one");
    }
    if (!has_normal) columns.fail(key, "needs input.normal (the contact normal, 3 numbers)");
    if (first == nullptr) {
      first = &components[axis];
      first_key = key;
    } else if ((*first)->delay_s != components[axis]->delay_s) {
      columns.child(key).fail(
          "delay_s", "must equal " + first_key + ".delay_s (the components are projected first)");
    }
  }
  return first != nullptr;
}

std::array<double, 3> parse_normal(const MappingReader& input) {
  const YAML::Node node = input.node()["normal"];
  const auto bad = [&](const std::string& why) {
    input.fail("normal", "expected 3 numbers [nx, ny, nz] with a non-zero length" + why);
  };
  if (!node.IsSequence() || node.size() != 3) bad("");
  std::array<double, 3> n{};
  double length = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      n[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      bad(", got '" + (node[i].IsScalar() ? node[i].Scalar() : std::string("?")) + "'");
    }
    if (!std::isfinite(n[i])) bad("");
    length += n[i] * n[i];
  }
  if (!(length > 0.0)) bad("");
  for (double& c : n) c /= std::sqrt(length);
  return n;
}

preprocess::ForceOffset parse_force_offset(const MappingReader& input) {
  preprocess::ForceOffset offset;
  const std::string text = input.optional<std::string>("force_offset", "none");
  if (text == "none") return offset;
  if (text == "auto") {
    offset.mode = preprocess::ForceOffset::Mode::kAuto;
    return offset;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    input.fail("force_offset", "expected auto, none or a force in N, got '" + text + "'");
  }
  offset.mode = preprocess::ForceOffset::Mode::kFixed;
  offset.fixed_n = value;
  return offset;
}

}  // namespace

preprocess::PreprocessConfig preprocess_config(const InputMapping& m) {
  preprocess::PreprocessConfig c = m.preprocess;
  const auto any = [](std::initializer_list<const std::optional<ColumnSpec>*> specs) {
    for (const auto* s : specs) {
      if (s->has_value()) return true;
    }
    return false;
  };
  const auto delay = [](std::initializer_list<const std::optional<ColumnSpec>*> specs) {
    for (const auto* s : specs) {
      if (s->has_value()) return (*s)->delay_s;
    }
    return 0.0;
  };
  c.channels.penetration = m.penetration.has_value();
  c.channels.velocity = m.velocity.has_value();
  c.channels.displacement = m.displacement.has_value();
  c.channels.acceleration =
      any({&m.acceleration, &m.acceleration_x, &m.acceleration_y, &m.acceleration_z});
  c.channels.force = any({&m.force, &m.force_x, &m.force_y, &m.force_z});
  c.channels.in_contact = m.in_contact.has_value();
  c.delays.penetration_s = delay({&m.penetration});
  c.delays.velocity_s = delay({&m.velocity});
  c.delays.displacement_s = delay({&m.displacement});
  c.delays.acceleration_s =
      delay({&m.acceleration, &m.acceleration_x, &m.acceleration_y, &m.acceleration_z});
  c.delays.force_s = delay({&m.force, &m.force_x, &m.force_y, &m.force_z});
  c.velocity_filter_cutoff_hz = m.velocity_filter_cutoff_hz;
  c.contact.min_penetration_m = m.contact_min_penetration_m;
  c.contact.min_force_n = m.contact_min_force_n;
  return c;
}

InputMapping simulator_input_mapping() {
  InputMapping m;
  m.time = {"t", 1.0};
  m.penetration = ColumnSpec{"x_m", 1.0};
  m.velocity = ColumnSpec{"xdot", 1.0};
  m.force = ColumnSpec{"F_N", 1.0};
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
  m.penetration = parse_optional_column(columns, "penetration");
  m.velocity = parse_optional_column(columns, "velocity");
  m.displacement = parse_optional_column(columns, "displacement");
  m.acceleration = parse_optional_column(columns, "acceleration");
  m.acceleration_x = parse_optional_column(columns, "acceleration_x");
  m.acceleration_y = parse_optional_column(columns, "acceleration_y");
  m.acceleration_z = parse_optional_column(columns, "acceleration_z");
  m.force = parse_optional_column(columns, "force");
  m.force_x = parse_optional_column(columns, "force_x");
  m.force_y = parse_optional_column(columns, "force_y");
  m.force_z = parse_optional_column(columns, "force_z");
  m.power = parse_optional_column(columns, "power");
  m.in_contact = parse_optional_column(columns, "in_contact", /*scalable=*/false);
  m.true_stiffness = parse_optional_column(columns, "true_stiffness");
  m.true_damping = parse_optional_column(columns, "true_damping");
  m.true_exponent = parse_optional_column(columns, "true_exponent");

  const bool has_normal = input.has("normal");
  const std::optional<ColumnSpec> forces[3] = {m.force_x, m.force_y, m.force_z};
  const std::optional<ColumnSpec> accelerations[3] = {m.acceleration_x, m.acceleration_y,
                                                      m.acceleration_z};
  const bool vector_force = check_vector_role(columns, "force", m.force, forces, has_normal);
  const bool vector_acceleration =
      check_vector_role(columns, "acceleration", m.acceleration, accelerations, has_normal);
  if (has_normal) {
    if (!vector_force && !vector_acceleration) {
      input.fail("normal", "is only used with the force_x/_y/_z or acceleration_x/_y/_z roles");
    }
    m.normal = parse_normal(input);
  }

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

  preprocess::PreprocessConfig& p = m.preprocess;
  if (input.has("contact_release_force_n")) {
    p.contact.release_force_n = input.required<double>("contact_release_force_n");
  }
  p.contact.min_duration_s =
      input.optional_non_negative<double>("contact_min_duration_s", p.contact.min_duration_s);
  if (input.has("nominal_depth_m")) {
    p.nominal_depth_m = input.required<double>("nominal_depth_m");
  }
  p.crossover_hz = input.optional_positive<double>("crossover_hz", p.crossover_hz);
  p.output_rate_hz = input.optional_non_negative<double>("output_rate_hz", p.output_rate_hz);
  p.force_offset = parse_force_offset(input);
  p.tare_memory_s = input.optional_positive<double>("tare_memory_s", p.tare_memory_s);
  p.tare_guard_s = input.optional_non_negative<double>("tare_guard_s", p.tare_guard_s);
  input.reject_unknown_keys();

  // The consistency of the roles and the remaining ranges, named at their key.
  try {
    preprocess::validate(preprocess_config(m));
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    const auto colon = message.find(": ");
    const std::string key = message.substr(0, colon);
    const std::string reason = colon == std::string::npos ? message : message.substr(colon + 2);
    const std::string prefix = "columns.";
    if (key.rfind(prefix, 0) == 0) columns.fail(key.substr(prefix.size()), reason);
    input.fail(key, reason);
  }
  if (p.force_offset.mode != preprocess::ForceOffset::Mode::kNone &&
      !preprocess_config(m).channels.force) {
    input.fail("force_offset", "there is no force role to tare");
  }
  return m;
}

}  // namespace grindid::config
