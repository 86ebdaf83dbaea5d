#pragma once
// The second particle's share in a half-list pair loop. Each pair (i, j > i) is evaluated once,
// by the thread that owns i; what it gives j goes into that thread's own arrays, and the arrays
// are added up in thread order afterwards, so no two threads ever write the same place. With one
// thread the sums come out in one order, with two in another: results agree to round-off.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <omp.h>

namespace stresswave::sim {

class PairScatter {
 public:
  // Rows of `fields` quantities for n particles, per thread of the coming parallel region.
  void prepare(std::size_t n, int fields) {
    threads_ = omp_get_max_threads();
    n_ = n;
    fields_ = fields;
    data_.resize(static_cast<std::size_t>(threads_) * fields * n);
  }
  int threads() const { return threads_; }
  // The calling thread's block, zeroed by that thread: particle j's row starts at j * fields
  // (one cache line or two).
  double* mine() {
    double* block = data_.data() + static_cast<std::size_t>(omp_get_thread_num()) * fields_ * n_;
    std::fill(block, block + static_cast<std::size_t>(fields_) * n_, 0.0);
    return block;
  }
  // Over the team's threads (called inside the region, after the pair loop's barrier), in
  // thread order: the sum and the largest value of one field of particle i.
  double sum(std::size_t i, int field) const {
    double s = 0.0;
    for (int t = 0; t < omp_get_num_threads(); ++t) s += at(t, i, field);
    return s;
  }
  double max(std::size_t i, int field) const {
    double s = 0.0;
    for (int t = 0; t < omp_get_num_threads(); ++t) s = std::max(s, at(t, i, field));
    return s;
  }

 private:
  double at(int thread, std::size_t i, int field) const {
    return data_[(static_cast<std::size_t>(thread) * n_ + i) * fields_ + field];
  }
  int threads_ = 1, fields_ = 0;
  std::size_t n_ = 0;
  std::vector<double> data_;
};

}  // namespace stresswave::sim
