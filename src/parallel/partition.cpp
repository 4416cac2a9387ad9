#include "parallel/partition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <queue>
#include <stdexcept>

#include "boundary/wall.hpp"
#include "parallel/comm.hpp"

namespace finepack::parallel {
namespace {

// A share's copies reach a little beyond the range: a partner at the
// range's very edge must not be lost to the rounding of a distance taken
// another way than the list's. Extra copies change no result.
constexpr double kRangeMargin = 1.01;

// The distance from x to [a, b) on a circle of length l (0 inside).
double periodic_gap(double x, double a, double b, double l) {
  if (x >= a && x < b) return 0.0;
  double up = a - x, down = x - b;
  if (up < 0.0) up += l;
  if (down < 0.0) down += l;
  return std::min(up, down);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Slot k's `walls` wall histories from a list's array of them.
template <class T>
std::array<T, kMaxWallSlots> wall_histories(const HotArray<T>& all, std::size_t walls,
                                            std::size_t k) {
  std::array<T, kMaxWallSlots> out{};
  for (std::size_t w = 0; w < walls && (k + 1) * walls <= all.size(); ++w)
    out[w] = all[k * walls + w];
  return out;
}

// One particle's state as it travels between processes.
struct Traveller {
  std::uint32_t tag;
  std::int64_t user_id;
  std::uint16_t material;
  double radius, mass, inertia;
  Vec3 position, velocity, omega, force, torque;
  // The contact histories with the walls (the floor first), list.wall_slots() of them.
  std::array<Vec3, kMaxWallSlots> wall_shear;
  std::array<std::uint8_t, kMaxWallSlots> wall_contact;
};

Traveller traveller(const Particles& p, const VerletList& list, std::size_t k) {
  return {p.tag[k],
          p.user_id[k],
          p.material[k],
          p.radius[k],
          p.mass[k],
          p.inertia[k],
          p.position[k],
          p.velocity[k],
          p.omega[k],
          p.force[k],
          p.torque[k],
          wall_histories(list.wall_shear, list.wall_slots(), k),
          wall_histories(list.wall_contact, list.wall_slots(), k)};
}

// Appends slot k's wall histories from t to a list's (a copy's: none).
void push_walls(HotArray<Vec3>& shear, HotArray<std::uint8_t>& contact, std::size_t walls,
                const Traveller* t) {
  for (std::size_t w = 0; w < walls; ++w) {
    shear.push_back(t ? t->wall_shear[w] : Vec3{});
    contact.push_back(t ? t->wall_contact[w] : std::uint8_t{0});
  }
}

void append(Particles& p, const Traveller& t) {
  p.tag.push_back(t.tag);
  p.user_id.push_back(t.user_id);
  p.material.push_back(t.material);
  p.radius.push_back(t.radius);
  p.mass.push_back(t.mass);
  p.inertia.push_back(t.inertia);
  p.position.push_back(t.position);
  p.velocity.push_back(t.velocity);
  p.omega.push_back(t.omega);
  p.force.push_back(t.force);
  p.torque.push_back(t.torque);
}

template <class T>
void unpack_all(const Packets& in, std::vector<T>& out) {
  for (const auto& packet : in) {
    ByteReader r(packet);
    while (!r.done()) out.push_back(r.get<T>());
  }
}

}  // namespace

int Layout::owner(const Vec3& x) const {
  const int ix = std::clamp(static_cast<int>(x.x / (lx / px)), 0, px - 1);
  const int iy = std::clamp(static_cast<int>(x.y / (ly / py)), 0, py - 1);
  return iy * px + ix;
}

bool Layout::near(int r, const Vec3& x, double range) const {
  const int ix = r % px, iy = r / px;
  const double wx = lx / px, wy = ly / py;
  const double reach = range * kRangeMargin;
  const bool in_x = px == 1 || periodic_gap(x.x, ix * wx, (ix + 1) * wx, lx) < reach;
  const bool in_y = py == 1 || periodic_gap(x.y, iy * wy, (iy + 1) * wy, ly) < reach;
  return in_x && in_y;
}

Layout choose_layout(int processes, const Domain& domain, double range) {
  const int most_x = std::max(1, static_cast<int>(std::floor(domain.lx / range)));
  const int most_y = std::max(1, static_cast<int>(std::floor(domain.ly / range)));
  Layout best;
  double best_side = -1.0;
  for (int px = 1; px <= processes; ++px) {
    if (processes % px != 0) continue;
    const int py = processes / px;
    if ((px > 1 && px > most_x) || (py > 1 && py > most_y)) continue;
    const double side = std::min(domain.lx / px, domain.ly / py);
    if (side > best_side) best = {px, py, domain.lx, domain.ly}, best_side = side;
  }
  if (best_side < 0.0) {
    throw std::invalid_argument(fmt::format(
        "{} processes cannot share this box: each one's column must be at least the "
        "interaction range, {:.4g} m, wide, and the {:.4g} x {:.4g} m box allows at most "
        "{} processes ({} x {}); run with fewer (mpirun -np {})",
        processes, range, domain.lx, domain.ly, most_x * most_y, most_x, most_y, most_x * most_y));
  }
  return best;
}

Partition::Partition(Layout layout, const Domain& domain, int rank)
    : layout_(layout), domain_(domain), rank_(rank) {}

std::size_t Partition::owned_count() const {
  if (whole()) return held_;
  return static_cast<std::size_t>(std::count(owned_.begin(), owned_.end(), std::uint8_t{1}));
}

void Partition::select(Particles& all, double range) {
  held_ = all.size();
  if (whole()) return;
  std::vector<std::uint8_t> kept(all.size(), 0);
  owned_.clear();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Vec3& x = all.position[k];
    const bool own = layout_.owner(x) == rank_;
    if (!own && !layout_.near(rank_, x, range)) continue;
    kept[k] = 1;
    owned_.push_back(own ? 1 : 0);
  }
  all.keep(kept);
}

std::optional<ShareFrame> Partition::first_frame(double max_radius, double z_lo, double z_hi) {
  if (whole()) return std::nullopt;
  ShareFrame frame;
  frame.max_radius = max_radius;
  frame.z_lo = z_lo;
  frame.z_hi = z_hi;
  frame.owned = &owned_;
  return frame;
}

std::optional<ShareFrame> Partition::redistribute(Particles& particles, VerletList& list,
                                                  double range, double max_radius,
                                                  const std::vector<std::uint8_t>* gone) {
  if (whole()) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = particles.size();
  const auto processes = static_cast<std::size_t>(layout_.processes());
  std::vector<int> owner(n);  // -1: an owned particle that leaves the run
  for (std::size_t k = 0; k < n; ++k)
    owner[k] = gone && (*gone)[k] && owned_[k] ? -1 : layout_.owner(particles.position[k]);

  // Contacts to the new owners of their particles. Every pair listed here
  // has a particle owned here, whose history is right.
  std::vector<CarriedContact> carried = list.contacts(particles);
  {
    const std::vector<std::uint32_t> slot_of_tag = particles.slots_by_tag();
    Packets out(processes);
    for (const CarriedContact& c : carried) {
      const int a = owner[slot_of_tag[c.tag_i]], b = owner[slot_of_tag[c.tag_j]];
      if (a < 0 || b < 0) continue;  // with a particle that leaves
      if (a != rank_) ByteWriter(out[static_cast<std::size_t>(a)]).put(c);
      if (b != rank_ && b != a) ByteWriter(out[static_cast<std::size_t>(b)]).put(c);
    }
    unpack_all(send_and_receive(out), carried);
  }

  // Owned particles that left the column, to their new owners.
  std::vector<Traveller> mine;
  {
    Packets out(processes);
    for (std::size_t k = 0; k < n; ++k) {
      if (!owned_[k] || owner[k] < 0) continue;
      const Traveller t = traveller(particles, list, k);
      if (owner[k] == rank_) {
        mine.push_back(t);
      } else {
        ByteWriter(out[static_cast<std::size_t>(owner[k])]).put(t);
      }
    }
    unpack_all(send_and_receive(out), mine);
  }

  // Copies of the neighbours' particles within the range of this column.
  std::vector<Traveller> copies;
  {
    Packets out(processes);
    for (const Traveller& t : mine) {
      for (std::size_t r = 0; r < processes; ++r) {
        if (static_cast<int>(r) != rank_ && layout_.near(static_cast<int>(r), t.position, range))
          ByteWriter(out[r]).put(t);
      }
    }
    unpack_all(send_and_receive(out), copies);
  }

  Particles next;
  next.reserve(mine.size() + copies.size());
  owned_.assign(mine.size(), 1);
  owned_.resize(mine.size() + copies.size(), 0);
  list.wall_shear.clear();
  list.wall_contact.clear();
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (const Traveller& t : mine) {
    append(next, t);
    push_walls(list.wall_shear, list.wall_contact, list.wall_slots(), &t);
    z_lo = std::min(z_lo, t.position.z);
    z_hi = std::max(z_hi, t.position.z);
  }
  for (const Traveller& t : copies) {
    append(next, t);
    push_walls(list.wall_shear, list.wall_contact, list.wall_slots(), nullptr);
  }
  particles = std::move(next);

  // Keep the histories of pairs with an owned particle whose two particles
  // are both here; each once.
  std::vector<std::uint8_t> here_owned;  // by tag: 0 absent, 1 copy, 2 owned
  for (std::size_t k = 0; k < particles.size(); ++k) {
    if (particles.tag[k] >= here_owned.size()) here_owned.resize(particles.tag[k] + 1, 0);
    here_owned[particles.tag[k]] = owned_[k] ? 2 : 1;
  }
  const auto state = [&](std::uint32_t tag) -> int {
    return tag < here_owned.size() ? here_owned[tag] : 0;
  };
  std::erase_if(carried, [&](const CarriedContact& c) {
    const int a = state(c.tag_i), b = state(c.tag_j);
    return a == 0 || b == 0 || (a == 1 && b == 1);
  });
  std::sort(carried.begin(), carried.end(), [](const CarriedContact& a, const CarriedContact& b) {
    return std::minmax(a.tag_i, a.tag_j) < std::minmax(b.tag_i, b.tag_j);
  });
  carried.erase(std::unique(carried.begin(), carried.end(),
                            [](const CarriedContact& a, const CarriedContact& b) {
                              return std::minmax(a.tag_i, a.tag_j) == std::minmax(b.tag_i, b.tag_j);
                            }),
                carried.end());

  ShareFrame frame;
  frame.max_radius = max_radius;
  frame.z_lo = min_of(z_lo);
  frame.z_hi = max_of(z_hi);
  frame.carried = std::move(carried);
  frame.owned = &owned_;
  exchange_s_ += seconds_since(start);
  return frame;
}

ShareCost Partition::cost() const {
  ShareCost c;
  c.owned = owned_count();
  c.copies = copy_count();
  c.exchange_s = exchange_s_;
  c.wait_s = wait_s_;
  for (const auto& s : send_) c.bytes_per_step += s.size() * 3 * sizeof(Vec3);
  return c;
}

void Partition::plan_copies(const Particles& particles, const VerletList& list, double range) {
  if (whole()) return;
  const std::size_t n = particles.size();
  key_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    key_[k] = (static_cast<std::uint64_t>(list.cell_of()[k]) << 32) | particles.tag[k];
  plan_exchange(particles, list.built_at(), range);
}

void Partition::plan_exchange(const Particles& particles, const HotArray<Vec3>& built_at,
                              double range) {
  const std::size_t n = particles.size();
  const auto processes = static_cast<std::size_t>(layout_.processes());
  send_.assign(processes, {});
  recv_.assign(processes, {});
  Packets out(processes);
  for (std::size_t k = 0; k < n; ++k) {
    if (!owned_[k]) continue;
    for (std::size_t r = 0; r < processes; ++r) {
      if (static_cast<int>(r) == rank_ || !layout_.near(static_cast<int>(r), built_at[k], range))
        continue;
      send_[r].push_back(static_cast<std::uint32_t>(k));
      ByteWriter(out[r]).put(particles.tag[k]);
    }
  }
  // The copies here, by the tags their owners send, in their order.
  const std::vector<std::uint32_t> slot_of_tag = particles.slots_by_tag();
  const Packets in = send_and_receive(out);
  std::size_t filled = 0;
  for (std::size_t r = 0; r < processes; ++r) {
    ByteReader reader(in[r]);
    while (!reader.done()) {
      const auto tag = reader.get<std::uint32_t>();
      if (tag >= slot_of_tag.size() || slot_of_tag[tag] == UINT32_MAX || owned_[slot_of_tag[tag]])
        throw std::logic_error(
            fmt::format("process {} sends particle {}, not copied here", r, tag));
      recv_[r].push_back(slot_of_tag[tag]);
      ++filled;
    }
  }
  if (filled != copy_count())
    throw std::logic_error(fmt::format("{} copies here, {} sent", copy_count(), filled));
}

void Partition::update_copies(Particles& particles) {
  if (whole()) return;
  const auto start = std::chrono::steady_clock::now();
  // Their motion: what the pair forces read of a partner besides its
  // radius and mass, which do not change.
  struct Motion {
    Vec3 x, v, w;
  };
  const auto processes = static_cast<std::size_t>(layout_.processes());
  out_.resize(processes);
  in_.resize(processes);
  for (std::size_t r = 0; r < processes; ++r) {
    out_[r].resize(send_[r].size() * sizeof(Motion));
    auto* m = reinterpret_cast<Motion*>(out_[r].data());
    for (const std::uint32_t k : send_[r])
      *m++ = Motion{particles.position[k], particles.velocity[k], particles.omega[k]};
    in_[r].resize(recv_[r].size() * sizeof(Motion));
  }
  send_and_receive_into(out_, in_);
  for (std::size_t r = 0; r < processes; ++r) {
    const auto* m = reinterpret_cast<const Motion*>(in_[r].data());
    for (const std::uint32_t k : recv_[r]) {
      particles.position[k] = m->x;
      particles.velocity[k] = m->v;
      particles.omega[k] = m->w;
      ++m;
    }
  }
  exchange_s_ += seconds_since(start);
}

bool Partition::moved_here(bool hint, const Particles& particles, const HotArray<Vec3>& built_at,
                           double limit2) const {
  if (whole() || !hint) return hint;
  bool any = false;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    any |= owned_[k] && norm2(domain_.minimum_image(particles.position[k] - built_at[k])) > limit2;
  }
  return any;
}

