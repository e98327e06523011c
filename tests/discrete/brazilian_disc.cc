// Brazilian test, from the example prm/brazilian_disc.prm: a fracturable
// disc (D = 0.1 m, plane strain, unit thickness; MeshAdapt triangles of
// about 3 mm, 2368 cells), f_t = 5 MPa, G_f = 5 J/m^2, squeezed between two
// platens that close at 0.05 m/s each (ramped over 0.2 ms, so the peak
// comes after about 50 P-wave transits of the disc). Contact is not
// available yet, so each platen is a prescribed-velocity boundary (vy
// only) on a flat of half-angle 6 degrees cut into the disc. The load P is
// the mean of the reactions of the two flats. Checked: the indirect
// tensile strength 2 P_max / (pi D) against f_t (within 15 %: the flats
// lower the centre stress by about 2 % and the cracking before the peak
// raises the load); when the load has dropped to half its peak, most of
// the crack length lies within D/10 of the loaded diameter, and when it has
// dropped to a tenth the cracks there span at least 80 % of it (20 bins). The
// platens keep moving after the split and crush the halves near the flats
// (without contact the halves are not separated cleanly), so the fragments
// are only counted.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  const auto     prm =
    fdem::Parameters::from_file(FDEM_SOURCE_DIR "/prm/brazilian_disc.prm");
  fdem::Simulation sim(prm);
  sim.initialize();
  const double D = 0.1, ft = prm.bodies[0].fracture.tensile_strength;
  const auto  &s     = sim.state();
  const auto  &ci    = sim.cohesive_interfaces();
  double       y_top = 0;
  for (std::size_t i = 0; i < s.n_nodes(); ++i)
    y_top = std::max(y_top, s.Y[i]);
  std::vector<unsigned int> top, bottom;
  for (std::size_t i = 0; i < s.n_nodes(); ++i)
    if (s.Y[i] > y_top - 1e-9)
      top.push_back(i);
    else if (s.Y[i] < -y_top + 1e-9)
      bottom.push_back(i);

  const unsigned long n_steps = std::ceil(prm.time.end_time / sim.time_step());
  double              P_max = 0, t_peak = 0;
  double              along = 0, total = 0;
  std::vector<bool>   bins(20, false);
  for (unsigned long k = 0; k < n_steps; ++k)
    {
      sim.advance(1);
      double P = 0;
      for (const unsigned int i : top)
        P += 0.5 * s.fy[i];
      for (const unsigned int i : bottom)
        P -= 0.5 * s.fy[i];
      if (P > P_max)
        {
          P_max  = P;
          t_peak = s.time;
        }
      // The cracks when the load has dropped to half its peak (their
      // length near the diameter), and to a tenth (their extent along it).
      if (P < 0.5 * P_max && total == 0)
        for (const unsigned int i : ci.broken_interfaces())
          {
            const unsigned int *nd = ci.nodes(i);
            total += ci.reference_length(i);
            if (std::abs(0.5 * (s.X[nd[0]] + s.X[nd[1]])) < 0.1 * D)
              along += ci.reference_length(i);
          }
      if (P < 0.1 * P_max)
        {
          for (const unsigned int i : ci.broken_interfaces())
            {
              const unsigned int *nd = ci.nodes(i);
              const double        X  = 0.5 * (s.X[nd[0]] + s.X[nd[1]]);
              const double        Y  = 0.5 * (s.Y[nd[0]] + s.Y[nd[1]]);
              const int b = std::floor((Y + y_top) / (2 * y_top) * 20);
              if (std::abs(X) < 0.1 * D)
                bins[std::clamp(b, 0, 19)] = true;
            }
          std::printf("load down to a tenth at t = %g s: %zu broken "
                      "interfaces\n",
                      s.time,
                      ci.broken_interfaces().size());
          break;
        }
    }
  std::printf("at half the peak: %.3g of the crack length near the "
              "diameter\n",
              along / total);
  std::printf("peak load %g N/m at t = %g s\n", P_max, t_peak);
  log.check_relative("tensile strength 2 P / (pi D) [Pa] against f_t",
                     2 * P_max / (M_PI * D),
                     ft,
                     0.15);
  log.check_true("the load dropped after the peak", total > 0);
  log.check_true("more than 70 % of the crack length within D/10 of the "
                 "loaded diameter",
                 along > 0.7 * total);
  log.check_true("cracks along at least 80 % of the loaded diameter",
                 std::count(bins.begin(), bins.end(), true) >= 16);
  const auto  &fr = sim.fragments();
  auto         f  = fr.compute(s);
  const double m  = sim.lumped_mass(0);
  std::sort(f.begin(), f.end(), [](const auto &a, const auto &b) {
    return a.mass > b.mass;
  });
  std::printf("%u fragments, the largest %g and %g of the mass; %d of 20 "
              "bins along the diameter cracked\n",
              fr.n_fragments(),
              f[0].mass / m,
              f.size() > 1 ? f[1].mass / m : 0.,
              int(std::count(bins.begin(), bins.end(), true)));
  log.check_true("more than one fragment", fr.n_fragments() > 1);
}
