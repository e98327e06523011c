// The horizontal elastic response spectrum of Eurocode 8 (EN 1998-1:2004,
// sec. 3.2.2.2, eq. 3.2-3.5, tables 3.2 and 3.3): the target of the
// spectrum-compatible synthetic records (synthetic_record.h).
#ifndef fdem_analysis_design_spectrum_h
#define fdem_analysis_design_spectrum_h

#include <string>

namespace fdem::analysis
{
  // The two shapes of EN 1998-1: type 1 for the larger, distant
  // earthquakes (surface-wave magnitude above 5.5), type 2 for the smaller
  // ones (sec. 3.2.2.2(2)).
  enum class SpectrumType
  {
    type_1,
    type_2
  };

  // Ground types A (rock) to E of EN 1998-1, table 3.1.
  enum class GroundType
  {
    A,
    B,
    C,
    D,
    E
  };

  // The elastic spectrum S_e(T) [m/s^2] of a design ground acceleration on
  // type A ground a_g [m/s^2] and a viscous damping ratio xi:
  //   0 <= T <= T_B:   a_g S (1 + T / T_B (2.5 eta - 1))
  //   T_B <= T <= T_C: a_g S eta 2.5
  //   T_C <= T <= T_D: a_g S eta 2.5 T_C / T
  //   T_D <= T:        a_g S eta 2.5 T_C T_D / T^2
  // with the soil factor S and the corner periods of table 3.2 (type 1) or
  // 3.3 (type 2) and the damping correction eta = sqrt(10 / (5 + 100 xi))
  // >= 0.55 (eq. 3.6; eta = 1 at 5 %). The code defines S_e up to 4 s;
  // beyond, the last branch is continued.
  class DesignSpectrum
  {
  public:
    // a_g > 0 [m/s^2], 0 <= damping_ratio < 1 (throws std::runtime_error
    // otherwise).
    DesignSpectrum(const SpectrumType type,
                   const GroundType   ground,
                   const double       ag,
                   const double       damping_ratio = 0.05);

    // S_e(T) [m/s^2], T >= 0 [s].
    double
    operator()(const double period) const;

    // The parameters of the ground type and spectrum type.
    double
    soil_factor() const;
    double
    tb() const;
    double
    tc() const;
    double
    td() const;
    // eta [-].
    double
    damping_correction() const;
    double
    design_ground_acceleration() const;

  private:
    double ag, s, t_b, t_c, t_d, eta;
  };

  // "type 1" / "type 2" (also "1", "2", case-insensitive) and "A".."E";
  // throw std::runtime_error naming what is accepted.
  SpectrumType
  spectrum_type_from_string(const std::string &name);
  GroundType
  ground_type_from_string(const std::string &name);
} // namespace fdem::analysis

#endif
