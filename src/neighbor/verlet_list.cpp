#include "neighbor/verlet_list.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "neighbor/cell_grid.hpp"

namespace finepack {
namespace {

// The partners one thread has found, before they go into place: room
// taken once from an estimate and not written until used, so that room
// left over costs no resident memory (a vector grown by doubling took the
// 1,012,500-sphere bed on 2 threads from 392 to 405 B per sphere).
class FoundPartners {
 public:
  explicit FoundPartners(std::size_t room)
      : room_(room), data_(std::make_unique_for_overwrite<std::uint32_t[]>(room)) {}
  // Where `more` partners go, past those kept.
  std::uint32_t* room_for(std::size_t more) {
    if (used_ + more > room_) {
      const std::size_t room = std::max(used_ + more, room_ + room_ / 2);
      auto data = std::make_unique_for_overwrite<std::uint32_t[]>(room);
      std::copy(data_.get(), data_.get() + used_, data.get());
      data_ = std::move(data);
      room_ = room;
    }
    return data_.get() + used_;
  }
  void keep(std::size_t count) { used_ += count; }
  [[nodiscard]] const std::uint32_t* begin() const { return data_.get(); }
  [[nodiscard]] const std::uint32_t* end() const { return data_.get() + used_; }

 private:
  std::size_t room_, used_ = 0;
  std::unique_ptr<std::uint32_t[]> data_;
};

// The search for a row's partners: candidates from the cells of the block
// around its cell, tested without a branch per candidate (a list build
// of the peers' dilute fall, 4,500 spheres every 200 steps or so, was a
// tenth of its instructions and two fifths of its mispredicted branches
// as two passes, counting then filling, with a branch per candidate).
struct RowSearch {
  const CellGrid& grid;
  const Vec3* x;
  const double* radius;
  double lx, ly, reach, skin;
  bool forward_only;
  const std::uint8_t* owned;  // null: every particle (pairs of two unowned are left out)  //
                              // particles in cell order: the half stencil (cells >= i's)

  // Partners j > i of rows [first, last), each row's in increasing order,
  // appended to `found`; row i's count into counts[i].
  void rows(std::size_t first, std::size_t last, FoundPartners& found,
            std::uint32_t* counts) const {
    std::vector<std::uint32_t> cells;  // the stencil's scratch
    std::vector<CellGrid::Run> runs;
    std::size_t candidates = 0;
    std::uint32_t stencil_of = UINT32_MAX;  // particles come sorted by cell: reuse
    const std::uint32_t* const order = grid.cell_order().data();
    for (std::size_t i = first; i < last; ++i) {
      if (grid.cell_of(i) != stencil_of) {
        stencil_of = grid.cell_of(i);
        grid.stencil_runs(stencil_of, runs, forward_only, cells);
        candidates = 0;
        for (const CellGrid::Run& run : runs) candidates += run.end - run.begin;
      }
      std::uint32_t* const out = found.room_for(candidates);
      const Vec3 xi = x[i];
      const double ri = radius[i];
      const bool owns_i = owned == nullptr || owned[i] != 0;
      std::uint32_t count = 0;
      for (const CellGrid::Run& run : runs) {
        for (std::uint32_t s = run.begin; s < run.end; ++s) {
          const std::uint32_t j = order[s];
          const Vec3 d{Domain::nearest_image_in_box(xi.x - x[j].x, lx),
                       Domain::nearest_image_in_box(xi.y - x[j].y, ly), xi.z - x[j].z};
          const double cut = ri + radius[j] + reach + skin;
          out[count] = j;  // kept only if it counts
          const bool listed = owns_i || owned[j] != 0;
          count += static_cast<std::uint32_t>((j > i) & (norm2(d) < cut * cut) & listed);
        }
      }
      std::sort(out, out + count);
      counts[i] = count;
      found.keep(count);
    }
  }
};

}  // namespace

std::int64_t VerletList::find(std::uint32_t i, std::uint32_t j) const {
  const auto first = partner_.begin() + row_start_[i];
  const auto last = partner_.begin() + row_start_[i + 1];
  const auto it = std::lower_bound(first, last, j);
  if (it == last || *it != j) return -1;
  return it - partner_.begin();
}

void VerletList::build_rows(const Particles& particles, const Domain& domain, const CellGrid& grid,
                            const std::uint8_t* owned) {
  const std::size_t n = particles.size();
  const RowSearch search{grid,
                         particles.position.data(),
                         particles.radius.data(),
                         domain.period_x(),
                         domain.period_y(),
                         reach_,
                         skin_,
                         grid.in_particle_order(),
                         owned};

  // One search per row: each thread finds the partners of a contiguous run
  // of rows into a buffer of its own, then copies them into place once the
  // rows' starts are known. The old rows' index goes first (index_rows makes
  // it anew), so the buffers take no more memory than it held. Their room
  // is the old list's share and a quarter (a list changes little from one
  // build to the next), taken here rather than by each thread: memory a
  // worker thread takes comes from an arena of its own, which the later
  // allocations of the list (its index, its histories) cannot reuse once
  // freed (the 1,012,500-sphere bed on 2 threads peaked at 394-403 B per
  // sphere that way, against 389 B on 1 thread).
  const std::size_t old_entries = partner_.size();
  row_of_ = {};
  row_start_.assign(n + 1, 0);
  const auto run_begin = [n](std::size_t thread, std::size_t threads) {
    return n * thread / threads;
  };
  const auto planned = static_cast<std::size_t>(omp_get_max_threads());
  std::vector<FoundPartners> found;
  found.reserve(planned);
  for (std::size_t t = 0; t < planned; ++t) {
    const std::size_t rows = run_begin(t + 1, planned) - run_begin(t, planned);
    const std::size_t share = n > 0 ? old_entries * rows / n : 0;
    found.emplace_back(256 + (old_entries > 0 ? share + share / 4 : 4 * rows));
  }
#pragma omp parallel num_threads(static_cast <int>(planned))
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t first = run_begin(thread, threads);
    search.rows(first, run_begin(thread + 1, threads), found[thread], row_start_.data() + 1);
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
      partner_.resize(row_start_[n]);
    }
    std::copy(found[thread].begin(), found[thread].end(), partner_.begin() + row_start_[first]);
  }
}

