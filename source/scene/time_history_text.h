// Text helpers of the time history files (source/scene/time_history.cc and
// record_reader.cc): lower case, trimming, a number as a user writes it.
#ifndef fdem_scene_time_history_text_h
#define fdem_scene_time_history_text_h

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>

namespace fdem
{
  inline std::string
  lower_case(std::string s)
  {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
      return static_cast<char>(std::tolower(c));
    });
    return s;
  }

  inline std::string
  trimmed(const std::string &s)
  {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
      return "";
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
  }

  // A number as a user would write it, e.g. "0.2" rather than "0.200000".
  inline std::string
  number(const double x)
  {
    std::ostringstream s;
    s << x;
    return s.str();
  }
} // namespace fdem

#endif
