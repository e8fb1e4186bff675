// The live source's configuration: live: in YAML, --netft-address / --listen / --input -, and
// errors naming file, line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "acquisition_options.hpp"
#include "grindid/config/config_error.hpp"
#include "socket_util.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::acquisition {
namespace {

TEST(LiveOptions, NetftFromTheCommandLineAloneUsesTheDefaults) {
  CommandLine line;
  line.source = "netft";
  line.netft_address = "127.0.0.1:5000";
  const auto options = load_options(line);
  ASSERT_EQ(options.live.inputs.size(), 1u);
  const auto& netft = options.live.inputs[0].netft;
  EXPECT_EQ(netft.address, "127.0.0.1:5000");
  EXPECT_EQ(netft.counts_per_force, 1.0e6);
  EXPECT_EQ(netft.counts_per_torque, 1.0e6);
  EXPECT_EQ(netft.normal_axis, 2);
  EXPECT_EQ(netft.normal_sign, 1.0);
  EXPECT_EQ(netft.force_offset_n, 0.0);
}

TEST(LiveOptions, NetftWithAStreamForMotionMakesTwoInputsNetftFirst) {
  CommandLine line;
  line.source = "netft";
  line.listen = "tcp://127.0.0.1:0";
  line.netft_address = "10.0.0.2";
  const auto options = load_options(line);
  ASSERT_EQ(options.live.inputs.size(), 2u);
  EXPECT_EQ(options.live.inputs[0].kind, LiveInputSpec::Kind::kNetft);
  EXPECT_EQ(options.live.inputs[1].stream.endpoint, "tcp://127.0.0.1:0");
}

TEST(LiveOptions, MissingInputsAreClearErrors) {
  CommandLine line;
  line.source = "netft";
  EXPECT_THROW(load_options(line), std::invalid_argument);
  line.source = "stream";
  EXPECT_THROW(load_options(line), std::invalid_argument);
  line.source = "replay";
  line.input_file = "-";
  EXPECT_THROW(load_options(line), std::invalid_argument);
}

TEST(LiveOptions, YamlInputsAndPolicies) {
  test::ScratchDir dir("live-options");
  const auto file = dir.file("live.yaml");
  std::ofstream(file) << "service:\n  source: live\n"
                         "live:\n"
                         "  inputs:\n"
                         "    - kind: netft\n"
                         "      address: 192.168.1.1\n"
                         "      counts_per_force: 1000\n"
                         "      normal_axis: -y\n"
                         "      clock: arrival\n"
                         "    - kind: stream\n"
                         "      listen: udp://0.0.0.0:6000\n"
                         "  max_staleness_s: 0.02\n"
                         "  on_stale: hold\n"
                         "  on_bad_input: stop\n"
                         "  silence_timeout_s: 0.25\n"
                         "  on_silence: stop\n"
                         "  on_disconnect: wait\n";
  CommandLine line;
  line.common.config_file = file;
  const auto options = load_options(line);
  ASSERT_EQ(options.live.inputs.size(), 2u);
  const auto& netft = options.live.inputs[0].netft;
  EXPECT_EQ(netft.counts_per_force, 1000.0);
  EXPECT_EQ(netft.normal_axis, 1);
  EXPECT_EQ(netft.normal_sign, -1.0);
  EXPECT_EQ(netft.clock, NetftConfig::Clock::kArrival);
  EXPECT_EQ(options.live.aligner.max_staleness_s, 0.02);
  EXPECT_EQ(options.live.aligner.on_stale, AlignerConfig::OnStale::kHoldBack);
  EXPECT_TRUE(options.live.policy.stop_on_bad_input);
  EXPECT_EQ(options.live.policy.silence_timeout_s, 0.25);
  EXPECT_TRUE(options.live.policy.stop_on_silence);
  EXPECT_FALSE(options.live.policy.stop_on_disconnect);
}

TEST(LiveOptions, BadValuesNameFileLineAndKey) {
  test::ScratchDir dir("live-options");
  const auto check = [&](const std::string& body, int line_number, const std::string& key) {
    const auto file = dir.file("bad.yaml");
    std::ofstream(file) << "service:\n  source: live\nlive:\n" << body;
    CommandLine line;
    line.common.config_file = file;
    try {
      load_options(line);
      ADD_FAILURE() << "no ConfigError for " << body;
    } catch (const config::ConfigError& error) {
      const std::string expected = file + ":" + std::to_string(line_number) + ": " + key;
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << error.what() << " lacks " << expected;
    }
  };
  check("  inputs:\n    - kind: netft\n      address: a\n      normal_axis: w\n", 7,
        "live.inputs[0].normal_axis");
  check("  inputs:\n    - kind: serial\n", 5, "live.inputs[0].kind");
  check("  inputs:\n    - kind: netft\n      address: a\n      counts_per_force: 0\n", 7,
        "live.inputs[0].counts_per_force");
  check("  on_stale: maybe\n", 4, "live.on_stale");
  check("  inputs:\n    - kind: stream\n      listen: x\n      port: 5\n", 7,
        "live.inputs[0].port");
}

TEST(LiveOptions, TheShippedConfigLoadsWithTheDocumentedDefaults) {
  CommandLine line;
  line.common.config_file = std::string(GRINDID_CONFIG_DIR) + "/acquisition.yaml";
  line.source = "netft";
  line.netft_address = "127.0.0.1:49152";
  const auto options = load_options(line);
  ASSERT_EQ(options.live.inputs.size(), 1u);  // the config lists no input of its own
  EXPECT_EQ(options.live.aligner.max_staleness_s, 0.05);
  EXPECT_EQ(options.live.aligner.on_stale, AlignerConfig::OnStale::kPublishForceOnly);
  EXPECT_FALSE(options.live.policy.stop_on_bad_input);
  EXPECT_EQ(options.live.policy.silence_timeout_s, 1.0);
  EXPECT_FALSE(options.live.policy.stop_on_silence);
  EXPECT_TRUE(options.live.policy.stop_on_disconnect);
}

TEST(HostPort, ParsesHostsPortsAndRejectsNonsense) {
  EXPECT_EQ(parse_host_port("10.0.0.1", 49152).port, 49152);
  EXPECT_EQ(parse_host_port("10.0.0.1:7", 49152).port, 7);
  EXPECT_EQ(parse_host_port("sensor.local:49153").host, "sensor.local");
  EXPECT_EQ(parse_host_port("[::1]:80").host, "::1");
  EXPECT_THROW(parse_host_port("10.0.0.1"), std::invalid_argument);  // no default port
  EXPECT_THROW(parse_host_port("10.0.0.1:0", 1), std::invalid_argument);
  EXPECT_THROW(parse_host_port("10.0.0.1:70000", 1), std::invalid_argument);
  EXPECT_THROW(parse_host_port(":5", 1), std::invalid_argument);
  EXPECT_THROW(parse_host_port("::1:5", 1), std::invalid_argument);
  // Listening: port 0 lets the system choose; a port is still required.
  EXPECT_EQ(parse_listen_address("127.0.0.1:0").port, 0);
  EXPECT_EQ(parse_listen_address("0.0.0.0:5000").port, 5000);
  EXPECT_THROW(parse_listen_address("127.0.0.1"), std::invalid_argument);
}

}  // namespace
}  // namespace grindid::acquisition
