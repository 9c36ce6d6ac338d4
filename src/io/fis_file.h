#pragma once
// MATLAB .fis import and export ([System], [Input1..], [Output1], [Rules]).

#include <string>
#include <string_view>
#include <vector>

#include "fis/engine.h"

namespace stepfis::io {

struct FisImport {
  fis::Engine engine;
  // What the file asks for that stepfis cannot represent exactly, one line
  // each, naming the section and key (e.g. "[System] ImpMethod='prod'").
  // Empty when the import is faithful.
  std::vector<std::string> unsupported;
};

// Throws IoError (file, line) on syntax errors. Unsupported features are
// reported in FisImport::unsupported, never silently dropped.
[[nodiscard]] FisImport parseFis(std::string_view text, const std::string& sourceName);
// Text that loads in MATLAB and in Octave's fuzzy-logic-toolkit; MATLAB
// evaluates it like the engine's centroid-sampled mode at 101 points, the
// toolkit like centroid-sampled-trapz. The model's own defuzzifier (any mode)
// is kept in a "% stepfis:" comment, so parseFis() restores it. Throws
// std::invalid_argument if the model cannot be expressed (e.g. a vertical
// edge inside a range).
[[nodiscard]] std::string fisText(const fis::Engine& engine);

}  // namespace stepfis::io
