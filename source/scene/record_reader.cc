// Records read from files (PEER AT2, CSV of time and value) and the velocity
// history of a ground motion made from its spec (expression or record).
#include <fdem/scene/time_history.h>

#include "time_history_text.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdem
{
  namespace
  {
    // Parses a whole token as a number. Fortran double-precision exponents
    // ("1.0D-03") are accepted, as some older record files use them.
    bool
    parse_number(std::string token, double &value)
    {
      std::replace(token.begin(), token.end(), 'D', 'E');
      std::replace(token.begin(), token.end(), 'd', 'e');
      const char *begin = token.c_str();
      char       *end   = nullptr;
      value             = std::strtod(begin, &end);
      return end != begin && *end == '\0' && std::isfinite(value);
    }

    // Reads the number after "KEY" and an optional '=' in a header line,
    // e.g. "NPTS=   5372," or "DT= .01000 SEC". Returns false if the key or
    // the number is missing.
    bool
    keyed_number(const std::string &line, const std::string &key, double &value)
    {
      const std::string upper = [&] {
        std::string u = line;
        std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) {
          return static_cast<char>(std::toupper(c));
        });
        return u;
      }();
      const auto at = upper.find(key);
      if (at == std::string::npos)
        return false;
      std::size_t p = at + key.size();
      while (p < line.size() && (line[p] == ' ' || line[p] == '\t'))
        ++p;
      if (p >= line.size() || line[p] != '=')
        return false;
      ++p;
      const char *begin = line.c_str() + p;
      char       *end   = nullptr;
      value             = std::strtod(begin, &end);
      return end != begin && std::isfinite(value);
    }

    // Splits a line at white space and commas (and semicolons).
    std::vector<std::string>
    split_fields(const std::string &line)
    {
      std::vector<std::string> fields;
      std::string              current;
      for (const char c : line)
        {
          if (c == ',' || c == ';' ||
              std::isspace(static_cast<unsigned char>(c)))
            {
              if (!current.empty())
                fields.push_back(current);
              current.clear();
            }
          else
            current += c;
        }
      if (!current.empty())
        fields.push_back(current);
      return fields;
    }
  } // namespace


  TimeHistory
  TimeHistory::from_at2_file(const std::string &file,
                             const double       scale,
                             const Units        units)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error(file + ": cannot open the AT2 record file");

    std::string header[4];
    for (unsigned int i = 0; i < 4; ++i)
      if (!std::getline(in, header[i]))
        throw std::runtime_error(
          file + ": an AT2 file starts with 4 header lines, but the file has " +
          std::to_string(i) + " lines");

    // Line 4: "NPTS= 5372, DT= .0100 SEC" (NGA), or in the older PEER
    // format "5372 0.0100 NPTS, DT".
    double npts_value = 0.0, dt = 0.0;
    bool   have_header = keyed_number(header[3], "NPTS", npts_value) &&
                       keyed_number(header[3], "DT", dt);
    if (!have_header)
      {
        const auto fields = split_fields(header[3]);
        have_header       = fields.size() >= 2 &&
                      parse_number(fields[0], npts_value) &&
                      parse_number(fields[1], dt);
      }
    if (!have_header || !(npts_value >= 1.0) ||
        npts_value != std::floor(npts_value) || !(dt > 0.0))
      throw std::runtime_error(
        file +
        ": header line 4 should read 'NPTS= <number of points>, DT= <time "
        "step> SEC' with NPTS >= 1 and DT > 0, but reads '" +
        trimmed(header[3]) + "'");
    // A count beyond any record (1e8 points of 0.005 s are 6 days) is a
    // damaged header; refused before the cast, which would be undefined
    // for a count beyond the range of size_t (found by the record fuzzer).
    if (npts_value > 1e8)
      throw std::runtime_error(
        file + ": header line 4 gives NPTS = " + trimmed(header[3]) +
        ", more points than any record holds (at most 1e8): the header is "
        "damaged");
    const auto npts = static_cast<std::size_t>(npts_value);

    const double        factor = scale * si_factor(units);
    std::vector<double> values;
    // The header's count is not trusted for memory: a value takes at least
    // two bytes of the file (a digit and a separator), so a 60-byte file
    // claiming 6.8e7 points reserved 542 MB (found by the record fuzzer).
    std::error_code ec;
    const auto      bytes = std::filesystem::file_size(file, ec);
    values.reserve(ec ? std::min<std::size_t>(npts, 1 << 20) :
                        std::min<std::size_t>(npts, bytes / 2 + 1));
    std::string  line;
    unsigned int line_number = 4;
    while (std::getline(in, line))
      {
        ++line_number;
        for (const auto &token : split_fields(line))
          {
            double v;
            if (!parse_number(token, v))
              throw std::runtime_error(file + ": line " +
                                       std::to_string(line_number) + ": '" +
                                       token + "' is not a number");
            values.push_back(factor * v);
          }
      }
    if (values.size() != npts)
      throw std::runtime_error(
        file + ": header says NPTS=" + std::to_string(npts) + " but " +
        std::to_string(values.size()) + " values were read");
    return from_samples(0.0, dt, std::move(values));
  }



  TimeHistory
  TimeHistory::from_csv_file(const std::string &file,
                             const double       scale,
                             const Units        units)
  {
    std::ifstream in(file);
    if (!in)
      throw std::runtime_error(file + ": cannot open the CSV record file");

    const double        factor = scale * si_factor(units);
    std::vector<double> times, values;
    std::string         line;
    unsigned int        line_number = 0;
    bool                first_line  = true;
    while (std::getline(in, line))
      {
        ++line_number;
        const auto hash = line.find('#');
        if (hash != std::string::npos)
          line.erase(hash);
        const auto fields = split_fields(line);
        if (fields.empty())
          continue;
        double     t, v;
        const bool numeric = fields.size() == 2 && parse_number(fields[0], t) &&
                             parse_number(fields[1], v);
        if (!numeric)
          {
            // The first non-comment line may name the columns.
            if (first_line && !parse_number(fields[0], t))
              {
                first_line = false;
                continue;
              }
            throw std::runtime_error(
              file + ": line " + std::to_string(line_number) +
              ": expected two numbers 't, value', but read '" + trimmed(line) +
              "'");
          }
        first_line = false;
        if (!times.empty() && !(t > times.back()))
          throw std::runtime_error(
            file + ": line " + std::to_string(line_number) +
            ": the time must increase, but t = " + fields[0] +
            " follows t = " + number(times.back()));
        times.push_back(t);
        values.push_back(factor * v);
      }
    if (times.size() < 2)
      throw std::runtime_error(file +
                               ": expected at least two rows 't, value', "
                               "but read " +
                               std::to_string(times.size()));
    return from_samples(std::move(times), std::move(values));
  }



  TimeHistory
  make_velocity_history(const TimeHistorySpec &spec,
                        const std::string     &base_dir)
  {
    const std::string type     = lower_case(trimmed(spec.type));
    const std::string quantity = lower_case(trimmed(spec.quantity));
    if (quantity != "velocity" && quantity != "acceleration")
      throw std::runtime_error("time history: unknown quantity '" +
                               spec.quantity +
                               "': expected velocity or acceleration");
    const bool acceleration = (quantity == "acceleration");

    Units units;
    if (!trimmed(spec.units).empty())
      units = units_from_string(spec.units);
    else if (type == "at2")
      units = Units::g;
    else
      units = acceleration ? Units::meter_per_second_squared :
                             Units::meter_per_second;
    if (is_acceleration(units) != acceleration)
      throw std::runtime_error(
        "time history: units '" + to_string(units) + "' are those of " +
        (is_acceleration(units) ? "an acceleration" : "a velocity") +
        ", but the quantity is " + quantity);

    const auto resolved = [&]() {
      if (trimmed(spec.file).empty())
        throw std::runtime_error("time history of type " + spec.type +
                                 ": no file given");
      const std::filesystem::path path(spec.file);
      if (path.is_absolute() || base_dir.empty())
        return path.string();
      return (std::filesystem::path(base_dir) / path).string();
    };

    TimeHistory history;
    if (type == "expression")
      {
        history = TimeHistory::from_expression(spec.expression)
                    .scaled(spec.scale * si_factor(units));
        if (acceleration)
          {
            if (!(spec.sample_dt > 0.0) || !(spec.end_time > spec.sample_dt) ||
                !(spec.end_time / spec.sample_dt <= 1e8))
              throw std::runtime_error(
                "time history: an acceleration expression is sampled before "
                "it is integrated, so it needs a sample interval > 0 and an "
                "end time > the interval, with at most 1e8 samples, but they "
                "are " +
                number(spec.sample_dt) + " s and " + number(spec.end_time) +
                " s");
            const auto n = static_cast<unsigned int>(std::floor(
                             spec.end_time / spec.sample_dt + 1e-9)) +
                           1;
            history = history.sampled(0.0, spec.sample_dt, n);
          }
      }
    else if (type == "at2")
      history = TimeHistory::from_at2_file(resolved(), spec.scale, units);
    else if (type == "csv")
      history = TimeHistory::from_csv_file(resolved(), spec.scale, units);
    else
      throw std::runtime_error("time history: unknown type '" + spec.type +
                               "': expected expression, AT2 or CSV");

    return acceleration ?
             history.baseline_corrected_velocity_from_acceleration() :
             history;
  }
} // namespace fdem
