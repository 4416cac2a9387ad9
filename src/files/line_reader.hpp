// Reads a text file a piece at a time and hands over its lines, so that a
// large input (a particle list of a million spheres is about 175 MB) is
// never held whole in memory.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace finepack {

// Calls on_line(line) for each '\n'-separated line of `text`, without the
// '\n'; the text after the last '\n' (empty when the text ends with one)
// is the last line.
template <class OnLine>
void for_each_line(std::string_view text, OnLine&& on_line) {
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      on_line(text.substr(start));
      return;
    }
    on_line(text.substr(start, end - start));
    start = end + 1;
  }
}

// The same for a file, read in pieces of `piece_bytes`. Returns false if the
// file cannot be opened or a read fails (on_line may have seen some lines).
template <class OnLine>
bool for_each_file_line(const std::filesystem::path& file, OnLine&& on_line,
                        std::size_t piece_bytes = std::size_t{1} << 20) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::vector<char> piece(piece_bytes);
  std::string partial;  // a line that runs past the end of a piece
  for (;;) {
    in.read(piece.data(), static_cast<std::streamsize>(piece.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    const std::string_view chunk(piece.data(), got);
    std::size_t start = 0;
    for (;;) {
      const std::size_t end = chunk.find('\n', start);
      if (end == std::string_view::npos) {
        partial.append(chunk.substr(start));
        break;
      }
      if (partial.empty()) {
        on_line(chunk.substr(start, end - start));
      } else {
        partial.append(chunk.substr(start, end - start));
        on_line(std::string_view(partial));
        partial.clear();
      }
      start = end + 1;
    }
  }
  if (in.bad()) return false;
  on_line(std::string_view(partial));
  return true;
}

}  // namespace finepack
