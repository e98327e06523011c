// Scenes that used to run into garbage, a crash or a misleading message
// are refused (or warned about) at set-up, before any work, with a message
// that names the entry, the element or the file: a sliver element that
// makes the stable-step estimate fail, implausible physical values, a rigid
// wall through a body, a probe or a seismic source outside the mesh, a
// scene that includes itself, a mesh size far too small for the geometry,
// a 3-D mesh, a .geo syntax error, an absolute 'Scene/Name'. A step equal
// to the limit that a refusal prints is accepted; an include file is found
// beside the file that includes it, and the mesh of an included base
// scene beside that base scene; a record that starts after the end
// time is warned about.
#include <fdem/driver/simulation.h>

#include "../tests.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace
{
  const std::string good_body =
    "subsection Bodies\n set Names = rock\nend\n"
    "subsection Body rock\n set Density = 2500\nend\n";

  std::string
  scene(const std::string &mesh, const std::string &rest = good_body)
  {
    return "subsection Scene\n set Name = refused\n set Output directory = "
           "results\n set Mesh file = " +
           mesh + "\nend\n" + rest;
  }

  // Set-up and initial state; the message of the InputError.
  std::string
  error_of(const std::string &prm_text)
  {
    try
      {
        fdem::Simulation sim(
          fdem::Parameters::from_string(prm_text, ".", "refused.prm"));
        sim.initialize();
      }
    catch (const fdem::InputError &e)
      {
        return e.what();
      }
    return "NO ERROR";
  }

  std::string
  error_of_file(const std::string &file)
  {
    try
      {
        fdem::Simulation sim(fdem::Parameters::from_file(file));
      }
    catch (const fdem::InputError &e)
      {
        return e.what();
      }
    return "NO ERROR";
  }

  std::string
  read(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream t;
    t << in.rdbuf();
    return t.str();
  }
} // namespace

