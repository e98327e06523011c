// The lumped mass of every kind of body equals rho times its area, and
// broken scenes stop before any work with a message that names the file,
// the entry (or element) and what was expected; the executable exits with a
// non-zero code and leaves no output folder.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <cstdlib>
#include <filesystem>

namespace
{
  const std::string good_body =
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Density = 2500\nend\n";

  std::string
  scene(const std::string &mesh, const std::string &rest = good_body)
  {
    return "subsection Scene\n set Name = broken\n set Output directory = "
           "results\n"
           " set Mesh file = " +
           mesh + "\nend\n" + rest;
  }

  // Runs set-up and initial state; returns the message of the InputError.
  std::string
  error_of(const std::string &prm_text)
  {
    try
      {
        fdem::Simulation sim(
          fdem::Parameters::from_string(prm_text, ".", "broken.prm"));
        sim.initialize();
      }
    catch (const fdem::InputError &e)
      {
        return e.what();
      }
    return "NO ERROR";
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;

  // Lumped mass.
  for (const std::string kind : {"elastic", "elastic quads", "fracturable"})
    {
      const bool quads = kind == "elastic quads";
      fdem_test::write_text("rect.geo",
                            fdem_test::rectangle_geo(3, 2, 6, 5, quads));
      const std::string k = quads ? "elastic" : kind;
      fdem::Simulation  sim(fdem::Parameters::from_string(
        scene("rect.geo",
              "subsection Bodies\n set Names = rock\nend\n"
               "subsection Body rock\n set Kind = " +
                k + "\n set Density = 2500\nend\n"),
        "."));
      log.check_relative(kind + ": total lumped mass [kg/m]",
                         sim.lumped_mass(0),
                         2500 * 6.,
                         1e-12);
    }

  // Broken scenes.
  fdem_test::write_text("rect.geo", fdem_test::rectangle_geo(3, 2, 3, 2));
  fdem_test::write_text(
    "two.geo",
    fdem_test::rectangle_geo(3, 2, 3, 2) +
      "Point(5) = {4, 0, 0}; Point(6) = {5, 0, 0}; Point(7) = {5, 1, 0};\n"
      "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 5};\n"
      "Curve Loop(2) = {5, 6, 7}; Plane Surface(2) = {2};\n"
      "Physical Surface(\"block\") = {2};\n");
  fdem_test::write_text(
    "nogroups.geo",
    "Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5};\n"
    "Point(3) = {0, 1, 0, 0.5}; Line(1) = {1, 2}; Line(2) = {2, 3};\n"
    "Line(3) = {3, 1}; Curve Loop(1) = {1, 2, 3};\n"
    "Plane Surface(1) = {1};\n");
  fdem_test::write_text(
    "inverted.msh",
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
    "$PhysicalNames\n1\n2 1 \"rock\"\n$EndPhysicalNames\n"
    "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 2 0 0\n$EndNodes\n"
    "$Elements\n3\n1 2 2 1 1 1 2 3\n2 2 2 1 1 1 4 3\n"
    "3 2 2 1 1 2 5 3\n$EndElements\n");
  fdem_test::write_text("empty.msh", "");
  fdem_test::write_text("corrupt.msh",
                        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n"
                        "1 0 0 0\n2 1 0\n");
  // A block placed half into the rock, and one that only touches it
  // along the rock's right edge (which is allowed).
  const std::string block_geo =
    "Point(5) = {X, 0.5, 0}; Point(6) = {X + 1, 0.5, 0};\n"
    "Point(7) = {X + 1, 1.5, 0}; Point(8) = {X, 1.5, 0};\n"
    "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8};\n"
    "Line(8) = {8, 5}; Curve Loop(2) = {5, 6, 7, 8};\n"
    "Plane Surface(2) = {2}; Physical Surface(\"block\") = {2};\n";
  fdem_test::write_text("overlap.geo",
                        fdem_test::rectangle_geo(3, 2, 3, 2) + "X = 2.5;\n" +
                          block_geo);
  fdem_test::write_text("touch.geo",
                        fdem_test::rectangle_geo(3, 2, 3, 2) + "X = 3;\n" +
                          block_geo);
  const std::string two_bodies =
    "subsection Bodies\n set Names = rock, block\nend\n"
    "subsection Body rock\n set Density = 2500\nend\n"
    "subsection Body block\n set Density = 2500\nend\n"
    "subsection Initial state\n set Static solve = false\nend\n";
  // An AT2 record whose header promises more points than it holds.
  fdem_test::write_text("short.AT2",
                        "PEER STRONG MOTION DATABASE RECORD\nTEST\n"
                        "ACCELERATION TIME HISTORY IN UNITS OF G\n"
                        "NPTS=  8, DT= .01000 SEC\n"
                        "  .1E-02  .2E-02  .3E-02  .4E-02  .5E-02\n");

  const std::vector<std::pair<std::string, std::string>> cases = {
    {"unknown entry",
     scene("rect.geo",
           good_body +
             "subsection Body rock\n set Youngs modulus = 1e9\nend\n")},
    {"Poisson ratio 0.5",
     scene("rect.geo",
           good_body +
             "subsection Body rock\n set Poisson ratio = 0.5\nend\n")},
    {"negative Young modulus",
     scene("rect.geo",
           good_body +
             "subsection Body rock\n set Young modulus = -1e9\nend\n")},
    {"zero density",
     scene("rect.geo",
           good_body + "subsection Body rock\n set Density = 0\nend\n")},
    {"wrong type",
     scene("rect.geo",
           good_body + "subsection Time\n set End time = soon\nend\n")},
    {"missing mesh", scene("nothere.geo")},
    {"empty mesh", scene("empty.msh")},
    {"mesh with no physical groups", scene("nogroups.geo")},
    {"physical surface without a body", scene("two.geo")},
    {"body not in the mesh",
     scene("rect.geo",
           "subsection Bodies\n set Names = granite\nend\n"
           "subsection Body granite\nend\n")},
    {"no bodies", scene("rect.geo", "")},
    {"boundary not in the mesh",
     scene("rect.geo",
           good_body + "subsection Boundaries\n set Names = base\nend\n"
                       "subsection Boundary base\n set Type = fixed\nend\n")},
    {"bad velocity expression",
     scene("rect.geo",
           good_body + "subsection Boundaries\n set Names = left\nend\n"
                       "subsection Boundary left\n set Type = velocity\n"
                       " set Velocity x = sin(\nend\n")},
    {"inverted element", scene("inverted.msh")},
    {"corrupt mesh", scene("corrupt.msh")},
    {"Poisson ratio above 0.5",
     scene("rect.geo",
           good_body +
             "subsection Body rock\n set Poisson ratio = 0.7\nend\n")},
    {"zero Young modulus",
     scene("rect.geo",
           good_body + "subsection Body rock\n set Young modulus = 0\nend\n")},
    {"wrong type of a boolean",
     scene("rect.geo",
           good_body + "subsection Output\n set Write VTU = maybe\nend\n")},
    {"unknown subsection",
     scene("rect.geo",
           good_body + "subsection Bodys\n set Names = rock\nend\n")},
    {"overlapping bodies", scene("overlap.geo", two_bodies)},
    {"AT2 record with a wrong NPTS",
     scene("rect.geo",
           good_body + "subsection Boundaries\n set Names = bottom\nend\n"
                       "subsection Boundary bottom\n set Type = velocity\n"
                       " subsection Ground motion x\n  set Type = AT2\n"
                       "  set File = short.AT2\n  set Quantity = acceleration\n"
                       " end\nend\n")},
    {"time step above the stable limit",
     scene("rect.geo",
           good_body + "subsection Time\n set Time step = 0.01\nend\n")},
  };
  for (const auto &[what, text] : cases)
    {
      std::string msg = error_of(text);
      // The stable limit depends on round-off in its last digits.
      const auto p = msg.find("stable limit of this scene, ");
      if (p != std::string::npos)
        msg =
          msg.substr(0, p + 28) + "<limit>" + msg.substr(msg.find(" s (", p));
      log.line(what + ":\n  " + msg);
    }

  // Bodies that only touch along a line are accepted.
  log.line("touching bodies:\n  " + error_of(scene("touch.geo", two_bodies)));

  // The executable: non-zero exit, no output folder.
  fdem_test::write_text("broken.prm", cases[1].second);
  std::filesystem::remove_all("results/broken");
  const int rc = std::system(FDEM_BINARY " broken.prm > /dev/null 2>&1");
  log.check_true("fdem broken.prm exits with a non-zero code", rc != 0);
  log.check_true("and leaves no output folder",
                 !std::filesystem::exists("results/broken"));
}
