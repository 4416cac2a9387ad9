// The terms a thread's pairs leave for particles of a later thread's run
// (force_pipeline.cpp): written by one core in the pair phase, read by the
// other in its closing pass, every step.
//
// Written with non-temporal (streaming) stores, a whole 64-byte term per
// cache line. With ordinary stores each line the reader had cached must
// first be taken back from the other core before the writer's store can
// complete, and the writer's next stores wait behind it: the rows where two
// threads' runs meet then take about twice their time on one thread.
// Streaming stores need no such round trip (the reader then reads the terms
// from memory, in order, which the prefetcher follows).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/vec3.hpp"

namespace finepack {

// A pair's terms on its partner, one cache line.
struct alignas(64) SeamTerm {
  std::uint32_t partner;
  Vec3 force;   // N, on the partner
  Vec3 torque;  // N m, on the partner (R_j arm)
  double fn;    // |Fn|, N
};
static_assert(sizeof(SeamTerm) == 64, "a seam term is one cache line");
static_assert(offsetof(SeamTerm, force) == 8,
              "append() writes the partner into the line's first 8 bytes");

class SeamBuffer {
 public:
  void clear() { count_ = 0; }

  // Room for `more` terms beyond those held; allocates only when the seam
  // outgrows every earlier step's.
  void reserve_more(std::size_t more) {
    if (count_ + more > storage_.size()) storage_.resize(count_ + more);
  }

  // Appends one term (after reserve_more made room for it).
  void append(std::uint32_t partner, const Vec3& force, const Vec3& torque, double fn) {
    SeamTerm* const slot = storage_.data() + count_++;
#if defined(__SSE2__)
    double* const out = reinterpret_cast<double*>(slot);
    double head = 0.0;  // the line's first 8 bytes: the partner and padding
    __builtin_memcpy(&head, &partner, sizeof partner);
    _mm_stream_pd(out, _mm_set_pd(force.x, head));
    _mm_stream_pd(out + 2, _mm_set_pd(force.z, force.y));
    _mm_stream_pd(out + 4, _mm_set_pd(torque.y, torque.x));
    _mm_stream_pd(out + 6, _mm_set_pd(fn, torque.z));
#else
    *slot = {partner, force, torque, fn};
#endif
  }

  // Orders the streamed stores before whatever tells the reader that the
  // terms are there (they are weakly ordered; a release store alone does
  // not order them).
  static void publish() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] const SeamTerm& operator[](std::size_t q) const { return storage_[q]; }

 private:
  std::vector<SeamTerm> storage_;  // 64-byte aligned: SeamTerm is over-aligned
  std::size_t count_ = 0;
};

}  // namespace finepack
