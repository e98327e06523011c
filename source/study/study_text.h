// Text helpers of the study files (source/study/study*.cc): trimming and
// splitting entries, numbers as text (exact, or to 9 digits) and CSV
// quoting.
#ifndef fdem_study_study_text_h
#define fdem_study_study_text_h

#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace fdem::study
{
  inline std::string
  trim(const std::string &s)
  {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
      return "";
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
  }

  inline std::vector<std::string>
  split(const std::string &s, const char sep)
  {
    std::vector<std::string> out;
    std::string              item;
    std::istringstream       in(s);
    while (std::getline(in, item, sep))
      if (!trim(item).empty())
        out.push_back(trim(item));
    return out;
  }

  // The user's part of a deal.II ParameterHandler exception: the text
  // after "Additional information:", without the stack trace, on one line.
  inline std::string
  parse_message(const std::exception &e)
  {
    std::string msg  = e.what();
    const auto  info = msg.find("Additional information:");
    if (info != std::string::npos)
      msg = msg.substr(info + 23);
    const auto stack = msg.find("Stacktrace");
    if (stack != std::string::npos)
      msg = msg.substr(0, stack);
    std::string line;
    for (const char c : msg)
      if (c != '\n')
        line += c;
    return trim(line);
  }

  // A number as text that reads back to the same double.
  inline std::string
  exact(const double x)
  {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", x);
    return buf;
  }

  inline std::string
  num(const double x)
  {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.9g", x);
    return buf;
  }

  inline std::string
  quoted(const std::string &s)
  {
    if (s.find_first_of(",\"\n") == std::string::npos)
      return s;
    std::string q = "\"";
    for (const char c : s)
      {
        if (c == '"')
          q += '"';
        q += c == '\n' ? ' ' : c;
      }
    return q + "\"";
  }
} // namespace fdem::study

#endif
