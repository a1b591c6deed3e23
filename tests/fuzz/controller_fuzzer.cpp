// libFuzzer target for the controller loader (issue 8): any bytes either load as a controller or
// are refused with an InputError; nothing else may escape, crash or hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/controller_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  walklab::io::Json json;
  try {
    json = walklab::io::Json::parse(text);
  } catch (const walklab::io::Json::exception&) {
    return 0;  // not JSON: read_json_file turns this into an InputError
  }
  try {
    const walklab::control::Controller c = walklab::io::controller_from_json(walklab::io::Field(json, "fuzz.json"));
    // A loaded controller saves and loads back to the same file.
    const walklab::io::Json saved = walklab::io::to_json(c);
    if (walklab::io::to_json(walklab::io::controller_from_json(walklab::io::Field(saved, "again.json"))) != saved)
      __builtin_trap();
  } catch (const walklab::InputError&) {
  }
  return 0;
}
