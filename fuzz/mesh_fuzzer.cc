// libFuzzer target for the mesh reader: the input, written to a .msh file,
// is read through Gmsh as a scene's mesh; any input either reads or gives
// an fdem::InputError; any other exception, a crash, a sanitizer report or
// a hang is a finding (in our reader: Gmsh itself is not instrumented).
// Built and run by tools/run_fuzzer.sh (clang), not part of the default
// build.
#include <fdem/scene/mesh_reader.h>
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
    "/tmp/fdem_mesh_fuzz_" + std::to_string(::getpid()) + ".msh";
  std::ofstream(file, std::ios::binary)
    .write(reinterpret_cast<const char *>(data), size);
  try
    {
      const auto mesh = fdem::SceneMesh::read(file, 100000);
      (void)mesh;
    }
  catch (const fdem::InputError &)
    {
    }
  return 0;
}
