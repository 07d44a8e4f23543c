(* ========================================================================= *)
(*  hexcmap -- issue 23 on the dart model: the Euler characteristic         *)
(*  accounting of the sheet collapse.  Standard library only (Coq 8.16).    *)
(*  Every definition is computable: Extract_collapse.v extracts             *)
(*  [sheet_tally] and [generic_sheet], and tests/proofs/diff_collapse.ml    *)
(*  checks them against the cell counts of the code's results.              *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY                                                                 *)
(*                                                                           *)
(*  p, s, h of the accounting          -> [t_par], [t_side], [t_hexes]: the  *)
(*                  parallel edges, the side faces (edge and face orbits of  *)
(*                  the class darts) and the sheet hexes.                    *)
(*  the identifications of the collapse -> the merge steps [vmerge_step]     *)
(*                  (the two ends of a parallel edge), [emerge_step] (the    *)
(*                  two cap edges of a side quad), [fmerge_step] (the two    *)
(*                  cap faces of a sheet hex).                               *)
(*  "generic" (every identification joins two cells that were not yet one,  *)
(*  and every merged cell keeps a dart outside the sheet)                    *)
(*                                  -> [generic_sheet]: for each dimension,  *)
(*                  surviving merged classes + identifications = cells       *)
(*                  merged (true for a forest of identifications with none   *)
(*                  lost; exactly: lost classes balance the cycles).         *)
(*  count_cells(map).euler() after / before -> [euler] (Sheet_criteria.v).   *)
(*                                                                           *)
(*  Proved here: the exact defect identity of the Euler characteristic       *)
(*  ([euler_defect]); chi is kept when V, E, F drop by p, p + s, s + h       *)
(*  ([euler_kept_counts], [collapse_euler_kept_counts]); if the cells after  *)
(*  the collapse are the surviving merged classes ([cells_as_predicted]),   *)
(*  the change of chi is the tally's defect ([euler_change_predicted]) and   *)
(*  [generic_sheet] keeps chi ([generic_sheet_euler]).                       *)
(*  NOT proved: [cells_as_predicted] itself (it is checked on every case of  *)
(*  the differential test).  It is not true for every collapse: the slit     *)
(*  map of Sheet_cells.v breaks it, and a generic sheet there changes chi    *)
(*  ([generic_collapse_can_change_euler]); Sheet_cells.v proves its face     *)
(*  line, derives it from two connectivity properties, and proves chi kept  *)
(*  by [checked_collapse] (section 6 here: [collapse] refused unless         *)
(*  [euler_check], which checks them on the result).                         *)
(* ========================================================================= *)

From Coq Require Import Arith Lia List Bool ZArith.
From Hexcmap Require Import Sheet_collapse Sheet_criteria.
Import ListNotations.

(* ------------------------------------------------------------------------- *)
(*  1. Classes of a step among some darts (computable)                       *)
(* ------------------------------------------------------------------------- *)

(* The darts of the sheet hexes. *)
Definition sheet_darts (hs : list nat) : list nat :=
  flat_map (fun h => map (fun s => 24 * h + s) (seq 0 24)) hs.

(* The orbits of [orb] met by the darts xs, each once (the first dart of xs
   in it computes it). *)
Fixpoint classes (orb : nat -> list nat) (xs seen : list nat) (acc : list (list nat)) : list (list nat) :=
  match xs with
  | [] => acc
  | x :: r => if mem x seen then classes orb r seen acc
              else let o := orb x in classes orb r (o ++ seen) (o :: acc)
  end.

Definition n_classes (orb : nat -> list nat) (xs : list nat) : nat := length (classes orb xs [] []).

(* A merged class survives the collapse when it holds a dart outside the
   sheet hexes (the darts of the sheet hexes all go). *)
Definition n_surviving (hs : list nat) (orb : nat -> list nat) (xs : list nat) : nat :=
  length (filter (fun o => existsb (fun y => negb (in_sheet hs y)) o) (classes orb xs [] [])).

(* ------------------------------------------------------------------------- *)
(*  2. The identifications of the collapse                                   *)
(* ------------------------------------------------------------------------- *)

(* contract_cell<1>: the two ends of a parallel edge (x and beta2 x, both
   class darts, start at its two ends) become one vertex. *)
Definition vmerge_step (m : cmap) (c : list nat) (x : nat) : list nat :=
  vertex_step m x ++ (if mem x c then [beta2 m x] else []).

(* contract_cell<2>: a side quad x, beta1 x in c, beta1 beta1 x, beta0 x in
   c; its two cap edges (the side darts x and beta1 beta1 x) become one. *)
Definition emerge_step (m : cmap) (c hs : list nat) (x : nat) : list nat :=
  edge_step m x ++ (if side_dart c hs m x then [beta1 m (beta1 m x)] else []).

(* contract_cell<3>: the two cap faces of a sheet hex become one; a cap dart
   x faces the cap dart base x + opp_slot (x mod 24) across the hex. *)
Definition opp_cap (x : nat) : nat := base x + opp_slot (x mod 24).
Definition fmerge_step (m : cmap) (c hs : list nat) (x : nat) : list nat :=
  face_step m x ++ (if cap_dart c hs x m then [opp_cap x] else []).

(* ------------------------------------------------------------------------- *)
(*  3. The tally of a sheet and the generic condition                        *)
(* ------------------------------------------------------------------------- *)

Record tally := {
  t_par : nat;     (* p: parallel edges (edge orbits of the class darts) *)
  t_side : nat;    (* s: side faces (face orbits of the class darts) *)
  t_hexes : nat;   (* h: sheet hexes *)
  t_vnodes : nat;  (* the vertices at the ends of the parallel edges *)
  t_vsurv : nat;   (* their merged classes that survive *)
  t_enodes : nat;  (* the cap edges of the side quads *)
  t_esurv : nat;   (* their merged classes that survive *)
  t_fnodes : nat;  (* the cap faces of the sheet hexes *)
  t_fsurv : nat    (* their merged classes that survive *)
}.

Definition side_darts (m : cmap) (c hs : list nat) : list nat := filter (side_dart c hs m) (sheet_darts hs).
Definition cap_darts (m : cmap) (c hs : list nat) : list nat := filter (fun x => cap_dart c hs x m) (sheet_darts hs).

Definition sheet_tally (m : cmap) (c : list nat) : tally :=
  let hs := sheet_hexes c in
  let N := n_darts m in
  let sd := side_darts m c hs in
  let cd := cap_darts m c hs in
  {| t_par := n_classes (orbit_of (edge_step m) N) c;
     t_side := n_classes (orbit_of (face_step m) N) c;
     t_hexes := length hs;
     t_vnodes := n_classes (orbit_of (vertex_step m) N) c;
     t_vsurv := n_surviving hs (orbit_of (vmerge_step m c) N) c;
     t_enodes := n_classes (orbit_of (edge_step m) N) sd;
     t_esurv := n_surviving hs (orbit_of (emerge_step m c hs) N) sd;
     t_fnodes := n_classes (orbit_of (face_step m) N) cd;
     t_fsurv := n_surviving hs (orbit_of (fmerge_step m c hs) N) cd |}.

(* Generic: in each dimension, surviving merged classes + identifications (p
   of vertices, s of cap edges, h of cap faces) = cells merged.  It holds when
   the identifications form a forest (each joins two classes that were apart)
   and every merged class keeps a dart outside the sheet (none is lost); in
   general it says that the lost classes balance the independent cycles.
   Then the cells merged drop by exactly the number of identifications. *)
Definition generic_tally (t : tally) : bool :=
  (t_vsurv t + t_par t =? t_vnodes t) &&
  (t_esurv t + t_side t =? t_enodes t) &&
  (t_fsurv t + t_hexes t =? t_fnodes t).

Definition generic_sheet (m : cmap) (c : list nat) : bool := generic_tally (sheet_tally m c).

Lemma generic_sheet_iff : forall m c, let t := sheet_tally m c in
  generic_sheet m c = true <->
    t_vsurv t + t_par t = t_vnodes t /\ t_esurv t + t_side t = t_enodes t /\
    t_fsurv t + t_hexes t = t_fnodes t.
Proof.
  intros m c t. unfold generic_sheet, generic_tally. fold t.
  rewrite !andb_true_iff, !Nat.eqb_eq. tauto.
Qed.

Lemma tally_hexes : forall m c, t_hexes (sheet_tally m c) = length (sheet_hexes c).
Proof. reflexivity. Qed.

(* ------------------------------------------------------------------------- *)
(*  4. The Euler characteristic accounting                                   *)
(* ------------------------------------------------------------------------- *)

(* The exact identity: with p, s, h of the tally, chi after - chi before is
   (V' + p - V) - (E' + p + s - E) + (F' + s + h - F), whatever happens. *)
Theorem euler_defect :
  forall m e c, sheet_ok m e c ->
    let m' := contract_sheet m c in
    let t := sheet_tally m c in
    (euler m' - euler m =
       (Z.of_nat (n_vertices m') + Z.of_nat (t_par t) - Z.of_nat (n_vertices m))
     - (Z.of_nat (n_edges m') + Z.of_nat (t_par t) + Z.of_nat (t_side t) - Z.of_nat (n_edges m))
     + (Z.of_nat (n_faces m') + Z.of_nat (t_side t) + Z.of_nat (t_hexes t) - Z.of_nat (n_faces m)))%Z.
Proof.
  intros m e c Ok m' t. pose proof (collapse_volume_count m e c Ok) as C.
  rewrite <- (tally_hexes m c) in C. fold m' t in C.
  unfold euler. lia.
Qed.

(* The accounting: V drops by p, E by p + s, F by s + h (C drops by h,
   collapse_volume_count): then chi is kept. *)
Corollary euler_kept_counts :
  forall m e c, sheet_ok m e c ->
    let m' := contract_sheet m c in
    let t := sheet_tally m c in
    n_vertices m' + t_par t = n_vertices m ->
    n_edges m' + t_par t + t_side t = n_edges m ->
    n_faces m' + t_side t + t_hexes t = n_faces m ->
    euler m' = euler m.
Proof.
  intros m e c Ok m' t HV HE HF. pose proof (euler_defect m e c Ok) as D. cbv zeta in D. fold m' t in D.
  lia.
Qed.

Corollary collapse_euler_kept_counts :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    let m := as_read m0 in
    let t := sheet_tally m c in
    n_vertices m' + t_par t = n_vertices m ->
    n_edges m' + t_par t + t_side t = n_edges m ->
    n_faces m' + t_side t + t_hexes t = n_faces m ->
    euler m' = euler m.
Proof.
  intros m0 e c m' E m t. destruct (collapse_passed m0 e c m' E) as [Ok [_ ->]].
  apply (euler_kept_counts _ e c Ok).
Qed.

(* The cells after the collapse are the untouched cells and the surviving
   merged classes: V' = V - vnodes + vsurv, and so for E and F (the p
   parallel edges and the s side faces go entirely).  This is the statement
   the differential test checks on every collapsed case; it is NOT proved,
   and it fails on the slit map of Sheet_cells.v. *)
Definition cells_as_predicted (m m' : cmap) (t : tally) : Prop :=
  n_vertices m' + t_vnodes t = n_vertices m + t_vsurv t /\
  n_edges m' + t_par t + t_enodes t = n_edges m + t_esurv t /\
  n_faces m' + t_side t + t_fnodes t = n_faces m + t_fsurv t.

(* Then the change of chi is read off the tally alone (the map before). *)
Theorem euler_change_predicted :
  forall m e c, sheet_ok m e c ->
    let m' := contract_sheet m c in
    let t := sheet_tally m c in
    cells_as_predicted m m' t ->
    (euler m' - euler m =
       (Z.of_nat (t_vsurv t) + Z.of_nat (t_par t) - Z.of_nat (t_vnodes t))
     - (Z.of_nat (t_esurv t) + Z.of_nat (t_side t) - Z.of_nat (t_enodes t))
     + (Z.of_nat (t_fsurv t) + Z.of_nat (t_hexes t) - Z.of_nat (t_fnodes t)))%Z.
Proof.
  intros m e c Ok m' t [PV [PE PF]]. pose proof (euler_defect m e c Ok) as D. cbv zeta in D. fold m' t in D.
  lia.
Qed.

(* A generic sheet: V, E, F drop by exactly p, p + s, s + h, and chi is kept. *)
Theorem generic_sheet_counts :
  forall m e c, sheet_ok m e c ->
    let m' := contract_sheet m c in
    let t := sheet_tally m c in
    cells_as_predicted m m' t -> generic_sheet m c = true ->
    n_vertices m' + t_par t = n_vertices m /\
    n_edges m' + t_par t + t_side t = n_edges m /\
    n_faces m' + t_side t + t_hexes t = n_faces m /\
    n_volumes m' + t_hexes t = n_volumes m.
Proof.
  intros m e c Ok m' t [PV [PE PF]] G. apply generic_sheet_iff in G. fold t in G.
  pose proof (collapse_volume_count m e c Ok) as C. rewrite <- (tally_hexes m c) in C. fold m' t in C.
  lia.
Qed.

Corollary generic_sheet_euler :
  forall m e c, sheet_ok m e c ->
    cells_as_predicted m (contract_sheet m c) (sheet_tally m c) -> generic_sheet m c = true ->
    euler (contract_sheet m c) = euler m.
Proof.
  intros m e c Ok P G. destruct (generic_sheet_counts m e c Ok P G) as [HV [HE [HF _]]].
  apply (euler_kept_counts m e c Ok); assumption.
Qed.

(* And conversely: when the cells are as predicted, the tally decides
   exactly whether chi is kept, through its defect. *)
Corollary collapse_euler_iff :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    let m := as_read m0 in
    let t := sheet_tally m c in
    cells_as_predicted m m' t ->
    (euler m' = euler m <->
       (Z.of_nat (t_vsurv t) + Z.of_nat (t_par t) - Z.of_nat (t_vnodes t))
     - (Z.of_nat (t_esurv t) + Z.of_nat (t_side t) - Z.of_nat (t_enodes t))
     + (Z.of_nat (t_fsurv t) + Z.of_nat (t_hexes t) - Z.of_nat (t_fnodes t)) = 0)%Z.
Proof.
  intros m0 e c m' E. cbv zeta. intros P. destruct (collapse_passed m0 e c m' E) as [Ok [_ Em]].
  subst m'. pose proof (euler_change_predicted _ e c Ok P) as D. cbv zeta in D.
  lia.
Qed.

(* ------------------------------------------------------------------------- *)
(*  6. The checked collapse: the structure check that keeps chi              *)
(* ------------------------------------------------------------------------- *)

(* The merged class of z stays one cell of the result: its darts that live
   in the result (filter live') all lie in one orbit of the result's step
   (orb'), the one of the first of them.  A class with no dart left passes. *)
Definition class_connectedb (live' : nat -> bool) (orb orb' : nat -> list nat) (z : nat) : bool :=
  match filter live' (orb z) with
  | [] => true
  | x0 :: s => let o := orb' x0 in forallb (fun y => mem y o) (x0 :: s)
  end.

(* Every merged vertex class (the vmerge_step orbit of a class dart) is one
   vertex of contract_sheet m c; every merged edge class (the emerge_step
   orbit of a class dart or a side dart) is one edge of it.  Sheet_cells.v
   proves that these are vertex_classes_connected and edge_classes_connected
   (vertex_classes_connectedb_spec, edge_classes_connectedb_spec). *)
Definition vertex_classes_connectedb (m : cmap) (c : list nat) : bool :=
  let m' := contract_sheet m c in
  forallb (class_connectedb (live m') (orbit_of (vmerge_step m c) (n_darts m))
                            (orbit_of (vertex_step m') (n_darts m'))) c.

Definition edge_classes_connectedb (m : cmap) (c : list nat) : bool :=
  let m' := contract_sheet m c in
  let hs := sheet_hexes c in
  forallb (class_connectedb (live m') (orbit_of (emerge_step m c hs) (n_darts m))
                            (orbit_of (edge_step m') (n_darts m'))) (c ++ side_darts m c hs).

(* The condition under which Sheet_cells.v proves chi kept: the sheet is
   generic and no merged vertex or edge class splits. *)
Definition euler_check (m : cmap) (c : list nat) : bool :=
  generic_sheet m c && vertex_classes_connectedb m c && edge_classes_connectedb m c.

(* The collapse with the postcondition collapse_sheet checks on chi, as a
   structure check on the result: refused (8) when euler_check fails, as the
   code rolls back when chi changes ("the Euler characteristic changed"). *)
Definition checked_collapse (m0 : cmap) (e : nat) : outcome :=
  match collapse m0 e with
  | Collapsed c m' => if euler_check (as_read m0) c then Collapsed c m' else Refused 8
  | r => r
  end.
