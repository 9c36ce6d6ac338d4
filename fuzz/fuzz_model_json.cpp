// The stepfis-fis/1 JSON model reader on arbitrary bytes: it either returns a
// model that validates, evaluates and survives a save/read round trip, or
// throws IoError. Anything else (another exception, a crash, a sanitizer
// report) is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "fis/evaluator.h"
#include "io/io_error.h"
#include "io/model_file.h"

using namespace stepfis;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fis::Engine engine;
  try {
    engine = io::parseModelJson(text, "fuzz.json");
  } catch (const io::IoError&) {
    return 0;
  }
  io::validateLoaded(engine, "fuzz.json");  // what parseModelJson accepted must validate
  const fis::Engine back = io::parseModelJson(io::modelToJson(engine), "round-trip.json");
  if (!(back == engine)) throw std::logic_error("the JSON round trip changed the model");
  fis::Evaluator ev(engine);
  std::vector<double> mid;
  for (const auto& v : engine.inputs) mid.push_back(0.5 * (v.min + v.max));
  (void)ev.evaluate(mid);
  return 0;
}
