// Brazilian disc: diameter D = 0.1 m, loaded across its vertical diameter
// through two flats (platens) of half-angle alpha = 6 degrees, where the
// boundaries "top" and "bottom" prescribe the platens' velocity. MeshAdapt
// (algorithm 1) gives edges of all orientations in the centre; Gmsh's
// default frontal mesh there is nearly regular, with no edge along the
// loaded diameter, and the disc would have to break in shear.
R     = 0.05;
alpha = 6 * Pi / 180;
lc    = 3e-3;
Mesh.Algorithm = 1;
w = R * Sin(alpha);
h = R * Cos(alpha);
Point(1) = {0, 0, 0, lc};
Point(2) = {-w, h, 0, lc};
Point(3) = {w, h, 0, lc};
Point(4) = {w, -h, 0, lc};
Point(5) = {-w, -h, 0, lc};
Line(1)   = {2, 3};
Circle(2) = {3, 1, 4};
Line(3)   = {4, 5};
Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Surface("disc") = {1};
Physical Curve("top") = {1};
Physical Curve("bottom") = {3};
