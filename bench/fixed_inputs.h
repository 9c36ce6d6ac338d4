#pragma once
// The benchmarks' inputs: 4096 seeded random (frequency, strength) pairs over
// the paper model's ranges, the same in every benchmark binary.

#include <array>
#include <random>
#include <vector>

namespace stepfis::bench {

inline std::vector<std::array<double, 2>> fixedInputs() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> f(0.6, 3.0);
  std::uniform_real_distribution<double> s(2.0, 25.0);
  std::vector<std::array<double, 2>> in(4096);
  for (auto& x : in) x = {f(rng), s(rng)};
  return in;
}

}  // namespace stepfis::bench
