// The file writer every output goes through (src/files/atomic_file.hpp): what is
// streamed arrives whole and in order, even past its buffer; a writer that
// never commits leaves the old file and no temporary; a file that cannot be
// created is named in the error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "file_fixtures.hpp"
#include "files/atomic_file.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = testing::fresh_dir("atomic_" + name);
  fs::create_directories(d);
  return d;
}

TEST(AtomicFileWriter, StreamsPiecesLargerAndSmallerThanItsBufferInOrder) {
  const fs::path file = fresh_dir("stream") / "out.csv";
  std::string expected;
  {
    AtomicFileWriter out(file);
    for (int k = 0; k < 200000; ++k) {  // about 2.5 MB: the buffer is flushed many times
      out.print("{},{}\n", k, 0.5 * k);
      expected += std::to_string(k) + "," +
                  (k % 2 ? std::to_string(k / 2) + ".5" : std::to_string(k / 2)) + "\n";
    }
    const std::string big(3 << 20, 'x');  // written past the buffer
    out.write(big);
    expected += big;
    out.write("end\n");
    expected += "end\n";
    EXPECT_FALSE(fs::exists(file));  // nothing under the real name before commit
    out.commit();
  }
  EXPECT_EQ(slurp(file), expected);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(AtomicFileWriter, WithoutCommitTheOldFileStaysAndNoTemporaryIsLeft) {
  const fs::path file = fresh_dir("abandon") / "summary.json";
  write_file_atomically(file, "old\n");
  try {
    AtomicFileWriter out(file);
    out.write("half of a new file");
    throw std::runtime_error("stopped on the way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(file), "old\n");
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(AtomicFileWriter, AFileThatCannotBeCreatedIsNamed) {
  const fs::path file = fresh_dir("missing") / "no_such_folder" / "contacts.csv";
  try {
    AtomicFileWriter out(file);
    FAIL() << "created a file in a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("contacts.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace finepack
