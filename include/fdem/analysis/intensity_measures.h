// Ground-motion intensity measures of an acceleration record: peak ground
// acceleration and velocity, Arias intensity, significant duration and the
// linear elastic response spectrum (Kramer 1996, ch. 3; Chopra 2012,
// ch. 5-6). These are what a study scales its records by and what its
// charts put on the intensity axis.
#ifndef fdem_analysis_intensity_measures_h
#define fdem_analysis_intensity_measures_h

#include <fdem/scene/time_history.h>

#include <vector>

namespace fdem::analysis
{
  // The scalar intensity measures of one record. Accelerations in m/s^2,
  // velocities in m/s, times in s.
  struct IntensityMeasures
  {
    double pga = 0.; // max |a|
    double pgv = 0.; // max |v| of the baseline-corrected velocity
    // Arias intensity I_a = pi / (2 g) * integral of a^2 dt [m/s], with g
    // the standard gravity (Arias 1970).
    double arias = 0.;
    // Times at which the Husid curve (the running Arias intensity over
    // I_a) reaches 5 % and 95 %, and their difference, the significant
    // duration D5-95 (Trifunac & Brady 1975).
    double t5    = 0.;
    double t95   = 0.;
    double d5_95 = 0.;
  };

  // The intensity measures of an acceleration record a(t) [m/s^2]
  // (uniformly or not uniformly sampled, at least 3 samples). The velocity
  // for the PGV is the one a scene is driven with,
  // TimeHistory::baseline_corrected_velocity_from_acceleration().
  IntensityMeasures
  intensity_measures(const TimeHistory &acceleration);

  // Peak responses of a linear oscillator of natural period T and damping
  // ratio zeta to the record: relative displacement S_d [m], pseudo-
  // velocity S_v = omega S_d [m/s] and pseudo-acceleration S_a = omega^2
  // S_d [m/s^2].
  struct SpectralOrdinate
  {
    double period = 0.;
    double sd     = 0.;
    double psv    = 0.;
    double psa    = 0.;
  };

  // The response of u'' + 2 zeta omega u' + omega^2 u = -a(t) from rest,
  // integrated exactly for the piecewise linear record (Nigam & Jennings
  // 1969; Chopra 2012, sec. 5.2, table 5.2.1), and followed in free
  // vibration for one period after the record so that a late peak of a
  // long-period oscillator is not missed. 0 <= zeta < 1, T > 0. A record
  // sampled unequally is resampled at its smallest interval first.
  SpectralOrdinate
  spectral_ordinate(const TimeHistory &acceleration,
                    const double       period,
                    const double       damping_ratio = 0.05);

  // One step of the exact recurrence for u'' + 2 zeta omega u' + omega^2 u
  // = -a(t) over an interval dt in which a(t) is linear (Nigam & Jennings
  // 1969; Chopra 2012, table 5.2.1, unit mass, k = omega^2, load p = -a):
  // what spectral_ordinate() runs, shared with the spectral matching of
  // synthetic records (synthetic_record.h), which needs the whole response.
  class OscillatorStep
  {
  public:
    OscillatorStep(const double period, const double zeta, const double dt);

    // (u, u') at the end of the interval from their values at its start
    // and the ground acceleration a0 at its start and a1 at its end.
    void
    advance(double &u, double &ud, const double a0, const double a1) const
    {
      const double p0 = -a0, p1 = -a1;
      const double u1 = A * u + B * ud + C * p0 + D * p1;
      ud              = Ap * u + Bp * ud + Cp * p0 + Dp * p1;
      u               = u1;
    }

  private:
    double A, B, C, D, Ap, Bp, Cp, Dp;
  };

  // The peak of the relative displacement u of the oscillator from rest
  // under the uniformly sampled record a (dt apart), followed one period
  // past the record in free vibration: its signed value and the sample
  // index at which it occurs. What spectral_ordinate() takes |u| of and
  // the spectral matching of synthetic records corrects.
  struct PeakResponse
  {
    double      u     = 0.;
    std::size_t index = 0;
  };
  PeakResponse
  peak_response(const std::vector<double> &a,
                const double               dt,
                const double               period,
                const double               damping_ratio);

  // The spectrum at each of the periods.
  std::vector<SpectralOrdinate>
  response_spectrum(const TimeHistory         &acceleration,
                    const std::vector<double> &periods,
                    const double               damping_ratio = 0.05);

  // n periods spaced evenly in log T from t_min to t_max (n >= 2).
  std::vector<double>
  log_spaced_periods(const double       t_min,
                     const double       t_max,
                     const unsigned int n);
} // namespace fdem::analysis

#endif
