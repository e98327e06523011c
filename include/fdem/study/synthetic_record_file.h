// `fdem --synthetic-record records.prm`: spectrum-compatible synthetic
// records (analysis/synthetic_record.h) made from a parameter file with one
// `subsection Synthetic record`, written as PEER AT2 files in g that fdem's
// scenes and studies read, each with a CSV of the target and achieved
// spectrum (doc/studies.md, "Spectrum-compatible synthetic records").
#ifndef fdem_study_synthetic_record_file_h
#define fdem_study_synthetic_record_file_h

#include <fdem/analysis/design_spectrum.h>
#include <fdem/analysis/synthetic_record.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace fdem::study
{
  // Everything `subsection Synthetic record` says.
  struct SyntheticRecordParameters
  {
    std::string                       file; // the parameter file
    analysis::SpectrumType            spectrum;
    analysis::GroundType              ground;
    double                            ag_in_g;  // design ground acceleration
    analysis::SyntheticRecordSettings settings; // seed: the first of seeds
    std::vector<unsigned int>         seeds;
    // The AT2 file of a seed, '{seed}' replaced, relative to the
    // parameter file's folder.
    std::string output_file;

    // Throws InputError naming the file and entry.
    static SyntheticRecordParameters
    from_file(const std::string &file);

    // The AT2 file of a seed, resolved; the CSV beside it ends in
    // "_spectrum.csv" instead of ".AT2".
    std::string
    output_for(const unsigned int seed) const;
  };

  // Writes a record [m/s^2] as PEER AT2 in g, 5 values a line, with the
  // header lines given (the fourth is "NPTS= n, DT= dt SEC").
  void
  write_at2(const std::string &file,
            const TimeHistory &acceleration,
            const std::string &title,
            const std::string &description);

  // Makes the records of the file, one per seed, and says how close each
  // came to the target (a warning where the tolerance was not reached);
  // the exit code: 0 done, 1 bad input, 5 a file not written.
  int
  run_synthetic_record(const std::string &file, std::ostream &out);
} // namespace fdem::study

#endif
