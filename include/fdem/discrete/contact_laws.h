#ifndef fdem_discrete_contact_laws_h
#define fdem_discrete_contact_laws_h

#include <fdem/scene/contact_parameters.h>

#include <algorithm>
#include <cmath>

namespace fdem
{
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

  // The contact law between two owners (bodies, walls), as the kernel
  // (PotentialContactForce::add_forces) uses it: the normal penalty p,
  // Coulomb's tan(phi), the impact law's unloading exponent B, the stick
  // spring's stiffness as a ratio of the normal one, and the restitution
  // and tangential damping of the bodies' rigid motion
  // (RigidBodyContactDamping). A new law, or a new parameter of this one,
  // is a change here and in its parameters (scene/contact_parameters.h,
  // .cc): the kernel asks the law, and the scene builds it with from().
  struct ContactLaw
  {
    double penalty            = 1e9; // p [Pa]
    double tan_friction       = 0.577;
    double exponent           = 1; // B
    double tangential_ratio   = 1;
    double restitution        = 1;
    double tangential_damping = 0;

    // The law of a scene's parameters between owners of Young's moduli
    // E_a and E_b (the penalty scales with the stiffer).
    static ContactLaw
    from(const ContactLawParameters &lp, const double E_a, const double E_b)
    {
      ContactLaw law;
      law.penalty            = lp.penalty_factor * std::max(E_a, E_b);
      law.tan_friction       = std::tan(lp.friction_angle * M_PI / 180);
      law.exponent           = lp.unloading_exponent;
      law.tangential_ratio   = lp.tangential_ratio;
      law.restitution        = lp.restitution;
      law.tangential_damping = lp.tangential_damping_ratio;
      return law;
    }
    // The factor on the normal force p a of a contact at normalised
    // overlap a whose largest was a_max (the impact law, below).
    double
    normal_factor(const double a, const double a_max) const
    {
      return impact_unloading_factor(a, a_max, exponent);
    }
    // The cap of the tangential force at normal force N (Coulomb).
    double
    tangential_cap(const double N) const
    {
      return tan_friction * N;
    }
    // The stick spring's stiffness [N/m^2] of a contactor triangle of
    // contact length L and height h: the ratio times the stiffness 3 p L / h
    // of the normal potential across the triangle.
    double
    stick_stiffness(const double L, const double h) const
    {
      return tangential_ratio * 3 * penalty * L / h;
    }
  };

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
