// O-grid around a hole: a square plate with a round hole, meshed as 4
// transfinite + recombined blocks between the hole and the square.
If (!Exists(N)) N = 4; EndIf   // cells along each arc and each side of the square
If (!Exists(M)) M = 3; EndIf   // radial cells, hole to square
If (!Exists(L)) L = 2; EndIf   // cells across the thickness
r = 0.4; s = 1; h = 0.5;
c = r / Sqrt(2);
Point(1) = {0, 0, 0};
Point(2) = {-c, -c, 0}; Point(3) = {c, -c, 0}; Point(4) = {c, c, 0}; Point(5) = {-c, c, 0};
Point(6) = {-s, -s, 0}; Point(7) = {s, -s, 0}; Point(8) = {s, s, 0}; Point(9) = {-s, s, 0};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Line(5) = {6, 7}; Line(6) = {7, 8}; Line(7) = {8, 9}; Line(8) = {9, 6};
Line(9) = {2, 6}; Line(10) = {3, 7}; Line(11) = {4, 8}; Line(12) = {5, 9};
Curve Loop(1) = {1, 10, -5, -9};   Plane Surface(1) = {1};
Curve Loop(2) = {2, 11, -6, -10};  Plane Surface(2) = {2};
Curve Loop(3) = {3, 12, -7, -11};  Plane Surface(3) = {3};
Curve Loop(4) = {4, 9, -8, -12};   Plane Surface(4) = {4};
Extrude {0, 0, h} { Surface{1, 2, 3, 4}; }
// Divisions by curve: across the plate L, radial (ends at different radii) M, else N.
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