std::array<double, 3> Partition::sum_in_order(const std::vector<std::array<double, 3>>& terms,
                                              double& max) const {
  if (whole()) {  // the slots are the one-process order
    std::array<double, 3> sums{0.0, 0.0, 0.0};
    for (const std::array<double, 3>& t : terms)
      for (int c = 0; c < 3; ++c) sums[c] += t[c];
    return sums;
  }
  // Each owned particle's terms with its key, on the root, added in the
  // order of the keys: the one-process run's slot order.
  struct Keyed {
    std::uint64_t key;
    std::array<double, 3> terms;
  };
  std::vector<std::byte> mine;
  ByteWriter w(mine);
  std::size_t q = 0;
  for (std::size_t k = 0; k < owned_.size(); ++k) {
    if (owned_[k]) w.put(Keyed{key_[k], terms[q++]});
  }
  std::array<double, 3> sums{0.0, 0.0, 0.0};
  const Packets all = gather_to_root(std::move(mine));
  if (is_root()) {
    // Each process's slots are in key order (a rebuild sorts them so), so
    // its packet is too: the packets are merged where they lie, with no
    // table of all the terms beside them.
    const auto at = [&all](std::size_t r, std::size_t i) {
      Keyed k;
      std::memcpy(&k, all[r].data() + i * sizeof(Keyed), sizeof k);
      return k;
    };
    using Next = std::pair<std::uint64_t, std::size_t>;  // key, process
    std::priority_queue<Next, std::vector<Next>, std::greater<>> next;
    std::vector<std::size_t> read(all.size(), 0);
    for (std::size_t r = 0; r < all.size(); ++r) {
      if (!all[r].empty()) next.emplace(at(r, 0).key, r);
    }
    while (!next.empty()) {
      const std::size_t r = next.top().second;
      next.pop();
      const Keyed k = at(r, read[r]++);
      for (int c = 0; c < 3; ++c) sums[c] += k.terms[c];
      if (read[r] * sizeof(Keyed) < all[r].size()) {
        const std::uint64_t key = at(r, read[r]).key;
        if (key <= k.key) throw std::logic_error("a process's slots are not in key order");
        next.emplace(key, r);
      }
    }
  }
  for (double& s : sums) s = from_root(s);
  max = max_of(max);
  return sums;
}

