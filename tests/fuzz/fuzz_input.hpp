// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// What every libFuzzer target of tests/fuzz shares: the readers take a path, so each input is
/// written to a file in a scratch folder of this process under the system temporary folder
/// ($TMPDIR; the ctest runner points it into the run's own work folder), removed at exit.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "seabem/error.hpp"

namespace seabem::fuzz {

/// The scratch folder of this process (created on first use, removed with its files at exit).
inline const std::filesystem::path& scratch_dir() {
  struct Scratch {
    std::filesystem::path dir;
    Scratch() {
      dir = std::filesystem::temp_directory_path() / ("seabem-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(dir);
    }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

/// Writes the fuzzer's bytes to scratch_dir()/name (name carries the extension the reader
/// dispatches on) and returns the file's path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::filesystem::path path = scratch_dir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// A broken promise of a reader (an invariant of what it returned): report and abort, so that
/// libFuzzer keeps the input as a crash.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz: broken invariant: %s\n", what);
  std::abort();
}

/// Runs read(path) on the input; bad input must end in seabem::InputError and nothing else (any
/// other exception escapes and libFuzzer reports it as a crash, with the input kept).
template <class Read>
void expect_result_or_input_error(const std::filesystem::path& path, Read&& read) {
  try {
    read(path);
  } catch (const seabem::InputError& e) {
    if (std::string(e.what()).find(path.filename().string()) == std::string::npos) {
      std::fprintf(stderr, "fuzz: the error does not name the file: %s\n", e.what());
      std::abort();
    }
  }
}

}  // namespace seabem::fuzz
