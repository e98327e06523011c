// A 0.5 m slab on a rock joint dipping 26.6 deg on an elastic base (12 m x
// 7 m), coarse: the short scene of the study examples and of the study
// tests. The slab and the base share the curve "joint" (Line 4).
h = 1.0;  // mesh size of the base [m]
hs = 0.5; // mesh size along the joint and in the slab [m]
Point(1) = {0, 0, 0, h};
Point(2) = {12, 0, 0, h};
Point(3) = {12, 1, 0, h};
Point(4) = {5, 4.5, 0, hs};
Point(5) = {1, 6.5, 0, hs};
Point(6) = {0, 7, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
t = 0.5 / Sqrt(5);
Point(7) = {1 + t, 6.5 + 2 * t, 0, hs};
Point(8) = {5 + t, 4.5 + 2 * t, 0, hs};
Line(7) = {5, 7};
Line(8) = {7, 8};
Line(9) = {8, 4};
Curve Loop(2) = {-4, -9, -8, -7};
Plane Surface(2) = {2};
Physical Surface("base") = {1};
Physical Surface("slab") = {2};
Physical Curve("base_bottom") = {1};
Physical Curve("joint") = {4};
