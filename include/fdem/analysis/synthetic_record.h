// Spectrum-compatible synthetic acceleration records: seeded Gaussian noise
// under a trapezoidal-exponential envelope (Jennings, Housner & Tsai 1968),
// brought near the target spectrum by scaling its Fourier amplitudes
// (Gasparini & Vanmarcke 1976, SIMQKE), then matched in the time domain
// by adding tapered-cosine wavelets (Al Atik & Abrahamson 2010, "An
// improved method for nonstationary spectral matching", Earthquake Spectra
// 26(3), 601-617; after Lilhanand & Tseng 1988 and Hancock et al. 2006),
// and corrected to end at rest. doc/studies.md shows how well it matches.
#ifndef fdem_analysis_synthetic_record_h
#define fdem_analysis_synthetic_record_h

#include <fdem/scene/time_history.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace fdem::analysis
{
  // How a record is generated. Times in s.
  struct SyntheticRecordSettings
  {
    double        duration               = 20.;  // of the record
    double        strong_motion_duration = 10.;  // the envelope's plateau
    double        time_step              = 0.01; // of the samples
    double        damping_ratio          = 0.05; // of the target spectrum
    std::uint64_t seed                   = 1;    // of the noise
    double        period_min             = 0.05; // the band that is matched
    double        period_max             = 3.;
    // Wavelets added per correction; the spectrum is judged on a
    // log-spaced grid of 4 n_periods over the band.
    unsigned int n_periods      = 80;
    double       tolerance      = 0.05; // max |S_a / target - 1| wanted
    unsigned int max_iterations = 60;   // of the time-domain matching
  };

  // A generated record and how close it came.
  struct SyntheticRecord
  {
    TimeHistory         acceleration;    // [m/s^2] from t = 0
    std::vector<double> periods;         // the judged grid [s]
    std::vector<double> target;          // S_a there [m/s^2]
    std::vector<double> achieved;        // of the final record [m/s^2]
    double              max_misfit = 0.; // max |achieved / target - 1| there
    unsigned int        iterations = 0;  // of the time-domain matching
    // max_misfit <= tolerance; if not reached in max_iterations, the
    // record of least max_misfit found is returned.
    bool converged = false;
  };

  // The envelope e(t) of Jennings, Housner & Tsai (1968): (t / t1)^2 up to
  // the rise time t1, 1 for the strong motion duration t2 - t1, then
  // exp(-c (t - t2)) down to 5 % at the end. t1 is a quarter of the time
  // not in the plateau.
  double
  jennings_envelope(const double t,
                    const double duration,
                    const double strong_motion_duration);

  // The 5 %-damped (settings.damping_ratio) pseudo-spectral acceleration
  // target(T) [m/s^2] matched over [period_min, period_max]. Deterministic
  // for a seed: the noise is Box-Muller on std::mt19937_64's raw output.
  // The record starts and ends at rest: its trapezoidal velocity and
  // displacement are zero at the end. Throws std::runtime_error on
  // settings out of range (strong motion not shorter than the duration,
  // period_min under 4 time steps, period_max not above period_min).
  SyntheticRecord
  synthetic_record(const std::function<double(double)> &target,
                   const SyntheticRecordSettings       &settings);

  // Removes from a(t) the cubic c0 + c1 tau + c2 tau^2 + c3 tau^3, tau =
  // t / t_end, of least mean square that makes the trapezoidal velocity and
  // displacement end at zero: the smallest change of the record that brings
  // the ground to rest (Eigen's least squares).
  void
  remove_drift(std::vector<double> &a, const double dt);
} // namespace fdem::analysis

#endif
