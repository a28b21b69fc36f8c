// libFuzzer harness for the scenario parser (scripts/fuzz, docs/reliability.md): any text must
// either parse or throw pmvs::InputError; anything else (a crash, another exception, a sanitizer
// report) is a finding. A parsed scenario is also dumped back to YAML and re-parsed (ToYaml round
// trip).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pmvs::Scenario s = pmvs::ParseScenario(text, "<fuzz>");
    (void)pmvs::ToJson(s);
    const pmvs::Scenario again = pmvs::ParseScenario(pmvs::ToYaml(s), "<fuzz-roundtrip>");
    (void)again;
  } catch (const pmvs::InputError&) {
    // The expected outcome for a bad scenario.
  }
  return 0;
}
