// The dynamic relaxation writes its unbalanced-force history to
// relaxation.csv: an elastic column (prm/column.geo, 10 x 2 m, fixed base,
// rollers) starts unloaded (no static solve), so the first row's largest
// unbalanced force is the largest nodal weight (ratio 1 to round-off: one
// step of elastic forces against a whole weight); the rows follow every
// 100th step; the last row is the step where the relaxation stopped,
// below the tolerance, and every row before it above; the kinetic energy
// is finite and not negative; the ratio falls by the five decades asked.
// The stage column is 1 until the ratio is below 1e-2, then 2 (the far
// field's masses lighter) to the end. A run with the relaxation off writes
// no such file.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace
{
  std::string
  scene(const bool relax)
  {
    const std::string src = FDEM_SOURCE_DIR;
    return "include " + src + "/prm/column_under_gravity.prm\n" +
           "subsection Scene\n set Mesh file = " + src +
           "/prm/column.geo\n set Output directory = results\n"
           " set Name = " +
           (relax ? "relaxed" : "solved") +
           "\nend\n"
           "subsection Time\n set End time = 0.001\nend\n"
           "subsection Output\n set Write VTU = false\n"
           " set Progress = false\nend\n"
           "subsection Initial state\n set Static solve = " +
           (relax ? "false" : "true") +
           "\n set Dynamic relaxation = " + (relax ? "true" : "false") +
           "\n set Relaxation tolerance = 1e-5\nend\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  {
    fdem::Simulation sim(fdem::Parameters::from_string(scene(true), "."));
    sim.run();
  }
  std::ifstream in("results/relaxed/relaxation.csv");
  std::string   header, line;
  std::getline(in, header);
  log.line("header: " + header);
  std::vector<std::array<double, 4>> rows;
  while (std::getline(in, line))
    {
      std::array<double, 4> r{};
      char                  comma;
      std::istringstream    s(line);
      s >> r[0] >> comma >> r[1] >> comma >> r[2] >> comma >> r[3];
      rows.push_back(r);
    }
  log.check_true("rows written", rows.size() > 2);
  if (rows.size() < 3)
    return 0;
  log.check_absolute("first row: step", rows[0][0], 0, 0);
  log.check_relative("first row: unbalanced force over the largest weight",
                     rows[0][1],
                     1,
                     1e-3);
  bool spaced = true, above = true, energy = true, stages = true;
  for (std::size_t k = 0; k < rows.size(); ++k)
    {
      if (k + 1 < rows.size())
        {
          spaced = spaced && rows[k][0] == 100. * k;
          above  = above && rows[k][1] >= 1e-5;
        }
      energy = energy && std::isfinite(rows[k][2]) && rows[k][2] >= 0;
      // Stages 1 then 2. Stage 2 starts at the first check below 1e-2
      // (every 10th step), after that step's row: a row of stage 1 below
      // 1e-2 is the last of stage 1.
      const bool last_of_one = k + 1 == rows.size() || rows[k + 1][3] == 2;
      stages                 = stages && (rows[k][3] == 1 || rows[k][3] == 2) &&
               (k == 0 || rows[k][3] >= rows[k - 1][3]) &&
               (rows[k][3] == 2 || rows[k][1] >= 1e-2 || last_of_one);
    }
  const auto &last = rows.back();
  log.check_true("rows every 100 steps", spaced);
  log.check_true("every row before the last above the tolerance", above);
  log.check_true("the last row after the one before it, within 100 steps",
                 last[0] > rows[rows.size() - 2][0] &&
                   last[0] <= rows[rows.size() - 2][0] + 100);
  log.check_below("last row: unbalanced force over the largest weight",
                  last[1],
                  1e-5);
  log.check_true("kinetic energy finite and not negative", energy);
  log.check_true("stage 1 above 1e-2 of the weight, 2 after it", stages);
  log.check_true("the last row in stage 2", rows.back()[3] == 2);
  {
    fdem::Simulation sim(fdem::Parameters::from_string(scene(false), "."));
    sim.run();
  }
  log.check_true("no relaxation.csv without the relaxation",
                 std::filesystem::exists("results/solved/energy.csv") &&
                   !std::filesystem::exists("results/solved/relaxation.csv"));
}
