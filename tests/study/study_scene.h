// A small scene for the study tests: a 0.5 m slab on a rock joint dipping
// 26.6 deg on an elastic base, the base's bottom moved as a rigid base by
// the x ground motion; coarse, so a member runs in about a second.
#ifndef fdem_tests_study_scene_h
#define fdem_tests_study_scene_h

#include <string>

#include "tests.h"

namespace fdem_test
{
  // extra is appended to the scene (entries set again override).
  inline void
  write_small_slide(const double end_time, const std::string &extra = "")
  {
    write_text("small.geo",
               "h = 1.0; hs = 0.5;\n"
               "Point(1) = {0, 0, 0, h}; Point(2) = {12, 0, 0, h};\n"
               "Point(3) = {12, 1, 0, h}; Point(4) = {5, 4.5, 0, hs};\n"
               "Point(5) = {1, 6.5, 0, hs}; Point(6) = {0, 7, 0, h};\n"
               "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};\n"
               "Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};\n"
               "Curve Loop(1) = {1, 2, 3, 4, 5, 6}; Plane Surface(1) = {1};\n"
               "t = 0.5 / Sqrt(5);\n"
               "Point(7) = {1 + t, 6.5 + 2 * t, 0, hs};\n"
               "Point(8) = {5 + t, 4.5 + 2 * t, 0, hs};\n"
               "Line(7) = {5, 7}; Line(8) = {7, 8}; Line(9) = {8, 4};\n"
               "Curve Loop(2) = {-4, -9, -8, -7}; Plane Surface(2) = {2};\n"
               "Physical Surface(\"base\") = {1};\n"
               "Physical Surface(\"slab\") = {2};\n"
               "Physical Curve(\"base_bottom\") = {1};\n"
               "Physical Curve(\"joint\") = {4};\n");
    write_text("small.prm",
               "subsection Scene\n"
               "  set Name      = small\n"
               "  set Mesh file = small.geo\n"
               "  set Gravity   = 0, -9.81\n"
               "end\n"
               "subsection Time\n"
               "  set End time = " +
                 std::to_string(end_time) +
                 "\n"
                 "end\n"
                 "subsection Bodies\n"
                 "  set Names = base, slab\n"
                 "end\n"
                 "subsection Body base\n"
                 "  set Young modulus = 1e9\n"
                 "end\n"
                 "subsection Body slab\n"
                 "  set Young modulus = 1e9\n"
                 "end\n"
                 "subsection Boundaries\n"
                 "  set Names = base_bottom\n"
                 "end\n"
                 "subsection Boundary base_bottom\n"
                 "  set Type = velocity\n"
                 "  subsection Ground motion x\n"
                 "    set Type       = expression\n"
                 "    set Expression = 0\n"
                 "  end\n"
                 "end\n"
                 "subsection Initial state\n"
                 "  set Static solve = false\n"
                 "end\n"
                 "subsection Contact\n"
                 "  set Penalty factor = 1\n"
                 "end\n"
                 "subsection Joints\n"
                 "  set Names = joint\n"
                 "end\n"
                 "subsection Joint joint\n"
                 "  set Line                    = joint\n"
                 "  set Peak friction angle     = 25\n"
                 "  set Residual friction angle = 18\n"
                 "  set Peak displacement       = 0.005\n"
                 "  set Tangential penalty      = 1e10\n"
                 "end\n"
                 "subsection Output\n"
                 "  set VTU interval = 0.1\n"
                 "  set CSV interval = 0.01\n"
                 "end\n" +
                 extra);
  }
} // namespace fdem_test

#endif
