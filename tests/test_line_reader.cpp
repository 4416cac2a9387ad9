// The line reader the particle list goes through (src/files/line_reader.hpp): a
// file read in pieces gives the lines the whole text gives, wherever the
// pieces end (inside a line, on a newline, inside a CRLF), with or without a
// final newline; a missing file is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "file_fixtures.hpp"
#include "files/line_reader.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of_text(const std::string& text) {
  std::vector<std::string> out;
  for_each_line(text, [&](std::string_view line) { out.emplace_back(line); });
  return out;
}

TEST(LineReader, TextSplitsAtNewlines) {
  EXPECT_EQ(lines_of_text("a\nbc\n"), (std::vector<std::string>{"a", "bc", ""}));
  EXPECT_EQ(lines_of_text("a\n\nbc"), (std::vector<std::string>{"a", "", "bc"}));
  EXPECT_EQ(lines_of_text(""), (std::vector<std::string>{""}));
}

TEST(LineReader, FileInPiecesGivesTheLinesOfTheWholeText) {
  const fs::path dir = testing::fresh_dir("line_reader");
  fs::create_directories(dir);
  const std::vector<std::string> texts = {"", "\n", "one line, no newline",
                                          "id,radius\r\n0,1e-5\r\n1,2e-5\r\n",
                                          "a\nbb\nccc\ndddd\neeeee\n\n\nlast without newline"};
  for (const std::string& text : texts) {
    const fs::path file = dir / "lines.txt";
    std::ofstream(file, std::ios::binary) << text;
    for (const std::size_t piece : {1, 2, 3, 7, 1 << 20}) {
      std::vector<std::string> got;
      ASSERT_TRUE(for_each_file_line(
          file, [&](std::string_view line) { got.emplace_back(line); }, piece));
      EXPECT_EQ(got, lines_of_text(text)) << "piece " << piece << ", text '" << text << "'";
    }
  }
  EXPECT_FALSE(for_each_file_line(dir / "no_such_file.txt", [](std::string_view) {}));
}

}  // namespace
}  // namespace finepack
