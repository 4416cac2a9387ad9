#include "state/particles.hpp"

namespace finepack {
namespace {

// The arrays keep their storage: views of them (the Python module's numpy
// arrays) stay valid across re-orderings.
template <class Array>
void apply_order(Array& a, const std::vector<std::uint32_t>& order) {
  const Array old = a;
  for (std::size_t k = 0; k < order.size(); ++k) a[k] = old[order[k]];
}

template <class Array>
void keep_in(Array& a, const std::vector<std::uint8_t>& kept) {
  std::size_t m = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    if (kept[k]) a[m++] = a[k];
  }
  a.resize(m);
  a.shrink_to_fit();
}

}  // namespace

void Particles::keep(const std::vector<std::uint8_t>& kept) {
  keep_in(tag, kept);
  keep_in(user_id, kept);
  keep_in(material, kept);
  keep_in(radius, kept);
  keep_in(mass, kept);
  keep_in(inertia, kept);
  keep_in(position, kept);
  keep_in(velocity, kept);
  keep_in(omega, kept);
  keep_in(force, kept);
  keep_in(torque, kept);
  if (has_external()) {
    keep_in(external_force, kept);
    keep_in(external_torque, kept);
  }
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
  apply_order(tag, order);
  apply_order(user_id, order);
  apply_order(material, order);
  apply_order(radius, order);
  apply_order(mass, order);
  apply_order(inertia, order);
  apply_order(position, order);
  apply_order(velocity, order);
  apply_order(omega, order);
  apply_order(force, order);
  apply_order(torque, order);
  if (has_external()) {
    apply_order(external_force, order);
    apply_order(external_torque, order);
  }
}

}  // namespace finepack
