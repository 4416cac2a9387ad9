// The random streams that insertion draws from (see core/random.hpp). Each
// purpose has its own stream, so changing, say, the velocity jitter never
// changes the diameters or the site assignment of the same seed.
// Streams 1-15 are reserved for insertion.
#pragma once

#include <cstdint>

namespace finepack::random_stream {

inline constexpr std::uint64_t kDiameter = 1;        // counter: particle index
inline constexpr std::uint64_t kSiteShuffle = 2;     // sequential (Fisher-Yates)
inline constexpr std::uint64_t kVelocityJitter = 3;  // counter: 3 * site + axis
inline constexpr std::uint64_t kPositionJitter = 4;  // counter: 3 * site + axis
inline constexpr std::uint64_t kPourOrder = 5;       // sequential (Fisher-Yates)
inline constexpr std::uint64_t kPourPlace = 6;       // counter: a trial place's (pour.cpp)

}  // namespace finepack::random_stream
