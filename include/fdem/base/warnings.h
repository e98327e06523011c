#ifndef fdem_base_warnings_h
#define fdem_base_warnings_h

#include <functional>
#include <string>

namespace fdem
{
  // Where the library's warnings go: a run that goes on, but whose user
  // should know (a record that gives no input, a relaxation that did not
  // settle, a static solve that stopped short). By default each goes to
  // stderr as one line, "fdem: warning: <message>"; a tool or a test may
  // set its own sink, which returns the one it replaces.
  using WarningSink = std::function<void(const std::string &message)>;

  WarningSink
  set_warning_sink(WarningSink sink);

  void
  warn(const std::string &message);
} // namespace fdem

#endif
