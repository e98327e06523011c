// A 20 x 5 m block on a flat base, the two joined by the joint "joint";
// prm/block_on_plane.prm tilts gravity by 25 deg, which makes the base an
// incline of 25 deg. The limit equilibrium is exact: the block stays if the
// joint's friction angle is above 25 deg. h (mesh size) from the command
// line or an including .geo; 0.375 m is the mesh on which the block slid
// at 26 deg until the fix of 2026-12-21 (doc/validation.md 0.2, 0.0).
If (!Exists(h)) h = 0.375; EndIf
Point(1) = {-5, -5, 0, h}; Point(2) = {35, -5, 0, h};
Point(3) = {35, 0, 0, h};  Point(4) = {25, 0, 0, h};
Point(5) = {5, 0, 0, h};   Point(6) = {-5, 0, 0, h};
Point(7) = {25, 5, 0, h};  Point(8) = {5, 5, 0, h};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 6}; Line(6) = {6, 1};
Line(7) = {4, 7}; Line(8) = {7, 8}; Line(9) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {-4, 7, 8, 9};      Plane Surface(2) = {2};
Physical Surface("base")  = {1};
Physical Surface("block") = {2};
Physical Curve("joint")   = {4};
Physical Curve("bottom")  = {1};
