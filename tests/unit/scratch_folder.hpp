// A folder of a test's own under the test temporary folder, removed with what the test
// wrote in it when the test ends (pass or fail).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace csmp::testing {

class ScratchFolder : public std::filesystem::path {
 public:
  /// TempDir()/PREFIX_PID_NAME, new and empty.
  ScratchFolder(const std::string& prefix, const std::string& name)
      : std::filesystem::path(std::filesystem::path(::testing::TempDir()) /
                              (prefix + "_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(*this);
    std::filesystem::create_directories(*this);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(*this, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
};

}  // namespace csmp::testing
