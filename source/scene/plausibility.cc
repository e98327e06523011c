#include <fdem/scene/parameters.h>
#include <fdem/scene/plausibility.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace fdem
{
  namespace
  {
    // Throws unless lo <= value <= hi (NaN fails).
    void
    in_range(const std::string &where,
             const std::string &entry,
             const double       value,
             const double       lo,
             const double       hi,
             const std::string &unit)
    {
      if (value >= lo && value <= hi)
        return;
      char buf[160];
      std::snprintf(buf,
                    sizeof(buf),
                    "' = %g %s is outside the plausible range [%g, %g] %s",
                    value,
                    unit.c_str(),
                    lo,
                    hi,
                    unit.c_str());
      throw InputError(where + "'" + entry + buf +
                       " (doc/robustness.md lists the ranges)");
    }
  } // namespace

  void
  check_plausible(const Parameters &p)
  {
    const std::string scene = "subsection 'Scene': ";
    in_range(scene,
             "Gravity",
             std::hypot(p.scene.gravity[0], p.scene.gravity[1]),
             0,
             1e3,
             "m/s^2 (its magnitude)");
    const std::string time = "subsection 'Time': ";
    in_range(time, "End time", p.time.end_time, 0, 1e7, "s");
    in_range(time, "Time step", p.time.time_step, 0, 1e3, "s");
    for (const auto &b : p.bodies)
      {
        const std::string where = "subsection 'Body " + b.name + "': ";
        // The entries as given (a base region scales them afterwards).
        const double f = b.base_region_factor > 1 ? b.base_region_factor : 1;
        const auto  &m = b.material;
        in_range(where, "Density", m.density / f, 1, 1e5, "kg/m^3");
        in_range(where, "Young modulus", m.youngs_modulus / f, 1e3, 1e13, "Pa");
        in_range(where, "Viscosity", m.viscosity / f, 0, 1e12, "Pa s");
        in_range(where,
                 "Initial velocity",
                 std::hypot(b.initial_velocity[0], b.initial_velocity[1]),
                 0,
                 1e4,
                 "m/s (its magnitude)");
        if (b.kind == BodyParameters::Kind::fracturable)
          {
            const auto &fr = b.fracture;
            in_range(where,
                     "Fracture/Tensile strength",
                     fr.tensile_strength,
                     0,
                     1e10,
                     "Pa");
            in_range(where, "Fracture/Cohesion", fr.cohesion, 0, 1e10, "Pa");
            in_range(where,
                     "Fracture/Mode I fracture energy",
                     fr.mode_I_energy,
                     0,
                     1e7,
                     "J/m^2");
            in_range(where,
                     "Fracture/Mode II fracture energy",
                     fr.mode_II_energy,
                     0,
                     1e7,
                     "J/m^2");
          }
      }

    // Contact and joints: the entries their patterns leave open.
    for (const auto &w : p.contact.walls)
      if (w.youngs_modulus != 0)
        in_range("subsection 'Rigid wall " + w.name + "': ",
                 "Young modulus",
                 w.youngs_modulus,
                 1e3,
                 1e13,
                 "Pa (0 takes the body's)");
    for (const auto &j : p.contact.joints)
      {
        const std::string where = "subsection 'Joint " + j.name + "': ";
        in_range(
          where, "Peak displacement", j.peak_displacement, 1e-9, 10, "m");
        in_range(
          where, "Tangential penalty", j.tangential_penalty, 1e3, 1e16, "Pa/m");
        in_range(where, "Cohesion", j.cohesion, 0, 1e10, "Pa");
        in_range(where, "Tensile strength", j.tensile_strength, 0, 1e10, "Pa");
        // A joint that gains strength as it slips is not the law of eq. 4-5.
        in_range(where,
                 "Residual friction angle",
                 j.residual_friction_angle,
                 0,
                 j.peak_friction_angle,
                 "deg (at most the 'Peak friction angle')");
      }
  }
} // namespace fdem
