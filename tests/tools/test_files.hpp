// Helpers of the tools tests: a fresh folder of a test's own, a file read whole, a substring.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace talon::tools::test {

/// An empty folder under GoogleTest's temporary directory; name it after the suite and the
/// case, as CTest runs cases in parallel processes.
inline std::filesystem::path FreshTestDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The whole file, or "" when it cannot be read.
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// True when part occurs in text (command output, a page, a file).
inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace talon::tools::test
