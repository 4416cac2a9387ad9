#include "verify/contact_ode.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace finepack::verify {

theory::Collision NormalModel::collision() const {
  return r2 > 0.0 ? theory::sphere_sphere(r1, r2, density) : theory::sphere_floor(r1, density);
}

double NormalModel::contact_force(double xi, double xi_dot) const {
  if (xi <= 0.0) return 0.0;
  const double r_eff = collision().r_eff;
  const double root = std::sqrt(r_eff * xi);
  const double f = (2.0 / 3.0) * modulus * root * xi + gamma * modulus * root * xi_dot;
  return clamp ? std::max(f, 0.0) : f;
}

double NormalModel::attraction(double h) const {
  if (hamaker <= 0.0 || h >= h_cut) return 0.0;
  const double g = std::max(h, h_min);
  return r2 > 0.0 ? theory::hamaker_force_spheres(hamaker, r1, r2, g)
                  : theory::hamaker_force_plane(hamaker, r1, g);
}

namespace {

double energy(const NormalModel& m, double h) {
  return m.r2 > 0.0 ? theory::hamaker_energy_spheres(m.hamaker, m.r1, m.r2, h)
                    : theory::hamaker_energy_plane(m.hamaker, m.r1, h);
}

// One RK4 step of (xi, u = xi') under m* u' = -F_c(xi, u) + F_vdw(-xi).
struct State {
  double xi, u;
};
State rk4(const NormalModel& m, double m_eff, State s, double dt) {
  auto acc = [&](const State& y) {
    return (-m.contact_force(y.xi, y.u) + m.attraction(-y.xi)) / m_eff;
  };
  const State k1{s.u, acc(s)};
  const State y2{s.xi + 0.5 * dt * k1.xi, s.u + 0.5 * dt * k1.u};
  const State k2{y2.u, acc(y2)};
  const State y3{s.xi + 0.5 * dt * k2.xi, s.u + 0.5 * dt * k2.u};
  const State k3{y3.u, acc(y3)};
  const State y4{s.xi + dt * k3.xi, s.u + dt * k3.u};
  const State k4{y4.u, acc(y4)};
  return {s.xi + dt / 6.0 * (k1.xi + 2.0 * k2.xi + 2.0 * k3.xi + k4.xi),
          s.u + dt / 6.0 * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u)};
}

// Gauss-Legendre, 8 nodes on [-1, 1].
constexpr std::array<double, 8> kNodes{
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                         0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                         0.2223810344533745, 0.1012285362903763};

}  // namespace

double NormalModel::adhesion_work() const {
  if (hamaker <= 0.0) return 0.0;
  // Constant force below h_min (the h = max(h, h_min) choice), then the
  // energy difference up to the cut-off.
  return attraction(h_min) * h_min + (energy(*this, h_cut) - energy(*this, h_min));
}

double ode_restitution(const NormalModel& m, double v, int steps) {
  const theory::Collision c = m.collision();
  const double dt = theory::hertz_duration(m.modulus, c, v) / steps;
  State s{0.0, v};
  for (long k = 0; k < 100L * steps; ++k) {
    s = rk4(m, c.m_eff, s, dt);
    // The force has ended: out of contact, or clamped at zero while
    // separating (from then on it stays zero: the elastic term falls faster
    // than the viscous one as xi shrinks).
    if (s.u < 0.0 && (s.xi <= 0.0 || m.contact_force(s.xi, s.u) == 0.0)) return -s.u / v;
  }
  return NAN;
}

double capture_step(const NormalModel& m, double v) {
  const theory::Collision c = m.collision();
  const double v_well = std::sqrt(v * v + 2.0 * m.adhesion_work() / c.m_eff);
  const double by_contact = theory::hertz_duration(m.modulus, c, v_well) / 10000.0;
  const double by_well = m.h_min / v_well / 100.0;
  return std::min(by_contact, by_well);
}

CaptureOutcome ode_capture(const NormalModel& m, double v, double dt) {
  const theory::Collision c = m.collision();
  CaptureOutcome out;
  State s{-m.h_cut, v};
  bool was_in_contact = false;
  // Generous: the approach and the climb out, and a hundred contacts.
  const double t_c = theory::hertz_duration(m.modulus, c, v);
  const auto limit = static_cast<long>((50.0 * m.h_cut / v + 100.0 * t_c) / dt);
  for (long k = 0; k < limit; ++k) {
    const State prev = s;
    s = rk4(m, c.m_eff, s, dt);
    if (s.xi > 0.0) was_in_contact = true;
    if (was_in_contact && prev.xi > 0.0 && s.xi <= 0.0) {
      // Left contact: linear interpolation of the speed at xi = 0.
      const double f = prev.xi / (prev.xi - s.xi);
      out.left_contact = true;
      out.exit_speed = -(prev.u + f * (s.u - prev.u));
    }
    if (s.xi <= -m.h_cut && s.u < 0.0) {
      out.escaped = true;
      return out;
    }
    if (prev.u < 0.0 && s.u >= 0.0) return out;  // turned back: captured
  }
  return out;
}