std::optional<WholeState> Partition::gather(const Particles& p, const VerletList& list) const {
  struct Row {
    std::uint64_t key;
    Traveller t;
    Vec3 built_at;
    std::uint32_t entries;
  };
  struct Entry {
    std::uint32_t partner_tag;
    Vec3 shear;
    std::uint8_t contact;
  };
  std::vector<std::byte> mine;
  ByteWriter w(mine);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!owned_[k]) continue;
    w.put(Row{key_[k], traveller(p, list, k), list.built_at()[k],
              list.row_end(k) - list.row_begin(k)});
    for (std::uint32_t e = list.row_begin(k); e < list.row_end(k); ++e)
      w.put(Entry{p.tag[list.partner(e)], list.shear[e], list.contact[e]});
  }
  const Packets all = gather_to_root(std::move(mine));
  if (!is_root()) return std::nullopt;

  // Each particle's row where it lies in the packets, in the one-process
  // order: the whole state is built straight from the packets, which are
  // its only other copy on the root.
  struct Place {
    std::uint64_t key;
    const std::byte* row;
  };
  std::vector<Place> places;
  std::size_t entries = 0;
  for (const auto& packet : all) {
    ByteReader r(packet);
    while (!r.done()) {
      const std::byte* at = r.take(0).data();
      const Row row = r.get<Row>();
      places.push_back({row.key, at});
      r.take(row.entries * sizeof(Entry));
      entries += row.entries;
    }
  }
  std::sort(places.begin(), places.end(),
            [](const Place& a, const Place& b) { return a.key < b.key; });
  const auto row_at = [](const Place& place) {
    Row row;
    std::memcpy(&row, place.row, sizeof row);
    return row;
  };
  WholeState whole;
  const std::size_t n = places.size();
  // By tag (those of spheres that left the run are missing).
  std::vector<std::uint32_t> slot_of_tag;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t tag = row_at(places[k]).t.tag;
    if (tag >= slot_of_tag.size()) slot_of_tag.resize(tag + 1, UINT32_MAX);
    if (slot_of_tag[tag] != UINT32_MAX) throw std::logic_error("two particles with one tag");
    slot_of_tag[tag] = static_cast<std::uint32_t>(k);
  }
  whole.particles.reserve(n);
  VerletListState& st = whole.list;
  st.row_start.assign(n + 1, 0);
  st.built_at.resize(n);
  const std::size_t walls = list.wall_slots();
  st.wall_shear.reserve(n * walls);
  st.wall_contact.reserve(n * walls);
  st.partner.reserve(entries);
  st.shear.reserve(entries);
  st.contact.reserve(entries);
  std::vector<std::pair<std::uint32_t, Entry>> row_entries;
  for (std::size_t k = 0; k < n; ++k) {
    const Row row = row_at(places[k]);
    append(whole.particles, row.t);
    st.built_at[k] = row.built_at;
    push_walls(st.wall_shear, st.wall_contact, walls, &row.t);
    ByteReader r(std::span(places[k].row + sizeof(Row), row.entries * sizeof(Entry)));
    row_entries.clear();
    for (std::uint32_t e = 0; e < row.entries; ++e) {
      const Entry entry = r.get<Entry>();
      row_entries.emplace_back(slot_of_tag[entry.partner_tag], entry);
    }
    std::sort(row_entries.begin(), row_entries.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [slot, e] : row_entries) {
      st.partner.push_back(slot);
      st.shear.push_back(e.shear);
      st.contact.push_back(e.contact);
    }
    st.row_start[k + 1] = static_cast<std::uint32_t>(st.partner.size());
  }
  st.builds = list.builds();
  st.skin = list.skin();
  return whole;
}

