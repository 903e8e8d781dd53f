// OwnerLock's file: removed by a holder that ends normally, never while someone else's, and a
// lock taken on a file that is no longer at the path does not count.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "experiments/OwnerLock.h"

namespace fs = std::filesystem;
using amos::app::OwnerLock;

namespace {

std::string freshDir() {
  std::string t = (fs::temp_directory_path() / "amos-lock-XXXXXX").string();
  if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
  return t;
}

}  // namespace

TEST(OwnerLock, GoesWithItsHolder) {
  const std::string d = freshDir(), p = d + "/.lock";
  {
    OwnerLock a(p, "DIR");
    EXPECT_TRUE(fs::exists(p));
    EXPECT_THROW(OwnerLock(p, "DIR"), OwnerLock::Busy);
  }
  EXPECT_FALSE(fs::exists(p));
  { OwnerLock again(p, "DIR"); }
  EXPECT_FALSE(fs::exists(p));
  fs::remove_all(d);
}

// A process that opened the file just before its holder unlinked it, and locked it after:
// its lock is on a file no longer at the path; a new owner is not blocked by it.
TEST(OwnerLock, ALockOnTheUnlinkedFileDoesNotCount) {
  const std::string d = freshDir(), p = d + "/.lock";
  const int late = ::open(p.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(late, 0);
  EXPECT_TRUE(amos::app::namesOpenFile(p, late));
  ASSERT_EQ(::unlink(p.c_str()), 0);  // the holder's exit
  ASSERT_EQ(::flock(late, LOCK_EX | LOCK_NB), 0);
  EXPECT_FALSE(amos::app::namesOpenFile(p, late));  // so OwnerLock would start over
  {
    OwnerLock owner(p, "DIR");
    EXPECT_TRUE(fs::exists(p));
  }
  ::close(late);
  fs::remove_all(d);
}

// A file put at the path by someone else while this holder ran is not its to remove.
TEST(OwnerLock, LeavesAReplacedFile) {
  const std::string d = freshDir(), p = d + "/.lock";
  {
    OwnerLock a(p, "DIR");
    std::ofstream(d + "/other") << "someone else's\n";
    fs::rename(d + "/other", p);
  }
  EXPECT_TRUE(fs::exists(p));
  fs::remove_all(d);
}
