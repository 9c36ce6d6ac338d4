// The subject profile reader on arbitrary bytes: a profile or an IoError; a
// profile that was read is written (profileText) and must read back the same.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "io/io_error.h"
#include "io/json_fields.h"
#include "io/subject_profile.h"

using namespace stepfis;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::SubjectProfile p;
  try {
    p = io::parseProfile(io::parseJsonText(text, "fuzz.json"), "fuzz.json");
  } catch (const io::IoError&) {
    return 0;
  }
  const std::string written = io::profileText(p, "fuzz.json");
  const io::SubjectProfile back = io::parseProfile(io::parseJsonText(written, "round-trip.json"), "round-trip.json");
  if (back.id != p.id || back.trials != p.trials || back.model != p.model || !(back.calibration == p.calibration))
    throw std::logic_error("the profile round trip changed the profile");
  return 0;
}
