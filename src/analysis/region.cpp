#include "analysis/region.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/sphere_slab.hpp"

namespace finepack {
namespace {

constexpr double kPi = std::numbers::pi;

// The area of the disk (centre (px, py), radius rho) inside the rectangle
// [x0, x1] x [y0, y1]: the integral over x of the chord's part in [y0, y1],
// piece by piece between the points where the chord's ends meet y0 or y1,
// each piece in closed form through G(u) = (u s + rho^2 asin(u / rho)) / 2,
// the primitive of the half chord s(u) = sqrt(rho^2 - u^2).
double disk_in_rectangle(double px, double py, double rho, double x0, double x1, double y0,
                         double y1) {
  if (!(rho > 0.0)) return 0.0;
  const double u0 = std::max(x0 - px, -rho), u1 = std::min(x1 - px, rho);
  const double a = y0 - py, b = y1 - py;
  if (!(u1 > u0) || !(b > -rho) || !(a < rho)) return 0.0;
  const auto half = [rho](double u) { return std::sqrt(std::max(0.0, rho * rho - u * u)); };
  const auto primitive = [&](double u) {
    return 0.5 * (u * half(u) + rho * rho * std::asin(std::clamp(u / rho, -1.0, 1.0)));
  };
  std::array<double, 6> cuts{u0, u1};
  std::size_t n = 2;
  for (const double y : {a, b}) {
    if (std::abs(y) < rho) {
      for (const double u : {-half(y), half(y)})
        if (u > u0 && u < u1) cuts[n++] = u;
    }
  }
  std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(n));
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double p = cuts[k], q = cuts[k + 1];
    const double s = half(0.5 * (p + q));
    if (!(std::min(b, s) > std::max(a, -s))) continue;
    const double chord = primitive(q) - primitive(p);  // the integral of s
    const double top = b < s ? b * (q - p) : chord;
    const double bottom = a > -s ? a * (q - p) : -chord;
    area += top - bottom;
  }
  return area;
}

// The area common to two disks of radii r1, r2 whose centres are d apart.
double disks_overlap(double r1, double r2, double d) {
  if (!(r1 > 0.0) || !(r2 > 0.0) || d >= r1 + r2) return 0.0;
  if (d <= std::abs(r1 - r2)) return kPi * std::min(r1, r2) * std::min(r1, r2);
  const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
  const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(0.0, k));
}

// Gauss-Legendre, 8 points on [-1, 1] (the positive half; symmetric).
constexpr std::array<double, 4> kNode{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                      0.9602898564975363};
constexpr std::array<double, 4> kWeight{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                        0.1012285362903763};
constexpr int kPanels = 4;  // per piece between two kinks

