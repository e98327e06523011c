// libFuzzer target for the scene parser: any input either parses or gives
// an fdem::InputError; any other exception, a crash, a sanitizer report or
// a hang is a finding. Built and run by tools/run_fuzzer.sh (clang), not
// part of the default build.
#include <fdem/scene/parameters.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, const std::size_t size)
{
  const std::string text(reinterpret_cast<const char *>(data), size);
  try
    {
      const auto p = fdem::Parameters::from_string(text, ".", "fuzz.prm");
      (void)p;
    }
  catch (const fdem::InputError &)
    {
    }
  return 0;
}
