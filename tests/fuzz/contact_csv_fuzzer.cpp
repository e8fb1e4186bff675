// libFuzzer target: the contact CSV file reader (io::ContactCsvReader) on arbitrary file contents.
// The input's first byte picks the column mapping (fuzz_mappings.hpp), the rest is the file.
// CsvError is the reader's designed answer to bad input; any other exception, a crash, a
// sanitizer report or records out of order is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fuzz_failure.hpp"
#include "fuzz_mappings.hpp"
#include "grindid/io/contact_csv_reader.hpp"
#include "support/scratch_dir.hpp"

namespace {

// One private folder for the whole run; the input goes to one file in it.
const std::string& input_path() {
  static const grindid::test::ScratchDir dir("fuzz-csv");
  static const std::string path = dir.file("input.csv");
  return path;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = grindid::fuzz::split_fuzz_input(data, size);
  write_file(input_path(), input.text);
  try {
    grindid::io::ContactCsvReader reader(input_path(), input.mapping);
    std::uint64_t expected_seq = 0;
    while (const auto record = reader.next()) {
      if (record->seq != expected_seq++) {
        std::fprintf(stderr, "record seq %llu out of order\n",
                     static_cast<unsigned long long>(record->seq));
        std::abort();
      }
    }
  } catch (const grindid::io::CsvError&) {
    // A clear error naming file and line: what bad input should get.
  } catch (...) {
    grindid::fuzz::unexpected_exception("ContactCsvReader");
  }
  return 0;
}
