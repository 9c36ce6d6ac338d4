// Saves that lose nothing: through symlinks, keeping the mode, several
// outputs all or none; reads that refuse what is not a regular file; outputs
// that would replace an input.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include "io/atomic_file.h"
#include "io/io_error.h"
#include "io/output_paths.h"
#include "support/temp_dir.h"
#include "support/text.h"

namespace fs = std::filesystem;
using namespace stepfis;

namespace {
void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
using stepfis::testing::contains;
int files(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}
}  // namespace

TEST(AtomicFile, SavingThroughASymlinkWritesTheTargetAndKeepsItsMode) {
  stepfis::testing::TempDir dir;
  const fs::path target = dir.path() / "real.json";
  const fs::path link = dir.path() / "link.json";
  put(target, "old");
  ::chmod(target.c_str(), 0600);
  fs::create_symlink("real.json", link);
  io::writeFileAtomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(io::readTextFile(target), "new");
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(files(dir.path()), 2) << "no temporary file left behind";
}

TEST(AtomicFile, AFifoIsRefusedWithoutBlocking) {
  stepfis::testing::TempDir dir;
  const fs::path fifo = dir.path() / "model.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    (void)io::readTextFile(fifo);
    FAIL() << "a FIFO was read";
  } catch (const io::IoError& e) {
    EXPECT_TRUE(contains(e.what(), "FIFO")) << e.what();
    EXPECT_EQ(e.file(), fifo.string());
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_THROW((void)io::readTextFile(dir.path()), io::IoError);
}

TEST(AtomicFile, ABatchWritesAllOrNone) {
  stepfis::testing::TempDir dir;
  const fs::path a = dir.path() / "a.json";
  put(a, "old a");
  io::OutputBatch batch;
  batch.add(a, "new a");
  batch.add(dir.path() / "missing-dir" / "r.md", "report");
  EXPECT_THROW(batch.commit(), io::IoError);
  EXPECT_EQ(io::readTextFile(a), "old a");
  EXPECT_EQ(files(dir.path()), 1) << "the first output's temporary file is removed";

  io::OutputBatch good;
  good.add(a, "new a");
  good.add(dir.path() / "b.md", "b");
  good.commit();
  EXPECT_EQ(io::readTextFile(a), "new a");
  EXPECT_EQ(io::readTextFile(dir.path() / "b.md"), "b");
}

TEST(OutputPaths, AnOutputThatIsAnInputUnderAnotherNameIsRefused) {
  stepfis::testing::TempDir dir;
  const fs::path in = dir.path() / "profile.json";
  put(in, "{}");
  fs::create_hard_link(in, dir.path() / "hard.json");
  fs::create_symlink("profile.json", dir.path() / "soft.json");
  const std::vector<fs::path> inputs = {in};
  for (const fs::path& out : std::vector<fs::path>{in, dir.path() / "hard.json", dir.path() / "soft.json", dir.path() / "." / "profile.json"}) {
    try {
      io::refuseOutputsOverInputs(std::vector<fs::path>{out}, inputs);
      ADD_FAILURE() << out << " accepted";
    } catch (const io::IoError& e) {
      EXPECT_TRUE(contains(e.what(), "same file as the input")) << e.what();
    }
  }
  EXPECT_NO_THROW(io::refuseOutputsOverInputs(std::vector<fs::path>{dir.path() / "new.json"}, inputs));
  // Two outputs to one file (not existing yet) are refused too.
  EXPECT_THROW(io::refuseOutputsOverInputs(std::vector<fs::path>{dir.path() / "x.json", dir.path() / "sub/../x.json"}, inputs),
               io::IoError);
}
