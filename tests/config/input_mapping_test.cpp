#include "grindid/config/input_mapping.hpp"

#include <gtest/gtest.h>

#include "config_test_support.hpp"

namespace grindid::config {
namespace {

using test::error_of;

InputMapping parse(const std::string& yaml) {
  const YamlDocument doc = YamlDocument::parse(yaml, "test.yaml");
  MappingReader root(doc, doc.root(), "");
  auto mapping = parse_input_mapping(root.child("input"));
  root.reject_unknown_keys();
  return mapping;
}

std::string error(const std::string& yaml) {
  return error_of(yaml, [](const MappingReader& root) {
    parse_input_mapping(root.child("input"));
    root.reject_unknown_keys();
  });
}

const char* kMinimal =
    "input:\n"
    "  columns:\n"
    "    time:        {name: t}\n"
    "    penetration: {name: x_mm, scale: 1.0e-3}\n"
    "    force:       {name: F}\n";

TEST(InputMapping, MinimalMappingUsesDefaults) {
  const InputMapping m = parse(kMinimal);
  EXPECT_EQ(m.time.name, "t");
  EXPECT_DOUBLE_EQ(m.time.scale, 1.0);
  EXPECT_EQ(m.penetration->name, "x_mm");
  EXPECT_DOUBLE_EQ(m.penetration->scale, 1e-3);
  EXPECT_FALSE(m.velocity.has_value());
  EXPECT_FALSE(m.power.has_value());
  EXPECT_FALSE(m.in_contact.has_value());
  EXPECT_EQ(m.on_malformed, InputMapping::OnMalformed::kSkip);
  EXPECT_GT(m.velocity_filter_cutoff_hz, 0.0);
}

TEST(InputMapping, FullMapping) {
  const InputMapping m = parse(
      "input:\n"
      "  columns:\n"
      "    time:        {name: t, scale: 1.0e-3}\n"
      "    penetration: {name: x_m}\n"
      "    velocity:    {name: xdot, scale: 2.0}\n"
      "    force:       {name: F_N}\n"
      "    power:       {name: P_W}\n"
      "    in_contact:  {name: contact}\n"
      "    true_damping: {name: b_true}\n"
      "  on_malformed: fail\n"
      "  velocity_filter_cutoff_hz: 80\n"
      "  contact_min_force_n: 1.5\n");
  ASSERT_TRUE(m.velocity.has_value());
  EXPECT_DOUBLE_EQ(m.velocity->scale, 2.0);
  EXPECT_EQ(m.power->name, "P_W");
  EXPECT_EQ(m.in_contact->name, "contact");
  EXPECT_EQ(m.true_damping->name, "b_true");
  EXPECT_FALSE(m.true_stiffness.has_value());
  EXPECT_EQ(m.on_malformed, InputMapping::OnMalformed::kFail);
  EXPECT_DOUBLE_EQ(m.velocity_filter_cutoff_hz, 80.0);
  EXPECT_DOUBLE_EQ(m.contact_min_force_n, 1.5);
  EXPECT_DOUBLE_EQ(m.time.scale, 1e-3);
}

TEST(InputMapping, Errors) {
  EXPECT_EQ(error("input:\n  columns:\n    force: {name: F}\n"),
            "test.yaml:3: input.columns.time: missing required key");
  EXPECT_EQ(error(std::string(kMinimal) + "    pressure: {name: p}\n")
                .rfind("test.yaml:6: input.columns.pressure: unknown key", 0),
            0u);
  EXPECT_EQ(error(std::string(kMinimal) + "  on_malformed: ignore\n"),
            "test.yaml:6: input.on_malformed: expected skip or fail, got 'ignore'");
  EXPECT_EQ(error("input:\n  columns:\n    time: {name: t, scale: 0}\n"
                  "    penetration: {name: x}\n    force: {name: F}\n"),
            "test.yaml:3: input.columns.time.scale: must not be zero");
  EXPECT_EQ(error("input:\n  columns:\n    time: {name: t, unit: s}\n"
                  "    penetration: {name: x}\n    force: {name: F}\n")
                .rfind("test.yaml:3: input.columns.time.unit: unknown key", 0),
            0u);
  EXPECT_EQ(error(std::string(kMinimal) + "    in_contact: {name: c, scale: 2}\n")
                .rfind("test.yaml:6: input.columns.in_contact.scale: unknown key", 0),
            0u);
  EXPECT_EQ(error(std::string(kMinimal) + "  velocity_filter_cutoff_hz: -5\n"),
            "test.yaml:6: input.velocity_filter_cutoff_hz: must be > 0");
}

const char* kRig =
    "input:\n"
    "  columns:\n"
    "    time:         {name: t}\n"
    "    force:        {name: Fz, delay_s: 1.0e-3}\n"
    "    acceleration: {name: az_g, scale: 9.80665}\n"
    "    displacement: {name: depth_um, scale: 1.0e-6, delay_s: 0.03}\n";

TEST(InputMapping, RawRolesAndPreprocessingKeys) {
  const InputMapping m = parse(std::string(kRig) +
                               "  force_offset: auto\n"
                               "  crossover_hz: 3\n"
                               "  output_rate_hz: 512\n"
                               "  contact_release_force_n: 0.25\n"
                               "  contact_min_duration_s: 0.01\n");
  EXPECT_FALSE(m.penetration.has_value());
  EXPECT_DOUBLE_EQ(m.acceleration->scale, 9.80665);
  const preprocess::PreprocessConfig p = preprocess_config(m);
  EXPECT_TRUE(p.channels.force && p.channels.acceleration && p.channels.displacement);
  EXPECT_FALSE(p.channels.penetration || p.channels.velocity || p.channels.in_contact);
  EXPECT_EQ(preprocess::select_motion_path(p), preprocess::MotionPath::kFusion);
  EXPECT_DOUBLE_EQ(p.delays.force_s, 1e-3);
  EXPECT_DOUBLE_EQ(p.delays.displacement_s, 0.03);
  EXPECT_EQ(p.force_offset.mode, preprocess::ForceOffset::Mode::kAuto);
  EXPECT_DOUBLE_EQ(p.crossover_hz, 3.0);
  EXPECT_DOUBLE_EQ(p.output_rate_hz, 512.0);
  EXPECT_DOUBLE_EQ(p.contact.release_force_n, 0.25);
  EXPECT_DOUBLE_EQ(p.contact.min_duration_s, 0.01);

  const InputMapping fixed = parse(std::string(kRig) + "  force_offset: -2.5\n");
  EXPECT_EQ(fixed.preprocess.force_offset.mode, preprocess::ForceOffset::Mode::kFixed);
  EXPECT_DOUBLE_EQ(fixed.preprocess.force_offset.fixed_n, -2.5);
}

TEST(InputMapping, VectorRolesAreProjectedOntoTheNormal) {
  const InputMapping m = parse(
      "input:\n  columns:\n    time: {name: t}\n"
      "    force_x: {name: Fx}\n    force_y: {name: Fy}\n    force_z: {name: Fz}\n"
      "    displacement: {name: d}\n"
      "  normal: [0, 3, 4]\n");
  EXPECT_DOUBLE_EQ(m.normal[0], 0.0);
  EXPECT_DOUBLE_EQ(m.normal[1], 0.6);
  EXPECT_DOUBLE_EQ(m.normal[2], 0.8);
  EXPECT_EQ(preprocess::select_motion_path(preprocess_config(m)),
            preprocess::MotionPath::kDisplacement);
}

TEST(InputMapping, InconsistentRolesNameFileLineAndKey) {
  const std::string time = "input:\n  columns:\n    time: {name: t}\n    force: {name: F}\n";
  EXPECT_EQ(error(time + "    velocity: {name: v}\n"),
            "test.yaml:5: input.columns.velocity: a velocity column is only used with a "
            "penetration column");
  EXPECT_EQ(error(time + "    acceleration: {name: a}\n"),
            "test.yaml:5: input.columns.acceleration: needs a displacement column or "
            "input.nominal_depth_m for the low band");
  EXPECT_EQ(error(time + "    penetration: {name: x}\n    displacement: {name: d}\n"),
            "test.yaml:6: input.columns.displacement: penetration and displacement are "
            "alternative motion inputs: map one");
  EXPECT_EQ(error(time + "    displacement: {name: d}\n  nominal_depth_m: 0.001\n"),
            "test.yaml:6: input.nominal_depth_m: is only used with an acceleration column");
  EXPECT_EQ(error(time + "    force_z: {name: Fz}\n  normal: [0, 0, 1]\n"),
            "test.yaml:5: input.columns.force_z: 'force' (along the normal) and 'force_z' are "
            "alternatives: map one");
  EXPECT_EQ(error("input:\n  columns:\n    time: {name: t}\n    force_z: {name: Fz}\n"),
            "test.yaml:4: input.columns.force_z: needs input.normal (the contact normal, 3 "
            "numbers)");
  EXPECT_EQ(error(time + "  normal: [0, 0, 1]\n"),
            "test.yaml:5: input.normal: is only used with the force_x/_y/_z or "
            "acceleration_x/_y/_z roles");
  EXPECT_EQ(error(time + "  force_offset: lots\n"),
            "test.yaml:5: input.force_offset: expected auto, none or a force in N, got 'lots'");
  EXPECT_EQ(error(time + "    displacement: {name: d, delay_s: -1}\n"),
            "test.yaml:5: input.columns.displacement.delay_s: must be >= 0");
  EXPECT_EQ(error(kRig + std::string("  contact_release_force_n: 2\n")),
            "test.yaml:7: input.contact_release_force_n: must be <= contact_min_force_n");
  EXPECT_EQ(error("input:\n  columns:\n    time: {name: t}\n"),
            "test.yaml:2: input.columns: no motion (penetration, displacement, acceleration) "
            "and no force role");
}

TEST(InputMapping, SimulatorMappingMatchesItsColumns) {
  const InputMapping m = simulator_input_mapping();
  EXPECT_EQ(m.time.name, "t");
  EXPECT_EQ(m.penetration->name, "x_m");
  EXPECT_EQ(m.velocity->name, "xdot");
  EXPECT_EQ(m.force->name, "F_N");
  EXPECT_EQ(m.power->name, "P_W");
  EXPECT_EQ(m.in_contact->name, "contact");
  EXPECT_EQ(m.true_stiffness->name, "h_true");
}

}  // namespace
}  // namespace grindid::config
