#ifndef fdem_discrete_joint_shear_law_h
#define fdem_discrete_joint_shear_law_h

namespace fdem
{
  // Rock joint shear strength degradation (Lisjak & Grasselli 2011, eqs. 4
  // and 5, after Mahabadi & Grasselli 2010): elastic tau = p_t u up to the
  // peak tau_p = c + sigma_n tan(phi_p), constant up to the peak
  // displacement u_p, then tau = tau_r + (tau_p - tau_r) u_p / u with
  // tau_r = sigma_n tan(phi_r).
  struct JointShearLaw
  {
    double tan_peak;
    double tan_residual;
    double peak_displacement;  // u_p [m]
    double tangential_penalty; // p_t [Pa/m]
    double cohesion;           // c [Pa]
    // Tensile strength [Pa] of the bonds that hold the two sides of an
    // intact joint together against opening (0: no bonds).
    double tensile_strength = 0;

    // Shear strength [Pa] at normal stress sigma_n [Pa] and shear
    // displacement u [m].
    double
    strength(const double sigma_n, const double u) const
    {
      const double tp = cohesion + sigma_n * tan_peak;
      const double tr = sigma_n * tan_residual;
      if (u <= peak_displacement)
        return tp;
      return tr + (tp - tr) * peak_displacement / u;
    }

    // The shear stress of monotonic shearing to u at constant sigma_n.
    double
    monotonic_stress(const double sigma_n, const double u) const
    {
      const double elastic = tangential_penalty * u;
      const double s       = strength(sigma_n, u);
      return elastic < s ? elastic : s;
    }
  };
} // namespace fdem

#endif
