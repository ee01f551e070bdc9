// Shared by the libFuzzer targets: the input is written to a scratch file (the parsers under test
// read files, as the CLI does) and every parser is called as the CLI calls it. An InputError is
// the expected outcome of bad input; any other exception, a crash or a sanitizer report is a
// defect (the CLI would print "internal error" and exit 3), so it aborts and libFuzzer keeps it.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "input/input_error.hpp"

namespace demkit::fuzz {

// <scratch>/<rel>, its directories created; scratch is $DEMKIT_FUZZ_SCRATCH or /tmp, one folder
// per process.
inline std::string write_scratch(const std::uint8_t* data, std::size_t size,
                                 const std::string& rel) {
  namespace fs = std::filesystem;
  static const fs::path root = [] {
    const char* env = std::getenv("DEMKIT_FUZZ_SCRATCH");
    fs::path p = fs::path(env ? env : "/tmp") / ("demkit-fuzz-" + std::to_string(::getpid()));
    return p;
  }();
  const fs::path file = root / rel;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file.string();
}

template <class F> int guarded(F&& f) {
  try {
    f();
  } catch (const input::InputError&) {
    // the contract: one line, exit 2
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not an InputError (the CLI would exit 3): %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace demkit::fuzz
