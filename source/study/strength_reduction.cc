#include <fdem/driver/simulation.h>
#include <fdem/study/strength_reduction.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>

namespace fdem::study
{
  namespace
  {
    double
    reduced_angle(const double degrees, const double factor)
    {
      return std::atan(std::tan(degrees * M_PI / 180) / factor) * 180 / M_PI;
    }
  } // namespace

  Parameters
  reduced_strength(const Parameters                &prm,
                   const double                     factor,
                   const StrengthReductionSettings &what)
  {
    Parameters p = prm;
    for (auto &j : p.contact.joints)
      {
        j.peak_friction_angle = reduced_angle(j.peak_friction_angle, factor);
        j.residual_friction_angle =
          reduced_angle(j.residual_friction_angle, factor);
        j.cohesion /= factor;
        j.tensile_strength /= factor;
      }
    if (what.contact)
      {
        p.contact.defaults.friction_angle =
          reduced_angle(p.contact.defaults.friction_angle, factor);
        for (auto &pair : p.contact.pairs)
          pair.law.friction_angle =
            reduced_angle(pair.law.friction_angle, factor);
      }
    if (what.interfaces)
      for (auto &b : p.bodies)
        {
          b.fracture.cohesion /= factor;
          b.fracture.tensile_strength /= factor;
          b.fracture.friction_angle =
            reduced_angle(b.fracture.friction_angle, factor);
        }
    // Static: gravity alone.
    for (auto &b : p.boundaries)
      for (auto &g : b.ground_motion)
        g.given = false;
    for (auto &g : p.seismic_source.ground_motion)
      g.given = false;
    return p;
  }

  namespace
  {
    // One trial: the scene with its strengths divided by F under gravity
    // alone, failed if a joint slipped more than the limit (or the run
    // stopped).
    StrengthReductionTrial
    run_trial(const Parameters                &prm,
              const StrengthReductionSettings &settings,
              const std::string               &dir,
              const double                     F,
              std::ostream                    &out)
    {
      StrengthReductionTrial t;
      t.factor     = F;
      Parameters p = reduced_strength(prm, F, settings);
      char       name[32];
      std::snprintf(name, sizeof(name), "F%.6f", F);
      p.scene.output_directory = dir;
      p.scene.name             = name;
      p.output.write_vtu       = false;
      p.output.progress        = false;
      p.output.overwrite       = true;
      try
        {
          Simulation sim(p);
          sim.initialize();
          sim.run();
          t.slip              = sim.largest_joint_slip();
          const NodalState &s = sim.state();
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            t.displacement =
              std::max(t.displacement,
                       std::hypot(s.x[i] - s.X[i], s.y[i] - s.Y[i]));
          t.failed = t.slip > settings.slip_limit ||
                     (settings.displacement_limit > 0 &&
                      t.displacement > settings.displacement_limit);
        }
      catch (const RunError &e)
        {
          t.failed = true;
          t.note   = e.what();
        }
      out << "strength-reduction: F = " << F << ": largest joint slip "
          << t.slip << " m, largest displacement " << t.displacement
          << " m at t = " << p.time.end_time
          << " s: " << (t.failed ? "fails" : "holds")
          << (t.note.empty() ? "" : " (stopped: " + t.note + ")") << "\n"
          << std::flush;
      return t;
    }

    // strength_reduction.csv of the trials, and the factor of safety.
    void
    report(const Parameters                &prm,
           const StrengthReductionSettings &settings,
           const std::string               &dir,
           const StrengthReductionResult   &result,
           std::ostream                    &out)
    {
      std::ofstream csv(dir + "/strength_reduction.csv");
      csv << "factor,failed,largest_joint_slip_m,largest_displacement_m,"
             "note\n";
      for (const auto &t : result.trials)
        csv << t.factor << "," << (t.failed ? 1 : 0) << "," << t.slip << ","
            << t.displacement << ",\"" << t.note << "\"\n";
      if (result.bracketed)
        out << "strength-reduction: factor of safety " << result.factor
            << " (between " << result.low << " and " << result.high
            << "; failure: largest joint slip above " << settings.slip_limit
            << " m"
            << (settings.displacement_limit > 0 ?
                  " or largest displacement above " +
                    std::to_string(settings.displacement_limit) + " m" :
                  std::string())
            << " after " << prm.time.end_time << " s under gravity)\n";
      else
        out << "strength-reduction: not bracketed: the scene "
            << (result.factor == settings.low ? "fails at F = " :
                                                "holds at F = ")
            << result.factor << "\n";
      out << "strength-reduction: trials in " << dir
          << "/strength_reduction.csv\n";
    }
  } // namespace

  StrengthReductionResult
  strength_reduction(const Parameters                &prm,
                     const StrengthReductionSettings &settings,
                     std::ostream                    &out)
  {
    if (prm.contact.joints.empty() && !settings.interfaces)
      throw InputError(prm.file + ": strength reduction needs joints (or "
                                  "reduced cohesive interfaces)");
    const std::string dir =
      prm.scene.output_directory + "/" + prm.scene.name + "_srm";
    StrengthReductionResult result;
    const auto              trial = [&](const double F) {
      result.trials.push_back(run_trial(prm, settings, dir, F, out));
      return result.trials.back().failed;
    };

    double lo = settings.low, hi = settings.high;
    if (trial(lo))
      {
        result.factor = result.low = result.high = lo;
      }
    else if (!trial(hi))
      {
        result.factor = result.low = result.high = hi;
      }
    else
      {
        while (hi - lo > settings.tolerance * lo)
          {
            const double mid       = 0.5 * (lo + hi);
            (trial(mid) ? hi : lo) = mid;
          }
        result.bracketed = true;
        result.low       = lo;
        result.high      = hi;
        result.factor    = 0.5 * (lo + hi);
      }

    report(prm, settings, dir, result, out);
    return result;
  }
} // namespace fdem::study
