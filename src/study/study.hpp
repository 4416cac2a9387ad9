// A study: a named list of cases, each the study's base case plus overrides
// (the `--set key=value` mechanism of src/config). The paper's 36 cases
// (paper_study.hpp) and user study files (study_file.hpp) both produce one;
// study_runner.hpp runs it into a folder of case folders.
#pragma once

#include <string>
#include <vector>

#include "config/case_config.hpp"
#include "config/load_case.hpp"

namespace finepack {

struct StudyCase {
  std::string name;                 // also the case folder's name and the config's `name`
  std::vector<Override> overrides;  // applied to the base case, in order
  std::string group;                // the case it repeats with another seed (empty: none)
};

struct Study {
  std::string name;
  std::string base_file;  // case file under every case; empty: the built-in default case
  std::vector<StudyCase> cases;
  int seeds = 1;  // insertion seeds per case (the study file's `seeds`)
};

// The study with each case run over `seeds` insertion seeds: the case as it
// is (its own insertion.seed s), then <name>.s2 ... <name>.sN with seeds
// s + 1 ... s + N - 1, all in the case's group. `extra` is the command
// line's --set, which must not set insertion.seed then. ConfigError for
// seeds < 1.
Study with_seeds(const Study& study, int seeds, const std::vector<Override>& extra);

// The group of a case: the case it repeats, or its own name.
inline const std::string& group_of(const StudyCase& c) {
  return c.group.empty() ? c.name : c.group;
}

// What the case sets over the base file, in the order applied: the case's
// overrides, then `extra` (the command line's --set, which win), then
// name = the case name.
std::vector<Override> study_case_overrides(const StudyCase& c, const std::vector<Override>& extra);
// The case's configuration: the base file with study_case_overrides.
CaseConfig resolve_study_case(const Study& study, const StudyCase& c,
                              const std::vector<Override>& extra = {});

// Throws ConfigError unless every case name is unique and usable as a folder
// name (letters, digits and . _ - + =; not starting with '.').
void check_case_names(const Study& study);

// The cases whose names contain one of `patterns` (all of them when it is
// empty); ConfigError when a pattern matches nothing, so that a typo does
// not silently run nothing.
Study select_cases(const Study& study, const std::vector<std::string>& patterns);

}  // namespace finepack
