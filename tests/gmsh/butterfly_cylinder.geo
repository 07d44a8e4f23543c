// Butterfly (O-grid) cylinder: a centre box and 4 blocks around it, each a
// transfinite + recombined volume.
If (!Exists(N)) N = 4; EndIf   // cells along each side of the centre square
If (!Exists(M)) M = 3; EndIf   // radial cells of the outer blocks
If (!Exists(L)) L = 5; EndIf   // cells along the axis
a = 0.4; r = 1; h = 2;
c = r / Sqrt(2);
Point(1) = {0, 0, 0};
Point(2) = {-a, -a, 0}; Point(3) = {a, -a, 0}; Point(4) = {a, a, 0}; Point(5) = {-a, a, 0};
Point(6) = {-c, -c, 0}; Point(7) = {c, -c, 0}; Point(8) = {c, c, 0}; Point(9) = {-c, c, 0};
Line(1) = {2, 3}; Line(2) = {3, 4}; Line(3) = {4, 5}; Line(4) = {5, 2};
Circle(5) = {6, 1, 7}; Circle(6) = {7, 1, 8}; Circle(7) = {8, 1, 9}; Circle(8) = {9, 1, 6};
Line(9) = {2, 6}; Line(10) = {3, 7}; Line(11) = {4, 8}; Line(12) = {5, 9};
Curve Loop(1) = {1, 2, 3, 4};      Plane Surface(1) = {1};
Curve Loop(2) = {1, 10, -5, -9};   Plane Surface(2) = {2};
Curve Loop(3) = {2, 11, -6, -10};  Plane Surface(3) = {3};
Curve Loop(4) = {3, 12, -7, -11};  Plane Surface(4) = {4};
Curve Loop(5) = {4, 9, -8, -12};   Plane Surface(5) = {5};
Extrude {0, 0, h} { Surface{1, 2, 3, 4, 5}; }
// Divisions by curve: along the axis L, radial (ends at different radii) M, else N.
curves[] = Curve{:};
For i In {0 : #curves[] - 1}
  ends[] = PointsOf{ Curve{curves[i]}; };
  p[] = Point{ends[0]}; q[] = Point{ends[1]};
  If (Fabs(p[2] - q[2]) > 1e-9)
    Transfinite Curve {curves[i]} = L + 1;
  ElseIf (Fabs(Hypot(p[0], p[1]) - Hypot(q[0], q[1])) > 1e-9)
    Transfinite Curve {curves[i]} = M + 1;
  Else
    Transfinite Curve {curves[i]} = N + 1;
  EndIf
EndFor
Transfinite Surface {:};
Recombine Surface {:};
Transfinite Volume {:};