// One image of a sphere: its volume inside the region.
double image_volume(const Region& g, const Vec3& c, double r) {
  const double z0 = g.lo.z, z1 = g.hi.z;
  if (c.z + r <= z0 || c.z - r >= z1) return 0.0;
  // The sphere's horizontal extent against the cross-section: outside,
  // wholly inside (only the horizontal faces cut it), or cut by a side.
  bool inside = false;
  if (g.kind == Region::Kind::kBox) {
    if (c.x + r <= g.lo.x || c.x - r >= g.hi.x || c.y + r <= g.lo.y || c.y - r >= g.hi.y)
      return 0.0;
    inside = c.x - r >= g.lo.x && c.x + r <= g.hi.x && c.y - r >= g.lo.y && c.y + r <= g.hi.y;
  } else {
    const double d = std::hypot(c.x - g.cx, c.y - g.cy);
    if (d >= g.radius + r) return 0.0;
    inside = d + r <= g.radius;
  }
  if (inside) return sphere_slab_volume(r, c.z, z0, z1);
  // The slice at height c.z + r sin(theta) has radius r cos(theta) and
  // thickness r cos(theta) dtheta. Its area inside the cross-section has a
  // kink where the slice's rim meets a side or a corner (a rectangle's) or
  // the circle's nearest and farthest points: the integral goes piece by
  // piece between them.
  const double t0 = std::asin(std::clamp((z0 - c.z) / r, -1.0, 1.0));
  const double t1 = std::asin(std::clamp((z1 - c.z) / r, -1.0, 1.0));
  std::array<double, 2 + 2 * 8> cuts{t0, t1};
  std::size_t n = 2;
  const auto kink = [&](double rho) {
    if (!(rho > 0.0 && rho < r)) return;
    for (const double t : {-std::acos(rho / r), std::acos(rho / r)})
      if (t > t0 && t < t1) cuts[n++] = t;
  };
  if (g.kind == Region::Kind::kBox) {
    for (const double d : {c.x - g.lo.x, g.hi.x - c.x, c.y - g.lo.y, g.hi.y - c.y})
      kink(std::abs(d));
    for (const double x : {g.lo.x, g.hi.x})
      for (const double y : {g.lo.y, g.hi.y}) kink(std::hypot(x - c.x, y - c.y));
  } else {
    const double d = std::hypot(c.x - g.cx, c.y - g.cy);
    kink(std::abs(g.radius - d));
    kink(g.radius + d);
  }
  std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(n));
  const auto slice = [&](double theta) {
    const double rho = r * std::cos(theta);
    const double area = g.kind == Region::Kind::kBox
                            ? disk_in_rectangle(c.x, c.y, rho, g.lo.x, g.hi.x, g.lo.y, g.hi.y)
                            : disks_overlap(rho, g.radius, std::hypot(c.x - g.cx, c.y - g.cy));
    return area * rho;
  };
  // Each piece as theta = a + (b - a) s(u), s(u) = 3u^2 - 2u^3 for u in
  // [0, 1]: the points crowd at the kinks, where the area's growth like
  // (theta - theta_k)^(3/2) becomes smooth in u.
  double volume = 0.0;
  for (std::size_t piece = 0; piece + 1 < n; ++piece) {
    const double a = cuts[piece], span = cuts[piece + 1] - cuts[piece];
    const auto at = [&](double u) {
      return slice(a + span * u * u * (3.0 - 2.0 * u)) * span * 6.0 * u * (1.0 - u);
    };
    const double panel = 1.0 / kPanels;
    double sum = 0.0;
    for (int k = 0; k < kPanels; ++k) {
      const double mid = (k + 0.5) * panel;
      for (std::size_t q = 0; q < kNode.size(); ++q) {
        const double off = 0.5 * panel * kNode[q];
        sum += kWeight[q] * (at(mid - off) + at(mid + off));
      }
    }
    volume += 0.5 * panel * sum;
  }
  return volume;
}

// The shifts of the box's images next to it (one: no periodic box).
template <class F>
void each_image(double lx, double ly, F&& f) {
  for (const double sx : {0.0, -lx, lx}) {
    for (const double sy : {0.0, -ly, ly}) {
      f(Vec3{sx, sy, 0.0});
      if (!(ly > 0.0)) break;
    }
    if (!(lx > 0.0)) break;
  }
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto k = static_cast<std::size_t>(at);
  if (k + 1 >= sorted.size()) return sorted.back();
  return sorted[k] + (at - static_cast<double>(k)) * (sorted[k + 1] - sorted[k]);
}

}  // namespace

double sphere_volume_in(const Region& region, const Vec3& c, double r, double lx, double ly) {
  double v = 0.0;
  each_image(lx, ly, [&](const Vec3& shift) { v += image_volume(region, c + shift, r); });
  return v;
}

RegionMeasures measure_region(const Particles& p, const Domain& domain, const Region& region,
                              const std::vector<int>& coordination) {
  RegionMeasures m;
  m.volume = region.volume();
  // An open side has no images (each_image takes 0 for none).
  const double lx = domain.periodic_x ? domain.lx : 0.0, ly = domain.periodic_y ? domain.ly : 0.0;
  std::vector<double> diameters;
  double contacts = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m.solid_volume += sphere_volume_in(region, p.position[i], p.radius[i], lx, ly);
    bool in = false;
    each_image(lx, ly,
               [&](const Vec3& shift) { in = in || region.contains(p.position[i] + shift); });
    if (!in) continue;
    ++m.centres;
    diameters.push_back(2.0 * p.radius[i]);
    contacts += coordination[i];
  }
  m.porosity = 1.0 - m.solid_volume / m.volume;
  std::sort(diameters.begin(), diameters.end());
  m.coordination = m.centres > 0 ? contacts / static_cast<double>(m.centres)
                                 : std::numeric_limits<double>::quiet_NaN();
  m.d10 = quantile(diameters, 0.1);
  m.d50 = quantile(diameters, 0.5);
  m.d90 = quantile(diameters, 0.9);
  return m;
}

}  // namespace finepack
