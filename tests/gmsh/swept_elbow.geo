// A swept part: an L-shaped section of 3 transfinite quad patches, swept a
// quarter turn about the y axis by Extrude with Layers and Recombine (an
// elbow), so every hex is a prism of a section quad over one layer.
If (!Exists(N)) N = 2; EndIf   // cells along each side of a section patch
If (!Exists(K)) K = 6; EndIf   // layers of the sweep
Point(1) = {1, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {3, 0, 0};
Point(4) = {1, 1, 0}; Point(5) = {2, 1, 0}; Point(6) = {3, 1, 0};
Point(7) = {1, 2, 0}; Point(8) = {2, 2, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {4, 5}; Line(4) = {5, 6}; Line(5) = {7, 8};
Line(6) = {1, 4}; Line(7) = {2, 5}; Line(8) = {3, 6}; Line(9) = {4, 7}; Line(10) = {5, 8};
Curve Loop(1) = {1, 7, -3, -6};  Plane Surface(1) = {1};
Curve Loop(2) = {2, 8, -4, -7};  Plane Surface(2) = {2};
Curve Loop(3) = {3, 10, -5, -9}; Plane Surface(3) = {3};
Transfinite Curve {1:10} = N + 1;
Transfinite Surface {1, 2, 3};
Recombine Surface {1, 2, 3};
Extrude {{0, 1, 0}, {0, 0, 0}, Pi / 2} { Surface{1, 2, 3}; Layers{K}; Recombine; }
