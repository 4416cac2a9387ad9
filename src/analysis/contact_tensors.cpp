#include "analysis/contact_tensors.hpp"

#include <cmath>
#include <stdexcept>

namespace finepack {

ContactTensors contact_tensors(const Particles& p, const Domain& domain,
                               const std::function<void(const PairVisitor&)>& pairs,
                               double volume) {
  if (!(volume > 0.0)) throw std::invalid_argument("contact_tensors: the volume must be > 0");
  ContactTensors t;
  const auto add = [](Tensor3& m, const Vec3& a, const Vec3& b, double scale) {
    const double u[3] = {a.x, a.y, a.z}, v[3] = {b.x, b.y, b.z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] += scale * u[r] * v[c];
  };
  pairs([&](const PairRecord& r) {
    const Vec3 f = r.normal_force + r.tangential_force + r.vdw_force;  // on i
    const Vec3& x = p.position[r.i];
    if (r.with_wall()) {
      // The wall's nearest point: below the centre on the floor, else
      // along the record's normal (from the surface to the centre).
      const Vec3 at =
          r.wall_index() == 0 ? Vec3{x.x, x.y, 0.0} : x - (p.radius[r.i] - r.overlap) * r.normal;
      add(t.stress, at - x, f, -1.0 / volume);
      return;
    }
    const Vec3 l = domain.minimum_image(p.position[r.j] - x);
    add(t.stress, l, f, -1.0 / volume);
    if (r.contact) {
      const Vec3 n = (1.0 / norm(l)) * l;
      add(t.fabric, n, n, 1.0);
      ++t.sphere_contacts;
    }
  });
  if (t.sphere_contacts > 0) {
    for (auto& row : t.fabric)
      for (double& v : row) v /= static_cast<double>(t.sphere_contacts);
  }
  return t;
}

}  // namespace finepack
