// What a fuzzer does with an exception the parser does not throw by design: it is a finding, so
// it is printed and the process aborts (libFuzzer then saves the input as a crash).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

namespace grindid::fuzz {

[[noreturn]] inline void unexpected_exception(const char* parser) {
  try {
    throw;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s threw an unexpected exception: %s\n", parser, error.what());
  } catch (...) {
    std::fprintf(stderr, "%s threw an unexpected non-std exception\n", parser);
  }
  std::abort();
}

}  // namespace grindid::fuzz
