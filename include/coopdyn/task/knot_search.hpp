#pragma once
/// @file knot_search.hpp
/// @brief The one binary search over sorted knots of the task layer (profile
/// segment starts, the path's quadrature knots), and a guide index that
/// replaces it where one table is searched many times.

#include <cstddef>
#include <vector>

namespace coopdyn {

/// The index of the last of the sorted values[0], ..., values[count - 1]
/// that is <= x, or 0 when x is below them all (count >= 1). Works for any
/// indexable container and any scalar ordered by <=.
template <typename Container, typename Scalar>
std::size_t lastKnotAtOrBelow(const Container& values, std::size_t count, const Scalar& x) {
  std::size_t lo = 0, hi = count - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (values[mid] <= x)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

/// A guide index over sorted, strictly increasing knots k_0 < ... < k_{n-1}:
/// the range [k_0, k_{n-1}] cut into n equal buckets, each holding the last
/// knot at or below its start. A lookup is one load from the guide and a
/// short walk (about one step: the buckets are as many as the knots), in
/// place of log2(n) dependent steps of a binary search; the answer is the
/// binary search's (lastKnotAtOrBelow) for every x. The guide holds no
/// reference to the knots (a copy of their owner stays valid): each lookup is
/// given them. Built once (allocates); lookups neither allocate nor throw.
template <typename Scalar>
class KnotGuide {
 public:
  KnotGuide() = default;
  /// Builds the guide over the knots values[0 .. count-1] (count >= 1).
  template <typename Container>
  KnotGuide(const Container& values, std::size_t count) : origin_(values[0]), count_(count) {
    const Scalar range = values[count - 1] - values[0];
    perBucket_ = count > 1 && range > Scalar(0) ? Scalar(count - 1) / range : Scalar(0);
    guide_.assign(count, 0);
    for (std::size_t b = 1; b < count && perBucket_ > Scalar(0); ++b) {
      guide_[b] = lastKnotAtOrBelow(values, count, origin_ + Scalar(b) / perBucket_);
    }
  }

  /// The index of the last of the knots (the ones the guide was built on) that
  /// is <= x, or 0 when x is below them all.
  template <typename Container>
  std::size_t lastAtOrBelow(const Container& values, const Scalar& x) const noexcept {
    const Scalar t = (x - origin_) * perBucket_;
    // NaN and x below the knots start from the first; beyond them, from the last bucket.
    std::size_t k = 0;
    if (t >= Scalar(0) && t < Scalar(count_)) k = guide_[static_cast<std::size_t>(t)];
    if (t >= Scalar(count_)) k = guide_[count_ - 1];
    // The bucket's start may round to either side of x: walk both ways to the exact answer.
    while (k + 1 < count_ && values[k + 1] <= x) ++k;
    while (k > 0 && !(values[k] <= x)) --k;
    return k;
  }

 private:
  Scalar origin_ = Scalar(0);
  std::size_t count_ = 0;
  Scalar perBucket_ = Scalar(0);
  std::vector<std::size_t> guide_;
};

}  // namespace coopdyn
