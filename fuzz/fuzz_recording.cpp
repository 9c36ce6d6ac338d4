// The recording reader (sidecar + CSV) on arbitrary bytes, in memory: the
// input is "sidecar JSON \0 CSV" (without a NUL, all of it is the CSV under a
// fixed valid sidecar). It returns a recording or throws IoError; the checks
// the chain runs on a read recording must not fail on it.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/io_error.h"
#include "io/recording_reader.h"
#include "signal/plausibility.h"

using namespace stepfis;

namespace {
constexpr std::string_view kSidecar =
    R"({"format": "stepfis-trial/1", "subject": "fuzz", "kind": "free", "sample_rate_hz": 100})";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const auto nul = all.find('\0');
  const std::string_view json = nul == std::string_view::npos ? kSidecar : all.substr(0, nul);
  const std::string_view csv = nul == std::string_view::npos ? all : all.substr(nul + 1);
  io::Recording rec;
  try {
    rec = io::parseRecording(csv, json, "fuzz.csv", "fuzz.json");
  } catch (const io::IoError&) {
    return 0;
  }
  (void)signal::checkUnitPlausibility(rec.samples, rec.info.sampleRateHz.value_or(100.0), {});
  return 0;
}
