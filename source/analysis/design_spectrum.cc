#include <fdem/analysis/design_spectrum.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace fdem::analysis
{
  namespace
  {
    // S, T_B, T_C, T_D of EN 1998-1, table 3.2 (type 1) and table 3.3
    // (type 2), rows A to E.
    struct Corners
    {
      double s, tb, tc, td;
    };
    constexpr Corners type_1_corners[5] = {{1.0, 0.15, 0.4, 2.0},
                                           {1.2, 0.15, 0.5, 2.0},
                                           {1.15, 0.2, 0.6, 2.0},
                                           {1.35, 0.2, 0.8, 2.0},
                                           {1.4, 0.15, 0.5, 2.0}};
    constexpr Corners type_2_corners[5] = {{1.0, 0.05, 0.25, 1.2},
                                           {1.35, 0.05, 0.25, 1.2},
                                           {1.5, 0.1, 0.25, 1.2},
                                           {1.8, 0.1, 0.3, 1.2},
                                           {1.6, 0.05, 0.25, 1.2}};

    std::string
    normalized(const std::string &name)
    {
      std::string s;
      for (const char c : name)
        if (!std::isspace(static_cast<unsigned char>(c)))
          s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return s;
    }
  } // namespace

  DesignSpectrum::DesignSpectrum(const SpectrumType type,
                                 const GroundType   ground,
                                 const double       ag,
                                 const double       damping_ratio)
      : ag(ag)
  {
    if (!(ag > 0) || !(damping_ratio >= 0 && damping_ratio < 1))
      throw std::runtime_error("design spectrum: expected a_g > 0 and a "
                               "damping ratio in [0, 1)");
    const auto  row = static_cast<unsigned int>(ground);
    const auto &c =
      type == SpectrumType::type_1 ? type_1_corners[row] : type_2_corners[row];
    s   = c.s;
    t_b = c.tb;
    t_c = c.tc;
    t_d = c.td;
    // Eq. 3.6 with xi in percent.
    eta = std::max(0.55, std::sqrt(10 / (5 + 100 * damping_ratio)));
  }

  double
  DesignSpectrum::operator()(const double T) const
  {
    if (!(T >= 0))
      throw std::runtime_error("design spectrum: expected a period >= 0");
    const double plateau = ag * s * eta * 2.5;
    if (T <= t_b)
      return ag * s * (1 + T / t_b * (2.5 * eta - 1));
    if (T <= t_c)
      return plateau;
    if (T <= t_d)
      return plateau * t_c / T;
    return plateau * t_c * t_d / (T * T);
  }

  double
  DesignSpectrum::soil_factor() const
  {
    return s;
  }

  double
  DesignSpectrum::tb() const
  {
    return t_b;
  }

  double
  DesignSpectrum::tc() const
  {
    return t_c;
  }

  double
  DesignSpectrum::td() const
  {
    return t_d;
  }

  double
  DesignSpectrum::damping_correction() const
  {
    return eta;
  }

  double
  DesignSpectrum::design_ground_acceleration() const
  {
    return ag;
  }

  SpectrumType
  spectrum_type_from_string(const std::string &name)
  {
    const auto n = normalized(name);
    if (n == "type1" || n == "1" || n == "ec8type1")
      return SpectrumType::type_1;
    if (n == "type2" || n == "2" || n == "ec8type2")
      return SpectrumType::type_2;
    throw std::runtime_error("design spectrum: unknown spectrum '" + name +
                             "': expected 'EC8 type 1' or 'EC8 type 2'");
  }

  GroundType
  ground_type_from_string(const std::string &name)
  {
    const auto n = normalized(name);
    if (n.size() == 1 && n[0] >= 'a' && n[0] <= 'e')
      return static_cast<GroundType>(n[0] - 'a');
    throw std::runtime_error("design spectrum: unknown ground type '" + name +
                             "': expected A, B, C, D or E");
  }
} // namespace fdem::analysis
