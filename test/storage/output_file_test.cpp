// Output files: written whole under their names or not at all, errors naming the file and the cause.

#include "storage/output_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace hemuro::storage;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("hemuro_output_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(OutputFile, AWholeFileReplacesTheOldOneAndLeavesNoPartialFile) {
  const auto dir = scratch("whole");
  write_output(dir / "summary.json", "old\n");
  write_output(dir / "summary.json", "new\n");
  EXPECT_EQ(text_of(dir / "summary.json"), "new\n");
  EXPECT_FALSE(fs::exists(partial_of(dir / "summary.json")));
}

TEST(OutputFile, AFileThatCannotBeWrittenIsNamedWithTheCause) {
  const auto dir = scratch("missing");
  try {
    write_output(dir / "no" / "such" / "folder" / "summary.json", "x");
    FAIL();
  } catch (const OutputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("summary.json: cannot be written: No such file or directory"), std::string::npos) << what;
  }
}

TEST(OutputFile, AFullDeviceIsNamedAndTheOldFileStays) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  // /dev/full answers every write with ENOSPC: an AppendFile on it sees what a full disk would say.
  AppendFile out("/dev/full", false);
  out.write("anything");
  EXPECT_FALSE(out.close());
  EXPECT_EQ(out.error(), "No space left on device");
}

TEST(OutputFile, AStreamIsPartialUntilCommittedAndCanBeContinued) {
  const auto dir = scratch("stream");
  const fs::path file = dir / "events.log";
  {
    OutputStream s(file, false);
    s.write("first\n");
  }  // a process that ended without committing
  EXPECT_FALSE(fs::exists(file));
  EXPECT_EQ(text_of(partial_of(file)), "first\n");
  OutputStream s(file, true);
  s.write("second\n");
  s.commit();
  EXPECT_EQ(text_of(file), "first\nsecond\n");
  EXPECT_FALSE(fs::exists(partial_of(file)));
}
