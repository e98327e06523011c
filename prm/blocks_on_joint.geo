// Blocks falling onto a slope, a slab sliding on a rock joint, a rigid floor
// and a 4 m rigid wall (the wall and floor are polylines in the .prm).
// The slope's base and the slab share the curve "joint" (Line 4), so the
// vertices on it are duplicated between the two bodies.
h = 0.4;   // mesh size of the base [m]
hs = 0.25; // mesh size of the slab and blocks [m]

// Base: (0,0) - (12,0) - (12,1) - incline up to (0,7).
Point(1) = {0, 0, 0, h};
Point(2) = {12, 0, 0, h};
Point(3) = {12, 1, 0, h};
Point(4) = {5, 4.5, 0, hs};
Point(5) = {1, 6.5, 0, hs};
Point(6) = {0, 7, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5}; // the joint
Line(5) = {5, 6};
Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};

// Slab on the joint, 0.5 m thick (normal of the incline: (1, 2)/sqrt(5)).
t = 0.5 / Sqrt(5);
Point(7) = {1 + t, 6.5 + 2 * t, 0, hs};
Point(8) = {5 + t, 4.5 + 2 * t, 0, hs};
Line(7) = {5, 7};
Line(8) = {7, 8};
Line(9) = {8, 4};
Curve Loop(2) = {-4, -9, -8, -7};
Plane Surface(2) = {2};

// Two blocks above the slope.
Point(11) = {2.5, 8.5, 0, hs};
Point(12) = {3.5, 8.5, 0, hs};
Point(13) = {3.5, 9.5, 0, hs};
Point(14) = {2.5, 9.5, 0, hs};
Line(11) = {11, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};
Line(14) = {14, 11};
Curve Loop(3) = {11, 12, 13, 14};
Plane Surface(3) = {3};
Point(21) = {7.5, 6.0, 0, hs};
Point(22) = {8.3, 6.0, 0, hs};
Point(23) = {8.3, 6.8, 0, hs};
Point(24) = {7.5, 6.8, 0, hs};
Line(21) = {21, 22};
Line(22) = {22, 23};
Line(23) = {23, 24};
Line(24) = {24, 21};
Curve Loop(4) = {21, 22, 23, 24};
Plane Surface(4) = {4};

Physical Surface("base") = {1};
Physical Surface("slab") = {2};
Physical Surface("block1") = {3};
Physical Surface("block2") = {4};
Physical Curve("base_bottom") = {1};
Physical Curve("joint") = {4};
