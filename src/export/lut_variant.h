#pragma once
// The "lut" C variant: the engine's output surface sampled on a rows x cols
// grid (rows over frequency, columns over strength) as a float table, with
// bilinear interpolation. Any model with two inputs fits, whatever its terms
// or defuzzifier. The nodes are evenly spaced (the cell is found by one
// multiply, the table holds the surface's samples) or, by default, on the
// input terms' vertices and spread by the error, with minimax-fitted values
// (lut_nodes.h; the header then holds the node arrays and finds the cell by
// binary search). stepLength() is the header's arithmetic in C++.

#include <string>
#include <vector>

#include "export/c_ranges.h"
#include "export/c_text.h"
#include "export/lut_nodes.h"
#include "fis/engine.h"

namespace stepfis::cexport {

// The engine's output at the evenly spaced grid nodes, row-major; shared with the q15 variant.
[[nodiscard]] std::vector<double> sampleSurface(const fis::Engine& engine, int rows, int cols);
// The engine's output at the given nodes (frequency x strength), row-major.
[[nodiscard]] std::vector<double> sampleSurface(const fis::Engine& engine, const std::vector<double>& frequencies,
                                                const std::vector<double>& strengths);
// Throws ExportError unless 2 <= rows, cols <= 1025.
void checkGrid(int rows, int cols);

class LutVariant {
 public:
  LutVariant(const fis::Engine& engine, int rows, int cols, LutSpacing spacing = LutSpacing::Vertices);

  [[nodiscard]] float stepLength(float frequencyHz, float strengthG) const noexcept;
  [[nodiscard]] std::string cCode(const CNames& names) const;
  [[nodiscard]] std::string summary() const;
  // The nodes as the header holds them (Hz, g), widened.
  [[nodiscard]] std::vector<double> frequencyNodes() const;
  [[nodiscard]] std::vector<double> strengthNodes() const;

 private:
  CRanges ranges_;
  int rows_;
  int cols_;
  LutSpacing spacing_;
  bool fitted_ = false;  // the table holds minimax-fitted values (holdsFittedValues), not samples
  float frequencyScale_ = 0.0f;  // rows per Hz (uniform)
  float strengthScale_ = 0.0f;   // columns per g (uniform)
  std::vector<float> frequencyNodes_;  // Hz, ascending (vertices)
  std::vector<float> strengthNodes_;   // g (vertices)
  std::vector<float> table_;  // cm, row-major
};

// Binary search: the largest i <= nodes.size() - 2 with nodes[i] <= x (x within the nodes).
// The header's $PFindCell() does the same.
[[nodiscard]] int findCell(const float* nodes, int count, float x) noexcept;

}  // namespace stepfis::cexport
