#pragma once
// The "q15" C variant, for cores without an FPU: the engine's output surface
// on a rows x cols grid as unsigned 16-bit codes (step length = base + code,
// in cm * 2^fractionBits), inputs in Q16.16, cell positions and weights in
// Q15, integer bilinear interpolation (32-bit, one 64-bit multiply per input).
// A float entry point converts once. The nodes are evenly spaced or, by
// default, on the input terms' vertices and spread by the error, with
// minimax-fitted values (lut_nodes.h): the header then holds them in Q16.16
// with a Q15 scale per cell and finds the cell by binary search.
// stepLengthFixed() and stepLength() are the header's arithmetic in C++ (bit
// for bit: integers only).

#include <cstdint>
#include <string>
#include <vector>

#include "export/c_ranges.h"
#include "export/c_text.h"
#include "export/lut_nodes.h"
#include "fis/engine.h"

namespace stepfis::cexport {

class Q15Variant {
 public:
  // Throws ExportError if an input range does not fit Q16.16 (|x| < 16384) or
  // the output range does not fit 16-bit codes.
  Q15Variant(const fis::Engine& engine, int rows, int cols, LutSpacing spacing = LutSpacing::Vertices);

  [[nodiscard]] std::int32_t stepLengthFixed(std::int32_t frequencyQ16, std::int32_t strengthQ16) const noexcept;
  [[nodiscard]] float stepLength(float frequencyHz, float strengthG) const noexcept;
  [[nodiscard]] int fractionBits() const noexcept { return fractionBits_; }
  [[nodiscard]] std::string cCode(const CNames& names) const;
  [[nodiscard]] std::string summary() const;
  // The nodes as the header holds them (Q16.16 / 65536: Hz, g).
  [[nodiscard]] std::vector<double> frequencyNodes() const;
  [[nodiscard]] std::vector<double> strengthNodes() const;

 private:
  struct Axis {
    std::int32_t minQ16;  // range ends, x * 65536 rounded
    std::int32_t maxQ16;
    std::uint64_t scale;  // 2^47 (samples - 1) / (maxQ16 - minQ16): Q16 offset -> Q15 cell position, >> 32
    std::vector<std::int32_t> nodesQ16;    // vertices spacing: x * 65536 rounded, ascending
    std::vector<std::uint64_t> cellScale;  // vertices spacing: 2^47 / (node[i + 1] - node[i]), per cell
  };
  // nodes: null for evenly spaced ones.
  static Axis axisOf(const fis::Variable& v, int samples, const std::vector<double>* nodes);
  static std::uint32_t positionQ15(const Axis& a, std::int32_t xQ16) noexcept;
  static std::vector<double> nodesOf(const Axis& a, int samples);

  CRanges ranges_;
  int rows_;
  int cols_;
  LutSpacing spacing_;
  bool fitted_ = false;  // the codes hold minimax-fitted values (holdsFittedValues), not samples
  Axis frequency_{};
  Axis strength_{};
  int fractionBits_ = 0;
  std::int32_t base_ = 0;          // cm * 2^fractionBits
  std::vector<std::uint16_t> codes_;  // row-major
};

}  // namespace stepfis::cexport