int
main(int argc, char **argv)
{
  fdem::Session  session(argc, argv);
  fdem_test::Log log;
  fdem_test::write_text("rect.geo", fdem_test::rectangle_geo(3, 2, 3, 2));
  // A unit square of four triangles, one of them a sliver 7e-9 m thick
  // along the diagonal.
  fdem_test::write_text("sliver.msh",
                        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
                        "$PhysicalNames\n1\n2 1 \"rock\"\n$EndPhysicalNames\n"
                        "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
                        "5 0.500000005 0.499999995 0\n$EndNodes\n$Elements\n4\n"
                        "1 2 2 1 1 1 2 5\n2 2 2 1 1 2 3 5\n3 2 2 1 1 1 5 3\n"
                        "4 2 2 1 1 1 3 4\n$EndElements\n");
  // A 100 m square with a mesh size of 0.1 mm: 1.5e12 triangles.
  fdem_test::write_text(
    "fine.geo",
    "h = 1e-4;\nPoint(1) = {0, 0, 0, h}; Point(2) = {100, 0, 0, h};\n"
    "Point(3) = {100, 100, 0, h}; Point(4) = {0, 100, 0, h};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; "
    "Line(4) = {4, 1};\nCurve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = "
    "{1};\nPhysical Surface(\"rock\") = {1};\n");
  fdem_test::write_text("box.geo",
                        fdem_test::rectangle_geo(3, 2, 3, 2) +
                          "Extrude {0, 0, 1} { Surface{1}; }\n");
  fdem_test::write_text("syntax.geo",
                        "Point(1) = {0, 0, 0, 0.5};\nPoint(2) = {1, 0, 0;\n");
  fdem_test::write_text("late.csv", "100, 0.1\n100.5, 0.2\n101, 0\n");
  // Found by fuzz/mesh_fuzzer.cc: 4 nodes announced, 5 given, an element
  // line short of its nodes; Gmsh 4.8 segfaults on it.
  fdem_test::write_text("crash.msh",
                        "$MeshFormat\n"
                        "2.2 0 8\n"
                        "$EndMeshFormat\n"
                        "$PhysicalNa\261es\n"
                        "1\n"
                        "2 1 \"rock\"\n"
                        "$EndPhysicalNames\n"
                        "$Nodes\n"
                        "4\n"
                        "1 0 0 0\n"
                        "2 1 0 0\n"
                        "3 1 1 0\n"
                        "4 0 1 0\n"
                        "5 0.500000005 0.499999995 0\n"
                        "$EndNodes\n"
                        "$Elements\n"
                        "4\n"
                        "1 2 2 1 1 1 2 5\n"
                        "2 2 2 1 3 5\n"
                        "3 2 2 1 1 1 5 3\n"
                        "4 2 2 1 1 1 3 4\n"
                        "$EndElements\n");
  fdem_test::write_text("nan.csv", "0, 0\n0.01, nan\n0.02, 0\n");

  const std::string velocity_bc =
    "subsection Boundaries\n set Names = bottom\nend\n"
    "subsection Boundary bottom\n set Type = fixed\nend\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"sliver element", scene("sliver.msh")},
    {"density 1e308",
     scene("rect.geo",
           good_body + "subsection Body rock\n set Density = 1e308\nend\n")},
    {"Young modulus 1e20",
     scene("rect.geo",
           good_body +
             "subsection Body rock\n set Young modulus = 1e20\nend\n")},
    {"gravity 1e6",
     "subsection Scene\n set Name = refused\n set Mesh file = rect.geo\n"
     " set Gravity = 0, -1e6\nend\n" +
       good_body},
    {"rigid wall through the body",
     scene("rect.geo",
           good_body + "subsection Rigid walls\n set Names = wall\nend\n"
                       "subsection Rigid wall wall\n"
                       " set Points = -1, 0.7; 4, 0.7\nend\n")},
    {"rigid wall along the bottom: accepted",
     scene("rect.geo",
           good_body + "subsection Rigid walls\n set Names = wall\nend\n"
                       "subsection Rigid wall wall\n"
                       " set Points = -1, 0; 4, 0\nend\n")},
    {"rigid wall of Young modulus 1e20",
     scene("rect.geo",
           good_body + "subsection Rigid walls\n set Names = wall\nend\n"
                       "subsection Rigid wall wall\n"
                       " set Points = -1, 0; 4, 0\n"
                       " set Young modulus = 1e20\nend\n")},
    {"probe 1000 km outside the mesh",
     scene("rect.geo",
           good_body + "subsection Probes\n set Names = far\n"
                       " set Points = 1e6, 0\nend\n")},
    {"seismic source 1000 km outside the mesh",
     scene("rect.geo",
           good_body + "subsection Seismic source\n set Points = 1e6, 0\n"
                       " subsection Ground motion x\n  set Type = expression\n"
                       "  set Expression = sin(t)\n end\nend\n")},
    {"mesh size 1e-4 on a 100 m square", scene("fine.geo")},
    {"3-D mesh", scene("box.geo")},
    {".geo syntax error", scene("syntax.geo")},
    {"absolute Scene/Name",
     "subsection Scene\n set Name = /tmp/elsewhere\n set Mesh file = "
     "rect.geo\nend\n" +
       good_body},
  };
  for (const auto &[what, text] : cases)
    {
      const auto   t0  = std::chrono::steady_clock::now();
      std::string  msg = error_of(text);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
      // Round-off digits of the power iteration.
      const auto p = msg.find("largest eigenvalue of ");
      if (p != std::string::npos)
        msg =
          msg.substr(0, p + 22) + "<value>" + msg.substr(msg.find(" 1/s", p));
      log.line(what + ":\n  " + msg);
      if (what.find("mesh size") == 0)
        log.check_below("  refused within seconds [s]", seconds, 20);
    }

  // A mesh file that crashes Gmsh is refused (Gmsh runs in a child
  // process); so is a record with a NaN.
  const std::string crash = error_of(scene("crash.msh"));
  std::printf("%s\n", crash.c_str());
  log.check_true("a .msh file that crashes Gmsh: refused, naming it",
                 crash.find("./crash.msh: Gmsh crashed reading it") !=
                   std::string::npos);
  log.line("a record with a NaN:\n  " +
           error_of(scene("rect.geo",
                          good_body + velocity_bc +
                            "subsection Seismic source\n set Points = 1.5, 1\n"
                            " subsection Ground motion x\n  set Type = CSV\n"
                            "  set File = nan.csv\n end\nend\n")));

  // Includes: a scene that includes itself is refused; a relative include
  // is found beside the file that includes it.
  std::filesystem::create_directories("sub");
  fdem_test::write_text("sub/self.prm", "include self.prm\n");
  log.line("scene that includes itself:\n  " + error_of_file("sub/self.prm"));
  fdem_test::write_text("sub/body.prm", good_body);
  fdem_test::write_text("sub/rect.geo", fdem_test::rectangle_geo(3, 2, 3, 2));
  fdem_test::write_text("sub/main.prm",
                        "include body.prm\nsubsection Scene\n set Name = "
                        "inc\n set Mesh file = rect.geo\nend\n");
  log.line("include beside the including file:\n  " +
           error_of_file("sub/main.prm"));
  // A base scene included from another folder finds its mesh beside
  // itself, not beside the including file (there is no rect.geo there).
  std::filesystem::create_directories("other");
  fdem_test::write_text("sub/base.prm",
                        good_body + "subsection Scene\n set Name = based\n"
                                    " set Mesh file = rect.geo\nend\n");
  fdem_test::write_text("other/main.prm", "include ../sub/base.prm\n");
  log.line("a base scene's mesh, included from another folder:\n  " +
           error_of_file("other/main.prm"));

  // The step that a refusal names as the limit passes.
  const std::string big = error_of(
    scene("rect.geo",
          good_body + "subsection Time\n set Time step = 0.01\nend\n"));
  const auto   at = big.find("stable limit of this scene, ");
  const double limit =
    at == std::string::npos ? 0 : std::strtod(big.c_str() + at + 28, nullptr);
  log.check_true("a time step equal to the limit in the refusal is accepted",
                 limit > 0 && error_of(scene("rect.geo",
                                             good_body +
                                               "subsection Time\n set Time "
                                               "step = " +
                                               fdem_test::Log::round(limit, 6) +
                                               "\nend\n")) == "NO ERROR");

  // A record that starts after the end time: a warning.
  fdem_test::write_text(
    "late.prm",
    scene("rect.geo",
          good_body + velocity_bc +
            "subsection Seismic source\n set Points = 1.5, 1\n"
            " subsection Ground motion x\n  set Type = CSV\n"
            "  set File = late.csv\n end\nend\n"
            "subsection Initial state\n set Static solve = false\nend\n"
            "subsection Time\n set End time = 0.001\nend\n"
            "subsection Output\n set Progress = false\n set Overwrite = true\n"
            " set Write VTU = false\nend\n"));
  const int rc = std::system(FDEM_BINARY " late.prm > /dev/null 2> late.err");
  log.check_true("a record after the end time: the run goes on (exit 0)",
                 rc == 0);
  log.check_true("with a warning that it gives no input",
                 read("late.err").find("gives no input in this run") !=
                   std::string::npos);
}
