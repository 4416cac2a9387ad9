#include "state/particles.hpp"

namespace finepack {
namespace {

template <class Array>
void apply_order(Array& a, const std::vector<std::uint32_t>& order) {
  Array out(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}

}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  apply_order(tag, order);
  apply_order(user_id, order);
  apply_order(radius, order);
  apply_order(mass, order);
  apply_order(inertia, order);
  apply_order(position, order);
  apply_order(velocity, order);
  apply_order(omega, order);
  apply_order(force, order);
  apply_order(torque, order);
}

}  // namespace finepack
