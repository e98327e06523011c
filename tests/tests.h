// Small helpers shared by the deal.II-style tests: every test writes its
// deterministic scalars to a file named "output" in the working directory,
// which the test driver compares to <name>.output with numdiff.
#ifndef fdem_tests_tests_h
#define fdem_tests_tests_h

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace fdem_test
{
  // Writes lines into ./output. A physics check writes the value, the
  // reference, the error and the verdict; values are rounded to a few
  // significant digits so that round-off does not change the file.
  class Log
  {
  public:
    Log()
      : out("output")
    {}

    // Relative check: |value - reference| <= tol * |reference|.
    bool
    check_relative(const std::string &what,
                   const double       value,
                   const double       reference,
                   const double       tol)
    {
      const double err = std::abs(value - reference) /
                         std::max(std::abs(reference), 1e-300);
      return write(what, value, reference, err, tol, err <= tol);
    }

    // Absolute check: |value - reference| <= tol.
    bool
    check_absolute(const std::string &what,
                   const double       value,
                   const double       reference,
                   const double       tol)
    {
      const double err = std::abs(value - reference);
      return write(what, value, reference, err, tol, err <= tol);
    }

    // A bound: value <= limit.
    bool
    check_below(const std::string &what, const double value, const double limit)
    {
      const bool ok = value <= limit;
      std::printf("%s: value %.9g limit %.9g %s\n", what.c_str(), value, limit,
                  ok ? "ok" : "FAILED");
      out << what << ": " << (ok ? "below " : "ABOVE ") << round(limit)
          << (ok ? " : ok" : " : FAILED (" + round(value) + ")") << "\n";
      return ok;
    }

    // A yes/no fact.
    bool
    check_true(const std::string &what, const bool ok)
    {
      out << what << ": " << (ok ? "yes : ok" : "no : FAILED") << "\n";
      return ok;
    }

    void
    line(const std::string &s)
    {
      out << s << "\n";
    }

    static std::string
    round(const double v, const int digits = 3)
    {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
      return buf;
    }

    std::ofstream out;

  private:
    bool
    write(const std::string &what,
          const double       value,
          const double       reference,
          const double       err,
          const double       tol,
          const bool         ok)
    {
      std::printf("%s: value %.9g reference %.9g error %.3g tolerance %.3g %s\n",
                  what.c_str(), value, reference, err, tol, ok ? "ok" : "FAILED");
      // The stored output holds the reference and the verdict; the measured
      // value and error go in only on failure, so that round-off changes in
      // the value do not make a passing test differ from its output file.
      out << what << ": reference " << round(reference, 4) << ", tolerance "
          << round(tol, 2);
      if (ok)
        out << " : ok\n";
      else
        out << " : FAILED (value " << round(value, 6) << ", error "
            << round(err, 3) << ")\n";
      return ok;
    }
  };
} // namespace fdem_test

#endif
