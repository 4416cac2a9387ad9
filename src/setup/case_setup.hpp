// Turns a case configuration into the initial state and the resolved
// settings of a run: sizes, insertion, cut-off, time step.
#pragma once

#include <optional>
#include <string>

#include "boundary/domain.hpp"
#include "config/case_config.hpp"
#include "engine/force_field.hpp"
#include "engine/simulation.hpp"
#include "insertion/particle_csv.hpp"
#include "insertion/pour.hpp"
#include "insertion/size_distribution.hpp"
#include "setup/time_step.hpp"
#include "state/particles.hpp"

namespace finepack {

struct PreparedCase {
  Particles particles;
  Domain domain;
  ForceSettings forces;
  NeighborSettings neighbor;
  TimeStepReport time_step;
  std::string size_description;
  double r_min = 0.0, r_max = 0.0;  // m
  // m/s, the largest impact speed expected at the start: the initial
  // speeds and a fall from the top (the safe time step's input).
  double fall_speed = 0.0;
  bool monosized = true;
  std::optional<PourPlan> pour;  // [pour]: spheres placed over time
};

// The size distribution the config describes (throws ConfigError), and
// that of a [particles] table (a [[materials]] entry's); `where` names it.
SizeDistribution size_distribution(const CaseConfig& config);
SizeDistribution size_distribution(const ParticleConfig& particles, const std::string& where);

// The case's materials: [material]'s one, or the [[materials]] entries with
// the pair table and the floor's.
model::MaterialSet material_set(const CaseConfig& config);

// The materials' names of a case of several ([[materials]]), in order;
// empty for one, whose particle lists have no material column.
std::vector<std::string> material_names(const CaseConfig& config);

// How to read a particle list of the case: its materials' names and
// densities (none for one material).
ParticleCsvOptions particle_list_options(const CaseConfig& config);

// Builds everything; throws ConfigError for inconsistent input, including a
// time step above the safe one unless run.force_dt is set.
PreparedCase prepare_case(const CaseConfig& config);

// The force settings of `config` for a run under way (a live edit,
// config/live_edit.hpp): its spheres' sizes and materials those of `prep`
// and `running`, its time step and its walls' servos and drives kept, the time step
// checked against the safe one of the new settings as at the start
// (ConfigError).
ForceSettings live_forces(const CaseConfig& config, const PreparedCase& prep,
                          const ForceSettings& running);

}  // namespace finepack
