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
  EXPECT_EQ(m.penetration.name, "x_mm");
  EXPECT_DOUBLE_EQ(m.penetration.scale, 1e-3);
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
  EXPECT_EQ(error("input:\n  columns:\n    time: {name: t}\n    force: {name: F}\n"),
            "test.yaml:3: input.columns.penetration: missing required key");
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

TEST(InputMapping, SimulatorMappingMatchesItsColumns) {
  const InputMapping m = simulator_input_mapping();
  EXPECT_EQ(m.time.name, "t");
  EXPECT_EQ(m.penetration.name, "x_m");
  EXPECT_EQ(m.velocity->name, "xdot");
  EXPECT_EQ(m.force.name, "F_N");
  EXPECT_EQ(m.power->name, "P_W");
  EXPECT_EQ(m.in_contact->name, "contact");
  EXPECT_EQ(m.true_stiffness->name, "h_true");
}

}  // namespace
}  // namespace grindid::config
