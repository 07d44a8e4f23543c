// Two boxes glued with an offset: box A = [0,2]x[0,1]x[0,1] and box B =
// [1,3]x[0,1]x[1,2] overlap on x in [1,2] only, so each is cut where the
// other ends and the contact face meets the free faces in T-junctions.  Four
// transfinite + recombined unit-cube volumes, glued by Coherence.
If (!Exists(N)) N = 3; EndIf   // cells along x
If (!Exists(M)) M = 2; EndIf   // cells along y
If (!Exists(L)) L = 4; EndIf   // cells along z
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
Box(3) = {1, 0, 1, 1, 1, 1};
Box(4) = {2, 0, 1, 1, 1, 1};
Coherence;
curves[] = Curve{:};
For i In {0 : #curves[] - 1}
  ends[] = PointsOf{ Curve{curves[i]}; };
  p[] = Point{ends[0]}; q[] = Point{ends[1]};
  If (Fabs(p[0] - q[0]) > 1e-9)
    Transfinite Curve {curves[i]} = N + 1;
  ElseIf (Fabs(p[1] - q[1]) > 1e-9)
    Transfinite Curve {curves[i]} = M + 1;
  Else
    Transfinite Curve {curves[i]} = L + 1;
  EndIf
EndFor
Transfinite Surface {:};
Recombine Surface {:};
Transfinite Volume {:};
