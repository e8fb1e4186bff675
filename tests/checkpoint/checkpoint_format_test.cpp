// The checkpoint text format: a bit-exact round trip, and a clear CheckpointError (never a
// crash, never a silently different checkpoint) for every damaged variant of a valid file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "grindid/checkpoint/checkpoint.hpp"
#include "grindid/checkpoint/percent_encoding.hpp"
#include "sample_checkpoint.hpp"

namespace grindid::checkpoint::testing {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_equal(const Checkpoint& a, const Checkpoint& b) {
  EXPECT_EQ(a.estimator_id, b.estimator_id);
  EXPECT_EQ(a.stream.source_id, b.stream.source_id);
  EXPECT_EQ(a.stream.epoch, b.stream.epoch);
  EXPECT_EQ(a.stream.first_seq, b.stream.first_seq);
  EXPECT_EQ(a.stream.last_seq, b.stream.last_seq);
  EXPECT_TRUE(same_bits(a.stream.last_utc_s, b.stream.last_utc_s));
  EXPECT_EQ(a.stream.received, b.stream.received);
  EXPECT_EQ(a.stream.missed, b.stream.missed);
  EXPECT_EQ(a.state.algorithm, b.state.algorithm);
  EXPECT_EQ(a.state.config_fingerprint, b.state.config_fingerprint);
  EXPECT_EQ(a.state.layout_version, b.state.layout_version);
  ASSERT_EQ(a.state.entries.size(), b.state.entries.size());
  for (std::size_t i = 0; i < a.state.entries.size(); ++i) {
    EXPECT_EQ(a.state.entries[i].name, b.state.entries[i].name);
    EXPECT_TRUE(same_bits(a.state.entries[i].value, b.state.entries[i].value))
        << a.state.entries[i].name;
  }
}

// The message of the CheckpointError parse_checkpoint throws, or "" when it accepts the text.
std::string refusal(std::string_view text) {
  try {
    parse_checkpoint(text);
  } catch (const CheckpointError& error) {
    return error.what();
  }
  return "";
}

TEST(CheckpointFormat, RoundTripsEveryValueBitForBit) {
  Checkpoint c = sample_checkpoint();
  c.stream.last_seq = std::numeric_limits<std::uint64_t>::max();
  c.stream.last_utc_s = std::numeric_limits<double>::quiet_NaN();
  c.state.entries.push_back({"edge.zero", -0.0});
  c.state.entries.push_back({"edge.denormal", std::numeric_limits<double>::denorm_min()});
  c.state.entries.push_back({"edge.max", -std::numeric_limits<double>::max()});
  c.state.entries.push_back({"edge.inf", std::numeric_limits<double>::infinity()});
  c.state.entries.push_back({"edge.nan", std::numeric_limits<double>::quiet_NaN()});
  const std::string text = format_checkpoint(c);
  expect_equal(parse_checkpoint(text), c);
  EXPECT_EQ(format_checkpoint(parse_checkpoint(text)), text);
}

TEST(CheckpointFormat, IsOneItemPerLineWithTheIdsEncoded) {
  const std::string text = format_checkpoint(sample_checkpoint());
  EXPECT_EQ(text.rfind("grindid-estimator-checkpoint 2\nestimator_id ukf%201/%25odd%0Aid\n", 0), 0u)
      << text.substr(0, 120);
  EXPECT_NE(
      text.find(
          "\nsource_id sim-7\nepoch 1766250000123456\nfirst_seq 0\nlast_seq 299\nlast_utc_s "),
      std::string::npos);
  EXPECT_NE(text.find("\nlayout_version 1\nentries "), std::string::npos);
  EXPECT_NE(text.find("\ncounters.updates "), std::string::npos);
}

TEST(CheckpointFormat, EveryTruncationIsRefused) {
  const std::string text = format_checkpoint(sample_checkpoint());
  for (std::size_t size = 0; size < text.size(); ++size) {
    EXPECT_NE(refusal(std::string_view(text).substr(0, size)), "") << "cut at " << size;
  }
}

TEST(CheckpointFormat, EveryChangedByteIsRefused) {
  const std::string text = format_checkpoint(sample_checkpoint());
  std::mt19937 rng(9);
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::string damaged = text;
    damaged[i] = static_cast<char>(damaged[i] ^ (1 + rng() % 255));
    EXPECT_NE(refusal(damaged), "") << "byte " << i << " changed";
  }
}

TEST(CheckpointFormat, RandomGarbageIsRefusedWithoutACrash) {
  std::mt19937 rng(2026);
  const std::string valid = format_checkpoint(sample_checkpoint());
  for (int round = 0; round < 2000; ++round) {
    std::string text = round % 2 ? valid.substr(0, rng() % valid.size()) : std::string();
    const std::size_t extra = rng() % 200;
    for (std::size_t i = 0; i < extra; ++i) text += static_cast<char>(rng() % 256);
    EXPECT_NE(refusal(text), "");
  }
}

// The body with the checksum line the format documents (FNV-1a 64 of every byte before it),
// computed here independently of the writer, so that a body breaking a rule can be sealed.
std::string resealed(std::string body) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : body) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
  return body + "checksum " + digits + "\n";
}

std::string body_of(const Checkpoint& c) {
  const std::string text = format_checkpoint(c);
  return text.substr(0, text.rfind("checksum "));
}

TEST(CheckpointFormat, TheDocumentedChecksumIsTheOneWritten) {
  const Checkpoint c = sample_checkpoint();
  EXPECT_EQ(resealed(body_of(c)), format_checkpoint(c));
}

TEST(CheckpointFormat, RefusesWellSealedFilesThatBreakARule) {
  const std::string body = body_of(sample_checkpoint());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string b = body;
    const auto at = b.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return resealed(b.replace(at, from.size(), to));
  };
  // Version 1, before epochs, is refused like any other: which start of the source it followed
  // is unknown.
  EXPECT_NE(refusal(replaced("checkpoint 2\n", "checkpoint 1\n")).find("format version"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("checkpoint 2\n", "checkpoint 3\n")).find("format version"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("last_seq 299", "last_seq -1")).find("line 6"), std::string::npos);
  EXPECT_NE(refusal(replaced("last_seq 299", "last_seq 99999999999999999999")), "");
  EXPECT_NE(refusal(replaced("source_id sim-7", "source_id sim%7")).find("percent-encoded"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("source_id sim-7", "source_id sim 7")).find("percent-encoded"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("\nentries ", "\nentries 9")), "");
  EXPECT_NE(refusal(replaced("\nentries ", "\nentries 100000\nx")).find("more than"),
            std::string::npos);
  EXPECT_NE(refusal(replaced("counters.updates ", "counters.updates 0x")), "");
  EXPECT_NE(refusal(replaced("counters.updates ", "counters/updates ")).find("name"),
            std::string::npos);
  EXPECT_NE(refusal(resealed(body) + "more\n").find("after the checksum"), std::string::npos);
  EXPECT_EQ(refusal(resealed(body)), "");
}

TEST(PercentEncoding, RoundTripsEveryByteAndRefusesBadEscapes) {
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  std::string decoded;
  ASSERT_TRUE(percent_decode(percent_encode(all), decoded));
  EXPECT_EQ(decoded, all);
  for (const char c : percent_encode(all)) EXPECT_TRUE(c >= '!' && c <= '~');
  EXPECT_FALSE(percent_decode("%", decoded));
  EXPECT_FALSE(percent_decode("%4", decoded));
  EXPECT_FALSE(percent_decode("%zz", decoded));
  EXPECT_FALSE(percent_decode("a b", decoded));
}

}  // namespace
}  // namespace grindid::checkpoint::testing
