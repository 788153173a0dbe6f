// SPDX-License-Identifier: MIT
// A batch's commit against a temporary swapped out between its write and the commit (another
// user of the output directory): a link, a FIFO, another file, or nothing. Each refuses the
// commit with one OutputError naming the temporary, promptly (a FIFO must not block the fsync's
// open), and leaves the target absent and no temporary behind.
#include "platform/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

namespace brdfbake {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Writes target in a batch, swaps its temporary by `swap`, commits: the error the commit throws.
std::string commit_after_swap(const fs::path& dir, const std::function<void(const std::string&)>& swap) {
  const std::string target = (dir / "t.exr").string();
  OutputBatch batch;
  std::string temp;
  {
    AtomicFile file(target);
    temp = file.temp_path();
    file.write("bytes", 5);
    file.commit();
  }
  swap(temp);
  try {
    batch.commit();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& name, const std::function<void(const std::string&)>& swap) {
  const fs::path dir = fresh_dir("atomic_swap_" + name);
  const std::string error = commit_after_swap(dir, swap);
  EXPECT_NE(error.find("was replaced or removed during the bake"), std::string::npos) << name << ": " << error;
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "t.exr"))) << name << ": the target appeared";
  int left = 0;
  for (const auto& e : fs::directory_iterator(dir)) left += is_temporary_name(e.path().filename().string()) ? 1 : 0;
  EXPECT_EQ(left, 0) << name << ": a temporary was left behind";
  fs::remove_all(dir);
}

TEST(OutputBatch, ACommitRefusesATemporarySwappedForALinkAFifoAnotherFileOrNothing) {
  const fs::path elsewhere = fresh_dir("atomic_swap_elsewhere") / "victim";
  std::ofstream(elsewhere) << "not brdfbake's";
  expect_refused("link", [&](const std::string& temp) {
    fs::remove(temp);
    fs::create_symlink(elsewhere, temp);
  });
  expect_refused("fifo", [](const std::string& temp) {
    fs::remove(temp);
    ASSERT_EQ(mkfifo(temp.c_str(), 0644), 0);
  });
  expect_refused("file", [&](const std::string& temp) {
    // The written file moved away (alive, so that the planted one cannot reuse its inode number:
    // the check is by device and inode), another in its place.
    fs::rename(temp, elsewhere.parent_path() / "moved");
    std::ofstream(temp) << "planted";
  });
  expect_refused("nothing", [](const std::string& temp) { fs::remove(temp); });
  std::ifstream victim(elsewhere);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(victim), {}), "not brdfbake's");
  fs::remove_all(elsewhere.parent_path());
}

}  // namespace
}  // namespace brdfbake
