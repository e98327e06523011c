// The seismic source of Lisjak & Grasselli (2011, sec. 3.2): velocity
// histories prescribed in x and y at the node nearest to a point inside the
// model, here the El Centro 1940 NS acceleration record (PEER AT2,
// integrated with baseline correction) in x and an expression in y, in a
// block with absorbing sides and base. The node's half-step velocity must
// be the history at the half step to round-off, for every step; a probe at
// the same point reports it in probes.csv. Then the same for a line of
// nodes (the base moving with a CSV velocity record, a rigid base motion).
#include <fdem/driver/simulation.h>
#include <fdem/scene/time_history.h>

#include "../tests.h"

#include <cmath>
#include <fstream>
#include <sstream>

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("block.geo", fdem_test::rectangle_geo(40, 20, 8, 4));
  const std::string record = std::string(FDEM_SOURCE_DIR) +
                             "/prm/records/RSN6_IMPVALL.I_I-ELC180-hor1.AT2";
  const std::string prm =
    "subsection Scene\n set Name = source\n set Mesh file = block.geo\n"
    " set Gravity = 0, 0\n set Output directory = .\nend\n"
    "subsection Time\n set End time = 3\nend\n"
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Density = 2700\n set Young modulus = 1e9\n"
    " set Poisson ratio = 0.25\nend\n"
    "subsection Boundaries\n set Names = bottom, left, right\nend\n"
    "subsection Boundary bottom\n set Type = absorbing\nend\n"
    "subsection Boundary left\n set Type = absorbing\nend\n"
    "subsection Boundary right\n set Type = absorbing\nend\n"
    "subsection Seismic source\n set Points = 21, 9\n"
    " subsection Ground motion x\n  set Type = AT2\n  set File = " +
    record +
    "\n  set Quantity = acceleration\n end\n"
    " subsection Ground motion y\n  set Type = expression\n"
    "  set Expression = 0.05*sin(2*pi*2*t)\n end\nend\n"
    "subsection Probes\n set Names = source\n set Points = 21, 9\nend\n"
    "subsection Initial state\n set Static solve = false\nend\n"
    "subsection Output\n set Write VTU = false\n set Progress = false\n"
    " set CSV interval = 0\nend\n";
  fdem::Simulation sim(fdem::Parameters::from_string(prm, "."));
  sim.initialize();

  // The reference histories, made here from the same specification.
  fdem::TimeHistorySpec sx;
  sx.type       = "AT2";
  sx.file       = record;
  sx.quantity   = "acceleration";
  const auto vx = fdem::make_velocity_history(sx, ".");
  const auto vy = fdem::TimeHistory::from_expression("0.05*sin(2*pi*2*t)");
  const unsigned int node = sim.nearest_node(21, 9);
  const auto        &s    = sim.state();
  log.check_true(
    "the source node is the mesh point (20, 10) nearest to (21, 9)",
    std::hypot(s.X[node] - 20, s.Y[node] - 10) < 1e-9);
  const double        dt  = sim.time_step();
  const unsigned long n   = std::ceil(3 / dt);
  double              err = 0, peak = 0;
  for (unsigned long k = 0; k < n; ++k)
    {
      sim.advance(1);
      const double t = s.time - 0.5 * dt;
      err            = std::max({err,
                                 std::abs(s.vx[node] - vx.value(t)),
                                 std::abs(s.vy[node] - vy.value(t))});
      peak = std::max({peak, std::abs(vx.value(t)), std::abs(vy.value(t))});
    }
  log.check_below("largest difference of the source node's velocity to the "
                  "history over 3 s, relative to the peak",
                  err / peak,
                  1e-12);

  // Through run(): the probe at the source point, mean of the two half
  // steps, against the history averaged the same way.
  fdem::Simulation run(fdem::Parameters::from_string(prm, "."));
  run.run();
  std::ifstream in("source/probes.csv");
  std::string   line;
  std::getline(in, line);
  log.check_true("probes.csv header",
                 line == "time,source_vx,source_vy,"
                         "source_ax,source_ay");
  double       perr = 0;
  unsigned int rows = 0;
  const double h    = run.time_step();
  while (std::getline(in, line))
    {
      std::istringstream row(line);
      double             t, px, py, ax, ay;
      char               c;
      row >> t >> c >> px >> c >> py >> c >> ax >> c >> ay;
      const double ref_x =
        0.5 * (vx.value(t - 0.5 * h) + vx.value(t + 0.5 * h));
      const double ref_a = (vx.value(t + 0.5 * h) - vx.value(t - 0.5 * h)) / h;
      perr               = std::max(
        {perr, std::abs(px - ref_x) / peak, std::abs(ax - ref_a) * h / peak});
      ++rows;
    }
  log.check_true("probes.csv has a row per step", rows + 1 >= 3 / h);
  log.check_below("probe velocity and acceleration against the history, "
                  "relative to the peak",
                  perr,
                  1e-7);

  // A line of nodes (the base, a rigid base motion): vx from a CSV velocity
  // record in cm/s, vy held at zero by the Velocity y expression.
  fdem_test::write_text("pulse.csv",
                        "# t [s], v [cm/s]\ntime,velocity\n0,0\n0.1,12\n"
                        "0.25,-7\n0.4,3\n0.6,0\n");
  const std::string line_prm =
    "subsection Scene\n set Mesh file = block.geo\n set Gravity = 0, 0\n"
    "end\n"
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Density = 2700\n set Young modulus = 1e9\n"
    "end\n"
    "subsection Boundaries\n set Names = bottom, left, right\nend\n"
    "subsection Boundary bottom\n set Type = velocity\n"
    " subsection Ground motion x\n  set Type = CSV\n  set File = pulse.csv\n"
    "  set Units = cm/s\n end\nend\n"
    "subsection Boundary left\n set Type = absorbing\nend\n"
    "subsection Boundary right\n set Type = absorbing\nend\n"
    "subsection Initial state\n set Static solve = false\nend\n";
  fdem::Simulation base(fdem::Parameters::from_string(line_prm, "."));
  base.initialize();
  const auto pulse =
    fdem::TimeHistory::from_csv_file("pulse.csv",
                                     1.0,
                                     fdem::Units::centimeter_per_second);
  const auto  &sb      = base.state();
  double       lerr    = 0;
  unsigned int on_line = 0;
  for (std::size_t i = 0; i < sb.n_nodes(); ++i)
    on_line += std::abs(sb.Y[i]) < 1e-9;
  const unsigned long nb = std::ceil(1 / base.time_step());
  for (unsigned long k = 0; k < nb; ++k)
    {
      base.advance(1);
      const double t = sb.time - 0.5 * base.time_step();
      for (std::size_t i = 0; i < sb.n_nodes(); ++i)
        if (std::abs(sb.Y[i]) < 1e-9)
          lerr = std::max(
            {lerr, std::abs(sb.vx[i] - pulse.value(t)), std::abs(sb.vy[i])});
    }
  log.check_true("the base line has 9 nodes", on_line == 9);
  log.check_below("largest difference of the base nodes' velocity to the CSV "
                  "record over 1 s, relative to its peak",
                  lerr / 0.12,
                  1e-12);
}
