#include "run/checkpoint.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <type_traits>

#include "core/build_info.hpp"
#include "files/atomic_file.hpp"
#include "files/whole_file.hpp"

namespace finepack {
namespace {

constexpr char kMagic[8] = {'F', 'P', 'C', 'K', 'P', 'T', '\r', '\n'};
// 2: the list's skin; 3: no transposed index; 4: each sphere's material;
// 5: the walls' servos and the outlet; 6: the time step, the events made
// and the spheres' external loads and periodic crossings, the walls' drives,
// the build that wrote it; 7: the box's open sides, the next tag and the
// pour's progress (versions 3 to 6 are
// still read: every sphere of the first material, no servo moved, no
// outlet, the case's time step, no event, periodic sides).
constexpr std::uint32_t kVersion = 7;

// FNV-1a, 64 bit: detects truncation and bit flips (not an adversary).
constexpr std::uint64_t kChecksumStart = 1469598103934665603ull;
std::uint64_t checksum(std::string_view bytes, std::uint64_t h = kChecksumStart) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The bytes of a plain value, as written to the file.
template <class T>
std::string_view bytes_of(const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  return {reinterpret_cast<const char*>(&v), sizeof(T)};
}

// Streams the payload to the file, keeping its size and checksum.
class Writer {
 public:
  explicit Writer(AtomicFileWriter& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof(T));
  }
  template <class T, class Allocator>
  void vec(const std::vector<T, Allocator>& v) {
    pod<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  [[nodiscard]] std::uint64_t size() const { return size_; }
  [[nodiscard]] std::uint64_t sum() const { return sum_; }

 private:
  void bytes(const void* data, std::size_t n) {
    const std::string_view piece(static_cast<const char*>(data), n);
    sum_ = checksum(piece, sum_);
    size_ += n;
    out_.write(piece);
  }
  AtomicFileWriter& out_;
  std::uint64_t size_ = 0;
  std::uint64_t sum_ = kChecksumStart;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <class T>
  T pod() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    std::vector<T> v;
    vec_into(v);
    return v;
  }
  template <class T, class Allocator>
  void vec_into(std::vector<T, Allocator>& v) {
    const auto n = pod<std::uint64_t>();
    if (n > (in_.size() - pos_) / sizeof(T))
      throw CheckpointError("truncated (array longer than the file)");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    if (n > in_.size() - pos_) throw CheckpointError("truncated (text longer than the file)");
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  [[nodiscard]] bool done() const { return pos_ == in_.size(); }

 private:
  void take(void* out, std::size_t n) {
    if (n > in_.size() - pos_) throw CheckpointError("truncated");
    if (n == 0) return;  // an empty array's data() may be null, which memcpy may not take
    std::memcpy(out, in_.data() + pos_, n);
    pos_ += n;
  }
  std::string_view in_;
  std::size_t pos_ = 0;
};

void encode(const CheckpointView& c, Writer& w) {
  w.str(c.config_json);
  w.pod(c.domain.lx);
  w.pod(c.domain.ly);
  w.pod<std::uint8_t>(c.domain.floor);
  w.pod(c.domain.outlet_z);
  w.pod<std::uint8_t>(c.domain.periodic_x);
  w.pod<std::uint8_t>(c.domain.periodic_y);
  const Particles& p = c.state.particles;
  w.vec(p.tag);
  w.vec(p.user_id);
  w.vec(p.material);
  w.vec(p.radius);
  w.vec(p.mass);
  w.vec(p.inertia);
  w.vec(p.position);
  w.vec(p.velocity);
  w.vec(p.omega);
  w.vec(p.force);
  w.vec(p.torque);
  w.vec(p.external_force);
  w.vec(p.external_torque);
  const VerletListView& l = c.state.list;
  w.vec(l.row_start);
  w.vec(l.partner);
  w.vec(l.built_at);
  w.vec(l.shear);
  w.vec(l.wall_shear);
  w.vec(l.contact);
  w.vec(l.wall_contact);
  w.pod(l.builds);
  w.pod(l.skin);
  w.pod<std::uint64_t>(c.state.steps);
  w.pod<std::uint64_t>(c.state.history_lost);
  w.vec(c.state.servos);
  w.pod(c.state.outflow_count);
  w.pod(c.state.outflow_mass);
  w.pod(c.state.max_radius);
  w.pod(c.state.dt);
  w.vec(c.state.images);
  w.vec(c.state.drives);
  w.pod(c.run.events_made);
  w.pod(c.state.next_tag);
  w.pod(c.run.pour);
  w.pod(c.run.pe_initial);
  w.pod(c.run.rest_hits);
  w.pod(c.run.wall_time);
  w.vec(c.run.vtu_times);
  w.pod<std::uint64_t>(c.run.vtu_files.size());
  for (const std::string& f : c.run.vtu_files) w.str(f);
  w.str(build_description());
}

Checkpoint decode(std::string_view payload, std::uint32_t version) {
  Reader r(payload);
  Checkpoint c;
  c.config_json = r.str();
  c.domain.lx = r.pod<double>();
  c.domain.ly = r.pod<double>();
  c.domain.floor = r.pod<std::uint8_t>() != 0;
  if (version >= 5) c.domain.outlet_z = r.pod<double>();
  if (version >= 7) {
    c.domain.periodic_x = r.pod<std::uint8_t>() != 0;
    c.domain.periodic_y = r.pod<std::uint8_t>() != 0;
  }
  Particles& p = c.state.particles;
  p.tag = r.vec<std::uint32_t>();
  p.user_id = r.vec<std::int64_t>();
  if (version >= 4) {
    p.material = r.vec<std::uint16_t>();
  } else {
    p.material.assign(p.user_id.size(), 0);
  }
  r.vec_into(p.radius);
  r.vec_into(p.mass);
  r.vec_into(p.inertia);
  r.vec_into(p.position);
  r.vec_into(p.velocity);
  r.vec_into(p.omega);
  r.vec_into(p.force);
  r.vec_into(p.torque);
  if (version >= 6) {
    p.external_force = r.vec<Vec3>();
    p.external_torque = r.vec<Vec3>();
  }
  VerletListState& l = c.state.list;
  r.vec_into(l.row_start);
  r.vec_into(l.partner);
  r.vec_into(l.built_at);
  r.vec_into(l.shear);
  r.vec_into(l.wall_shear);
  r.vec_into(l.contact);
  r.vec_into(l.wall_contact);
  l.builds = r.pod<std::uint64_t>();
  l.skin = r.pod<double>();
  c.state.steps = r.pod<std::uint64_t>();
  c.state.history_lost = r.pod<std::uint64_t>();
  if (version >= 5) {
    c.state.servos = r.vec<ServoState>();
    c.state.outflow_count = r.pod<std::uint64_t>();
    c.state.outflow_mass = r.pod<double>();
    c.state.max_radius = r.pod<double>();
  }
  if (version >= 6) {
    c.state.dt = r.pod<double>();
    c.state.images = r.vec<std::array<std::int32_t, 2>>();
    c.state.drives = r.vec<Drive>();
    c.run.events_made = r.pod<std::uint64_t>();
  }
  if (version >= 7) {
    c.state.next_tag = r.pod<std::uint32_t>();
    c.run.pour = r.pod<PourState>();
  }
  c.run.pe_initial = r.pod<double>();
  c.run.rest_hits = r.pod<std::int32_t>();
  c.run.wall_time = r.pod<double>();
  c.run.vtu_times = r.vec<double>();
  const auto files = r.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < files; ++k) c.run.vtu_files.push_back(r.str());
  if (version >= 6) c.build = r.str();
  if (!r.done()) throw CheckpointError("trailing bytes after the last field");
  const std::size_t n = p.radius.size();
  for (std::size_t s :
       {p.tag.size(), p.user_id.size(), p.material.size(), p.mass.size(), p.position.size(),
        p.velocity.size(), p.omega.size(), p.force.size(), p.torque.size()}) {
    if (s != n) throw CheckpointError("particle arrays of different lengths");
  }
  if (p.external_force.size() != p.external_torque.size() ||
      (!p.external_force.empty() && p.external_force.size() != n))
    throw CheckpointError("external loads of another length than the particles");
  // The wall histories: a whole number per particle (the case's walls,
  // which Simulation checks against the case).
  if (n > 0 ? l.wall_shear.size() % n != 0 : !l.wall_shear.empty())
    throw CheckpointError("wall histories that are not a whole number per particle");
  return c;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& dir, const CheckpointView& c) {
  const auto current = dir / kCheckpointFile;
  std::error_code ec;
  if (std::filesystem::exists(current))
    std::filesystem::rename(current, dir / kPreviousCheckpointFile, ec);
  // Streamed from the live state: a checkpoint of a million spheres is
  // about 300 MB, which is not copied. The header's size and checksum are
  // filled in once the payload is written.
  AtomicFileWriter out(current);
  const std::uint32_t version = kVersion;
  out.write(bytes_of(kMagic));
  out.write(bytes_of(version));
  out.write(bytes_of(std::array<std::uint64_t, 2>{0, 0}));  // size and checksum, below
  Writer w(out);
  encode(c, w);
  out.overwrite_at(sizeof(kMagic) + sizeof version,
                   bytes_of(std::array<std::uint64_t, 2>{w.size(), w.sum()}));
  out.commit();
}

Checkpoint read_checkpoint_file(const std::filesystem::path& file) {
  std::string bytes;
  if (!read_whole_file(file, bytes))
    throw CheckpointError(fmt::format("{}: cannot open", file.string()));
  constexpr std::size_t header = sizeof(kMagic) + 4 + 8 + 8;
  try {
    if (bytes.size() < header) throw CheckpointError("truncated header");
    if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
      throw CheckpointError("not a finepack checkpoint");
    std::uint32_t version;
    std::uint64_t size, sum;
    std::memcpy(&version, bytes.data() + 8, 4);
    std::memcpy(&size, bytes.data() + 12, 8);
    std::memcpy(&sum, bytes.data() + 20, 8);
    if (version < 3 || version > kVersion)
      throw CheckpointError(
          fmt::format("format version {}, this finepack reads 3 to {}", version, kVersion));
    if (bytes.size() - header != size)
      throw CheckpointError(fmt::format("truncated: {} of {} bytes", bytes.size() - header, size));
    const std::string_view payload(bytes.data() + header, size);
    if (checksum(payload) != sum) throw CheckpointError("checksum mismatch (corrupted)");
    return decode(payload, version);
  } catch (const CheckpointError& e) {
    throw CheckpointError(fmt::format("{}: {}", file.string(), e.what()));
  }
}

Checkpoint read_latest_checkpoint(const std::filesystem::path& dir, std::string& note) {
  try {
    return read_checkpoint_file(dir / kCheckpointFile);
  } catch (const CheckpointError& newest) {
    if (!std::filesystem::exists(dir / kPreviousCheckpointFile)) throw;
    Checkpoint c = read_checkpoint_file(dir / kPreviousCheckpointFile);
    note = fmt::format("{}; resuming from the previous checkpoint instead", newest.what());
    return c;
  }
}

}  // namespace finepack
