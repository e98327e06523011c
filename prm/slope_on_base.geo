// A 30 m rock slope (face at 37 degrees, crest at y = 60 m) on a base
// 100 m wide and 30 m deep, for the seismic input examples. The slope and
// the base are bodies of their own, tied along "interface"; "bottom" and
// "sides" (both sides of base and slope) take the far-field conditions.
h = 4;
Point(1) = {0, 0, 0, h};
Point(2) = {100, 0, 0, h};
Point(3) = {100, 30, 0, h};
Point(4) = {30, 30, 0, h};
Point(5) = {0, 30, 0, h};
Point(6) = {100, 60, 0, h};
Point(7) = {70, 60, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 1};
Line(6) = {3, 6};
Line(7) = {6, 7};
Line(8) = {7, 4};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Curve Loop(2) = {-3, 6, 7, 8};
Plane Surface(2) = {2};
Physical Surface("base") = {1};
Physical Surface("slope") = {2};
Physical Curve("bottom") = {1};
Physical Curve("sides") = {2, 5, 6};
Physical Curve("interface") = {3};
