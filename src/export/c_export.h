#pragma once
// `stepfis export-c`: a model as one self-contained C99 header for firmware
// (no heap, no mutable state, extern "C"), in one of three variants, with
// the variant's error against the engine measured at export time and written
// into the header's comment.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "export/accuracy.h"
#include "export/lut_nodes.h"
#include "fis/engine.h"

namespace stepfis::cexport {

enum class CVariant : unsigned char {
  Exact,  // float term and rule tables, the engine's closed-form centroid in C
  Lut,    // float table of the output surface, bilinear interpolation
  Q15,    // 16-bit codes, Q16.16 inputs, integer bilinear interpolation (no FPU)
};

[[nodiscard]] std::string_view toString(CVariant variant) noexcept;
[[nodiscard]] std::optional<CVariant> parseVariant(std::string_view text) noexcept;

struct CExportOptions {
  CVariant variant = CVariant::Exact;
  int lutRows = 33;  // lut and q15: frequency samples
  int lutCols = 33;  // lut and q15: strength samples
  LutSpacing lutSpacing = LutSpacing::Vertices;  // lut and q15: where the grid nodes lie
  std::string prefix = "StepFis";
  std::string sourceName;  // shown in the comment, e.g. the model file's name
  std::string sourceHash;  // e.g. "FNV-1a 64 0123456789abcdef"; empty: "none"
  std::string exportTime;  // e.g. "2026-12-13T15:00:00Z"; the only line that differs between exports
  int randomPoints = 10000;          // measured beside the grid
  std::uint64_t seed = 0x5354455046495331ULL;  // of the random points
};

struct CExport {
  std::string header;    // the whole file
  std::string summary;   // one line: the variant and its tables
  Accuracy accuracy;     // the header against the engine, as measured
  double reportedMaxError = 0.0;  // cm, the max error as the comment states it (rounded up)
  // The header's arithmetic in C++ (the same float/integer operations), to
  // compare a compiled header with.
  std::function<float(float, float)> stepLength;
};

// The largest error against the engine an export of `variant` may have, as a
// fraction of the output range: float rounding for exact, table
// interpolation for lut and q15 (docs/firmware-export.md). Beyond it the
// export is refused.
[[nodiscard]] double errorBoundFraction(CVariant variant) noexcept;

// Throws ExportError if the model fails validation or the variant cannot
// express it (or the prefix or grid is unusable), if a constant does not fit
// its C type, or if the measured error is not finite or beyond
// errorBoundFraction(). Writes nothing.
[[nodiscard]] CExport exportC(const fis::Engine& engine, const CExportOptions& options);

// exportC() then an atomic write: a refused export, or a failed write, leaves
// an existing file as it was. Throws ExportError or io::IoError.
CExport exportCToFile(const fis::Engine& engine, const CExportOptions& options, const std::filesystem::path& out);

// The current time as "YYYY-MM-DDThh:mm:ssZ".
[[nodiscard]] std::string utcTimestamp();

}  // namespace stepfis::cexport
