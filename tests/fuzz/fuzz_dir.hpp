#pragma once
// A scratch directory of this process for a fuzz target's files, removed at exit.
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

struct FuzzDir {
  std::filesystem::path dir;
  explicit FuzzDir(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() / ("leap-fuzz-" + tag + "-" + std::to_string(getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~FuzzDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};
