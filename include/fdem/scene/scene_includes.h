#ifndef fdem_scene_scene_includes_h
#define fdem_scene_scene_includes_h

#include <string>

namespace fdem
{
  // The text of a scene with its `include <file>` lines replaced by the
  // files they name, recursively, before deal.II's ParameterHandler sees
  // it (which would open them itself, against the working directory, and
  // recurse without end on a file that includes itself). A relative name is
  // looked for in the folder of the file that includes it, then in the
  // working directory (where scenes run from the repository root have
  // looked so far). In an included file, a relative 'Mesh file' or 'File'
  // (a record) is made absolute against that file's folder, so that a base
  // scene finds its mesh and records wherever it is included from; the top
  // file's relative names stay relative to its own folder. A missing file,
  // a cycle (the chain is named) or more than 16 levels are an InputError.
  std::string
  expand_includes(const std::string &text,
                  const std::string &folder,
                  const std::string &name);
} // namespace fdem

#endif
