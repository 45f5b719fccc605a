#pragma once
// A scratch folder per test process (ctest runs the tests of one binary in parallel
// processes), removed when the test ends.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace rotorsim::test {

struct ScratchFolder {
  std::filesystem::path path;
  explicit ScratchFolder(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("rotorsim-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace rotorsim::test
