// Planar slide of Lisjak & Grasselli (2011), section 4.1, Figure 6: a 30 m
// high rock cut with a 45 degree face; a continuous joint dipping 25 degrees
// out of the face daylights at the toe and cuts off a sliding block.
// Bodies: "block" (above the joint), "slope" (elastic rock above y = -20),
// "base" (the base region below, zero gravity, scaled inertia) tied to the
// slope along "base_top". Absorbing "bottom", "left" and "right"; the seismic
// source is the horizontal line "source" inside the base.
// Mesh size: fine in the block, coarser with distance (h_block, h_near,
// h_far can be set from the command line with -setnumber).
If (!Exists(h_block)) h_block = 1.5; EndIf
If (!Exists(h_near))  h_near  = 2.5; EndIf
If (!Exists(h_far))   h_far   = 6.0; EndIf
// The toe's tip, a 20 deg wedge that the floor bends up as the block
// slides: the block's displacement depends on how finely it is meshed
// (doc/validation.md 0.1, h_block 1.5 m, at 10 s: 0.64 m with the tip at
// 1.5 m, 1.10 m at 0.5 m, 1.03 m at 0.25 m).
If (!Exists(h_toe))   h_toe   = Min(h_block, 0.5); EndIf

H    = 30;                  // height of the cut [m]
face = 45 * Pi / 180;       // face angle
dip  = 25 * Pi / 180;       // joint dip
xc   = H / Tan(face);  // crest edge of the face
xj   = H / Tan(dip);   // where the joint meets the crest
xl   = -80;                 // left edge of the model
xr   = 180;                 // right edge
yb   = -20;                 // top of the base region
yd   = -50;                 // bottom of the model
ys   = -35;                 // the source line

Point(1)  = {0, 0, 0, h_toe};       // toe
Point(2)  = {xc, H, 0, h_block};    // crest edge
Point(3)  = {xj, H, 0, h_block};    // joint daylight at the crest
Point(4)  = {xr, H, 0, h_far};
Point(5)  = {xr, yb, 0, h_far};
Point(6)  = {xl, yb, 0, h_far};
Point(7)  = {xl, 0, 0, h_far};
Point(8)  = {xr, yd, 0, h_far};
Point(9)  = {xl, yd, 0, h_far};
Point(10) = {xl, ys, 0, h_far};
Point(11) = {xr, ys, 0, h_far};
Point(12) = {0, yb, 0, h_near};     // finer below the slope
Point(13) = {xj, yb, 0, h_near};

// Block.
Line(1) = {1, 3};   // the joint
Line(2) = {3, 2};   // crest between face and joint
Line(3) = {2, 1};   // face
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};

// Slope above the base: its top follows the toe floor, the joint and the
// crest beyond the joint.
Line(4)  = {3, 4};
Line(5)  = {4, 5};
Line(6)  = {5, 13};
Line(7)  = {13, 12};
Line(8)  = {12, 6};
Line(9)  = {6, 7};
Line(10) = {7, 1};
Line(11) = {1, 3};  // the joint, as seen from the slope
Curve Loop(2) = {-11, -10, -9, -8, -7, -6, -5, -4};
Plane Surface(2) = {2};

// Base region, with the source line inside it.
Line(12) = {6, 10};
Line(13) = {10, 9};
Line(14) = {9, 8};
Line(15) = {8, 11};
Line(16) = {11, 5};
Line(17) = {10, 11};
Curve Loop(3) = {12, 13, 14, 15, 16, 6, 7, 8};
Plane Surface(3) = {3};
Curve{17} In Surface{3};

Physical Surface("block") = {1};
Physical Surface("slope") = {2};
Physical Surface("base")  = {3};
Physical Curve("joint")    = {1, 11};
Physical Curve("base_top") = {6, 7, 8};
Physical Curve("bottom")   = {14};
Physical Curve("left")     = {9, 12, 13};
Physical Curve("right")    = {5, 15, 16};
Physical Curve("source")   = {17};
Mesh.Algorithm = 6;
