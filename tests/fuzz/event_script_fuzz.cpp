// libFuzzer harness: the event script parser (sim_node/io/event_script.*) and the `key` option
// (parse_key_option). Byte 0 chooses: even, the rest is a script; odd, the rest is a key option.
// A parsed script is used as sim_node uses it: tether indices checked, fingerprint, events
// popped in time order and request events applied.
// Property: the only error is EventScriptError, and a script's error names the script.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "fuzz_util.hpp"
#include "io/event_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const char* const source = "fuzz_input.ves";
  if (data[0] & 1) {
    try {
      (void)ves::io::parse_key_option(text);
    } catch (const ves::io::EventScriptError& e) {
      ves::fuzz::require_mentions(e.what(), "key");
    }
    return 0;
  }
  try {
    ves::io::EventScript script = ves::io::parse_event_script_string(text, source);
    (void)script.fingerprint();
    try {
      script.check_tether_indices(12);
    } catch (const ves::io::EventScriptError& e) {
      ves::fuzz::require_mentions(e.what(), source);
    }
    ves::io::UserRequestState requests;
    for (const ves::io::Event& event : script.pop_due(std::numeric_limits<double>::infinity())) {
      (void)ves::io::apply_request_event(event, requests);
    }
  } catch (const ves::io::EventScriptError& e) {
    ves::fuzz::require_mentions(e.what(), source);
  }
  return 0;
}
