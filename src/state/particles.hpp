// The particle state: structure of arrays, one entry per sphere.
//
// Index i is the storage slot, which changes when particles are re-ordered
// for locality. `tag` is the dense, permanent identity 0..N-1 that contact
// history and output use; `user_id` is the id the user gave (explicit
// particle lists) or the tag; `material` indexes the run's materials
// (model/materials.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/hot_array.hpp"
#include "core/vec3.hpp"

namespace finepack {

// The per-sphere arrays that the stepping threads sweep are HotArrays, each
// on pages of its own (core/hot_array.hpp); tag, user_id and material are
// not swept (material is read per pair only in a run of several).
struct Particles {
  std::vector<std::uint32_t> tag;
  std::vector<std::int64_t> user_id;
  std::vector<std::uint16_t> material;
  HotArray<double> radius;   // m
  HotArray<double> mass;     // kg
  HotArray<double> inertia;  // kg m^2, 0.4 m R^2 (solid sphere)
  HotArray<Vec3> position;   // m
  HotArray<Vec3> velocity;   // m/s
  HotArray<Vec3> omega;      // rad/s
  HotArray<Vec3> force;      // N, total force of the last force evaluation
  HotArray<Vec3> torque;     // N m
  // A force and torque applied to each sphere at every step besides the
  // contacts and gravity (N, N m); both empty (the rule) or of size().
  std::vector<Vec3> external_force, external_torque;

  [[nodiscard]] std::size_t size() const { return radius.size(); }
  // m, the largest radius (0 for none).
  [[nodiscard]] double max_radius() const {
    double r = 0.0;
    for (const double ri : radius) r = ri > r ? ri : r;
    return r;
  }

  // Appends one sphere of the given density and material; returns its slot.
  std::size_t add(double r, double density, const Vec3& x, const Vec3& v = {}, const Vec3& w = {},
                  std::int64_t id = -1, std::uint16_t of_material = 0) {
    const std::size_t i = size();
    const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * density;
    tag.push_back(static_cast<std::uint32_t>(i));
    user_id.push_back(id < 0 ? static_cast<std::int64_t>(i) : id);
    material.push_back(of_material);
    radius.push_back(r);
    mass.push_back(m);
    inertia.push_back(0.4 * m * r * r);
    position.push_back(x);
    velocity.push_back(v);
    omega.push_back(w);
    force.push_back({});
    torque.push_back({});
    if (has_external()) {
      external_force.push_back({});
      external_torque.push_back({});
    }
    return i;
  }

  // Whether the spheres carry external loads.
  [[nodiscard]] bool has_external() const { return !external_force.empty(); }

  // Per tag, the slot holding it (UINT32_MAX for a tag not held: a share of
  // a run over several processes holds some), up to the largest tag held.
  [[nodiscard]] std::vector<std::uint32_t> slots_by_tag() const {
    std::uint32_t tag_end = 0;
    for (const std::uint32_t t : tag) tag_end = t + 1 > tag_end ? t + 1 : tag_end;
    std::vector<std::uint32_t> slot(tag_end, UINT32_MAX);
    for (std::size_t s = 0; s < tag.size(); ++s) slot[tag[s]] = static_cast<std::uint32_t>(s);
    return slot;
  }

  // Whether any sphere is of another material than the first.
  [[nodiscard]] bool of_several_materials() const {
    for (const std::uint16_t m : material)
      if (m != 0) return true;
    return false;
  }

  // Room for n spheres in every array, so that adding them one by one
  // does not leave up to twice their memory held by the growth.
  void reserve(std::size_t n) {
    tag.reserve(n);
    user_id.reserve(n);
    material.reserve(n);
    radius.reserve(n);
    mass.reserve(n);
    inertia.reserve(n);
    position.reserve(n);
    velocity.reserve(n);
    omega.reserve(n);
    force.reserve(n);
    torque.reserve(n);
  }

  // Re-orders every array so that new slot k holds old slot order[k], in
  // the arrays' own storage.
  void permute(const std::vector<std::uint32_t>& order);
  // Keeps the spheres whose `kept` is nonzero, in their order, and gives
  // the rest's memory back, one array at a time.
  void keep(const std::vector<std::uint8_t>& kept);
};

}  // namespace finepack