void VerletList::index_rows() {
  row_of_.resize(partner_.size());
  for (std::size_t i = 0; i + 1 < row_start_.size(); ++i) {
    for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k)
      row_of_[k] = static_cast<std::uint32_t>(i);
  }
}

void VerletList::load(VerletListState st) {
  if (st.row_start.empty() || st.partner.size() != st.row_start.back() ||
      st.shear.size() != st.partner.size() || st.contact.size() != st.partner.size() ||
      st.wall_shear.size() != st.wall_contact.size() ||
      st.wall_shear.size() != st.built_at.size() * slots_ || !(st.skin > 0.0)) {
    throw std::invalid_argument("inconsistent neighbour list in checkpoint");
  }
  row_start_ = std::move(st.row_start);
  partner_ = std::move(st.partner);
  built_at_ = std::move(st.built_at);
  shear = std::move(st.shear);
  wall_shear = std::move(st.wall_shear);
  contact = std::move(st.contact);
  wall_contact = std::move(st.wall_contact);
  builds_ = st.builds;
  skin_ = st.skin;
  index_rows();
}

std::vector<CarriedContact> VerletList::contacts(const Particles& particles) const {
  std::vector<CarriedContact> carried;
  const std::size_t n = particles.size();
  for (std::size_t i = 0; i + 1 < row_start_.size() && i < n; ++i) {
    for (std::uint32_t k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      if (contact[k]) carried.push_back({particles.tag[i], particles.tag[partner_[k]], shear[k]});
    }
  }
  return carried;
}

void VerletList::drop(Particles& particles, const std::vector<std::uint8_t>& gone) {
  // The rows name the slots of the last rebuild: a second drop before the
  // next rebuild would find none of their histories.
  if (pending_) throw std::logic_error("VerletList::drop twice without a rebuild between");
  std::vector<CarriedContact> carried = contacts(particles);
  std::vector<std::uint8_t> gone_tag;
  const std::size_t n = particles.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!gone[k]) continue;
    if (particles.tag[k] >= gone_tag.size()) gone_tag.resize(particles.tag[k] + 1, 0);
    gone_tag[particles.tag[k]] = 1;
  }
  const auto left = [&](std::uint32_t tag) { return tag < gone_tag.size() && gone_tag[tag]; };
  std::erase_if(carried, [&](const CarriedContact& c) { return left(c.tag_i) || left(c.tag_j); });
  pending_ = std::move(carried);
  std::size_t kept = 0;
  std::vector<std::uint8_t> keep(n);
  for (std::size_t k = 0; k < n; ++k) {
    keep[k] = gone[k] ? 0 : 1;
    if (!keep[k]) continue;
    for (std::size_t w = 0; w < slots_; ++w) {
      wall_shear[wall_slot(kept, w)] = wall_shear[wall_slot(k, w)];
      wall_contact[wall_slot(kept, w)] = wall_contact[wall_slot(k, w)];
    }
    ++kept;
  }
  wall_shear.resize(kept * slots_);
  wall_contact.resize(kept * slots_);
  particles.keep(keep);
  // The rows named the old slots: none until the rebuild.
  row_start_.assign(1, 0);
  partner_.clear();
  row_of_.clear();
  shear.clear();
  contact.clear();
}

