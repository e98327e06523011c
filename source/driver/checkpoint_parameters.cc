// The scene a checkpoint was written by, read without building it (for
// `fdem --restart checkpoint.h5` without a scene file). A file of its own:
// the checkpoint fuzzer links it with the parser alone.
#include <fdem/base/checkpoint.h>
#include <fdem/driver/simulation.h>
#include <fdem/scene/parameters.h>

#include <string>

namespace fdem
{
  Parameters
  checkpoint_parameters(const std::string &file)
  {
    const auto  f = CheckpointFile::open(file);
    const auto  g = f.root().group("scene");
    std::string text, base_dir, name;
    g.read("parameters", text);
    g.read("base directory", base_dir);
    g.read("scene file", name);
    return Parameters::from_string(text,
                                   base_dir,
                                   file + " (scene " + name + ")");
  }
} // namespace fdem
