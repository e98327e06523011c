Point(1) = {0, 0, 0}; Point(2) = {31.6, 0, 0};
Point(3) = {31.6, 31.6, 0}; Point(4) = {0, 31.6, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 3} = 317;
Transfinite Curve{2, 4} = 317;
Transfinite Surface{1};
Physical Surface("rock") = {1}; Physical Curve("bottom") = {1};
