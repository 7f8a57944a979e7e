// Fuzz harness: the teleop key script (`cartrailer teleop --script "0.5:w
// 1:a ..."`): ParseKeyScript, then the ScriptedKeys source the teleop loop
// polls, polled at every event's time. Bad input must end in
// cartrailer::Error; anything else is a finding (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/runtime.h"

namespace ct = cartrailer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<ct::ScriptedKey> events = ct::ParseKeyScript(text);
    ct::ScriptedKeys keys(events);
    // Every event comes out once, in order, at its time (times are
    // non-decreasing: ParseKeyScript checks them).
    for (const ct::ScriptedKey& e : events) {
      ct::fuzz::Check(keys.Poll(e.time) == e.key, "ScriptedKeys returned a key out of order");
    }
    ct::fuzz::Check(keys.Poll(1e300) == ct::Key::kNone, "ScriptedKeys returned a key after the last one");
  } catch (const ct::Error&) {
    // Bad input, refused as documented.
  }
  return 0;
}
