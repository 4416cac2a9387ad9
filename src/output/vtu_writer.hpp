// ParaView output: one VTK XML UnstructuredGrid (.vtu) of vertex cells per
// snapshot, and a .pvd collection that lists them with their times.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "state/particles.hpp"

namespace finepack {

// Text, or the same arrays as raw little-endian bytes appended after the
// XML (VTK's "appended" format with 64-bit block headers).
enum class VtuFormat { kAscii, kBinary };

// Writes the particles as points with point data radius (m), diameter (m),
// velocity (m/s), omega (rad/s), coordination (-, one per particle), id and
// material (the index of the sphere's material, 0 for the first).
// Rows in tag order. Any set of tags: a piece of a snapshot holds some, the
// particles whose `selected` flag is set (all when it is empty).
void write_vtu(const std::filesystem::path& file, const Particles& particles,
               const std::vector<int>& coordination, VtuFormat format = VtuFormat::kAscii,
               std::span<const std::uint8_t> selected = {});

// A snapshot in pieces (one per process of a run over several): the .pvtu
// that names the piece files, each a .vtu of write_vtu's arrays.
void write_pvtu(const std::filesystem::path& file, const std::vector<std::string>& pieces,
                VtuFormat format = VtuFormat::kAscii);

// Keeps the list of snapshots and rewrites the .pvd after each one, so that
// the series is readable even if the run stops early.
class PvdSeries {
 public:
  static constexpr const char* kStem = "particles";
  explicit PvdSeries(std::filesystem::path dir, VtuFormat format = VtuFormat::kAscii,
                     std::string stem = kStem)
      : dir_(std::move(dir)), format_(format), stem_(std::move(stem)) {}
  // Writes snapshot number n at time t (s) and updates the collection.
  void write(double time, const Particles& particles, const std::vector<int>& coordination);
  // The name, without extension, of snapshot n of a series named `stem`
  // (the processes of a run over several name their pieces from it).
  [[nodiscard]] static std::string snapshot_stem(std::size_t n, const std::string& stem = kStem);
  // Lists a snapshot written otherwise (a .pvtu of pieces) and updates the
  // collection.
  void add(double time, const std::string& file);
  [[nodiscard]] VtuFormat format() const { return format_; }
  [[nodiscard]] std::size_t count() const { return entries_.size(); }
  // The snapshots so far, for checkpoints, and their restoration.
  [[nodiscard]] std::vector<double> times() const;
  [[nodiscard]] std::vector<std::string> files() const;
  void restore(const std::vector<double>& times, const std::vector<std::string>& files);

 private:
  struct Entry {
    double time;
    std::string file;
  };
  std::filesystem::path dir_;
  VtuFormat format_;
  std::string stem_;
  std::vector<Entry> entries_;
};

}  // namespace finepack
