// The parameter file of `fdem --synthetic-record`, the AT2 and CSV writers
// and the command itself.
#include <fdem/analysis/intensity_measures.h>
#include <fdem/base/errors.h>
#include <fdem/study/synthetic_record_file.h>

#include <deal.II/base/parameter_handler.h>

#include "study_text.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>

namespace fdem::study
{
  namespace fs = std::filesystem;
  using dealii::ParameterHandler;
  namespace Patterns = dealii::Patterns;

  namespace
  {
    void
    declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Synthetic record");
      prm.declare_entry("Spectrum",
                        "EC8 type 1",
                        Patterns::Selection("EC8 type 1|EC8 type 2"),
                        "Target: the horizontal elastic spectrum of EN "
                        "1998-1, sec. 3.2.2.2, type 1 or type 2.");
      prm.declare_entry("Ground type",
                        "B",
                        Patterns::Selection("A|B|C|D|E"),
                        "Ground type of EN 1998-1, table 3.1 (sets S, T_B, "
                        "T_C, T_D).");
      prm.declare_entry("Design ground acceleration",
                        "0.3",
                        Patterns::Double(1e-3, 3),
                        "a_g on type A ground [g].");
      prm.declare_entry("Damping ratio",
                        "0.05",
                        Patterns::Double(0, 0.5),
                        "Damping ratio of the target spectrum and of the "
                        "matching [-] (eta = sqrt(10 / (5 + 100 xi)) >= "
                        "0.55).");
      prm.declare_entry("Duration",
                        "20",
                        Patterns::Double(1, 600),
                        "Length of the record [s].");
      prm.declare_entry("Strong motion duration",
                        "10",
                        Patterns::Double(0.1, 600),
                        "Plateau of the Jennings envelope [s] (EN 1998-1, "
                        "3.2.3.1.2(4): at least 10 s); less than Duration.");
      prm.declare_entry("Time step",
                        "0.01",
                        Patterns::Double(1e-4, 0.05),
                        "Sampling interval of the record [s]; at most a "
                        "quarter of the smallest matched period.");
      prm.declare_entry("Seed",
                        "1",
                        Patterns::List(Patterns::Integer(0), 1),
                        "Comma-separated seeds of the noise: one record "
                        "each.");
      prm.declare_entry("Output file",
                        "synthetic_s{seed}.AT2",
                        Patterns::Anything(),
                        "The AT2 file (in g, relative to this file's "
                        "folder); '{seed}' is replaced by the seed. A CSV "
                        "of target and achieved spectrum goes beside it, "
                        "'.AT2' replaced by '_spectrum.csv'.");
      prm.declare_entry("Period range",
                        "0.05, 3",
                        Patterns::List(Patterns::Double(1e-3, 20), 2, 2),
                        "Smallest and largest period matched [s].");
      prm.declare_entry("Number of periods",
                        "80",
                        Patterns::Integer(2, 400),
                        "Wavelets per correction; the spectrum is judged at "
                        "4 times as many log-spaced periods.");
      prm.declare_entry("Tolerance",
                        "0.05",
                        Patterns::Double(0.001, 1),
                        "Matching stops once |S_a / target - 1| is below "
                        "this at every judged period [-].");
      prm.declare_entry("Maximum iterations",
                        "60",
                        Patterns::Integer(1, 10000),
                        "Of the time-domain matching; the best record "
                        "found is kept.");
      prm.leave_subsection();
    }

