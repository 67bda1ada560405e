// libFuzzer harness: the level loader (JSON parse, schema, semantics, a hand-written plan's
// parse) on arbitrary bytes. Bad input must be an InputError, one line: anything else
// thrown, a crash, a sanitizer report or a hang is a bug. `make fuzz` runs it.
#include "edi/engine/errors.hpp"
#include "edi/engine/level_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)edi::engine::load_level_text(text, "fuzz.json");
  } catch (const edi::engine::InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();  // one line, always
  }
  return 0;
}
