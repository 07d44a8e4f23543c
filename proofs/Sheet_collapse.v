(* ========================================================================= *)
(*  hexcmap -- sheet collapse as the code performs it, on the darts as the   *)
(*  code numbers them.  Standard library only (Coq 8.16).  Every definition  *)
(*  here is computable: Extract_collapse.v extracts [collapse] to OCaml, and *)
(*  tests/proofs/diff_collapse.ml runs it against hexcmap::collapse_sheet.   *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY  (C++ name  ->  name in this file)                              *)
(*                                                                           *)
(*  Hex_map (as exported in index form) -> Record [cmap]: [n_darts], a set   *)
(*                          of live darts [live], total [beta1 beta2 beta3]. *)
(*  index_of(m, d) = 24 hex + slot      -> a dart is that nat; its hex is    *)
(*                          [hex_of x = x / 24], its slot [x mod 24].        *)
(*  local_hex::next, local_hex::beta2   -> [slot_b1], [slot_b2]; beta0 is    *)
(*                          [slot_b0] (Hex_index_view::b0).                  *)
(*  is_free<3>(d), null beta3           -> [beta3 m d = d] ([sewn3] false).  *)
(*  check_validity V1..V4 (dart level)  -> [hex_map m] (Prop) and            *)
(*                          [check_hex_map m] (bool, [check_hex_map_sound]). *)
(*  sheets.cpp walk_class               -> [sheet_class m e]: the closure of *)
(*                          e under beta1 beta1, beta2, beta3 (3-free darts  *)
(*                          skipped), [class_step].                          *)
(*  Sheet::orientable / self_intersecting -> [orientable_class],             *)
(*                          [self_intersecting].                             *)
(*  collapse_refusal                    -> [refusal] (with one more refusal  *)
(*                          the C++ leaves to its later checks, [cap_glued]) *)
(*  contract_cell<1> on every edge      -> [contract_edges] (stage 1)        *)
(*  contract_cell<2> on the side digons -> [contract_digons] (stage 2)       *)
(*  contract_cell<3> on the pillows     -> [contract_pillows] (stage 3)      *)
(*  collapse_sheet_unchecked / collapse_sheet -> [collapse m e]              *)
(*                                                                           *)
(*  Darts that a collapse removes stay numbered but are no longer [live]:    *)
(*  the result is compared with the code's (renumbered) map by isomorphism.  *)
(* ========================================================================= *)

From Coq Require Import Arith Lia List Bool FinFun.
Import ListNotations.

(* ------------------------------------------------------------------------- *)
(*  1. The map, and one hexahedron's slot tables (cmap/local_hex.h)           *)
(* ------------------------------------------------------------------------- *)

Record cmap := {
  n_darts : nat;
  live : nat -> bool;
  beta1 : nat -> nat;
  beta2 : nat -> nat;
  beta3 : nat -> nat
}.

(* local_hex::next: position i of quad f goes to i + 1 mod 4. *)
Definition slot_b1 (s : nat) : nat := 4 * (s / 4) + (s mod 4 + 1) mod 4.
Definition slot_b0 (s : nat) : nat := 4 * (s / 4) + (s mod 4 + 3) mod 4.
(* local_hex::beta2, computed from hex_faces_outward (core/hex_mesh.h). *)
Definition b2_table : list nat :=
  [11; 23; 15; 16; 18; 13; 21; 9; 19; 7; 20; 0; 22; 5; 17; 2; 3; 14; 4; 8; 10; 6; 12; 1].
Definition slot_b2 (s : nat) : nat := nth s b2_table 0.

Definition hex_of (x : nat) : nat := x / 24.
Definition base (x : nat) : nat := 24 * (x / 24).
Definition std_b1 (x : nat) : nat := base x + slot_b1 (x mod 24).
Definition std_b0 (x : nat) : nat := base x + slot_b0 (x mod 24).
Definition std_b2 (x : nat) : nat := base x + slot_b2 (x mod 24).

Definition sewn3 (m : cmap) (x : nat) : bool := negb (beta3 m x =? x).

(* The conditions of a hex 3-map as hexcmap holds it (index form):
   live darts are whole hexes of 24 darts below n_darts; beta1 and beta2 are
   the slot tables of one hexahedron (so beta1 is a permutation with 4-cycles,
   the quads, and beta2 an involution without fixed point); beta3 is a partial
   involution of the live darts (free = fixed point) that pairs whole quads:
   the 3-map condition that beta1 beta3 is an involution, written as
   beta3 (beta1 x) = beta0 (beta3 x). *)
Definition hex_map (m : cmap) : Prop :=
  (forall x, live m x = true -> x < n_darts m) /\
  (forall x y, hex_of x = hex_of y -> live m x = live m y) /\
  (forall x, live m x = true -> beta1 m x = std_b1 x /\ beta2 m x = std_b2 x) /\
  (forall x, live m x = true -> live m (beta3 m x) = true /\ beta3 m (beta3 m x) = x) /\
  (forall x, live m x = true -> beta3 m x <> x ->
     beta3 m (beta1 m x) <> beta1 m x /\ beta1 m (beta3 m (beta1 m x)) = beta3 m x).

(* ------------------------------------------------------------------------- *)
(*  2. Small list tools (computable)                                          *)
(* ------------------------------------------------------------------------- *)

Definition mem (x : nat) (l : list nat) : bool := existsb (Nat.eqb x) l.

Lemma mem_In : forall x l, mem x l = true <-> In x l.
Proof.
  intros x l. unfold mem. rewrite existsb_exists. split.
  - intros [y [H E]]. apply Nat.eqb_eq in E. subst. exact H.
  - intros H. exists x. split; [exact H | apply Nat.eqb_refl].
Qed.

Lemma mem_false : forall x l, mem x l = false <-> ~ In x l.
Proof.
  intros x l. rewrite <- mem_In. destruct (mem x l); split; congruence.
Qed.

(* Adds the new elements of ys to seen and todo. *)
Fixpoint add_new (ys seen todo : list nat) : list nat * list nat :=
  match ys with
  | [] => (seen, todo)
  | y :: r => if mem y seen then add_new r seen todo else add_new r (y :: seen) (y :: todo)
  end.

(* Worklist closure under [step]; None when the fuel runs out. *)
Fixpoint close (step : nat -> list nat) (fuel : nat) (todo seen : list nat) : option (list nat) :=
  match fuel with
  | 0 => None
  | S f =>
      match todo with
      | [] => Some seen
      | x :: t => let (seen', todo') := add_new (step x) seen t in close step f todo' seen'
      end
  end.

Definition closure (step : nat -> list nat) (fuel e : nat) : option (list nat) :=
  close step fuel [e] [e].

(* ------------------------------------------------------------------------- *)
(*  3. Cells and the sheet (sheets.cpp)                                       *)
(* ------------------------------------------------------------------------- *)

(* walk_class: beta1 beta1, beta2, and beta3 unless 3-free. *)
Definition class_step (m : cmap) (x : nat) : list nat :=
  [beta1 m (beta1 m x); beta2 m x] ++ (if sewn3 m x then [beta3 m x] else []).

Definition sheet_class (m : cmap) (e : nat) : option (list nat) :=
  closure (class_step m) (S (n_darts m)) e.

(* The vertex (0-cell) of a dart: darts with the same origin. *)
Definition vertex_step (m : cmap) (x : nat) : list nat :=
  [beta1 m (beta2 m x); beta2 m (std_b0 x)] ++
  (if sewn3 m x then [beta1 m (beta3 m x)] else []) ++
  (if sewn3 m (std_b0 x) then [beta3 m (std_b0 x)] else []).

Definition vertex_orbit (m : cmap) (x : nat) : list nat :=
  match closure (vertex_step m) (S (n_darts m)) x with Some l => l | None => [x] end.

Definition vertex_rep (m : cmap) (x : nat) : nat := fold_left Nat.min (vertex_orbit m x) x.

(* The edge (1-cell, <beta2, beta3>) of a dart, by its smallest dart. *)
Definition edge_step (m : cmap) (x : nat) : list nat :=
  [beta2 m x] ++ (if sewn3 m x then [beta3 m x] else []).
Definition edge_rep (m : cmap) (x : nat) : nat :=
  match closure (edge_step m) (S (n_darts m)) x with
  | Some l => fold_left Nat.min l x | None => x end.

Fixpoint nodup_nat (l : list nat) : list nat :=
  match l with [] => [] | x :: r => if mem x r then nodup_nat r else x :: nodup_nat r end.

Definition sheet_hexes (c : list nat) : list nat := nodup_nat (map hex_of c).

(* Sheet::self_intersecting: a hex holds more than 8 darts of the class. *)
Definition self_intersecting (c : list nat) : bool :=
  existsb (fun x => 8 <? length (filter (fun y => hex_of y =? hex_of x) c)) c.

(* Sheet::orientable: signs flipping at each step; the sign of the BFS
   tree, then checked on every step. *)
Fixpoint signs (step : nat -> list nat) (fuel : nat) (todo : list (nat * bool)) (seen : list (nat * bool))
  : list (nat * bool) :=
  match fuel with
  | 0 => seen
  | S f =>
      match todo with
      | [] => seen
      | (x, s) :: t =>
          let fresh := nodup_nat (filter (fun y => negb (existsb (fun p => fst p =? y) seen)) (step x)) in
          let ps := map (fun y => (y, negb s)) fresh in
          signs step f (t ++ ps) (ps ++ seen)
      end
  end.

Definition sign_of (tab : list (nat * bool)) (x : nat) : bool :=
  match find (fun p => fst p =? x) tab with Some (_, s) => s | None => true end.

Definition orientable_class (m : cmap) (e : nat) (c : list nat) : bool :=
  let tab := signs (class_step m) (S (length c)) [(e, true)] [(e, true)] in
  forallb (fun x => forallb (fun y => eqb (sign_of tab y) (negb (sign_of tab x))) (class_step m x)) c.

(* ------------------------------------------------------------------------- *)
(*  4. The refusal (collapse_refusal) and the three stages (contract_sheet)   *)
(* ------------------------------------------------------------------------- *)

Definition in_sheet (hs : list nat) (x : nat) : bool := mem (hex_of x) hs.

(* A cap dart of a sheet hex: in a sheet hex, neither it nor its beta1 on a
   parallel edge. *)
Definition cap_dart (c hs : list nat) (x : nat) (m : cmap) : bool :=
  in_sheet hs x && negb (mem x c) && negb (mem (beta1 m x) c).

(* A cap quad glued (beta3) to a sheet hex: the collapse would have to
   re-sew across two pillows at once.  The C++ refuses it as a sheet that
   touches itself (each corner of the cap ends two parallel edges). *)
Definition cap_glued (m : cmap) (c hs : list nat) : bool :=
  existsb (fun h => existsb (fun s =>
     let x := 24 * h + s in
     cap_dart c hs x m && sewn3 m x && in_sheet hs (beta3 m x)) (seq 0 24)) hs.

(* "two of its parallel edges share a vertex": the origins of the class
   darts, by vertex, belong to one edge each, and no edge is a loop. *)
Definition touches_itself (m : cmap) (c : list nat) : bool :=
  let reps := map (fun x => (x, vertex_rep m x, edge_rep m x)) c in
  existsb (fun p => let '(x, v, e) := p in
     (v =? vertex_rep m (beta2 m x)) ||
     existsb (fun q => let '(_, v', e') := q in (v =? v') && negb (e =? e')) reps) reps.

(* "a hex outside the sheet holds both ends of a parallel edge". *)
Definition outside_holds_edge (m : cmap) (c hs : list nat) : bool :=
  existsb (fun x =>
    let a := map hex_of (vertex_orbit m x) in
    let b := map hex_of (vertex_orbit m (beta2 m x)) in
    existsb (fun h => negb (mem h hs) && mem h b) a) c.

(* Stage 1, contract_cell<1> on each parallel edge: the class darts go, and
   the beta1 of a dart before a removed one skips it (basic_link_beta_1 of
   beta0 d and beta1 d). *)
Definition contract_edges (m : cmap) (c : list nat) : cmap := {|
  n_darts := n_darts m;
  live := fun x => live m x && negb (mem x c);
  beta1 := fun x => if mem (beta1 m x) c then beta1 m (beta1 m x) else beta1 m x;
  beta2 := beta2 m;
  beta3 := beta3 m |}.

(* Stage 2, contract_cell<2> on each side digon {x, beta1 x}: the darts d1 =
   beta2 x and d2 = beta2 (beta1 x) are 2-linked. *)
Definition side_dart (c hs : list nat) (m0 : cmap) (x : nat) : bool :=
  in_sheet hs x && negb (mem x c) && mem (beta1 m0 x) c.

Definition contract_digons (m0 m1 : cmap) (c hs : list nat) : cmap := {|
  n_darts := n_darts m1;
  live := fun x => live m1 x && negb (side_dart c hs m0 x);
  beta1 := beta1 m1;
  beta2 := fun x => if side_dart c hs m0 (beta2 m1 x) then beta2 m1 (beta1 m1 (beta2 m1 x)) else beta2 m1 x;
  beta3 := beta3 m1 |}.

(* Stage 3, contract_cell<3> on each pillow: for a pillow dart x, d1 =
   beta3 x and d2 = beta3 (beta2 x) are 3-linked, or d1 made free when d2
   is null. *)
Definition contract_pillows (m2 : cmap) (hs : list nat) : cmap := {|
  n_darts := n_darts m2;
  live := fun x => live m2 x && negb (in_sheet hs x);
  beta1 := beta1 m2;
  beta2 := beta2 m2;
  beta3 := fun x =>
    if sewn3 m2 x && in_sheet hs (beta3 m2 x) then
      let y := beta2 m2 (beta3 m2 x) in if sewn3 m2 y then beta3 m2 y else x
    else beta3 m2 x |}.

Definition contract_sheet (m : cmap) (c : list nat) : cmap :=
  let hs := sheet_hexes c in
  let m1 := contract_edges m c in
  contract_pillows (contract_digons m m1 c hs) hs.

(* ------------------------------------------------------------------------- *)
(*  5. The collapse                                                           *)
(* ------------------------------------------------------------------------- *)

(* The map as read from the code's arrays: the darts 0 .. n_darts - 1. *)
Definition as_read (m : cmap) : cmap := {|
  n_darts := n_darts m; live := fun x => x <? n_darts m;
  beta1 := beta1 m; beta2 := beta2 m; beta3 := beta3 m |}.

Definition check_hex_map (m : cmap) : bool :=
  (n_darts m mod 24 =? 0) &&
  forallb (fun x =>
     (beta1 m x =? std_b1 x) && (beta2 m x =? std_b2 x) &&
     (beta3 m x <? n_darts m) && (beta3 m (beta3 m x) =? x) &&
     (negb (sewn3 m x) ||
        (sewn3 m (beta1 m x) && (beta1 m (beta3 m (beta1 m x)) =? beta3 m x))))
    (seq 0 (n_darts m)).

(* Why the model refuses (numbers for the driver):
   1 the map is not a hex map or e is not a dart; 2 the walk ran out of fuel;
   3 non-orientable; 4 self-intersecting; 5 touches itself; 6 a hex outside
   holds both ends of a parallel edge; 7 a cap glued to the sheet. *)
Inductive outcome := Refused (why : nat) | Collapsed (c : list nat) (result : cmap).

Definition refusal (m : cmap) (e : nat) (c : list nat) : nat :=
  let hs := sheet_hexes c in
  if negb (orientable_class m e c) then 3
  else if self_intersecting c then 4
  else if touches_itself m c then 5
  else if outside_holds_edge m c hs then 6
  else if cap_glued m c hs then 7
  else 0.

Definition collapse (m0 : cmap) (e : nat) : outcome :=
  let m := as_read m0 in
  if negb (check_hex_map m && (e <? n_darts m)) then Refused 1 else
  match sheet_class m e with
  | None => Refused 2
  | Some c => match refusal m e c with 0 => Collapsed c (contract_sheet m c) | k => Refused k end
  end.

(* ========================================================================= *)
(*  PROOFS                                                                   *)
(* ========================================================================= *)

(* ------------------------------------------------------------------------- *)
(*  6. The index form: hex and slot                                          *)
(* ------------------------------------------------------------------------- *)

Lemma div_mod_24 : forall q r, r < 24 -> (24 * q + r) / 24 = q /\ (24 * q + r) mod 24 = r.
Proof.
  intros q r H. split.
  - symmetry. apply (Nat.div_unique _ 24 q r); lia.
  - symmetry. apply (Nat.mod_unique _ 24 q r); lia.
Qed.

Lemma slot_lt : forall x, x mod 24 < 24.
Proof. intros x. apply Nat.mod_upper_bound. lia. Qed.

Lemma dart_split : forall x, x = base x + x mod 24.
Proof. intros x. unfold base. apply Nat.div_mod. lia. Qed.

Lemma at_slot_hex : forall x s, s < 24 -> hex_of (base x + s) = hex_of x.
Proof. intros x s H. unfold hex_of, base. apply div_mod_24. exact H. Qed.

Lemma at_slot_slot : forall x s, s < 24 -> (base x + s) mod 24 = s.
Proof. intros x s H. unfold base. apply div_mod_24. exact H. Qed.

Lemma same_dart : forall x y, hex_of x = hex_of y -> x mod 24 = y mod 24 -> x = y.
Proof.
  intros x y H1 H2. rewrite (dart_split x), (dart_split y). unfold base.
  unfold hex_of in H1. rewrite H1, H2. reflexivity.
Qed.

Lemma base_at_slot : forall x s, s < 24 -> base (base x + s) = base x.
Proof. intros x s H. unfold base at 1. fold (hex_of (base x + s)). rewrite at_slot_hex by exact H. reflexivity. Qed.

Lemma forall_slots : forall (p : nat -> bool), forallb p (seq 0 24) = true -> forall s, s < 24 -> p s = true.
Proof. intros p H s Hs. rewrite forallb_forall in H. apply H. apply in_seq. lia. Qed.

Lemma slot_b1_lt : forall s, s < 24 -> slot_b1 s < 24.
Proof. intros s H. apply Nat.ltb_lt. exact (forall_slots (fun s => slot_b1 s <? 24) eq_refl s H). Qed.
Lemma slot_b0_lt : forall s, s < 24 -> slot_b0 s < 24.
Proof. intros s H. apply Nat.ltb_lt. exact (forall_slots (fun s => slot_b0 s <? 24) eq_refl s H). Qed.
Lemma slot_b2_lt : forall s, s < 24 -> slot_b2 s < 24.
Proof. intros s H. apply Nat.ltb_lt. exact (forall_slots (fun s => slot_b2 s <? 24) eq_refl s H). Qed.

(* The std_b* tables in (hex, slot) form. *)
Lemma std_b1_parts : forall x, hex_of (std_b1 x) = hex_of x /\ std_b1 x mod 24 = slot_b1 (x mod 24).
Proof. intros x. unfold std_b1. split; [apply at_slot_hex | apply at_slot_slot]; apply slot_b1_lt, slot_lt. Qed.
Lemma std_b0_parts : forall x, hex_of (std_b0 x) = hex_of x /\ std_b0 x mod 24 = slot_b0 (x mod 24).
Proof. intros x. unfold std_b0. split; [apply at_slot_hex | apply at_slot_slot]; apply slot_b0_lt, slot_lt. Qed.
Lemma std_b2_parts : forall x, hex_of (std_b2 x) = hex_of x /\ std_b2 x mod 24 = slot_b2 (x mod 24).
Proof. intros x. unfold std_b2. split; [apply at_slot_hex | apply at_slot_slot]; apply slot_b2_lt, slot_lt. Qed.

(* One hexahedron's tables: beta1 is a permutation (inverse beta0) and
   beta2 an involution without fixed point, on the 24 slots. *)
Lemma slot_tables :
  forall s, s < 24 ->
    slot_b1 (slot_b0 s) = s /\ slot_b0 (slot_b1 s) = s /\ slot_b2 (slot_b2 s) = s /\ slot_b2 s <> s.
Proof.
  intros s H.
  pose proof (forall_slots (fun s => (slot_b1 (slot_b0 s) =? s) && (slot_b0 (slot_b1 s) =? s) &&
                                     (slot_b2 (slot_b2 s) =? s) && negb (slot_b2 s =? s)) eq_refl s H) as F.
  simpl in F. apply andb_prop in F as [F F4]. apply andb_prop in F as [F F3]. apply andb_prop in F as [F1 F2].
  apply Nat.eqb_eq in F1, F2, F3. apply negb_true_iff, Nat.eqb_neq in F4. auto.
Qed.

(* ------------------------------------------------------------------------- *)
(*  7. The boolean check is the Prop                                          *)
(* ------------------------------------------------------------------------- *)

Lemma forallb_seq : forall (p : nat -> bool) n, forallb p (seq 0 n) = true -> forall x, x < n -> p x = true.
Proof. intros p n H x Hx. rewrite forallb_forall in H. apply H. apply in_seq. lia. Qed.

Theorem check_hex_map_sound : forall m, check_hex_map m = true -> hex_map (as_read m).
Proof.
  intros m H. unfold check_hex_map in H.
  apply andb_prop in H as [Hn H].
  apply Nat.eqb_eq in Hn.
  pose proof (forallb_seq _ _ H) as F. clear H.
  assert (Live : forall x, live (as_read m) x = true <-> x < n_darts m)
    by (intros x; simpl; apply Nat.ltb_lt).
  assert (Pt : forall x, x < n_darts m ->
            beta1 m x = std_b1 x /\ beta2 m x = std_b2 x /\ beta3 m x < n_darts m /\
            beta3 m (beta3 m x) = x /\
            (sewn3 m x = true -> sewn3 m (beta1 m x) = true /\ beta1 m (beta3 m (beta1 m x)) = beta3 m x)).
  { intros x Hx. specialize (F x Hx). cbv beta in F.
    repeat match goal with H : (_ && _) = true |- _ => apply andb_prop in H as [? ?] end.
    repeat match goal with H : (_ =? _) = true |- _ => apply Nat.eqb_eq in H end.
    match goal with H : (_ <? _) = true |- _ => apply Nat.ltb_lt in H end.
    split; [auto|split; [auto|split; [auto|split; [auto|]]]].
    intros S. match goal with H : (negb _ || _) = true |- _ => rewrite S in H; cbn [negb orb] in H;
         apply andb_prop in H as [G1 G2]; apply Nat.eqb_eq in G2 end; auto. }
  unfold hex_map. simpl. split; [|split; [|split; [|split]]].
  - intros x Hx. apply Nat.ltb_lt. exact Hx.
  - assert (Big : forall x y, hex_of x = hex_of y -> x < n_darts m -> ~ y < n_darts m -> False).
    { intros x y Hxy Hx Hy. unfold hex_of in Hxy.
      assert (N : n_darts m = 24 * (n_darts m / 24)) by (pose proof (Nat.div_mod (n_darts m) 24); lia).
      assert (x / 24 < n_darts m / 24) by (apply Nat.div_lt_upper_bound; lia).
      assert (n_darts m / 24 <= y / 24) by (apply Nat.div_le_lower_bound; lia). lia. }
    intros x y Hxy. destruct (x <? n_darts m) eqn:Ex, (y <? n_darts m) eqn:Ey; auto; exfalso.
    + apply Nat.ltb_lt in Ex. apply Nat.ltb_ge in Ey. apply (Big x y); auto; lia.
    + apply Nat.ltb_lt in Ey. apply Nat.ltb_ge in Ex. apply (Big y x); auto; lia.
  - intros x Hx. apply Nat.ltb_lt in Hx. destruct (Pt x Hx) as [A [B _]]. auto.
  - intros x Hx. apply Nat.ltb_lt in Hx. destruct (Pt x Hx) as [_ [_ [C [D _]]]].
    split; [apply Nat.ltb_lt; exact C | exact D].
  - intros x Hx Hs. apply Nat.ltb_lt in Hx. destruct (Pt x Hx) as [_ [_ [_ [_ E]]]].
    assert (S : sewn3 m x = true) by (unfold sewn3; apply negb_true_iff, Nat.eqb_neq; exact Hs).
    destruct (E S) as [E1 E2]. unfold sewn3 in E1. apply negb_true_iff, Nat.eqb_neq in E1. auto.
Qed.

(* ------------------------------------------------------------------------- *)
(*  8. The worklist closure computes the least closed set                     *)
(* ------------------------------------------------------------------------- *)

Lemma add_new_spec :
  forall ys seen todo seen' todo', add_new ys seen todo = (seen', todo') ->
    (forall z, In z seen' <-> In z seen \/ In z ys) /\
    (forall z, In z todo' <-> In z todo \/ (In z ys /\ ~ In z seen)) /\
    (NoDup seen -> NoDup seen').
Proof.
  induction ys as [|y r IH]; intros seen todo seen' todo' E; simpl in E.
  - inversion E; subst. split; [|split]; intros; simpl; tauto.
  - destruct (mem y seen) eqn:M.
    + apply mem_In in M. destruct (IH _ _ _ _ E) as [A [B C]]. split; [|split]; auto.
      * intros z. rewrite A. simpl. split; [tauto|]. intros [H|[H|H]]; subst; tauto.
      * intros z. rewrite B. simpl. split; [tauto|]. intros [H|[[H|H] H']]; [tauto| subst; tauto | tauto].
    + apply mem_false in M. destruct (IH _ _ _ _ E) as [A [B C]]. split; [|split].
      * intros z. rewrite A. simpl. tauto.
      * intros z. rewrite B. simpl. split.
        -- intros [[H|H]|[H H']]; subst; tauto.
        -- intros [H|[[H|H] H']]; subst; [tauto|tauto|]. destruct (Nat.eq_dec y z); subst; tauto.
      * intros N. apply C. constructor; auto.
Qed.

Lemma close_spec :
  forall step fuel todo seen res, close step fuel todo seen = Some res ->
    NoDup seen -> incl todo seen ->
    (forall x, In x seen -> ~ In x todo -> incl (step x) seen) ->
    NoDup res /\ incl seen res /\ (forall x, In x res -> incl (step x) res) /\
    (forall P : nat -> Prop, (forall x y, P x -> In y (step x) -> P y) ->
       (forall x, In x seen -> P x) -> forall x, In x res -> P x).
Proof.
  induction fuel as [|f IH]; intros todo seen res E N I C; simpl in E; [discriminate|].
  destruct todo as [|x t].
  - inversion E; subst. split; [exact N|split; [apply incl_refl|split]].
    + intros x H. apply C; auto.
    + intros P _ HP. exact HP.
  - destruct (add_new (step x) seen t) as [seen' todo'] eqn:A.
    destruct (add_new_spec _ _ _ _ _ A) as [S1 [S2 S3]].
    assert (Hx : In x seen) by (apply I; left; reflexivity).
    destruct (IH _ _ _ E) as [R1 [R2 [R3 R4]]].
    + apply S3, N.
    + intros z Hz. apply S1. apply S2 in Hz as [Hz|[Hz _]]; [left; apply I; right; exact Hz | right; exact Hz].
    + intros z Hz Hnz. destruct (Nat.eq_dec z x) as [->|Ne].
      * intros w Hw. apply S1. right. exact Hw.
      * apply S1 in Hz as [Hz|Hz].
        -- intros w Hw. apply S1. left. apply (C z Hz); [|exact Hw].
           intros [H|H]; [congruence|]. apply Hnz, S2. left. exact H.
        -- destruct (In_dec Nat.eq_dec z seen) as [Hin|Hout].
           ++ intros w Hw. apply S1. left. apply (C z Hin); [|exact Hw].
              intros [H|H]; [congruence|]. apply Hnz, S2. left. exact H.
           ++ exfalso. apply Hnz, S2. right. auto.
    + split; [exact R1|split; [|split; [exact R3|]]].
      * intros z Hz. apply R2, S1. left. exact Hz.
      * intros P HP Hs. apply R4; [exact HP|]. intros z Hz. apply S1 in Hz as [Hz|Hz]; [auto|].
        apply (HP x); auto.
Qed.

(* Theorem of 2.: the sheet is the closure of e that walk_class computes: it
   holds e, once each dart, it is closed under beta1 beta1, beta2 and beta3
   (3-free darts skipped), and it lies in every set closed so that holds e
   (the least such set: nothing else is walked). *)
Theorem sheet_class_closure :
  forall m e c, sheet_class m e = Some c ->
    In e c /\ NoDup c /\
    (forall x, In x c -> In (beta1 m (beta1 m x)) c /\ In (beta2 m x) c /\
                         (beta3 m x <> x -> In (beta3 m x) c)) /\
    (forall Q : nat -> Prop, Q e -> (forall x y, Q x -> In y (class_step m x) -> Q y) ->
       forall x, In x c -> Q x).
Proof.
  intros m e c E. unfold sheet_class, closure in E.
  destruct (close_spec _ _ _ _ _ E) as [R1 [R2 [R3 R4]]].
  - constructor; [intros H; inversion H | constructor].
  - apply incl_refl.
  - intros x Hx Hn. exfalso. apply Hn. exact Hx.
  - split; [apply R2; left; reflexivity|split; [exact R1|split]].
    + intros x Hx. pose proof (R3 x Hx) as S. unfold class_step in S.
      split; [apply S; left; reflexivity|split; [apply S; right; left; reflexivity|]].
      intros Hs. apply S. right. right. unfold sewn3.
      destruct (beta3 m x =? x) eqn:B; [apply Nat.eqb_eq in B; contradiction|]. left. reflexivity.
    + intros Q Qe HQ. apply R4; [exact HQ|]. intros x [H|H]; [subst; exact Qe|inversion H].
Qed.

(* ------------------------------------------------------------------------- *)
(*  9. One hexahedron: the three directions, sides and caps (finite facts)   *)
(* ------------------------------------------------------------------------- *)

(* The direction (0, 1, 2) of the hex edge of each slot: the classes of the
   slots under slot_b1 slot_b1 and slot_b2 (reach_dir). *)
Definition dir_table : list nat := [0;1;0;1;1;0;1;0;2;0;2;0;2;0;2;0;1;2;1;2;2;1;2;1].
Definition dir (s : nat) : nat := nth s dir_table 0.
(* The dart across a pillow: from a cap dart through the side quad to the
   dart of the other cap on the edge below it (beta2 beta1 beta1 beta2). *)
Definition opp_slot (s : nat) : nat := slot_b2 (slot_b1 (slot_b1 (slot_b2 s))).
(* A cap slot for direction k: neither it nor its successor is parallel. *)
Definition cap_slot (k s : nat) : bool := negb (dir s =? k) && negb (dir (slot_b1 s) =? k).

Definition slot_step (s : nat) : list nat := [slot_b1 (slot_b1 s); slot_b2 s].
Fixpoint reach (n s : nat) : list nat :=
  match n with 0 => [s] | S k => let r := reach k s in r ++ flat_map slot_step r end.

Lemma reach_dir : forall s t, s < 24 -> t < 24 -> dir s = dir t -> In t (reach 7 s).
Proof.
  intros s t Hs Ht D.
  assert (F : forallb (fun s => forallb (fun t => implb (dir s =? dir t) (mem t (reach 7 s))) (seq 0 24))
                      (seq 0 24) = true) by (vm_compute; reflexivity).
  pose proof (forall_slots _ F s Hs) as F1. cbv beta in F1.
  pose proof (forall_slots _ F1 t Ht) as F2. cbv beta in F2.
  apply Nat.eqb_eq in D. rewrite D in F2. apply mem_In. exact F2.
Qed.

Lemma dir_lt : forall s, s < 24 -> dir s < 3.
Proof. intros s H. apply Nat.ltb_lt. exact (forall_slots (fun s => dir s <? 3) eq_refl s H). Qed.


(* The slot facts the collapse relies on, for each direction k. *)
Lemma cap_slot_facts :
  forall k s, k < 3 -> s < 24 -> cap_slot k s = true ->
    dir (slot_b2 s) <> k /\ dir (slot_b1 (slot_b2 s)) = k /\
    cap_slot k (opp_slot s) = true /\ opp_slot (opp_slot s) = s /\ opp_slot s <> s /\
    cap_slot k (slot_b0 s) = true /\ cap_slot k (slot_b1 s) = true /\
    opp_slot (slot_b0 s) = slot_b1 (opp_slot s).
Proof.
  intros k s Hk Hs C.
  assert (F : forallb (fun k => forallb (fun s => implb (cap_slot k s)
     (negb (dir (slot_b2 s) =? k) && (dir (slot_b1 (slot_b2 s)) =? k) &&
      cap_slot k (opp_slot s) && (opp_slot (opp_slot s) =? s) && negb (opp_slot s =? s) &&
      cap_slot k (slot_b0 s) && cap_slot k (slot_b1 s) &&
      (opp_slot (slot_b0 s) =? slot_b1 (opp_slot s)))) (seq 0 24)) (seq 0 3) = true)
    by (vm_compute; reflexivity).
  pose proof (forallb_seq _ _ F k Hk) as F1. cbv beta in F1.
  pose proof (forall_slots _ F1 s Hs) as F2. cbv beta in F2. rewrite C in F2. cbn [implb] in F2.
  repeat match goal with H : (_ && _) = true |- _ => apply andb_prop in H as [? ?] end.
  repeat match goal with H : negb _ = true |- _ => apply negb_true_iff in H end.
  repeat match goal with H : (_ =? _) = true |- _ => apply Nat.eqb_eq in H end.
  repeat match goal with H : (_ =? _) = false |- _ => apply Nat.eqb_neq in H end.
  repeat split; auto.
Qed.

Lemma opp_slot_lt : forall s, s < 24 -> opp_slot s < 24.
Proof. intros s H. unfold opp_slot. apply slot_b2_lt, slot_b1_lt, slot_b1_lt, slot_b2_lt, H. Qed.

(* ------------------------------------------------------------------------- *)
(*  10. A hex map walked by its tables                                        *)
(* ------------------------------------------------------------------------- *)


Lemma live_hex : forall m (Hm : hex_map m) x y, live m x = true -> hex_of y = hex_of x -> live m y = true.
Proof. intros m Hm x y Hx H. destruct Hm as [_ [W _]]. rewrite (W y x H). exact Hx. Qed.

Lemma live_slot : forall m (Hm : hex_map m) x s, live m x = true -> s < 24 -> live m (base x + s) = true.
Proof. intros m Hm x s Hx Hs. apply (live_hex m Hm x); auto. apply at_slot_hex. exact Hs. Qed.

Lemma b1_at : forall m (Hm : hex_map m) x, live m x = true -> beta1 m x = base x + slot_b1 (x mod 24).
Proof. intros m Hm x Hx. destruct Hm as [_ [_ [T _]]]. apply T. exact Hx. Qed.
Lemma b2_at : forall m (Hm : hex_map m) x, live m x = true -> beta2 m x = base x + slot_b2 (x mod 24).
Proof. intros m Hm x Hx. destruct Hm as [_ [_ [T _]]]. apply T. exact Hx. Qed.

Lemma b1_live : forall m (Hm : hex_map m) x, live m x = true -> live m (beta1 m x) = true.
Proof. intros m Hm x Hx. rewrite (b1_at m Hm) by exact Hx. apply (live_slot m Hm); [exact Hx|apply slot_b1_lt, slot_lt]. Qed.
Lemma b2_live : forall m (Hm : hex_map m) x, live m x = true -> live m (beta2 m x) = true.
Proof. intros m Hm x Hx. rewrite (b2_at m Hm) by exact Hx. apply (live_slot m Hm); [exact Hx|apply slot_b2_lt, slot_lt]. Qed.
Lemma b3_live : forall m (Hm : hex_map m) x, live m x = true -> live m (beta3 m x) = true.
Proof. intros m Hm x Hx. destruct Hm as [_ [_ [_ [T _]]]]. apply T. exact Hx. Qed.
Lemma b3_inv : forall m (Hm : hex_map m) x, live m x = true -> beta3 m (beta3 m x) = x.
Proof. intros m Hm x Hx. destruct Hm as [_ [_ [_ [T _]]]]. apply T. exact Hx. Qed.
Lemma b3_face : forall m (Hm : hex_map m) x, live m x = true -> beta3 m x <> x ->
  beta3 m (beta1 m x) <> beta1 m x /\ beta1 m (beta3 m (beta1 m x)) = beta3 m x.
Proof. intros m Hm x Hx. destruct Hm as [_ [_ [_ [_ T]]]]. apply T. exact Hx. Qed.

Lemma b1_hex : forall m (Hm : hex_map m) x, live m x = true -> hex_of (beta1 m x) = hex_of x.
Proof. intros m Hm x Hx. rewrite (b1_at m Hm) by exact Hx. apply at_slot_hex, slot_b1_lt, slot_lt. Qed.
Lemma b2_hex : forall m (Hm : hex_map m) x, live m x = true -> hex_of (beta2 m x) = hex_of x.
Proof. intros m Hm x Hx. rewrite (b2_at m Hm) by exact Hx. apply at_slot_hex, slot_b2_lt, slot_lt. Qed.
Lemma b1_slot : forall m (Hm : hex_map m) x, live m x = true -> beta1 m x mod 24 = slot_b1 (x mod 24).
Proof. intros m Hm x Hx. rewrite (b1_at m Hm) by exact Hx. apply at_slot_slot, slot_b1_lt, slot_lt. Qed.
Lemma b2_slot : forall m (Hm : hex_map m) x, live m x = true -> beta2 m x mod 24 = slot_b2 (x mod 24).
Proof. intros m Hm x Hx. rewrite (b2_at m Hm) by exact Hx. apply at_slot_slot, slot_b2_lt, slot_lt. Qed.





(* ------------------------------------------------------------------------- *)
(*  11. The sheet in each of its hexes                                        *)
(* ------------------------------------------------------------------------- *)

(* What collapse checks before it contracts (collapse returns Collapsed only
   then, collapse_ok). *)
Definition sheet_ok (m : cmap) (e : nat) (c : list nat) : Prop :=
  hex_map m /\ live m e = true /\ sheet_class m e = Some c /\
  self_intersecting c = false /\ cap_glued m c (sheet_hexes c) = false.

Lemma In_nodup_nat : forall x l, In x (nodup_nat l) <-> In x l.
Proof.
  intros x l. induction l as [|y r IH]; simpl; [tauto|].
  destruct (mem y r) eqn:M; simpl; rewrite IH; [|tauto].
  apply mem_In in M. split; [tauto|]. intros [H|H]; subst; auto.
Qed.

Lemma in_sheet_iff : forall c x, in_sheet (sheet_hexes c) x = true <-> exists y, In y c /\ hex_of y = hex_of x.
Proof.
  intros c x. unfold in_sheet, sheet_hexes. rewrite mem_In, In_nodup_nat, in_map_iff.
  split; intros [y [A B]]; exists y; auto.
Qed.

Lemma class_in_sheet : forall c x, In x c -> in_sheet (sheet_hexes c) x = true.
Proof. intros c x H. apply in_sheet_iff. exists x. auto. Qed.

Lemma class_live : forall m e c, sheet_ok m e c -> forall x, In x c -> live m x = true.
Proof.
  intros m e c [Hm [He [Hc _]]]. destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [_ Q]]].
  apply Q; [exact He|]. intros x y Hx Hy. unfold class_step in Hy.
  destruct Hy as [<-|[<-|Hy]]; [apply (b1_live m Hm), (b1_live m Hm), Hx | apply (b2_live m Hm), Hx|].
  destruct (sewn3 m x); [destruct Hy as [<-|[]]; apply (b3_live m Hm), Hx | destruct Hy].
Qed.

Lemma reach_lt : forall n s t, s < 24 -> In t (reach n s) -> t < 24.
Proof.
  induction n as [|n IH]; intros s t Hs H; simpl in H; [destruct H as [<-|[]]; exact Hs|].
  apply in_app_or in H as [H|H]; [eauto|].
  apply in_flat_map in H as [u [Hu Ht]]. pose proof (IH s u Hs Hu) as U.
  destruct Ht as [<-|[<-|[]]]; [apply slot_b1_lt, slot_b1_lt, U | apply slot_b2_lt, U].
Qed.

Lemma base_hex : forall x y, hex_of x = hex_of y -> base x = base y.
Proof. intros x y H. unfold base. fold (hex_of x) (hex_of y). rewrite H. reflexivity. Qed.

(* The class holds, in a hex it meets, the darts of one direction... *)
Lemma class_dir_full :
  forall m e c, sheet_ok m e c -> forall x, In x c ->
    forall y, hex_of y = hex_of x -> dir (y mod 24) = dir (x mod 24) -> In y c.
Proof.
  intros m e c Ok x Hx y Hy D.
  assert (Hm : hex_map m) by apply Ok.
  assert (Hc : sheet_class m e = Some c) by apply Ok.
  destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [Cl _]]].
  assert (R : forall n t, In t (reach n (x mod 24)) -> In (base x + t) c).
  { induction n as [|n IH]; intros t Ht; simpl in Ht.
    - destruct Ht as [<-|[]]. rewrite <- dart_split. exact Hx.
    - apply in_app_or in Ht as [Ht|Ht]; [auto|].
      apply in_flat_map in Ht as [u [Hu Ht]].
      pose proof (IH u Hu) as Du. pose proof (reach_lt _ _ _ (slot_lt x) Hu) as U.
      pose proof (class_live m e c Ok _ Du) as L.
      destruct (Cl _ Du) as [C1 [C2 _]].
      assert (B1 : beta1 m (base x + u) = base x + slot_b1 u).
      { rewrite (b1_at m Hm) by exact L. rewrite base_at_slot, at_slot_slot by exact U. reflexivity. }
      destruct Ht as [<-|[<-|[]]].
      + assert (L1 : live m (base x + slot_b1 u) = true) by (rewrite <- B1; apply (b1_live m Hm), L).
        rewrite B1, (b1_at m Hm) in C1 by exact L1.
        rewrite base_at_slot, at_slot_slot in C1 by apply slot_b1_lt, U. exact C1.
      + rewrite (b2_at m Hm) in C2 by exact L.
        rewrite base_at_slot, at_slot_slot in C2 by exact U. exact C2. }
  pose proof (R 7 (y mod 24) (reach_dir _ _ (slot_lt x) (slot_lt y) (eq_sym D))) as Ry.
  rewrite (base_hex x y (eq_sym Hy)), <- dart_split in Ry. exact Ry.
Qed.

(* ... and no other (it is not self-intersecting: at most 8 per hex). *)
(* The 8 slots of each direction, as a table (a filter over the slots would
   be unfolded by the kernel into 2^24 cases on a symbolic direction). *)
Definition dir_slots (k : nat) : list nat :=
  nth k [[0;2;5;7;9;11;13;15]; [1;3;4;6;16;18;21;23]; [8;10;12;14;17;19;20;22]] [].
Definition in_hex_of (c : list nat) (x : nat) : list nat := filter (fun z => hex_of z =? hex_of x) c.

Lemma dir_slots_In : forall k t, In t (dir_slots k) <-> t < 24 /\ dir t = k.
Proof.
  intros k t. split.
  - intros H.
    assert (F : forallb (fun k => forallb (fun t => (t <? 24) && (dir t =? k)) (dir_slots k)) (seq 0 3) = true)
      by reflexivity.
    destruct (Nat.lt_ge_cases k 3) as [Hk|Hk].
    + pose proof (forallb_seq _ _ F k Hk) as F1. cbv beta in F1. rewrite forallb_forall in F1.
      apply F1 in H. apply andb_prop in H as [A B]. apply Nat.ltb_lt in A. apply Nat.eqb_eq in B. auto.
    + destruct k as [|[|[|k]]]; try lia. destruct k; cbn in H; destruct H.
  - intros [Ht Hd]. subst k.
    assert (F : forallb (fun t => mem t (dir_slots (dir t))) (seq 0 24) = true) by reflexivity.
    apply mem_In. exact (forall_slots _ F t Ht).
Qed.

Lemma dir_slots_nodup : forall k, NoDup (dir_slots k).
Proof.
  intros k. destruct k as [|[|[|[|k]]]]; cbn; repeat constructor; cbn; intuition congruence.
Qed.

Lemma dir_slots_length : forall k, k < 3 -> length (dir_slots k) = 8.
Proof. intros k H. destruct k as [|[|[|k]]]; try reflexivity. lia. Qed.

Lemma nine_darts_length : forall x y, length (y :: map (fun t => base x + t) (dir_slots (dir (x mod 24)))) = 9.
Proof.
  intros x y. pose proof (dir_slots_length (dir (x mod 24)) (dir_lt _ (slot_lt x))) as L.
  revert L. generalize (dir_slots (dir (x mod 24))). intros l L.
  cbn [length]. rewrite map_length, L. reflexivity.
Qed.

Lemma count_nine : forall (l f : list nat), NoDup l -> incl l f -> length f <= 8 -> length l = 9 -> False.
Proof. intros l f N I Le E. pose proof (NoDup_incl_length N I). lia. Qed.

Lemma nine_darts_nodup : forall x y, dir (y mod 24) <> dir (x mod 24) ->
  NoDup (y :: map (fun t => base x + t) (dir_slots (dir (x mod 24)))).
Proof.
  intros x y D. constructor.
  - intros H. apply in_map_iff in H as [t [Et Ht]]. apply dir_slots_In in Ht as [Tl Tk].
    apply D. rewrite <- Et, (at_slot_slot x t Tl). exact Tk.
  - apply Injective_map_NoDup; [intros a b E; lia|].
    apply dir_slots_nodup.
Qed.

Lemma at_most_eight : forall c x, In x c -> self_intersecting c = false -> length (in_hex_of c x) <= 8.
Proof.
  intros c x Hx Hsi. unfold self_intersecting in Hsi.
  destruct (Nat.le_gt_cases (length (in_hex_of c x)) 8) as [G|G]; [exact G|].
  exfalso. rewrite <- not_true_iff_false in Hsi. apply Hsi, existsb_exists.
  exists x. split; [exact Hx|]. apply Nat.ltb_lt. exact G.
Qed.

Lemma in_hex_of_In : forall c x y, In y c -> hex_of y = hex_of x -> In y (in_hex_of c x).
Proof. intros c x y Hy Hh. unfold in_hex_of. apply filter_In. split; [exact Hy|]. apply Nat.eqb_eq. exact Hh. Qed.

Lemma class_at_slot : forall m e c, sheet_ok m e c -> forall x, In x c ->
  forall t, t < 24 -> dir t = dir (x mod 24) -> In (base x + t) c.
Proof.
  intros m e c Ok x Hx t Tl Tk.
  assert (Hh' : hex_of (base x + t) = hex_of x) by (apply at_slot_hex; exact Tl).
  apply (class_dir_full m e c Ok x Hx); [exact Hh'|]. rewrite (at_slot_slot x t Tl). exact Tk.
Qed.

Lemma nine_darts_incl :
  forall m e c, sheet_ok m e c -> forall x, In x c -> forall y, In y c -> hex_of y = hex_of x ->
    incl (y :: map (fun t => base x + t) (dir_slots (dir (x mod 24)))) (in_hex_of c x).
Proof.
  intros m e c Ok x Hx y Hy Hh z Hz. destruct Hz as [E|Hz].
  - rewrite <- E. apply in_hex_of_In; assumption.
  - apply in_map_iff in Hz as [t [Et Ht]]. apply dir_slots_In in Ht as [Tl Tk]. rewrite <- Et.
    apply in_hex_of_In; [apply (class_at_slot m e c Ok x Hx t Tl Tk)|apply at_slot_hex; exact Tl].
Qed.

Lemma class_dir_only :
  forall m e c, sheet_ok m e c -> forall x, In x c ->
    forall y, In y c -> hex_of y = hex_of x -> dir (y mod 24) = dir (x mod 24).
Proof.
  intros m e c Ok x Hx y Hy Hh.
  destruct (Nat.eq_dec (dir (y mod 24)) (dir (x mod 24))) as [D|D]; [exact D|exfalso].
  assert (Hsi : self_intersecting c = false) by apply Ok.
  exact (count_nine _ _ (nine_darts_nodup x y D) (nine_darts_incl m e c Ok x Hx y Hy Hh)
           (at_most_eight c x Hx Hsi) (nine_darts_length x y)).
Qed.

(* ------------------------------------------------------------------------- *)
(*  12. The removed darts, the side darts and the pillow pairs                *)
(* ------------------------------------------------------------------------- *)

Lemma sewn3_iff : forall m x, sewn3 m x = true <-> beta3 m x <> x.
Proof. intros m x. unfold sewn3. rewrite negb_true_iff, Nat.eqb_neq. tauto. Qed.

Lemma hex_in_sheet : forall c x y, hex_of x = hex_of y -> in_sheet (sheet_hexes c) x = in_sheet (sheet_hexes c) y.
Proof. intros c x y H. unfold in_sheet. rewrite H. reflexivity. Qed.

(* A dart of a sheet hex that is not in the class, nor before a class dart,
   is a cap dart: cap_slot for the direction of the class in that hex. *)
Lemma cap_slot_of :
  forall m e c, sheet_ok m e c -> forall y, live m y = true -> in_sheet (sheet_hexes c) y = true ->
    ~ In y c -> ~ In (beta1 m y) c ->
    exists z, In z c /\ hex_of z = hex_of y /\ cap_slot (dir (z mod 24)) (y mod 24) = true.
Proof.
  intros m e c Ok y Ly Sy Ny N1.
  assert (Hm : hex_map m) by apply Ok.
  apply in_sheet_iff in Sy as [z [Hz Hzy]]. exists z. split; [exact Hz|split; [exact Hzy|]].
  unfold cap_slot. apply andb_true_intro. split; apply negb_true_iff, Nat.eqb_neq; intros D.
  - apply Ny. apply (class_dir_full m e c Ok z Hz); auto.
  - apply N1. apply (class_dir_full m e c Ok z Hz).
    + rewrite (b1_hex m Hm) by exact Ly. auto.
    + rewrite (b1_slot m Hm) by exact Ly. exact D.
Qed.

(* The removed darts are whole hexes (closed under beta1 and beta2), and
   beta3 leaves them only from cap darts: the partner of a surviving dart
   in a sheet hex is a cap dart (pillow pairs are derived, not assumed). *)
Lemma partner_is_cap :
  forall m e c, sheet_ok m e c -> forall x, live m x = true -> in_sheet (sheet_hexes c) x = false ->
    beta3 m x <> x -> in_sheet (sheet_hexes c) (beta3 m x) = true ->
    ~ In (beta3 m x) c /\ ~ In (beta1 m (beta3 m x)) c.
Proof.
  intros m e c Ok x Lx Sx Bx Sy.
  assert (Hm : hex_map m) by apply Ok.
  assert (Hc : sheet_class m e = Some c) by apply Ok.
  destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [Cl _]]].
  set (y := beta3 m x) in *.
  assert (Ly : live m y = true) by (apply (b3_live m Hm), Lx).
  assert (Iy : beta3 m y = x) by (apply (b3_inv m Hm), Lx).
  assert (Yx : y <> x) by exact Bx.
  split.
  - intros Cy. destruct (Cl y Cy) as [_ [_ C3]]. rewrite Iy in C3.
    rewrite (class_in_sheet c x (C3 (fun E => Yx (eq_sym E)))) in Sx. discriminate.
  - intros C1. destruct (b3_face m Hm y Ly) as [F1 F2]; [rewrite Iy; auto|].
    destruct (Cl _ C1) as [_ [_ C3]]. pose proof (C3 F1) as Cw.
    pose proof (class_live m e c Ok _ Cw) as Lw.
    pose proof (class_in_sheet c _ Cw) as Sw.
    rewrite (hex_in_sheet c _ (beta1 m (beta3 m (beta1 m y)))) in Sw by (symmetry; apply (b1_hex m Hm), Lw).
    rewrite F2, Iy, Sx in Sw. discriminate.
Qed.

(* The cap darts of a sheet hex are not glued to the sheet (cap_glued is
   false): the outer partners of a pillow survive. *)
Lemma cap_partner_survives :
  forall m e c, sheet_ok m e c -> forall y, in_sheet (sheet_hexes c) y = true ->
    ~ In y c -> ~ In (beta1 m y) c -> beta3 m y <> y -> in_sheet (sheet_hexes c) (beta3 m y) = false.
Proof.
  intros m e c Ok y Sy Ny N1 By.
  assert (G : cap_glued m c (sheet_hexes c) = false) by apply Ok.
  unfold cap_glued in G. rewrite <- not_true_iff_false in G.
  destruct (in_sheet (sheet_hexes c) (beta3 m y)) eqn:E; [|reflexivity]. exfalso. apply G.
  apply existsb_exists. exists (hex_of y). split; [unfold in_sheet in Sy; apply mem_In, Sy|].
  apply existsb_exists. exists (y mod 24). split; [apply in_seq; pose proof (slot_lt y); lia|].
  assert (Ey : 24 * hex_of y + y mod 24 = y) by (symmetry; apply dart_split). rewrite Ey.
  unfold cap_dart. rewrite Sy, E. apply mem_false in Ny, N1. rewrite Ny, N1.
  apply sewn3_iff in By. rewrite By. reflexivity.
Qed.

(* Stage 2 on a cap dart: after the side digon is removed, its beta2 is the
   dart across the pillow, base + opp_slot. *)
Lemma digon_beta2_cap :
  forall m e c, sheet_ok m e c -> forall y, live m y = true -> in_sheet (sheet_hexes c) y = true ->
    ~ In y c -> ~ In (beta1 m y) c ->
    beta2 (contract_digons m (contract_edges m c) c (sheet_hexes c)) y = base y + opp_slot (y mod 24).
Proof.
  intros m e c Ok y Ly Sy Ny N1.
  assert (Hm : hex_map m) by apply Ok.
  destruct (cap_slot_of m e c Ok y Ly Sy Ny N1) as [z [Hz [Hzy Cp]]].
  assert (Hk : dir (z mod 24) < 3) by apply dir_lt, slot_lt.
  destruct (cap_slot_facts _ _ Hk (slot_lt y) Cp) as [F1 [F2 _]].
  set (w := beta2 m y).
  assert (Lw : live m w = true) by (apply (b2_live m Hm), Ly).
  assert (Hw : hex_of w = hex_of y) by (apply (b2_hex m Hm), Ly).
  assert (Sw : w mod 24 = slot_b2 (y mod 24)) by (apply (b2_slot m Hm), Ly).
  assert (Nw : ~ In w c).
  { intros Cw. apply F1. rewrite <- Sw. apply (class_dir_only m e c Ok z Hz w Cw). congruence. }
  assert (C1 : In (beta1 m w) c).
  { apply (class_dir_full m e c Ok z Hz).
    - rewrite (b1_hex m Hm) by exact Lw. congruence.
    - rewrite (b1_slot m Hm), Sw by exact Lw. exact F2. }
  assert (SD : side_dart c (sheet_hexes c) m w = true).
  { unfold side_dart. rewrite (hex_in_sheet c w y Hw), Sy. apply mem_false in Nw. rewrite Nw.
    apply mem_In in C1. rewrite C1. reflexivity. }
  cbn [contract_digons contract_edges beta2 beta1]. fold w. rewrite SD.
  apply mem_In in C1. rewrite C1.
  assert (L1 : live m (beta1 m w) = true) by (apply (b1_live m Hm), Lw).
  assert (L2 : live m (beta1 m (beta1 m w)) = true) by (apply (b1_live m Hm), L1).
  rewrite (b2_at m Hm _ L2), (b1_at m Hm _ L1), (b1_at m Hm _ Lw).
  rewrite !base_at_slot by (repeat apply slot_b1_lt; apply slot_lt).
  rewrite !at_slot_slot by (repeat apply slot_b1_lt; apply slot_lt).
  unfold w. rewrite (b2_at m Hm _ Ly), base_at_slot, at_slot_slot by apply slot_b2_lt, slot_lt.
  reflexivity.
Qed.

(* ------------------------------------------------------------------------- *)
(*  13. The collapse keeps a hex 3-map                                        *)
(* ------------------------------------------------------------------------- *)

Lemma result_live :
  forall m e c, sheet_ok m e c -> forall x,
    live (contract_sheet m c) x = live m x && negb (in_sheet (sheet_hexes c) x).
Proof.
  intros m e c Ok x. unfold contract_sheet. cbn [contract_pillows contract_digons contract_edges live].
  destruct (in_sheet (sheet_hexes c) x) eqn:S; [rewrite !andb_false_r; reflexivity|].
  assert (Nx : mem x c = false) by (apply mem_false; intros H; rewrite (class_in_sheet c x H) in S; discriminate).
  assert (Ns : side_dart c (sheet_hexes c) m x = false) by (unfold side_dart; rewrite S; reflexivity).
  rewrite Nx, Ns. cbn. rewrite !andb_true_r. reflexivity.
Qed.

Lemma survivor :
  forall m e c, sheet_ok m e c -> forall x, live (contract_sheet m c) x = true ->
    live m x = true /\ in_sheet (sheet_hexes c) x = false.
Proof.
  intros m e c Ok x H. rewrite (result_live m e c Ok) in H. apply andb_prop in H as [A B].
  apply negb_true_iff in B. auto.
Qed.

Lemma result_b1 :
  forall m e c, sheet_ok m e c -> forall x, live (contract_sheet m c) x = true ->
    beta1 (contract_sheet m c) x = beta1 m x.
Proof.
  intros m e c Ok x H. destruct (survivor m e c Ok x H) as [Lx Sx].
  assert (Hm : hex_map m) by apply Ok.
  unfold contract_sheet. cbn [contract_pillows contract_digons contract_edges beta1].
  destruct (mem (beta1 m x) c) eqn:M; [|reflexivity].
  apply mem_In, (class_in_sheet c) in M. rewrite (hex_in_sheet c _ x) in M by apply (b1_hex m Hm), Lx.
  congruence.
Qed.

Lemma result_b2 :
  forall m e c, sheet_ok m e c -> forall x, live (contract_sheet m c) x = true ->
    beta2 (contract_sheet m c) x = beta2 m x.
Proof.
  intros m e c Ok x H. destruct (survivor m e c Ok x H) as [Lx Sx].
  assert (Hm : hex_map m) by apply Ok.
  unfold contract_sheet. cbn [contract_pillows contract_digons contract_edges beta2].
  unfold side_dart. rewrite (hex_in_sheet c _ x) by apply (b2_hex m Hm), Lx. rewrite Sx. reflexivity.
Qed.

(* Stage 3 on a surviving dart, in closed form: a dart glued to a pillow is
   glued across it, to the partner of the dart across (or made free). *)
Lemma result_b3 :
  forall m e c, sheet_ok m e c -> forall x, live (contract_sheet m c) x = true ->
    beta3 (contract_sheet m c) x =
      if sewn3 m x && in_sheet (sheet_hexes c) (beta3 m x) then
        let y := base (beta3 m x) + opp_slot (beta3 m x mod 24) in
        if sewn3 m y then beta3 m y else x
      else beta3 m x.
Proof.
  intros m e c Ok x H. destruct (survivor m e c Ok x H) as [Lx Sx].
  assert (Hm : hex_map m) by apply Ok.
  unfold contract_sheet. cbn [contract_pillows contract_digons contract_edges beta3].
  unfold sewn3 at 1 3. cbn [contract_digons contract_edges beta3].
  destruct (negb (beta3 m x =? x)) eqn:B; [|reflexivity].
  destruct (in_sheet (sheet_hexes c) (beta3 m x)) eqn:S; [|reflexivity]. cbn [andb].
  apply negb_true_iff, Nat.eqb_neq in B.
  destruct (partner_is_cap m e c Ok x Lx Sx B S) as [N0 N1].
  rewrite (digon_beta2_cap m e c Ok _ (b3_live m Hm x Lx) S N0 N1). reflexivity.
Qed.

(* The dart across the pillow from a cap dart y: a cap dart of the same hex,
   y across it again, and the relation with beta1 / beta0. *)
Lemma across_facts :
  forall m e c, sheet_ok m e c -> forall y, live m y = true -> in_sheet (sheet_hexes c) y = true ->
    ~ In y c -> ~ In (beta1 m y) c ->
    let y' := base y + opp_slot (y mod 24) in
    live m y' = true /\ hex_of y' = hex_of y /\ in_sheet (sheet_hexes c) y' = true /\
    ~ In y' c /\ ~ In (beta1 m y') c /\ ~ In (beta1 m (beta1 m y')) c /\ y' <> y /\
    base y' + opp_slot (y' mod 24) = y /\
    (forall w, live m w = true -> beta1 m w = y ->
       in_sheet (sheet_hexes c) w = true /\ ~ In w c /\ ~ In (beta1 m w) c /\
       base w + opp_slot (w mod 24) = beta1 m y' /\ beta1 m y' <> w).
Proof.
  intros m e c Ok y Ly Sy Ny N1 y'.
  assert (Hm : hex_map m) by apply Ok.
  destruct (cap_slot_of m e c Ok y Ly Sy Ny N1) as [z [Hz [Hzy Cp]]].
  set (k := dir (z mod 24)) in *.
  assert (Hk : k < 3) by apply dir_lt, slot_lt.
  pose proof (slot_lt y) as Ys.
  destruct (cap_slot_facts _ _ Hk Ys Cp) as [_ [_ [Co [Oo [On [C0 [C1 O0]]]]]]].
  assert (Os : opp_slot (y mod 24) < 24) by apply opp_slot_lt, Ys.
  assert (Hy' : hex_of y' = hex_of y) by (apply at_slot_hex, Os).
  assert (Sy' : y' mod 24 = opp_slot (y mod 24)) by (apply at_slot_slot, Os).
  assert (Ly' : live m y' = true) by (apply (live_slot m Hm), Os; exact Ly).
  (* not in the class: by slot directions *)
  assert (NotC : forall w, hex_of w = hex_of y -> cap_slot k (w mod 24) = true -> ~ In w c).
  { intros w Hw Cw Iw. unfold cap_slot in Cw. apply andb_prop in Cw as [A _].
    apply negb_true_iff, Nat.eqb_neq in A. apply A. apply (class_dir_only m e c Ok z Hz w Iw). congruence. }
  assert (NotC1 : forall w, live m w = true -> hex_of w = hex_of y -> cap_slot k (w mod 24) = true -> ~ In (beta1 m w) c).
  { intros w Lw Hw Cw. apply NotC; [rewrite (b1_hex m Hm) by exact Lw; exact Hw|].
    rewrite (b1_slot m Hm) by exact Lw.
    destruct (cap_slot_facts k (w mod 24) Hk (slot_lt w) Cw) as [_ [_ [_ [_ [_ [_ [Cs _]]]]]]].
    exact Cs. }
  split; [exact Ly'|split; [exact Hy'|split; [rewrite (hex_in_sheet c y' y Hy'); exact Sy|]]].
  assert (Cy' : cap_slot k (y' mod 24) = true) by (rewrite Sy'; exact Co).
  split; [apply NotC; auto|split; [apply NotC1; auto|split; [|split]]].
  - assert (L1 : live m (beta1 m y') = true) by (apply (b1_live m Hm), Ly').
    apply NotC1; [exact L1|rewrite (b1_hex m Hm) by exact Ly'; exact Hy'|].
    rewrite (b1_slot m Hm) by exact Ly'.
    destruct (cap_slot_facts k _ Hk (slot_lt y') Cy') as [_ [_ [_ [_ [_ [_ [Cs _]]]]]]]. exact Cs.
  - intros E. apply On. rewrite <- Sy'. rewrite E. reflexivity.
  - split.
    + rewrite (base_hex y' y Hy'), Sy', Oo. symmetry. apply dart_split.
    + intros w Lw Ew.
      assert (Hw : hex_of w = hex_of y) by (rewrite <- Ew; symmetry; apply (b1_hex m Hm), Lw).
      assert (Sw : w mod 24 = slot_b0 (y mod 24)).
      { rewrite <- Ew, (b1_slot m Hm) by exact Lw.
        destruct (slot_tables (w mod 24) (slot_lt w)) as [_ [T _]]. rewrite T. reflexivity. }
      assert (Cw : cap_slot k (w mod 24) = true) by (rewrite Sw; exact C0).
      split; [rewrite (hex_in_sheet c w y Hw); exact Sy|].
      split; [apply NotC; auto|split; [apply NotC1; auto|]].
      assert (B1y' : beta1 m y' = base y + slot_b1 (opp_slot (y mod 24))).
      { rewrite (b1_at m Hm) by exact Ly'. rewrite (base_hex y' y Hy'), Sy'. reflexivity. }
      split.
      * rewrite B1y', (base_hex w y Hw), Sw, O0. reflexivity.
      * intros E. rewrite B1y' in E.
        assert (E' : (base y + slot_b1 (opp_slot (y mod 24))) mod 24 = w mod 24) by (rewrite E; reflexivity).
        rewrite at_slot_slot in E' by (apply slot_b1_lt, Os). rewrite Sw, <- O0 in E'.
        destruct (cap_slot_facts _ _ Hk (slot_b0_lt _ Ys) C0) as [_ [_ [_ [_ [On0 _]]]]].
        apply On0. exact E'.
Qed.

Lemma survivor_live :
  forall m e c, sheet_ok m e c -> forall x, live m x = true -> in_sheet (sheet_hexes c) x = false ->
    live (contract_sheet m c) x = true.
Proof. intros m e c Ok x L S. rewrite (result_live m e c Ok), L, S. reflexivity. Qed.

(* Theorem of 3.: the collapse as the code performs it (contract_cell<1>
   on the parallel edges, <2> on the side digons, <3> on the pillows) leaves
   a hex 3-map: every condition of hex_map, so beta1 a permutation (the
   slot table), beta2 an involution, beta3 a partial involution of the
   surviving darts with beta1 beta3 an involution. *)
Theorem contract_sheet_hex_map : forall m e c, sheet_ok m e c -> hex_map (contract_sheet m c).
Proof.
  intros m e c Ok.
  assert (Hm : hex_map m) by apply Ok.
  (* beta3 of the result on a survivor, by cases *)
  assert (B3free : forall x, live (contract_sheet m c) x = true -> beta3 m x = x -> beta3 (contract_sheet m c) x = x).
  { intros x L B. rewrite (result_b3 m e c Ok x L). unfold sewn3. rewrite B, Nat.eqb_refl. reflexivity. }
  assert (B3out : forall x, live (contract_sheet m c) x = true -> beta3 m x <> x -> in_sheet (sheet_hexes c) (beta3 m x) = false ->
                   beta3 (contract_sheet m c) x = beta3 m x).
  { intros x L B S. rewrite (result_b3 m e c Ok x L). apply sewn3_iff in B. rewrite B, S. reflexivity. }
  assert (B3in : forall x, live (contract_sheet m c) x = true -> beta3 m x <> x -> in_sheet (sheet_hexes c) (beta3 m x) = true ->
                  beta3 (contract_sheet m c) x =
                  let y' := base (beta3 m x) + opp_slot (beta3 m x mod 24) in if sewn3 m y' then beta3 m y' else x).
  { intros x L B S. rewrite (result_b3 m e c Ok x L). apply sewn3_iff in B. rewrite B, S. reflexivity. }
  unfold hex_map. split; [|split; [|split; [|split]]].
  - intros x L. destruct (survivor m e c Ok x L) as [Lx _]. cbn [contract_sheet contract_pillows contract_digons contract_edges n_darts].
    destruct Hm as [Hn _]. apply Hn, Lx.
  - intros x y H. rewrite !(result_live m e c Ok). destruct Hm as [_ [W _]]. rewrite (W x y H).
    rewrite (hex_in_sheet c x y H). reflexivity.
  - intros x L. rewrite (result_b1 m e c Ok x L), (result_b2 m e c Ok x L).
    destruct Hm as [_ [_ [T _]]]. apply T, (survivor m e c Ok x L).
  - intros x L. destruct (survivor m e c Ok x L) as [Lx Sx].
    destruct (Nat.eq_dec (beta3 m x) x) as [Bx|Bx].
    + rewrite (B3free x L Bx), L. split; [reflexivity|]. apply B3free; assumption.
    + set (y := beta3 m x) in *.
      assert (Ly : live m y = true) by apply (b3_live m Hm), Lx.
      assert (Iy : beta3 m y = x) by apply (b3_inv m Hm), Lx.
      destruct (in_sheet (sheet_hexes c) y) eqn:Sy.
      * destruct (partner_is_cap m e c Ok x Lx Sx Bx Sy) as [N0 N1]. fold y in N0, N1.
        destruct (across_facts m e c Ok y Ly Sy N0 N1)
          as [Ly' [Hy' [Sy' [Ny' [N1y' [_ [Ey' [Oy' _]]]]]]]].
        rewrite (B3in x L Bx Sy). cbv zeta. fold y.
        set (y' := base y + opp_slot (y mod 24)) in *.
        destruct (sewn3 m y') eqn:Ty'.
        -- apply sewn3_iff in Ty'.
           assert (Sz : in_sheet (sheet_hexes c) (beta3 m y') = false) by (apply (cap_partner_survives m e c Ok); assumption).
           assert (Lz : live m (beta3 m y') = true) by apply (b3_live m Hm), Ly'.
           assert (Iz : beta3 m (beta3 m y') = y') by apply (b3_inv m Hm), Ly'.
           assert (Lz' := survivor_live m e c Ok _ Lz Sz).
           split; [exact Lz'|].
           assert (Bz : beta3 m (beta3 m y') <> beta3 m y') by (rewrite Iz; intros E; rewrite <- E in Sz; rewrite Sz in Sy'; discriminate).
           rewrite (B3in _ Lz' Bz) by (rewrite Iz; exact Sy'). cbv zeta. rewrite Iz, Oy'.
           assert (Ty : sewn3 m y = true) by (apply sewn3_iff; rewrite Iy; intros E; rewrite E in Sx; rewrite Sx in Sy; discriminate).
           rewrite Ty. exact Iy.
        -- split; [exact L|]. rewrite (B3in x L Bx Sy). cbv zeta. fold y. fold y'. rewrite Ty'. reflexivity.
      * assert (Ly' := survivor_live m e c Ok y Ly Sy).
        rewrite (B3out x L Bx Sy). split; [exact Ly'|].
        assert (By : beta3 m y <> y) by (rewrite Iy; intros E; apply Bx; symmetry; exact E).
        fold y. rewrite (B3out y Ly' By) by (rewrite Iy; exact Sx). exact Iy.
  - intros x L Ne. destruct (survivor m e c Ok x L) as [Lx Sx].
    rewrite (result_b1 m e c Ok x L).
    set (x1 := beta1 m x).
    assert (Lx1 : live m x1 = true) by apply (b1_live m Hm), Lx.
    assert (Hx1 : hex_of x1 = hex_of x) by apply (b1_hex m Hm), Lx.
    assert (Sx1 : in_sheet (sheet_hexes c) x1 = false) by (rewrite (hex_in_sheet c x1 x Hx1); exact Sx).
    assert (L1 := survivor_live m e c Ok x1 Lx1 Sx1).
    destruct (Nat.eq_dec (beta3 m x) x) as [Bx|Bx]; [rewrite (B3free x L Bx) in Ne; congruence|].
    destruct (b3_face m Hm x Lx Bx) as [F1 F2]. fold x1 in F1, F2.
    set (w := beta3 m x1) in *.
    assert (Lw : live m w = true) by apply (b3_live m Hm), Lx1.
    assert (Hw : hex_of w = hex_of (beta3 m x)) by (rewrite <- F2; symmetry; apply (b1_hex m Hm), Lw).
    destruct (in_sheet (sheet_hexes c) (beta3 m x)) eqn:Sy.
    + set (y := beta3 m x) in *.
      assert (Ly : live m y = true) by apply (b3_live m Hm), Lx.
      destruct (partner_is_cap m e c Ok x Lx Sx Bx Sy) as [N0 N1]. fold y in N0, N1.
      destruct (across_facts m e c Ok y Ly Sy N0 N1)
        as [Ly' [Hy' [Sy' [Ny' [N1y' [N11y' [_ [_ Wf]]]]]]]].
      set (y' := base y + opp_slot (y mod 24)) in *.
      destruct (Wf w Lw F2) as [Sw [Nw [N1w [Ow Dw]]]].
      rewrite (B3in x L Bx Sy) in Ne |- *. cbv zeta in Ne |- *. fold y y' in Ne |- *.
      destruct (sewn3 m y') eqn:Ty'; [|congruence].
      apply sewn3_iff in Ty'.
      destruct (b3_face m Hm y' Ly' Ty') as [G1 G2].
      rewrite (B3in x1 L1 F1 Sw). cbv zeta. fold w. rewrite Ow.
      assert (Tb : sewn3 m (beta1 m y') = true) by (apply sewn3_iff; exact G1). rewrite Tb.
      assert (Lb : live m (beta1 m y') = true) by apply (b1_live m Hm), Ly'.
      assert (Sb : in_sheet (sheet_hexes c) (beta1 m y') = true) by (rewrite (hex_in_sheet c _ y') by apply (b1_hex m Hm), Ly'; exact Sy').
      assert (Su : in_sheet (sheet_hexes c) (beta3 m (beta1 m y')) = false) by (apply (cap_partner_survives m e c Ok); assumption).
      assert (Lu : live m (beta3 m (beta1 m y')) = true) by apply (b3_live m Hm), Lb.
      split.
      * intros E. apply Dw. unfold w. rewrite <- E. symmetry. apply (b3_inv m Hm), Lb.
      * rewrite (result_b1 m e c Ok _ (survivor_live m e c Ok _ Lu Su)). exact G2.
    + assert (Sw : in_sheet (sheet_hexes c) w = false) by (rewrite (hex_in_sheet c w _ Hw); exact Sy).
      rewrite (B3out x L Bx Sy). rewrite (B3out x1 L1 F1 Sw). split; [exact F1|].
      fold w. rewrite (result_b1 m e c Ok _ (survivor_live m e c Ok _ Lw Sw)). exact F2.
Qed.

(* ------------------------------------------------------------------------- *)
(*  14. The theorems, as the collapse states them                            *)
(* ------------------------------------------------------------------------- *)

(* Theorem of 2.: what collapse_sheet assumes of the removed darts and the
   pillow pairs, derived from the sheet and the collapse predicate.
   (1) the removed darts (the sheet's hexes) are closed under beta1 and
   beta2, the class under beta2 and beta3; (2) a side dart (before a class
   dart) is 3-linked only inside the sheet; (3) a surviving dart 3-linked to
   the sheet is linked to a cap dart y, whose pillow partner y' (across the
   removed side digon) is a cap dart of the same hex, y' <> y, the partner of
   y' is y, and the outer partner of y' survives. *)
Theorem removed_darts_and_pillow_pairs :
  forall m e c, sheet_ok m e c ->
    (forall x, live m x = true ->
       in_sheet (sheet_hexes c) (beta1 m x) = in_sheet (sheet_hexes c) x /\
       in_sheet (sheet_hexes c) (beta2 m x) = in_sheet (sheet_hexes c) x) /\
    (forall x, In x c -> In (beta2 m x) c /\ (beta3 m x <> x -> In (beta3 m x) c)) /\
    (forall s, live m s = true -> In (beta1 m s) c -> beta3 m s <> s -> in_sheet (sheet_hexes c) (beta3 m s) = true) /\
    (forall x, live m x = true -> in_sheet (sheet_hexes c) x = false -> beta3 m x <> x ->
       in_sheet (sheet_hexes c) (beta3 m x) = true ->
       let y := beta3 m x in let y' := base y + opp_slot (y mod 24) in
       ~ In y c /\ ~ In (beta1 m y) c /\
       beta2 (contract_digons m (contract_edges m c) c (sheet_hexes c)) y = y' /\
       hex_of y' = hex_of y /\ ~ In y' c /\ ~ In (beta1 m y') c /\ y' <> y /\
       base y' + opp_slot (y' mod 24) = y /\
       (beta3 m y' <> y' -> in_sheet (sheet_hexes c) (beta3 m y') = false)).
Proof.
  intros m e c Ok.
  assert (Hm : hex_map m) by apply Ok.
  assert (Hc : sheet_class m e = Some c) by apply Ok.
  destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [Cl _]]].
  split; [|split; [|split]].
  - intros x Lx. split; apply hex_in_sheet; [apply (b1_hex m Hm) | apply (b2_hex m Hm)]; exact Lx.
  - intros x Hx. destruct (Cl x Hx) as [_ [A B]]. auto.
  - intros s Ls C1 Bs. destruct (b3_face m Hm s Ls Bs) as [F1 F2].
    destruct (Cl _ C1) as [_ [_ C3]]. pose proof (C3 F1) as Cw.
    pose proof (class_live m e c Ok _ Cw) as Lw.
    rewrite <- F2, (hex_in_sheet c _ (beta3 m (beta1 m s))) by apply (b1_hex m Hm), Lw.
    apply class_in_sheet, Cw.
  - intros x Lx Sx Bx Sy y y'.
    destruct (partner_is_cap m e c Ok x Lx Sx Bx Sy) as [N0 N1].
    assert (Ly : live m y = true) by apply (b3_live m Hm), Lx.
    destruct (across_facts m e c Ok y Ly Sy N0 N1) as [Ly' [Hy' [Sy' [Ny' [N1y' [N11y' [D [O _]]]]]]]].
    split; [exact N0|split; [exact N1|split; [apply (digon_beta2_cap m e c Ok); assumption|]]].
    split; [exact Hy'|split; [exact Ny'|split; [exact N1y'|split; [exact D|split; [exact O|]]]]].
    intros B. apply (cap_partner_survives m e c Ok); assumption.
Qed.

(* The collapse of the model: when it does not refuse, the map it read is a
   hex map, the predicate holds, the result is the three contractions of
   the class of e, and it is again a hex map. *)
Theorem collapse_keeps_hex_map :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    hex_map (as_read m0) /\ sheet_ok (as_read m0) e c /\
    m' = contract_sheet (as_read m0) c /\ hex_map m'.
Proof.
  intros m0 e c m' E. unfold collapse in E.
  destruct (check_hex_map (as_read m0) && (e <? n_darts (as_read m0))) eqn:H; cbn [negb] in E; [|discriminate].
  apply andb_prop in H as [H1 H2].
  assert (Hm : hex_map (as_read m0)).
  { apply check_hex_map_sound in H1. unfold as_read in H1 |- *. cbn in H1. exact H1. }
  destruct (sheet_class (as_read m0) e) as [c0|] eqn:Hc; [|discriminate].
  destruct (refusal (as_read m0) e c0) eqn:R; [|discriminate].
  inversion E; subst c0 m'.
  unfold refusal in R.
  destruct (negb (orientable_class (as_read m0) e c)); [discriminate|].
  destruct (self_intersecting c) eqn:Si; [discriminate|].
  destruct (touches_itself (as_read m0) c); [discriminate|].
  destruct (outside_holds_edge (as_read m0) c (sheet_hexes c)); [discriminate|].
  destruct (cap_glued (as_read m0) c (sheet_hexes c)) eqn:Cg; [discriminate|].
  assert (Ok : sheet_ok (as_read m0) e c) by (split; [exact Hm|split; [exact H2|split; [exact Hc|split; [exact Si|exact Cg]]]]).
  split; [exact Hm|split; [exact Ok|split; [reflexivity|]]].
  apply (contract_sheet_hex_map _ e c Ok).
Qed.

(* The hexes the collapse removes are exactly the sheet's hexes (the C++
   postcondition: the hex count drops by the sheet's hexes), and the
   survivors keep their beta1 and beta2. *)
Theorem collapse_removes_sheet_hexes :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    (forall x, live m' x = true <-> x < n_darts m0 /\ ~ In (hex_of x) (sheet_hexes c)) /\
    (forall x, live m' x = true -> beta1 m' x = beta1 m0 x /\ beta2 m' x = beta2 m0 x).
Proof.
  intros m0 e c m' E.
  destruct (collapse_keeps_hex_map m0 e c m' E) as [_ [Ok [-> _]]].
  split.
  - intros x. rewrite (result_live _ e c Ok). cbn [as_read live].
    rewrite andb_true_iff, negb_true_iff, Nat.ltb_lt. unfold in_sheet. rewrite mem_false. tauto.
  - intros x L. rewrite (result_b1 _ e c Ok x L), (result_b2 _ e c Ok x L). cbn [as_read beta1 beta2]. auto.
Qed.
