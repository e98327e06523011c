#include <fdem/base/warnings.h>

#include <iostream>
#include <mutex>
#include <utility>

namespace fdem
{
  namespace
  {
    std::mutex  sink_mutex;
    WarningSink sink;
  } // namespace

  WarningSink
  set_warning_sink(WarningSink new_sink)
  {
    std::lock_guard<std::mutex> lock(sink_mutex);
    return std::exchange(sink, std::move(new_sink));
  }

  void
  warn(const std::string &message)
  {
    std::lock_guard<std::mutex> lock(sink_mutex);
    if (sink)
      sink(message);
    else
      std::cerr << "fdem: warning: " << message << "\n";
  }
} // namespace fdem
