// What the process holds in memory, for the summary's costs.
#pragma once

#include <cstddef>

namespace finepack {

// The process's peak resident memory so far (B).
std::size_t peak_resident_bytes();
// The process's resident memory now (B).
std::size_t resident_bytes();

}  // namespace finepack
