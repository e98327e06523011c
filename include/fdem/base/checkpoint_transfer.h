// Saving and loading a checkpoint by one function per part of the state
// (doc/architecture.md, "A run").
#ifndef fdem_base_checkpoint_transfer_h
#define fdem_base_checkpoint_transfer_h

#include <fdem/base/checkpoint.h>

#include <string>

namespace fdem
{
  // One name, one place: a value goes to the checkpoint group or comes back
  // from it by the same line, so that what is saved and what is loaded
  // cannot drift apart.
  template <typename T>
  void
  transfer(const CheckpointGroup &g,
           const bool             loading,
           const std::string     &name,
           T                     &value)
  {
    if (loading)
      g.read(name, value);
    else
      g.write(name, value);
  }

} // namespace fdem

#endif
