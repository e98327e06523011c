// The lumped mass of every kind of body equals rho times its area, and
// broken scenes stop before any work with a message that names the file,
// the entry (or element) and what was expected; the executable exits with a
// non-zero code and leaves no output folder.
#include <fdem/core/simulation.h>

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

  // The executable: non-zero exit, no output folder.
  fdem_test::write_text("broken.prm", cases[1].second);
  std::filesystem::remove_all("results/broken");
  const int rc = std::system(FDEM_BINARY " broken.prm > /dev/null 2>&1");
  log.check_true("fdem broken.prm exits with a non-zero code", rc != 0);
  log.check_true("and leaves no output folder",
                 !std::filesystem::exists("results/broken"));
}
