// The planar slide's mesh (prm/planar_slide.geo) with the block at
// h_block = 2.12 m instead of 1.5 m, the tip of the toe still at 0.5 m:
// within 2.5 % of the finer meshes for the block's displacement at 10 s
// (doc/validation.md 0.1) at 0.8 of their cells and a 1.3 times larger
// step, for studies of many members (prm/studies/planar_slide_ida.prm).
h_block = 2.12;
Include "../planar_slide.geo";
