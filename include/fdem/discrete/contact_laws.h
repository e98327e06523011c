#ifndef fdem_discrete_contact_laws_h
#define fdem_discrete_contact_laws_h

#include <algorithm>
#include <cmath>

namespace fdem
{
  // The parameters of the contact between two owners (bodies, walls):
  // the normal penalty p, Coulomb's tan(phi), the impact law's unloading
  // exponent B, the stick spring's stiffness as a ratio of the normal
  // one, and the restitution and tangential damping of the bodies' rigid
  // motion (RigidBodyContactDamping).
  struct ContactLaw
  {
    double penalty            = 1e9; // p [Pa]
    double tan_friction       = 0.577;
    double exponent           = 1; // B
    double tangential_ratio   = 1;
    double restitution        = 1;
    double tangential_damping = 0;
  };

  // The dissipative impact law of Lisjak & Grasselli (2010) on the
  // normalised overlap a of a contact: loading sigma = p a, unloading
  // sigma = A a^B with A = p a_max^(1-B), a_max the largest overlap so far.
  // The factor on the contact's normal force p a while it unloads:
  // (a / a_max)^(B-1); 1 while it loads, or for B = 1 (elastic).
  inline double
  impact_unloading_factor(const double a,
                          const double a_max,
                          const double exponent)
  {
    double scale = 1;
    if (a < a_max && exponent != 1)
      scale = std::pow(a / a_max, exponent - 1);
    return scale;
  }

  // The elastic stick spring of a contact's tangential force, capped by
  // Tmax (Coulomb tan(phi) N, Mahabadi et al. 2010, or a joint's
  // strength), with the return mapping of plasticity.
  struct TangentialSpring
  {
    struct Result
    {
      double T;        // the new tangential force [N/m]
      double slip = 0; // the plastic slip of the step [m]
      double Tmax;     // the cap that acted
    };
    // From the force T_old of a spring of stiffness k_old (0: a new
    // contact) to stiffness k after the tangential displacement du.
    // `hold`: no cap (while the initial state settles).
    static Result
    update(const double T_old,
           const double k_old,
           const double k,
           const double du,
           double       Tmax,
           const bool   hold)
    {
      // A change of stiffness (a new joint point length) rescales the
      // spring at constant elastic displacement.
      const double T0 = k_old > 0 ? T_old * k / k_old : 0;
      const double Tt = T0 - k * du;
      Result       r;
      r.T = Tt;
      // While the initial state settles the contacts stick: the
      // gravity equilibrium forms with elastic joints, and the strength
      // acts from time zero on.
      if (hold)
        Tmax = std::max(Tmax, std::abs(Tt));
      if (std::abs(Tt) > Tmax)
        {
          // Return mapping: the plastic slip is the excess of the trial
          // force over the stiffness.
          r.T    = std::copysign(Tmax, Tt);
          r.slip = std::abs(Tt - r.T) / k;
        }
      r.Tmax = Tmax;
      return r;
    }
  };
} // namespace fdem

#endif
