// A scene of two bodies (an elastic slab and a fracturable block on it, not
// touching) writes VTU/PVTU/PVD that VTK's own reader (the one ParaView
// uses) opens, with every field and all cells of both bodies, and an energy
// CSV whose header names the balance terms.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cstdio>
#include <fstream>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text(
    "two_bodies.geo",
    "Point(1) = {0, 0, 0, 0.5}; Point(2) = {4, 0, 0, 0.5};\n"
    "Point(3) = {4, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; "
    "Line(4) = {4, 1};\n"
    "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
    "Point(5) = {1, 2, 0, 0.25}; Point(6) = {2, 2, 0, 0.25};\n"
    "Point(7) = {2, 3, 0, 0.25}; Point(8) = {1, 3, 0, 0.25};\n"
    "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; "
    "Line(8) = {8, 5};\n"
    "Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(2) = {2};\n"
    "Physical Surface(\"slab\") = {1};\n"
    "Physical Surface(\"block\") = {2};\n"
    "Physical Curve(\"base\") = {1};\n");
  const std::string prm =
    "subsection Scene\n set Name = two_bodies\n"
    " set Mesh file = two_bodies.geo\n"
    " set Output directory = results\nend\n"
    "subsection Time\n set End time = 0.01\nend\n"
    "subsection Bodies\n set Names = slab, block\nend\n"
    "subsection Body slab\nend\n"
    "subsection Body block\n set Kind = fracturable\nend\n"
    "subsection Boundaries\n set Names = base\nend\n"
    "subsection Boundary base\n set Type = fixed\nend\n"
    "subsection Output\n set Progress = false\n"
    " set VTU interval = 0.005\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.run();
  log.line("cells in the scene: " + std::to_string(sim.n_cells()));
  const std::string cmd = std::string("/usr/bin/python3 ") + FDEM_SOURCE_DIR +
                          "/tools/check_vtu.py results/two_bodies/solution.pvd";
  if (FILE *p = popen(cmd.c_str(), "r"))
    {
      char line[1024];
      while (fgets(line, sizeof(line), p))
        log.out << "VTK reader: " << line;
      pclose(p);
    }
  std::ifstream csv("results/two_bodies/energy.csv");
  std::string   header;
  std::getline(csv, header);
  log.line("energy CSV header: " + header);
}
