#include "iglic/io/atomic_file.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "support/run_binary.h"

namespace iglic::io {
namespace {

namespace fs = std::filesystem;
using iglic::testing::make_scratch_directory;
using iglic::testing::read_file;
using iglic::testing::write_file;

void write_all(const AtomicFile& file, std::string_view text) {
  ASSERT_EQ(::write(file.fd(), text.data(), text.size()), static_cast<ssize_t>(text.size()));
}

// The target changes only at commit(); until then, and without it, it stays as it was and
// no temporary file is left behind.
TEST(AtomicFile, ReplacesTheTargetOnlyOnCommit) {
  const std::string directory = make_scratch_directory("atomic_commit");
  const std::string target = directory + "/out.csv";
  write_file(target, "old\n");
  {
    AtomicFile file(target);
    ASSERT_TRUE(file.ok()) << file.error();
    write_all(file, "half");
  }
  EXPECT_EQ(read_file(target), "old\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(directory), fs::directory_iterator()), 1);
  AtomicFile file(target);
  write_all(file, "new\n");
  ASSERT_TRUE(file.commit()) << file.error();
  EXPECT_EQ(read_file(target), "new\n");
}

// A symbolic link keeps pointing where it did, at the replaced file; the file keeps its
// permissions.
TEST(AtomicFile, KeepsLinksAndPermissions) {
  const std::string directory = make_scratch_directory("atomic_link");
  const std::string real = directory + "/real.csv";
  const std::string link = directory + "/link.csv";
  write_file(real, "old\n");
  ::chmod(real.c_str(), 0640);
  fs::create_symlink("real.csv", link);
  AtomicFile file(link);
  ASSERT_TRUE(file.ok()) << file.error();
  write_all(file, "new\n");
  ASSERT_TRUE(file.commit()) << file.error();
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_file(real), "new\n");
  struct stat status {};
  ASSERT_EQ(::stat(real.c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 07777, 0640u);
}

// A directory that does not exist is an error that names the target.
TEST(AtomicFile, MissingDirectoryIsAnError) {
  AtomicFile file("no/such/directory/out.csv");
  EXPECT_FALSE(file.ok());
  EXPECT_EQ(file.error(), "cannot write no/such/directory/out.csv: No such file or directory");
}

}  // namespace
}  // namespace iglic::io
