// The small scene of issue 18's start-up goal: a 10 m elastic square,
// 32 x 32 squares cut in two (2,048 triangles), fixed at its base.
Point(1) = {0, 0, 0, 1};
Point(2) = {10, 0, 0, 1};
Point(3) = {10, 10, 0, 1};
Point(4) = {0, 10, 0, 1};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 33;
Transfinite Surface{1};
Physical Surface("rock") = {1};
Physical Curve("bottom") = {1};
