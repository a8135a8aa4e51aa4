// libFuzzer target for the guarded YAML loader (pre-scan + yaml-cpp): any text must load or throw
// InputError; nothing may crash or overflow the stack (depth and aliases are bounded first).
#include <cstddef>
#include <cstdint>
#include <string>

#include "graspkit/models/error.hpp"
#include "graspkit/models/yaml_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    graspkit::LoadYamlString(text, "fuzz.yaml");
  } catch (const graspkit::InputError&) {
  }
  return 0;
}
