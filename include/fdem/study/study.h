// Seismic design studies: many runs of one base scene, each a "member"
// that differs by its input record and scale (records x levels, scaled by
// a factor, PGA, PGV or the spectral acceleration at a period), by
// parameter sweeps over any scene entry and by seeded realizations. The
// study file is a .prm with one `subsection Study`; `fdem --study
// study.prm` runs it, serially or on MPI ranks (doc/studies.md).
//
// Each member is a scene file of its own (the base scene included, then
// the member's entries set after it), written to
// <Output directory>/<Name>/members/<member>/scene.prm and run in-process
// through the same Simulation code path as `fdem scene.prm`, into that
// folder; `fdem --overwrite <that scene.prm>` reruns it alone with the same
// output.
#ifndef fdem_study_study_h
#define fdem_study_study_h

#include <fdem/analysis/intensity_measures.h>
#include <fdem/scene/parameters.h>

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace fdem::study
{
  // An entry of the scene by its path, "Subsection/.../Entry", and a value.
  using Entry = std::pair<std::string, std::string>;

  // The entries as .prm text, one `subsection ... set ... end` block each;
  // throws InputError on a path without an entry name.
  std::string
  entries_to_prm(const std::vector<Entry> &entries);

  // "path = v1, v2; path2 = v3" -> the sweeps; throws InputError.
  struct Sweep
  {
    std::string              entry;
    std::vector<std::string> values;
  };
  std::vector<Sweep>
  parse_sweeps(const std::string &text);

  // Everything `subsection Study` says (doc/studies.md lists the entries).
  struct StudyParameters
  {
    std::string file;     // the study file
    std::string base_dir; // its folder: relative paths resolve here

    std::string name;
    std::string base_scene;
    std::string output_directory;

    std::vector<std::string> records;
    std::string              record_format;
    std::string              record_units;
    std::string              record_input;
    enum class ScaleBy
    {
      factor,
      pga,
      pgv,
      sa
    } scale_by;
    double              period;
    double              damping_ratio;
    std::vector<double> levels;

    std::vector<Sweep> sweeps;
    std::vector<Entry> overrides;

    unsigned int             realizations;
    std::vector<std::string> seed_entries;
    unsigned int             base_seed;

    double                   failure_slip;
    double                   failure_runout;
    bool                     stop_at_failure;
    double                   runout_fraction;
    std::vector<std::string> runout_bodies;
    std::string              crest_probe;
    std::string              site_probe;

    static StudyParameters
    from_file(const std::string &file);

    std::string
    resolve(const std::string &path) const;

    // "factor", "PGA", "PGV", "Sa".
    std::string
    scale_name() const;
  };

  // A record of the suite with its intensity measures (SI) and its
  // spectral acceleration at the study's period [m/s^2].
  struct RecordInfo
  {
    std::string                 name; // file name without folder and suffix
    std::string                 file; // absolute
    analysis::IntensityMeasures im;
    double                      sa = 0.;
    std::vector<analysis::SpectralOrdinate> spectrum;
  };

  // One run of the study.
  struct Member
  {
    unsigned int index = 0;
    std::string  name;
    int          record = -1; // index into Study::records; -1: the scene's
    double       level  = 0.; // as given in 'Levels'
    double       factor = 1.; // multiplies the record
    std::vector<std::string> sweep_values; // one per sweep
    unsigned int             realization = 0;
    std::vector<Entry>       entries; // set after the base scene
  };

  // The design quantities of a finished (or failed) member.
  struct MemberResult
  {
    std::string   status = "ok"; // ok, failed (blow-up), error
    std::string   message;
    double        max_joint_slip          = 0.;
    bool          failed                  = false;
    double        failure_time            = -1.;
    double        runout_max              = 0.;
    double        runout_fraction         = 0.;
    double        wall_energy             = 0.;
    double        wall_peak_force         = 0.;
    double        peak_crest_acceleration = 0.;
    unsigned int  fragments               = 0;
    double        newmark_slip            = -1.; // -1: not computed
    bool          newmark_failed          = false;
    double        newmark_site_slip       = -1.; // -1: not computed
    bool          newmark_site_failed     = false;
    unsigned long steps                   = 0;
    double        end_time                = 0.;
    double        wall_seconds            = 0.;
  };

  // A study read from its file, with its records measured and its members
  // laid out; the constructor checks every member's scene (it parses), so
  // that bad input stops the study before any run.
  class Study
  {
  public:
    explicit Study(const std::string &file);

    const StudyParameters &
    parameters() const;
    const std::vector<RecordInfo> &
    records() const;
    const std::vector<Member> &
    members() const;

    // <Output directory>/<Name>, absolute.
    std::string
    directory() const;
    // directory()/members/<member>.
    std::string
    member_directory(const Member &m) const;
    // The member's scene file text.
    std::string
    member_scene(const Member &m) const;

    // Writes every member's scene.prm, records.csv (intensity measures)
    // and spectra.csv (5 %-damped PSA of each record) into directory().
    void
    write_inputs() const;

    // Whether the member has a result (finished or failed): skipped on a
    // rerun of the study.
    bool
    finished(const Member &m) const;

    // Runs the member (resuming from its checkpoint if one is there and no
    // result), writes its result.csv and returns it. A blow-up or bad
    // member input is caught and reported in the result. stopped is set if
    // a signal stopped the run (no result is written then).
    MemberResult
    run_member(const Member &m, bool &stopped) const;

    // The study.csv header and a member's row.
    std::string
    csv_header() const;
    std::string
    csv_row(const Member &m, const MemberResult &r) const;

    // Collects the members' result.csv into directory()/study.csv; returns
    // the number of members without a result.
    unsigned int
    write_table() const;

    // directory()/fragility.csv: the lognormal fragility of the members
    // that ran to the end (maximum likelihood on their failure flags,
    // analysis::fit_fragility), for FEM/DEM and for the Newmark block.
    void
    write_fragility() const;

  private:
    // Parses every member's scene (input errors before any run).
    void
    check_member_scenes() const;

    StudyParameters         prm;
    Parameters              base;
    std::string             base_file; // absolute
    std::vector<RecordInfo> records_;
    std::vector<Member>     members_;
    std::vector<Entry>      path_entries; // base scene paths made absolute
  };

  // `fdem --study file`: runs the study on the processes of MPI_COMM_WORLD
  // (one when started without mpirun), handing each pending member to the
  // next rank that asks (a shared counter, MPI_Fetch_and_op), and writes
  // study.csv. Returns the exit code: 0 done (failed members are in the
  // table), 1 bad input, 4 stopped by a signal.
  int
  run_study(const std::string &file, std::ostream &out);
} // namespace fdem::study

#endif