RebuildStats VerletList::rebuild(Particles& particles, const Domain& domain, bool sort,
                                 const ShareFrame* share) {
  const std::size_t n = particles.size();
  // Keep the old list's contacts, keyed by tags, before anything moves.
  std::vector<CarriedContact> own_carried;
  if (pending_) {
    own_carried = std::move(*pending_);
    pending_.reset();
  } else if (!share) {
    own_carried = contacts(particles);
  }
  const std::vector<CarriedContact>& carried = share ? share->carried : own_carried;
  wall_shear.resize(n * slots_);
  wall_contact.resize(n * slots_, 0);

  const double largest =
      share ? share->max_radius : std::max(particles.max_radius(), largest_radius_);
  const double range = 2.0 * largest + reach_ + skin_;
  if (domain.lx < 2.0 * range || domain.ly < 2.0 * range) {
    throw std::invalid_argument(fmt::format(
        "periodic box {:.4g} x {:.4g} m is smaller than twice the interaction range {:.4g} m; "
        "use a wider box (more lattice cells in x and y)",
        domain.lx, domain.ly, range));
  }
  // One grid serves the sort and the search for partners: once the
  // particles take its cell order, it follows them. A local: its 12 B or so
  // per sphere are needed only while the rows are found, not held through
  // the steps between rebuilds. Sorted by cell and then by tag, the order
  // (and so the order of every sum over a particle's pairs) is a function
  // of the state alone: a state stored in another order steps to the same
  // bits.
  CellGrid grid;
  const CellGrid::ZExtent z{share ? share->z_lo : 0.0, share ? share->z_hi : 0.0};
  grid.build(
      particles.position, domain, range,
      sort ? std::span<const std::uint32_t>(particles.tag) : std::span<const std::uint32_t>(),
      share ? &z : nullptr);
  std::uint8_t* owned = nullptr;
  if (sort) {
    const std::vector<std::uint32_t>& order = grid.cell_order();
    particles.permute(order);
    HotArray<Vec3> fs(n * slots_);
    HotArray<std::uint8_t> ft(n * slots_);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t w = 0; w < slots_; ++w) {
        fs[wall_slot(k, w)] = wall_shear[wall_slot(order[k], w)];
        ft[wall_slot(k, w)] = wall_contact[wall_slot(order[k], w)];
      }
    }
    wall_shear.swap(fs);
    wall_contact.swap(ft);
    if (share && share->owned) {
      std::vector<std::uint8_t> o(n);
      for (std::size_t k = 0; k < n; ++k) o[k] = (*share->owned)[order[k]];
      share->owned->swap(o);
    }
    grid.follow_cell_order();
  }
  if (share && share->owned) owned = share->owned->data();
  cell_of_.clear();
  if (share) {
    cell_of_.resize(n);
    for (std::size_t k = 0; k < n; ++k) cell_of_[k] = grid.cell_of(k);
  }

  build_rows(particles, domain, grid, owned);
  index_rows();
  shear.assign(partner_.size(), Vec3{});
  contact.assign(partner_.size(), 0);

  const std::vector<std::uint32_t> slot_of_tag = particles.slots_by_tag();
  const std::size_t tag_end = slot_of_tag.size();
  RebuildStats stats;
  stats.pairs = partner_.size();
  for (const CarriedContact& c : carried) {
    // A share's histories name only its own particles; be sure of it.
    if (c.tag_i >= tag_end || c.tag_j >= tag_end || slot_of_tag[c.tag_i] == UINT32_MAX ||
        slot_of_tag[c.tag_j] == UINT32_MAX) {
      ++stats.history_lost;
      continue;
    }
    std::uint32_t a = slot_of_tag[c.tag_i];
    std::uint32_t b = slot_of_tag[c.tag_j];
    Vec3 xi = c.shear;
    if (a > b) {  // the pair's orientation flipped: xi is i's view of j
      std::swap(a, b);
      xi = -xi;
    }
    const std::int64_t k = find(a, b);
    if (k < 0) {
      ++stats.history_lost;
      continue;
    }
    shear[static_cast<std::size_t>(k)] = xi;
    contact[static_cast<std::size_t>(k)] = 1;
    ++stats.history_kept;
  }
  built_at_ = particles.position;
  ++builds_;
  return stats;
}

}  // namespace finepack
