// Small helpers shared by the deal.II-style tests: every test writes its
// deterministic scalars to a file named "output" in the working directory,
// which the test driver compares to <name>.output with numdiff.
#ifndef fdem_tests_tests_h
#define fdem_tests_tests_h

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace fdem_test
{
  // Writes a small input file (mesh geometry, scene) into the working
  // directory of the test.
  inline void
  write_text(const std::string &file, const std::string &text)
  {
    std::ofstream(file) << text;
  }

  // A Gmsh rectangle [0, L] x [0, H] with structured cells (nx by ny
  // intervals; triangles unless quads), physical surface "rock" and
  // physical lines "bottom", "right", "top", "left".
  inline std::string
  rectangle_geo(const double       L,
                const double       H,
                const unsigned int nx,
                const unsigned int ny,
                const bool         quads = false)
  {
    std::string g;
    g += "L = " + std::to_string(L) + "; H = " + std::to_string(H) + ";\n";
    g += "Point(1) = {0, 0, 0}; Point(2) = {L, 0, 0};\n";
    g += "Point(3) = {L, H, 0}; Point(4) = {0, H, 0};\n";
    g += "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; "
         "Line(4) = {4, 1};\n";
    g += "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n";
    g += "Transfinite Curve{1, 3} = " + std::to_string(nx + 1) + ";\n";
    g += "Transfinite Curve{2, 4} = " + std::to_string(ny + 1) + ";\n";
    g += "Transfinite Surface{1};\n";
    if (quads)
      g += "Recombine Surface{1};\n";
    g += "Physical Surface(\"rock\") = {1};\n";
    g += "Physical Curve(\"bottom\") = {1}; Physical Curve(\"right\") = {2};\n";
    g += "Physical Curve(\"top\") = {3}; Physical Curve(\"left\") = {4};\n";
    return g;
  }

  // Writes lines into ./output. A physics check writes the value, the
  // reference, the error and the verdict; values are rounded to a few
  // significant digits so that round-off does not change the file.
  class Log
  {
  public:
    Log()
        : out("output")
    {
    }

    // Relative check: |value - reference| <= tol * |reference|.
    bool
    check_relative(const std::string &what,
                   const double       value,
                   const double       reference,
                   const double       tol)
    {
      const double err =
        std::abs(value - reference) / std::max(std::abs(reference), 1e-300);
      return write(what, value, reference, err, tol, err <= tol);
    }

    // Absolute check: |value - reference| <= tol.
    bool
    check_absolute(const std::string &what,
                   const double       value,
                   const double       reference,
                   const double       tol)
    {
      const double err = std::abs(value - reference);
      return write(what, value, reference, err, tol, err <= tol);
    }

    // A bound: value <= limit.
    bool
    check_below(const std::string &what, const double value, const double limit)
    {
      const bool ok = value <= limit;
      std::printf("%s: value %.9g limit %.9g %s\n",
                  what.c_str(),
                  value,
                  limit,
                  ok ? "ok" : "FAILED");
      out << what << ": " << (ok ? "below " : "ABOVE ") << round(limit)
          << (ok ? " : ok" : " : FAILED (" + round(value) + ")") << "\n";
      return ok;
    }

    // A yes/no fact.
    bool
    check_true(const std::string &what, const bool ok)
    {
      out << what << ": " << (ok ? "yes : ok" : "no : FAILED") << "\n";
      return ok;
    }

    void
    line(const std::string &s)
    {
      out << s << "\n";
    }

    static std::string
    round(const double v, const int digits = 3)
    {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
      return buf;
    }

    std::ofstream out;

  private:
    bool
    write(const std::string &what,
          const double       value,
          const double       reference,
          const double       err,
          const double       tol,
          const bool         ok)
    {
      std::printf(
        "%s: value %.9g reference %.9g error %.3g tolerance %.3g %s\n",
        what.c_str(),
        value,
        reference,
        err,
        tol,
        ok ? "ok" : "FAILED");
      // The stored output holds the reference and the verdict; the measured
      // value and error go in only on failure, so that round-off changes in
      // the value do not make a passing test differ from its output file.
      out << what << ": reference " << round(reference, 4) << ", tolerance "
          << round(tol, 2);
      if (ok)
        out << " : ok\n";
      else
        out << " : FAILED (value " << round(value, 6) << ", error "
            << round(err, 3) << ")\n";
      return ok;
    }
  };
  // A simulation's energy term or joint value by name (NaN if it has
  // none): Sim is fdem::Simulation, a template so that this header needs
  // no fdem header.
  template <typename Sim>
  double
  energy_term(const Sim &sim, const std::string &name)
  {
    for (const auto &t : sim.energy_terms())
      if (t.name == name)
        return t.value;
    return std::nan("");
  }

  template <typename Sim>
  double
  joint_value(const Sim &sim, const std::string &name)
  {
    for (const auto &p : sim.joint_values())
      if (p.first == name)
        return p.second;
    return std::nan("");
  }

  // The fragments of the body named `body` (sim.fragments().compute() on
  // the current state), in their order.
  template <typename Sim>
  auto
  body_fragments(Sim &sim, const std::string &body)
  {
    const unsigned int b   = sim.body_index(body);
    auto               all = sim.fragments().compute(sim.state());
    decltype(all)      out;
    for (const auto &g : all)
      if (g.body == b)
        out.push_back(g);
    return out;
  }

  // Mass-weighted mean over the nodes of body b of a nodal array of
  // sim.state() (x, vx, vy, ...): the centre of mass, its velocity.
  template <typename Sim, typename Array>
  double
  body_mean(Sim &sim, const unsigned int b, const Array &values)
  {
    const auto &s = sim.state();
    double      M = 0, m = 0;
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      if (s.body[i] == b)
        {
          M += s.mass[i];
          m += s.mass[i] * values[i];
        }
    return m / M;
  }
} // namespace fdem_test

#endif
