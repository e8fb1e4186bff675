// libFuzzer target: the live stream's line parser (io::ContactLineDecoder) fed the way the
// acquisition's stream input feeds it: the bytes cut at '\n', each line pushed as it completes,
// records popped after every line, a trailing partial line dropped (a vanished peer), finish()
// once a header was seen. The first byte picks the column mapping (fuzz_mappings.hpp). CsvError
// is the designed answer to a bad header or, under on_malformed: fail, a bad row.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz_failure.hpp"
#include "fuzz_mappings.hpp"
#include "grindid/io/contact_line_decoder.hpp"

namespace {

// Pops what is ready; seq must count 0, 1, 2, ... over all records.
void drain(grindid::io::ContactLineDecoder& decoder, std::uint64_t& expected_seq) {
  while (const auto record = decoder.pop()) {
    if (record->seq != expected_seq++) {
      std::fprintf(stderr, "record seq %llu out of order\n",
                   static_cast<unsigned long long>(record->seq));
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = grindid::fuzz::split_fuzz_input(data, size);
  const std::string_view text = input.text;
  std::uint64_t expected_seq = 0;
  try {
    grindid::io::ContactLineDecoder decoder(input.mapping, "tcp://fuzz:0");
    std::size_t begin = 0;
    for (std::size_t newline = text.find('\n'); newline != std::string_view::npos;
         newline = text.find('\n', begin)) {
      decoder.push_line(text.substr(begin, newline - begin));
      drain(decoder, expected_seq);
      begin = newline + 1;
    }
    if (decoder.header_seen()) {
      decoder.finish();
      drain(decoder, expected_seq);
    }
  } catch (const grindid::io::CsvError&) {
    // A clear stop naming the source and line.
  } catch (...) {
    grindid::fuzz::unexpected_exception("ContactLineDecoder");
  }
  return 0;
}
