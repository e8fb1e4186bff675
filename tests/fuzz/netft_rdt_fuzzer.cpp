// libFuzzer target: the ATI Net F/T RDT codec and sequence tracker on arbitrary datagrams. The
// input is a series of datagrams, each a length byte (0..255) and that many bytes. Every datagram
// goes through decode_record and decode_request, as the acquisition's netft input and the
// stand-in sensor decode them; the decoded records' sequence numbers go through the tracker.
// The decoders report bad datagrams by value (nullopt and a reason), so every exception is a
// finding, and so is a decoded record that does not re-encode to its bytes or books that do
// not balance.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_failure.hpp"
#include "grindid/netft/rdt_codec.hpp"
#include "grindid/netft/rdt_sequence_tracker.hpp"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grindid::netft;
  try {
    RdtSequenceTracker tracker;
    std::uint64_t arrivals = 0;
    std::size_t at = 0;
    while (at < size) {
      const std::size_t length = std::min<std::size_t>(data[at], size - at - 1);
      const std::uint8_t* datagram = data + at + 1;
      at += 1 + length;

      std::string why;
      if (const auto record = decode_record(datagram, length, &why)) {
        if (length != kRecordSize) finding("decoded a record from a datagram of the wrong size");
        const auto again = encode_record(*record);
        if (!std::equal(again.begin(), again.end(), datagram)) {
          finding("a decoded record does not re-encode to its bytes");
        }
        const Wrench wrench = to_wrench(*record, kDefaultCountsPerUnit, kDefaultCountsPerUnit);
        for (std::size_t i = 0; i < 3; ++i) {
          if (!std::isfinite(wrench.force[i]) || !std::isfinite(wrench.torque[i])) {
            finding("non-finite wrench from finite counts");
          }
        }
        tracker.classify(record->rdt_sequence);
        ++arrivals;
      } else if (why.empty()) {
        finding("decode_record rejected a datagram without a reason");
      }
      why.clear();
      if (decode_request(datagram, length, &why)) {
        if (length != kRequestSize) finding("decoded a request from a datagram of the wrong size");
      } else if (why.empty()) {
        finding("decode_request rejected a datagram without a reason");
      }
    }
    const SequenceCounts& c = tracker.counts();
    if (c.next + c.duplicates + c.late + c.too_old != arrivals) {
      finding("sequence tracker: arrivals != next + duplicates + late + too_old");
    }
  } catch (...) {
    grindid::fuzz::unexpected_exception("RDT codec");
  }
  return 0;
}
