// Geometry helpers shared by the contact tests: blocks as Gmsh rectangles
// with structured cells, each its own physical surface (body).
#ifndef fdem_tests_discrete_contact_scenes_h
#define fdem_tests_discrete_contact_scenes_h

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace fdem_test
{
  // Appends a rectangle [x0, x0 + W] x [y0, y0 + H] rotated by `angle`
  // [rad] about (xr, yr), with nx by ny structured cells (quads if asked),
  // as physical surface `name`, its bottom edge as physical line
  // `name`_bottom and its top as `name`_top. Entity numbers start at 100 k.
  inline std::string
  block_geo(const std::string &name,
            const unsigned int k,
            const double       x0,
            const double       y0,
            const double       W,
            const double       H,
            const unsigned int nx,
            const unsigned int ny,
            const bool         quads = false,
            const double       angle = 0,
            const double       xr    = 0,
            const double       yr    = 0)
  {
    const std::string b  = std::to_string(100 * k);
    auto              id = [&](int i) { return std::to_string(100 * k + i); };
    std::string       g;
    auto              point = [&](int i, double x, double y) {
      const double c = std::cos(angle), s = std::sin(angle);
      const double X = xr + c * (x - xr) - s * (y - yr);
      const double Y = yr + s * (x - xr) + c * (y - yr);
      char         buf[128];
      std::snprintf(buf, sizeof(buf), "%.15g, %.15g", X, Y);
      g += "Point(" + id(i) + ") = {" + buf + ", 0};\n";
    };
    point(1, x0, y0);
    point(2, x0 + W, y0);
    point(3, x0 + W, y0 + H);
    point(4, x0, y0 + H);
    g += "Line(" + id(1) + ") = {" + id(1) + ", " + id(2) + "};\n";
    g += "Line(" + id(2) + ") = {" + id(2) + ", " + id(3) + "};\n";
    g += "Line(" + id(3) + ") = {" + id(3) + ", " + id(4) + "};\n";
    g += "Line(" + id(4) + ") = {" + id(4) + ", " + id(1) + "};\n";
    g += "Curve Loop(" + id(1) + ") = {" + id(1) + ", " + id(2) + ", " + id(3) +
         ", " + id(4) + "};\n";
    g += "Plane Surface(" + id(1) + ") = {" + id(1) + "};\n";
    g += "Transfinite Curve{" + id(1) + ", " + id(3) +
         "} = " + std::to_string(nx + 1) + ";\n";
    g += "Transfinite Curve{" + id(2) + ", " + id(4) +
         "} = " + std::to_string(ny + 1) + ";\n";
    g += "Transfinite Surface{" + id(1) + "};\n";
    if (quads)
      g += "Recombine Surface{" + id(1) + "};\n";
    g += "Physical Surface(\"" + name + "\") = {" + id(1) + "};\n";
    g += "Physical Curve(\"" + name + "_bottom\") = {" + id(1) + "};\n";
    g += "Physical Curve(\"" + name + "_top\") = {" + id(3) + "};\n";
    return g;
  }

  // A body subsection.
  inline std::string
  body_prm(const std::string &name,
           const double       E,
           const double       rho,
           const std::string &velocity = "0, 0",
           const std::string &extra    = "")
  {
    return "subsection Body " + name +
           "\n set Young modulus = " + std::to_string(E) +
           "\n set Density = " + std::to_string(rho) +
           "\n set Poisson ratio = 0.25\n set Initial velocity = " + velocity +
           "\n" + extra + "end\n";
  }

  // A rubble pile (the benchmarks' scene): n x n square elastic blocks of
  // 0.5 m, 4 x 4 cells (32 triangles) each, in staggered rows 2 cm apart,
  // in a rigid box, under gravity, Coulomb 30 deg. Writes the mesh to
  // geo_file (give an absolute path, or one relative to the scene's
  // folder) and returns the scene without its Initial state subsection.
  inline std::string
  rubble_scene(const unsigned int n, const std::string &geo_file)
  {
    const double b = 0.5, gap = 0.02;
    std::string  geo, names, bodies;
    unsigned int k = 0;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i, ++k)
        {
          const std::string name = "b" + std::to_string(k);
          const double      x0   = 0.05 + i * (b + gap) + (j % 2) * 0.5 * b;
          const double      y0   = 0.01 + j * (b + gap);
          geo += block_geo(name, k + 1, x0, y0, b, b, 4, 4);
          names += (k ? ", " : "") + name;
          bodies += body_prm(name, 1e9, 2700);
        }
    std::ofstream(geo_file) << geo;
    const double W = 0.1 + n * (b + gap) + 0.5 * b;
    const double H = 2 * n * (b + gap);
    char         walls[256];
    std::snprintf(
      walls, sizeof(walls), "0, %g; 0, 0; %g, 0; %g, %g", H, W, W, H);
    return "subsection Scene\n set Mesh file = " + geo_file +
           "\n set Gravity = 0, -9.81\nend\n"
           "subsection Bodies\n set Names = " +
           names + "\nend\n" + bodies +
           "subsection Rigid walls\n set Names = box\nend\n"
           "subsection Rigid wall box\n set Points = " +
           walls +
           "\nend\n"
           "subsection Contact\n set Friction angle = 30\nend\n";
  }
} // namespace fdem_test

#endif
