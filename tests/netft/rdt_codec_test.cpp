#include "grindid/netft/rdt_codec.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace grindid::netft {
namespace {

TEST(RdtCodec, StartRequestIsTheDocumentedEightBigEndianBytes) {
  const auto bytes = encode_request(RdtCommand::kStartHighSpeedStreaming, 0);
  const std::array<std::uint8_t, 8> expected{0x12, 0x34, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(bytes, expected);
  const auto stop = encode_request(RdtCommand::kStopStreaming, 0x01020304);
  const std::array<std::uint8_t, 8> expected_stop{0x12, 0x34, 0x00, 0x00, 0x01, 0x02, 0x03, 0x04};
  EXPECT_EQ(stop, expected_stop);
}

TEST(RdtCodec, RequestRoundTripsAndRejectsWrongHeaderOrSize) {
  const auto bytes = encode_request(RdtCommand::kStartHighSpeedStreaming, 1000);
  const auto request = decode_request(bytes.data(), bytes.size());
  ASSERT_TRUE(request);
  EXPECT_EQ(request->command, 2);
  EXPECT_EQ(request->sample_count, 1000u);

  std::string why;
  EXPECT_FALSE(decode_request(bytes.data(), 7, &why));
  EXPECT_NE(why.find("7 bytes"), std::string::npos) << why;
  auto bad = bytes;
  bad[0] = 0x43;
  EXPECT_FALSE(decode_request(bad.data(), bad.size(), &why));
  EXPECT_NE(why.find("header"), std::string::npos) << why;
}

TEST(RdtCodec, RecordDecodesBigEndianFieldsAndNegativeCounts) {
  // rdt 1, ft 0x01000000, status 0x80000000, Fx -1, Fy 2, Fz INT32_MIN, Tx INT32_MAX, Ty 0, Tz -2
  const std::vector<std::uint8_t> bytes{0,    0,    0,    1,    1, 0, 0, 0, 0x80, 0,    0,    0,
                                        0xff, 0xff, 0xff, 0xff, 0, 0, 0, 2, 0x80, 0,    0,    0,
                                        0x7f, 0xff, 0xff, 0xff, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0xfe};
  ASSERT_EQ(bytes.size(), kRecordSize);
  const auto record = decode_record(bytes.data(), bytes.size());
  ASSERT_TRUE(record);
  EXPECT_EQ(record->rdt_sequence, 1u);
  EXPECT_EQ(record->ft_sequence, 0x01000000u);
  EXPECT_EQ(record->status, 0x80000000u);
  const std::array<std::int32_t, 6> counts{-1, 2, INT32_MIN, INT32_MAX, 0, -2};
  EXPECT_EQ(record->counts, counts);
  EXPECT_EQ(
      encode_record(*record),
      (std::array<std::uint8_t, 36>{0,    0,    0,    1,    1, 0, 0, 0, 0x80, 0,    0,    0,
                                    0xff, 0xff, 0xff, 0xff, 0, 0, 0, 2, 0x80, 0,    0,    0,
                                    0x7f, 0xff, 0xff, 0xff, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0xfe}));
}

TEST(RdtCodec, RecordOfAnyOtherSizeIsRejectedWithTheSize) {
  const std::vector<std::uint8_t> bytes(64, 0);
  for (std::size_t size : {0u, 1u, 35u, 37u, 64u}) {
    std::string why;
    EXPECT_FALSE(decode_record(bytes.data(), size, &why)) << size;
    EXPECT_NE(why.find(std::to_string(size) + " bytes"), std::string::npos) << why;
  }
}

TEST(RdtCodec, WrenchIsCountsDividedByCountsPerUnit) {
  RdtRecord record;
  record.counts = {1000000, -2500000, 123456789, 7, -7, 0};
  const Wrench w = to_wrench(record, 1.0e6, 1.0e3);
  EXPECT_EQ(w.force[0], 1.0);
  EXPECT_EQ(w.force[1], -2.5);
  EXPECT_EQ(w.force[2], 123456789.0 / 1.0e6);
  EXPECT_EQ(w.torque[0], 0.007);
  EXPECT_EQ(w.torque[1], -0.007);
  EXPECT_EQ(w.torque[2], 0.0);
}

}  // namespace
}  // namespace grindid::netft
