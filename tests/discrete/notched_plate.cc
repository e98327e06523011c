// A notched plate in tension breaks at the notch: a fracturable plate
// 0.2 m x 0.05 m with a V-notch 10 mm deep at the middle of its lower edge
// (MeshAdapt triangles of about 4 mm), on rollers at its left end and
// pulled at its right end at 0.05 m/s (ramped over 0.1 ms; the peak comes
// after about 20 P-wave transits of the plate). Checked: the plate breaks
// into exactly 2 fragments, every crack lies within 20 mm of the notch,
// and the energy balance (kinetic + stored + dissipated - boundary work)
// closes within 1 % of the work done by the boundary, through the
// fracture, at the end of the run.
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/discrete/fragments.h>
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text(
    "plate.geo",
    "lc = 4e-3;\nMesh.Algorithm = 1;\n"
    "Point(1) = {0, 0, 0, lc}; Point(2) = {0.095, 0, 0, lc};\n"
    "Point(3) = {0.1, 0.01, 0, lc}; Point(4) = {0.105, 0, 0, lc};\n"
    "Point(5) = {0.2, 0, 0, lc}; Point(6) = {0.2, 0.05, 0, lc};\n"
    "Point(7) = {0, 0.05, 0, lc};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};\n"
    "Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 7};\n"
    "Line(7) = {7, 1};\n"
    "Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7}; Plane Surface(1) = {1};\n"
    "Physical Surface(\"plate\") = {1};\n"
    "Physical Curve(\"left\") = {7}; Physical Curve(\"right\") = {5};\n");
  const std::string prm =
    "subsection Scene\n set Mesh file = plate.geo\n set Gravity = 0, 0\nend\n"
    "subsection Time\n set End time = 3e-3\nend\n"
    "subsection Bodies\n set Names = plate\nend\n"
    "subsection Body plate\n set Kind = fracturable\n"
    " set Young modulus = 1e10\n set Poisson ratio = 0.25\n"
    " subsection Fracture\n  set Model = munjiza\n"
    "  set Tensile strength = 5e6\n  set Cohesion = 15e6\n"
    "  set Mode I fracture energy = 20\n end\nend\n"
    "subsection Boundaries\n set Names = left, right\nend\n"
    "subsection Boundary left\n set Type = roller\nend\n"
    "subsection Boundary right\n set Type = velocity\n"
    " set Velocity x = 0.05 * min(t / 1e-4, 1)\n set Constrain y = false\n"
    "end\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();
  const auto         &s  = sim.state();
  const auto         &ci = sim.cohesive_interfaces();
  const unsigned long n =
    std::ceil(sim.parameters().time.end_time / sim.time_step());
  double worst_error = 0;
  sim.advance(n % 100);
  for (unsigned long k = n % 100; k < n; k += 100)
    {
      sim.advance(100);
      double E = sim.kinetic_energy(), W = 0;
      for (const auto &t : sim.energy_terms())
        if (t.kind == fdem::EnergyTerm::work)
          {
            E -= t.value;
            W += t.value;
          }
        else
          E += t.value;
      // The error is measured against the input work of the whole run
      // (divided below): against the work done so far it is dominated by
      // the impulsive start of the prescribed velocity in the first steps,
      // where the work is near zero (1.3 % of 5e-6 J/m at t = 6 us).
      worst_error = std::max(worst_error, std::abs(E));
    }
  double fracture = 0, work = 0;
  for (const auto &t : sim.energy_terms())
    {
      if (t.name == "fracture")
        fracture = t.value;
      if (t.kind == fdem::EnergyTerm::work)
        work += t.value;
    }
  worst_error /= work;
  double far = 0;
  for (const unsigned int i : ci.broken_interfaces())
    {
      const unsigned int *nd = ci.nodes(i);
      far = std::max(far, std::abs(0.5 * (s.X[nd[0]] + s.X[nd[1]]) - 0.1));
    }
  std::printf("%zu broken interfaces, crack length %g m, fracture %g J/m, "
              "boundary work %g J/m, largest balance error %g of the work, "
              "farthest crack %g m from the notch\n",
              ci.broken_interfaces().size(),
              ci.crack_length(),
              fracture,
              work,
              worst_error,
              far);
  log.check_true("the plate broke into 2 fragments",
                 sim.fragments().n_fragments() == 2);
  log.check_below("farthest crack from the notch [m]", far, 0.02);
  log.check_below(
    "largest energy balance error over the run / input work of the run",
    worst_error,
    0.01);
}
