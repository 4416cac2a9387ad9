// `finepack plot` hands the drawing to scripts/plot_study.py (Python 3 with
// numpy and matplotlib, as Debian packages them); this finds the script and
// the interpreter and runs them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace finepack {

// scripts/plot_study.py: $FINEPACK_PLOT_SCRIPT if set; else next to the
// executable (<exe dir>/../scripts for a build folder inside the source
// tree, <exe dir>/../share/finepack for an install); else the source tree
// the binary was built from (FINEPACK_SOURCE_DIR). ConfigError when none
// exists.
std::filesystem::path find_plot_script();

// $FINEPACK_PYTHON if set, else /usr/bin/python3 (Debian's, which sees the
// python3-numpy and python3-matplotlib packages; a python3 earlier on PATH,
// e.g. from pyenv or a venv, may not).
std::string plot_interpreter();

}  // namespace finepack