void Partition::select_saved(WholeState&& saved, Particles& particles, VerletListState& list,
                             double range) {
  held_ = saved.particles.size();
  if (whole()) {
    particles = std::move(saved.particles);
    list = std::move(saved.list);
    return;
  }
  const Particles& all = saved.particles;
  const VerletListState& st = saved.list;
  const std::size_t n = all.size();
  const std::size_t walls = n > 0 ? st.wall_shear.size() / n : 0;
  std::vector<std::uint32_t> local(n, UINT32_MAX);
  owned_.clear();
  key_.clear();
  particles = Particles{};
  list = VerletListState{};
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& at = st.built_at[k];
    const bool own = layout_.owner(at) == rank_;
    if (!own && !layout_.near(rank_, at, range)) continue;
    local[k] = static_cast<std::uint32_t>(owned_.size());
    owned_.push_back(own ? 1 : 0);
    key_.push_back(k);
    append(particles, {all.tag[k],
                       all.user_id[k],
                       all.material[k],
                       all.radius[k],
                       all.mass[k],
                       all.inertia[k],
                       all.position[k],
                       all.velocity[k],
                       all.omega[k],
                       all.force[k],
                       all.torque[k],
                       {},
                       {}});
    list.built_at.push_back(at);
    for (std::size_t w = k * walls; w < (k + 1) * walls; ++w) {
      list.wall_shear.push_back(st.wall_shear[w]);
      list.wall_contact.push_back(st.wall_contact[w]);
    }
  }
  list.row_start.push_back(0);
  for (std::size_t k = 0; k < n; ++k) {
    if (local[k] == UINT32_MAX) continue;
    for (std::uint32_t e = st.row_start[k]; e < st.row_start[k + 1]; ++e) {
      const std::uint32_t j = st.partner[e];
      if (local[j] == UINT32_MAX || (!owned_[local[k]] && !owned_[local[j]])) continue;
      list.partner.push_back(local[j]);
      list.shear.push_back(st.shear[e]);
      list.contact.push_back(st.contact[e]);
    }
    list.row_start.push_back(static_cast<std::uint32_t>(list.partner.size()));
  }
  list.builds = st.builds;
  list.skin = st.skin;
  plan_exchange(particles, list.built_at, range);
}

}  // namespace finepack::parallel
