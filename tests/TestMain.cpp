// main() of every GoogleTest executable: each test process gets a fresh temporary directory
// ($TMPDIR for mkdtemp, std::filesystem::temp_directory_path and the amos children it starts;
// TEST_TMPDIR for ::testing::TempDir()), removed at the end unless a test failed. ctest runs
// every test as a process of its own, so no test leaves files in /tmp or meets another's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  const char* base = std::getenv("TMPDIR");
  std::string dir = std::string(base && *base ? base : "/tmp") + "/amos-test-XXXXXX";
  if (!::mkdtemp(dir.data())) {
    std::cerr << "cannot make a temporary directory from " << dir << "\n";
    return 1;
  }
  ::setenv("TMPDIR", dir.c_str(), 1);
  ::setenv("TEST_TMPDIR", dir.c_str(), 1);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  std::error_code ec;
  if (rc == 0) std::filesystem::remove_all(dir, ec);
  else std::cerr << "temporary files of the failed run kept in " << dir << "\n";
  return rc;
}
