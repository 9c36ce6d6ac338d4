// The MATLAB .fis reader on arbitrary bytes: it returns an import or throws
// IoError; a faithful import that validates is written back with fisText and
// must read again (what the writer writes, the reader reads).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fis/evaluator.h"
#include "fis/validation.h"
#include "io/fis_file.h"
#include "io/io_error.h"

using namespace stepfis;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::FisImport imp;
  try {
    imp = io::parseFis(text, "fuzz.fis");
  } catch (const io::IoError&) {
    return 0;
  }
  if (!imp.unsupported.empty() || !fis::validate(imp.engine).ok()) return 0;
  std::string written;
  try {
    written = io::fisText(imp.engine);
  } catch (const std::invalid_argument&) {
    return 0;  // a model .fis cannot express is refused by the writer, with a reason
  }
  const io::FisImport back = io::parseFis(written, "round-trip.fis");  // throws (a finding) if not readable
  if (!back.unsupported.empty()) throw std::logic_error("the .fis written by stepfis has unsupported features");
  fis::Evaluator ev(imp.engine);
  std::vector<double> mid;
  for (const auto& v : imp.engine.inputs) mid.push_back(0.5 * (v.min + v.max));
  (void)ev.evaluate(mid);
  return 0;
}
