// libFuzzer target for the checkpoint reader: the input, written to a
// file, is opened as a checkpoint and its scene read, as `fdem --restart`
// does first; any input either reads or gives an fdem::InputError (a
// damaged file is refused by its seal before HDF5 reads it); any other
// exception, a crash, a sanitizer report or a hang is a finding. Seeded
// with a real checkpoint by tools/run_fuzzer.sh (clang), not part of the
// default build.
#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>
#include <fdem/scene/parameters.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, const std::size_t size)
{
  static const std::string file =
    "/tmp/fdem_checkpoint_fuzz_" + std::to_string(::getpid()) + ".h5";
  std::ofstream(file, std::ios::binary)
    .write(reinterpret_cast<const char *>(data), size);
  try
    {
      const auto p = fdem::checkpoint_parameters(file);
      (void)p;
    }
  catch (const fdem::InputError &)
    {
    }
  return 0;
}
