// The crack and fragment output opens with VTK's own readers: the block of
// cohesive_mode_I is pulled until its middle interface breaks, through
// Simulation::run() with snapshots; a python3 script with VTK
// (check_vtk_output.py) then reads the last cracks VTU (one line cell with
// mode, mode_I_fraction, time_of_breaking, energy, length) and the last
// solution PVTU (a fragment field with two fragments); its verdicts are the
// output. Also checks that fragments.csv and the crack columns of
// energy.csv are written.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cstdlib>
#include <fstream>
#include <string>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("block.geo", fdem_test::rectangle_geo(0.1, 0.1, 1, 2));
  const std::string prm =
    "subsection Scene\n set Name = pulled\n set Mesh file = block.geo\n"
    " set Output directory = out\n set Gravity = 0, 0\nend\n"
    "subsection Time\n set End time = 0.14\nend\n"
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Kind = fracturable\n"
    " set Young modulus = 1e10\n set Poisson ratio = 0.25\n"
    " subsection Fracture\n  set Model = munjiza\n"
    "  set Tensile strength = 5e6\n  set Cohesion = 20e6\n"
    "  set Mode I fracture energy = 100\n end\nend\n"
    "subsection Boundaries\n set Names = bottom, top\nend\n"
    "subsection Boundary bottom\n set Type = roller\nend\n"
    "subsection Boundary top\n set Type = velocity\n"
    " set Velocity y = 1e-3 * min(t / 0.005, 1)\n set Constrain x = false\n"
    "end\n"
    "subsection Output\n set VTU interval = 0.07\n set CSV interval = 0.01\n"
    " set Progress = false\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.run();
  const unsigned int n_cracks    = sim.cohesive_interfaces().n_broken();
  const unsigned int n_fragments = sim.fragments().n_fragments();
  log.check_true("one interface broke", n_cracks == 1);
  log.check_true("two fragments", n_fragments == 2);

  // python3 with VTK: the system's interpreter if the one on the path has
  // no VTK (e.g. under pyenv).
  std::string python = "python3";
  if (std::system("python3 -c 'import vtk' > /dev/null 2>&1") != 0 &&
      std::system("/usr/bin/python3 -c 'import vtk' > /dev/null 2>&1") == 0)
    python = "/usr/bin/python3";
  const std::string cmd = python +
                          " " FDEM_SOURCE_DIR
                          "/tests/discrete/check_vtk_output.py "
                          "out/pulled " +
                          std::to_string(n_cracks) + " " +
                          std::to_string(n_fragments) + " > verdicts.txt 2>&1";
  log.check_true("the VTK script ran", std::system(cmd.c_str()) == 0);
  std::ifstream in("verdicts.txt");
  for (std::string line; std::getline(in, line);)
    log.line(line);

  std::ifstream csv("out/pulled/fragments.csv");
  std::string   header, row, last;
  std::getline(csv, header);
  while (std::getline(csv, row))
    last = row;
  // time,step,fragments,...: the last row counts two fragments.
  const auto c1 = last.find(','), c2 = last.find(',', c1 + 1),
             c3 = last.find(',', c2 + 1);
  log.check_true("fragments.csv ends with 2 fragments",
                 last.substr(c2 + 1, c3 - c2 - 1) == "2");
  std::ifstream energy("out/pulled/energy.csv");
  std::getline(energy, header);
  log.check_true("energy.csv has the fracture and crack_length columns",
                 header.find(",fracture,") != std::string::npos &&
                   header.find("crack_length") != std::string::npos);
}