double vdw_time_to_gap(const NormalModel& m, double h0, double h) {
  // h' = h0 - s^2 removes the 1/sqrt singularity at the release point.
  const double m_eff = m.collision().m_eff;
  const double w0 = energy(m, h0);
  auto integrand = [&](double s) {
    if (s == 0.0) return 2.0 / std::sqrt(2.0 * m.attraction(h0) / m_eff);
    const double drop = w0 - energy(m, h0 - s * s);
    return 2.0 * s / std::sqrt(2.0 * drop / m_eff);
  };
  const double s_end = std::sqrt(h0 - h);
  constexpr int kPanels = 400;
  double sum = 0.0;
  for (int p = 0; p < kPanels; ++p) {
    const double a = s_end * p / kPanels, b = s_end * (p + 1) / kPanels;
    for (std::size_t k = 0; k < kNodes.size(); ++k) {
      sum += 0.5 * (b - a) * kWeights[k] * integrand(0.5 * (a + b) + 0.5 * (b - a) * kNodes[k]);
    }
  }
  return sum;
}

double vdw_time_to_contact(const NormalModel& m, double h0) {
  const double m_eff = m.collision().m_eff;
  const double t1 = vdw_time_to_gap(m, h0, m.h_min);
  const double v1 = std::sqrt(2.0 * (energy(m, h0) - energy(m, m.h_min)) / m_eff);
  const double a = m.attraction(m.h_min) / m_eff;
  // h_min = v1 t + a t^2 / 2, in the cancellation-free form.
  const double t2 = 2.0 * m.h_min / (v1 + std::sqrt(v1 * v1 + 2.0 * a * m.h_min));
  return t1 + t2;
}

ObliqueRebound ode_oblique_floor(const laws::Material& mat, bool damping, double r, double vn,
                                 double vt, int steps) {
  const double modulus = mat.youngs_modulus / (1.0 - mat.poisson_ratio * mat.poisson_ratio);
  const double mass = theory::sphere_mass(r, mat.density);
  const double inertia = 0.4 * mass * r * r;
  const double slip_ratio =
      mat.friction * (2.0 - mat.poisson_ratio) / (2.0 * (1.0 - mat.poisson_ratio));
  const double gamma = damping ? mat.damping : 0.0;
  // y = (xi_n, u_n, v_t, omega, xi_t): overlap, approach rate, centre
  // tangential velocity, spin, tangential displacement (docs/PHYSICS.md eq. 7).
  using Y = std::array<double, 5>;
  double impulse_n = 0.0, impulse_t = 0.0;
  auto forces = [&](const Y& y, double& fn, double& ft) {
    fn = 0.0;
    ft = 0.0;
    if (y[0] <= 0.0) return;
    const double root = std::sqrt(r * y[0]);
    fn = std::max(0.0, (2.0 / 3.0) * modulus * root * y[0] + gamma * modulus * root * y[1]);
    const double xi_max = slip_ratio * y[0];
    const double len = std::fabs(y[4]);
    if (len == 0.0 || xi_max <= 0.0) return;
    const double s = 1.0 - std::min(len, xi_max) / xi_max;
    ft = -mat.friction * fn * (1.0 - s * std::sqrt(s)) * (y[4] > 0.0 ? 1.0 : -1.0);  // eq. 6
  };
  auto deriv = [&](const Y& y) {
    double fn, ft;
    forces(y, fn, ft);
    // Torque of Ft at the contact point -R n (docs/PHYSICS.md eq. 12) about the
    // spin axis n x t: -R Ft.
    return Y{y[1], -fn / mass, ft / mass, -r * ft / inertia, y[2] - r * y[3]};
  };
  const theory::Collision c = theory::sphere_floor(r, mat.density);
  const double dt = theory::hertz_duration(modulus, c, vn) / steps;
  Y y{0.0, vn, vt, 0.0, 0.0};
  for (long k = 0; k < 100L * steps; ++k) {
    const Y k1 = deriv(y);
    Y t;
    for (int i = 0; i < 5; ++i) t[i] = y[i] + 0.5 * dt * k1[i];
    const Y k2 = deriv(t);
    for (int i = 0; i < 5; ++i) t[i] = y[i] + 0.5 * dt * k2[i];
    const Y k3 = deriv(t);
    for (int i = 0; i < 5; ++i) t[i] = y[i] + dt * k3[i];
    const Y k4 = deriv(t);
    const Y before = y;
    for (int i = 0; i < 5; ++i) y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    // Sliding: |xi_t| stops growing at xi_max (docs/PHYSICS.md section 3).
    const double xi_max = slip_ratio * std::max(y[0], 0.0);
    y[4] = std::clamp(y[4], -xi_max, xi_max);
    impulse_n += -mass * (y[1] - before[1]);
    impulse_t += mass * (y[2] - before[2]);
    if (y[0] <= 0.0 && y[1] < 0.0) break;
  }
  ObliqueRebound out;
  out.vt = y[2];
  out.omega = y[3];
  out.vn = -y[1];
  out.slip = y[2] - r * y[3];
  out.impulse_ratio = std::fabs(impulse_t) / impulse_n;
  return out;
}

}  // namespace finepack::verify