    // Parses strictly; deal.II's message without its stack trace.
    void
    parse(ParameterHandler &prm, const std::string &file)
    {
      std::ifstream in(file);
      if (!in)
        throw InputError(file + ": cannot open the synthetic record file");
      try
        {
          prm.parse_input(in, file, "", false);
        }
      catch (const std::exception &e)
        {
          throw InputError(file + ": " + parse_message(e));
        }
    }
  } // namespace

  SyntheticRecordParameters
  SyntheticRecordParameters::from_file(const std::string &file)
  {
    ParameterHandler prm;
    declare(prm);
    parse(prm, file);
    SyntheticRecordParameters p;
    p.file = file;
    prm.enter_subsection("Synthetic record");
    p.spectrum      = analysis::spectrum_type_from_string(prm.get("Spectrum"));
    p.ground        = analysis::ground_type_from_string(prm.get("Ground type"));
    p.ag_in_g       = prm.get_double("Design ground acceleration");
    auto &s         = p.settings;
    s.damping_ratio = prm.get_double("Damping ratio");
    s.duration      = prm.get_double("Duration");
    s.strong_motion_duration = prm.get_double("Strong motion duration");
    s.time_step              = prm.get_double("Time step");
    for (const auto &seed : split(prm.get("Seed"), ','))
      p.seeds.push_back(std::stoul(seed));
    p.output_file    = trim(prm.get("Output file"));
    const auto range = split(prm.get("Period range"), ',');
    s.period_min     = std::stod(range[0]);
    s.period_max     = std::stod(range[1]);
    s.n_periods      = prm.get_integer("Number of periods");
    s.tolerance      = prm.get_double("Tolerance");
    s.max_iterations = prm.get_integer("Maximum iterations");
    prm.leave_subsection();

    const auto where = [&](const std::string &entry) {
      return file + ": entry 'Synthetic record/" + entry + "'";
    };
    if (!(s.strong_motion_duration < s.duration))
      throw InputError(where("Strong motion duration") +
                       " must be less than 'Duration'");
    if (!(s.period_max > s.period_min))
      throw InputError(where("Period range") +
                       ": expected the smallest period, then a larger one");
    if (!(s.period_min >= 4 * s.time_step))
      throw InputError(where("Time step") +
                       " must be at most a quarter of the smallest period "
                       "of 'Period range'");
    if (p.seeds.size() > 1 && p.output_file.find("{seed}") == std::string::npos)
      throw InputError(where("Output file") +
                       " needs '{seed}' for more than one seed");
    if (p.output_file.empty())
      throw InputError(where("Output file") + " is empty");
    return p;
  }

  std::string
  SyntheticRecordParameters::output_for(const unsigned int seed) const
  {
    std::string name = output_file;
    const auto  at   = name.find("{seed}");
    if (at != std::string::npos)
      name.replace(at, 6, std::to_string(seed));
    const fs::path path(name);
    if (path.is_absolute())
      return name;
    return (fs::absolute(file).parent_path() / path).lexically_normal();
  }

  void
  write_at2(const std::string &file,
            const TimeHistory &a,
            const std::string &title,
            const std::string &description)
  {
    std::FILE *f = std::fopen(file.c_str(), "w");
    if (!f)
      throw WriteError(file + ": cannot write the AT2 file");
    const auto &v = a.sample_values();
    std::fprintf(f, "%s\n%s\n", title.c_str(), description.c_str());
    std::fprintf(f, "ACCELERATION TIME HISTORY IN UNITS OF G\n");
    std::fprintf(f, "NPTS= %zu, DT= %.6f SEC\n", v.size(), a.sample_dt());
    for (std::size_t i = 0; i < v.size(); ++i)
      std::fprintf(f,
                   "%16.7E%s",
                   v[i] / standard_gravity,
                   (i % 5 == 4 || i + 1 == v.size()) ? "\n" : "");
    if (std::fclose(f) != 0)
      throw WriteError(file + ": writing the AT2 file failed");
  }

  namespace
  {
    // Target and achieved spectrum [g] at 200 log-spaced periods over the
    // matched band, measured on the record as read back from its AT2 file
    // (what a study sees, after the 8 digits of the file).
    void
    write_spectrum_csv(const std::string                       &file,
                       const TimeHistory                       &record,
                       const analysis::DesignSpectrum          &target,
                       const analysis::SyntheticRecordSettings &s)
    {
      std::ofstream out(file);
      const auto    periods =
        analysis::log_spaced_periods(s.period_min, s.period_max, 200);
      const auto sp =
        analysis::response_spectrum(record, periods, s.damping_ratio);
      out << "period_s,target_g,achieved_g,ratio\n";
      for (std::size_t i = 0; i < periods.size(); ++i)
        out << periods[i] << "," << target(periods[i]) / standard_gravity << ","
            << sp[i].psa / standard_gravity << ","
            << sp[i].psa / target(periods[i]) << "\n";
      if (!out)
        throw WriteError(file + ": cannot write the spectrum CSV");
    }

    // The largest |S_a / target - 1| at n log-spaced periods over [lo, hi].
    double
    max_error(const TimeHistory              &record,
              const analysis::DesignSpectrum &target,
              const double                    lo,
              const double                    hi,
              const double                    zeta)
    {
      const auto periods = analysis::log_spaced_periods(lo, hi, 200);
      const auto sp      = analysis::response_spectrum(record, periods, zeta);
      double     e       = 0;
      for (std::size_t i = 0; i < periods.size(); ++i)
        e = std::max(e, std::abs(sp[i].psa / target(periods[i]) - 1));
      return e;
    }
  } // namespace

  int
  run_synthetic_record(const std::string &file, std::ostream &out)
  {
    try
      {
        const auto p = SyntheticRecordParameters::from_file(file);
        const analysis::DesignSpectrum target(p.spectrum,
                                              p.ground,
                                              p.ag_in_g * standard_gravity,
                                              p.settings.damping_ratio);
        const std::string              spectrum_name =
          std::string("EC8 TYPE ") +
          (p.spectrum == analysis::SpectrumType::type_1 ? "1" : "2") +
          ", GROUND " + char('A' + static_cast<int>(p.ground));
        for (const unsigned int seed : p.seeds)
          {
            auto s       = p.settings;
            s.seed       = seed;
            const auto r = analysis::synthetic_record(
              [&](const double T) { return target(T); }, s);
            const auto at2 = p.output_for(seed);
            char       description[256];
            std::snprintf(description,
                          sizeof(description),
                          "%s, AG= %g G, XI= %g, SEED= %u, DURATION= %g S, "
                          "STRONG MOTION %g S (fdem --synthetic-record)",
                          spectrum_name.c_str(),
                          p.ag_in_g,
                          s.damping_ratio,
                          seed,
                          s.duration,
                          s.strong_motion_duration);
            write_at2(at2,
                      r.acceleration,
                      "FDEM SYNTHETIC RECORD, SPECTRUM-COMPATIBLE (WAVELET "
                      "MATCHING, AL ATIK & ABRAHAMSON 2010)",
                      description);
            // Judged as a study reads it: from the file.
            const auto read = TimeHistory::from_at2_file(at2);
            const auto csv =
              at2.substr(0,
                         at2.size() -
                           fs::path(at2).extension().string().size()) +
              "_spectrum.csv";
            write_spectrum_csv(csv, read, target, s);
            const double band = max_error(
              read, target, s.period_min, s.period_max, s.damping_ratio);
            out << "fdem: synthetic record seed " << seed << ": " << at2 << " ("
                << read.n_samples() << " samples), PGA "
                << read.peak_abs() / standard_gravity << " g; max |S_a / "
                << "target - 1| over " << s.period_min << "-" << s.period_max
                << " s: " << 100 * band << " % after " << r.iterations
                << " iterations; spectrum in " << csv << "\n";
            if (!r.converged)
              out << "fdem: note: seed " << seed << " did not reach the "
                  << "tolerance " << 100 * s.tolerance << " % in "
                  << s.max_iterations << " iterations (the best record "
                  << "found is written)\n";
          }
        return 0;
      }
    catch (const WriteError &e)
      {
        std::cerr << "fdem: error: " << e.what() << "\n";
        return 5;
      }
    catch (const std::exception &e)
      {
        std::cerr << "fdem: error: " << e.what() << "\n";
        return 1;
      }
  }
} // namespace fdem::study
