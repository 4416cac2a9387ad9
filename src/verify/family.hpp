// What every test family of the verification suite shares: where it writes,
// how thorough it is, and how it describes itself in docs/VERIFICATION.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "verify/check_table.hpp"

namespace finepack::verify {

struct Context {
  bool quick = false;             // the CI subset: fewer cases, same checks
  std::filesystem::path out_dir;  // root of everything the suite writes
  [[nodiscard]] std::filesystem::path cases_dir() const { return out_dir / "cases"; }
  [[nodiscard]] std::filesystem::path data_dir() const { return out_dir / "data"; }
};

struct Family {
  std::string id;     // short name, also the family column of the checks
  std::string title;  // section heading
  void (*run)(const Context&, CheckTable&);
  std::string doc;  // markdown: what is compared with what, the source, the tolerances
  std::vector<std::string> plots;  // PNG file names made by scripts/plot_verification.py
};

// One per test family, in the order of the issue (each in its own file).
Family elastic_impact_family();
Family restitution_family();
Family oblique_impact_family();
Family rolling_family();
Family van_der_waals_family();
Family conservation_family();
Family convergence_family();
Family jkr_family();
Family dmt_family();
Family walls_family();
Family mesh_walls_family();

}  // namespace finepack::verify
