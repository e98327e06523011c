// The three seismic input examples of doc/seismic_input.md (prm/*.prm: a
// source point, a compliant base, a rigid base motion), each run for a
// shortened time (3 s, through the strong phase of El Centro): the scene
// must set up, keep its energy balance (absorbed energy and input work
// included) within 1 % and shake the crest of the slope. While the model
// shakes, the leap-frog energy is conserved only to O((omega dt)^2) (it
// comes back to round-off once the model is at rest, see
// compliant_base_column), hence the 1 %. This is a check that the examples
// keep working, not a physics reference.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <algorithm>
#include <fstream>
#include <sstream>

int
main(int argc, char **argv)
{
  fdem::Session     session(argc, argv);
  fdem_test::Log    log;
  const std::string dir = std::string(FDEM_SOURCE_DIR) + "/prm";
  for (const std::string name : {"seismic_source_point",
                                 "compliant_base_elcentro",
                                 "rigid_base_elcentro"})
    {
      std::ifstream     in(dir + "/" + name + ".prm");
      std::stringstream text;
      text << in.rdbuf();
      // Later entries override earlier ones: a shorter run, output here.
      text << "subsection Time\n set End time = 3\nend\n"
              "subsection Scene\n set Output directory = .\nend\n"
              "subsection Output\n set Write VTU = false\n"
              " set Progress = false\nend\n";
      fdem::Simulation sim(
        fdem::Parameters::from_string(text.str(), dir, name + ".prm"));
      const auto r = sim.run();
      std::printf("%s: %lu steps, energy balance error %.3g\n",
                  name.c_str(),
                  r.steps,
                  r.energy_error);
      log.check_below(name + ": energy balance error after 3 s",
                      r.energy_error,
                      1e-2);
      // Largest crest speed from probes.csv (columns crest_vx, crest_vy).
      std::ifstream probes(name + "/probes.csv");
      std::string   line;
      std::getline(probes, line);
      double vmax = 0;
      while (std::getline(probes, line))
        {
          std::replace(line.begin(), line.end(), ',', ' ');
          std::istringstream row(line);
          double             t, vx, vy;
          row >> t >> vx >> vy;
          vmax = std::max(vmax, std::hypot(vx, vy));
        }
      log.check_true(name + ": the crest moves (peak speed above 1 cm/s)",
                     vmax > 0.01);
    }
}
