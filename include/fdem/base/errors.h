#ifndef fdem_base_errors_h
#define fdem_base_errors_h

#include <stdexcept>

// The exceptions of fdem, one per way a run can stop, and the exit code
// main() gives each (doc/robustness.md). Bottom of the layers
// (doc/architecture.md): any file may include this, and it includes nothing
// of fdem.
namespace fdem
{
  // An error in what the user gave us (scene file, mesh, record): the run
  // stops before any work with this message.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  // A run stopped by a blow-up check (NaN or Inf in the state, an inverted
  // element, energy growth beyond the work put in, a contact overlap deeper
  // than the limit): the message says what, where, when and the likely
  // cause. The output written before the check is kept; fdem exits with 3.
  class RunError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  // An output file could not be written in full (disk full, file size
  // limit, folder removed): the message names the file and the system's
  // reason. The run stops at once; fdem exits with 5.
  class WriteError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
  // SIGINT or SIGTERM during the set-up of a run (static solve, dynamic
  // relaxation), before there is a state worth a checkpoint: the set-up
  // stops at its next iteration; fdem exits with 6.
  class Interrupted : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace fdem

#endif
