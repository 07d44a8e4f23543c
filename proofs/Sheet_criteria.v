(* ========================================================================= *)
(*  hexcmap -- issue 23 on the dart model of Sheet_collapse.v: the orbits   *)
(*  of the worklist closure, the hex count of a collapse, and the §4.2      *)
(*  candidate criteria (src/sheets/sheets.cpp, base_complex_sheets) stated  *)
(*  on the darts.  Standard library only (Coq 8.16).                        *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY  (C++ name  ->  name in this file)                              *)
(*                                                                           *)
(*  edge_valence(m, d).valence / .boundary -> [edge_valence], [edge_on_boundary] *)
(*  Edge_valence::irregular()            -> [singular_edge]                  *)
(*  on_curve (vertices of the singular curves) -> [on_curve]                 *)
(*  criterion 1 of base_complex_sheets   -> [criterion1]                     *)
(*  criterion 2 of base_complex_sheets   -> [criterion2]                     *)
(*  the vertex merge of contract_cell<1> -> [merge_vertex]                   *)
(*  Hex_map::number_of_hexes             -> [n_hexes]                        *)
(*  count_cells(map).euler()             -> [euler] (V - E + F - C, cells as *)
(*                          orbits counted by their smallest dart, [n_cells])*)
(*                                                                           *)
(*  Proved here: the closure of Sheet_collapse.v computes orbits (enough     *)
(*  fuel, same set from every element, one smallest dart per cell,           *)
(*  [cells_counted_once]); the volumes are the hexes ([volumes_are_hexes]), *)
(*  and the collapse removes exactly the sheet's hexes from them, the term C *)
(*  of [euler] ([collapse_hex_count], [collapse_volume_count]); the vertex   *)
(*  merge identifies exactly the two ends of each parallel edge             *)
(*  ([merge_vertex_identifies]);                                             *)
(*  criterion 1 merges two curve vertices only along a singular parallel    *)
(*  edge ([criterion1_merge]); criterion 2 leaves every singular curve an    *)
(*  edge that is not contracted ([criterion2_keeps_curves]).                 *)
(*  NOT proved: how V, E and F change, so nothing about [euler] after the    *)
(*  collapse beyond its C term (see proofs/README.md).                       *)
(* ========================================================================= *)

From Coq Require Import Arith Lia List Bool ZArith.
From Hexcmap Require Import Sheet_collapse.
Import ListNotations.

(* ------------------------------------------------------------------------- *)
(*  1. The worklist closure terminates and computes orbits                  *)
(* ------------------------------------------------------------------------- *)

Lemma add_new_length : forall ys seen todo seen' todo', add_new ys seen todo = (seen', todo') ->
  length seen' + length todo = length todo' + length seen.
Proof.
  induction ys as [|y r IH]; intros seen todo seen' todo' E; simpl in E.
  - inversion E; subst. lia.
  - destruct (mem y seen); [apply (IH _ _ _ _ E)|].
    specialize (IH _ _ _ _ E). simpl in IH. lia.
Qed.

Lemma nodup_bounded_length : forall N (l : list nat), NoDup l -> (forall z, In z l -> z < N) -> length l <= N.
Proof.
  intros N l D B. rewrite <- (seq_length N 0). apply NoDup_incl_length; [exact D|].
  intros z Hz. apply in_seq. specialize (B z Hz). lia.
Qed.

(* Enough fuel: (N - |seen|) + |todo| drops by one per round. *)
Lemma close_some :
  forall (P : nat -> Prop) N step,
    (forall x, P x -> x < N) -> (forall x y, P x -> In y (step x) -> P y) ->
    forall fuel todo seen, NoDup seen -> (forall z, In z seen -> P z) -> incl todo seen ->
      N - length seen + length todo < fuel ->
      exists res, close step fuel todo seen = Some res.
Proof.
  intros P N step B S. induction fuel as [|f IH]; intros todo seen D Ps I L; [lia|].
  simpl. destruct todo as [|x t]; [eauto|].
  destruct (add_new (step x) seen t) as [seen' todo'] eqn:A.
  destruct (add_new_spec _ _ _ _ _ A) as [S1 [S2 S3]].
  pose proof (add_new_length _ _ _ _ _ A) as Len.
  assert (Px : P x) by (apply Ps, I; left; reflexivity).
  assert (Ps' : forall z, In z seen' -> P z).
  { intros z Hz. apply S1 in Hz as [Hz|Hz]; [apply Ps, Hz|apply (S x z Px Hz)]. }
  assert (D' : NoDup seen') by (apply S3, D).
  assert (L1 : length seen <= N) by (apply nodup_bounded_length; [exact D|intros z Hz; apply B, Ps, Hz]).
  assert (L2 : length seen' <= N) by (apply nodup_bounded_length; [exact D'|intros z Hz; apply B, Ps', Hz]).
  apply IH; [exact D'|exact Ps'| |].
  - intros z Hz. apply S1. apply S2 in Hz as [Hz|[Hz _]]; [left; apply I; right; exact Hz|right; exact Hz].
  - simpl in L. lia.
Qed.

(* A closure computed from x: x is in it, it is closed, and it lies in
   every closed set that holds x. *)
Lemma closure_facts :
  forall step f x l, closure step f x = Some l ->
    In x l /\ (forall z, In z l -> incl (step z) l) /\
    (forall l', In x l' -> (forall z, In z l' -> incl (step z) l') -> incl l l').
Proof.
  intros step f x l E. unfold closure in E.
  destruct (close_spec _ _ _ _ _ E) as [_ [R2 [R3 R4]]].
  - constructor; [intros H; inversion H|constructor].
  - apply incl_refl.
  - intros z Hz Hn. exfalso. apply Hn, Hz.
  - split; [apply R2; left; reflexivity|split; [exact R3|]].
    intros l' Hx Cl z Hz. apply (R4 (fun z => In z l')); [|intros w [<-|[]]; exact Hx|exact Hz].
    intros a b Ha Hb. exact (Cl a Ha b Hb).
Qed.


(* The closure from any element of a closure is the same set, for a step
   relation that keeps P (bounded by N) and is symmetric on P. *)
Lemma closure_same :
  forall (P : nat -> Prop) N step,
    (forall x, P x -> x < N) -> (forall x y, P x -> In y (step x) -> P y) ->
    (forall x y, P x -> In y (step x) -> In x (step y)) ->
    forall x y lx ly, P x -> closure step (S N) x = Some lx -> closure step (S N) y = Some ly ->
      In y lx -> forall z, In z lx <-> In z ly.
Proof.
  intros P N step B Pr Sy x y lx ly Px Ex Ey Hy.
  assert (Some_of : forall a, P a -> exists la, closure step (S N) a = Some la).
  { intros a Pa. unfold closure. apply (close_some P N step B Pr).
    - constructor; [intros H; inversion H|constructor].
    - intros z [<-|[]]; exact Pa.
    - apply incl_refl.
    - specialize (B a Pa). simpl. lia. }
  destruct (closure_facts _ _ _ _ Ex) as [Xx [Cx Lx]].
  destruct (closure_facts _ _ _ _ Ey) as [Yy [Cy Ly]].
  (* x lies in the closure of every element of lx *)
  assert (Back : forall a, In a lx -> forall la, closure step (S N) a = Some la -> In x la).
  { unfold closure in Ex. destruct (close_spec _ _ _ _ _ Ex) as [_ [_ [_ R4]]].
    - constructor; [intros H; inversion H|constructor].
    - apply incl_refl.
    - intros w Hw Hn. exfalso. apply Hn, Hw.
    - intros a Ha.
      apply (R4 (fun a => P a /\ forall la, close step (S N) [a] [a] = Some la -> In x la)) in Ha as [_ Ha];
        [exact Ha| |].
      + intros a0 b [Pa Qa] Hb. split; [apply (Pr a0 b Pa Hb)|].
        intros lb Eb. destruct (Some_of a0 Pa) as [la Ea].
        destruct (closure_facts _ _ _ _ Eb) as [Bb [Cb _]].
        destruct (closure_facts _ _ _ _ Ea) as [_ [_ La]].
        apply (La lb); [apply (Cb b Bb), (Sy a0 b Pa Hb)|exact Cb|]. apply Qa, Ea.
      + intros w [<-|[]]. split; [exact Px|]. intros la E. rewrite E in Ex. inversion Ex; subst. exact Xx. }
  assert (Xy : In x ly) by (apply (Back y Hy), Ey).
  intros z. split; intros Hz; [apply (Lx ly Xy Cy), Hz|apply (Ly lx Hy Cx), Hz].
Qed.

(* The smallest element, as vertex_rep and edge_rep take it. *)
Lemma fold_min_spec : forall l a,
  fold_left Nat.min l a <= a /\ (forall z, In z l -> fold_left Nat.min l a <= z) /\
  (fold_left Nat.min l a = a \/ In (fold_left Nat.min l a) l).
Proof.
  induction l as [|z r IH]; intros a; simpl.
  - split; [lia|split; [intros _ []|left; reflexivity]].
  - destruct (IH (Nat.min a z)) as [A [B C]]. split; [lia|split].
    + intros w [<-|Hw]; [lia|apply B, Hw].
    + destruct C as [C|C]; [|right; right; exact C]. rewrite C.
      destruct (Nat.min_spec a z) as [[_ ->]|[_ ->]]; [left; reflexivity|right; left; reflexivity].
Qed.

Lemma fold_min_same : forall l1 l2 a b, In a l1 -> In b l2 -> (forall z, In z l1 <-> In z l2) ->
  fold_left Nat.min l1 a = fold_left Nat.min l2 b.
Proof.
  intros l1 l2 a b Ha Hb E.
  destruct (fold_min_spec l1 a) as [_ [B1 C1]]. destruct (fold_min_spec l2 b) as [_ [B2 C2]].
  assert (M1 : In (fold_left Nat.min l1 a) l1) by (destruct C1 as [C1|C1]; [rewrite C1|]; assumption).
  assert (M2 : In (fold_left Nat.min l2 b) l2) by (destruct C2 as [C2|C2]; [rewrite C2|]; assumption).
  pose proof (B1 _ (proj2 (E _) M2)). pose proof (B2 _ (proj1 (E _) M1)). lia.
Qed.

(* ------------------------------------------------------------------------- *)
(*  2. Edges (<beta2, beta3>) of a hex map                                   *)
(* ------------------------------------------------------------------------- *)

Lemma b2_inv : forall m (Hm : hex_map m) x, live m x = true -> beta2 m (beta2 m x) = x.
Proof.
  intros m Hm x Lx. pose proof (b2_live m Hm x Lx) as L2.
  rewrite (b2_at m Hm _ L2), (b2_at m Hm _ Lx), base_at_slot, at_slot_slot by apply slot_b2_lt, slot_lt.
  destruct (slot_tables _ (slot_lt x)) as [_ [_ [T _]]]. rewrite T. symmetry. apply dart_split.
Qed.

Lemma edge_step_live : forall m (Hm : hex_map m) x y, live m x = true -> In y (edge_step m x) -> live m y = true.
Proof.
  intros m Hm x y Lx Hy. unfold edge_step in Hy. destruct (sewn3 m x); simpl in Hy.
  - destruct Hy as [<-|[<-|[]]]; [apply (b2_live m Hm), Lx|apply (b3_live m Hm), Lx].
  - destruct Hy as [<-|[]]. apply (b2_live m Hm), Lx.
Qed.

Lemma edge_step_sym : forall m (Hm : hex_map m) x y, live m x = true -> In y (edge_step m x) -> In x (edge_step m y).
Proof.
  intros m Hm x y Lx Hy. unfold edge_step in *.
  destruct (sewn3 m x) eqn:Sx; simpl in Hy; destruct Hy as [<-|Hy].
  - left. apply (b2_inv m Hm), Lx.
  - destruct Hy as [<-|[]]. apply sewn3_iff in Sx.
    assert (Sy : sewn3 m (beta3 m x) = true).
    { apply sewn3_iff. rewrite (b3_inv m Hm x Lx). intros E. apply Sx. symmetry. exact E. }
    rewrite Sy. right. left. apply (b3_inv m Hm), Lx.
  - left. apply (b2_inv m Hm), Lx.
  - destruct Hy.
Qed.

(* The darts of the edge of x: the closure edge_rep computes. *)
Definition edge_orbit (m : cmap) (x : nat) : list nat :=
  match closure (edge_step m) (S (n_darts m)) x with Some l => l | None => [x] end.

Lemma edge_closure : forall m (Hm : hex_map m) x, live m x = true ->
  closure (edge_step m) (S (n_darts m)) x = Some (edge_orbit m x).
Proof.
  intros m Hm x Lx. unfold edge_orbit.
  destruct (close_some (fun z => live m z = true) (n_darts m) (edge_step m))
    with (fuel := S (n_darts m)) (todo := [x]) (seen := [x]) as [l E].
  - destruct Hm as [B _]. exact B.
  - apply (edge_step_live m Hm).
  - constructor; [intros H; inversion H|constructor].
  - intros z [<-|[]]; exact Lx.
  - apply incl_refl.
  - destruct Hm as [B _]. specialize (B x Lx). simpl. lia.
  - unfold closure. rewrite E. reflexivity.
Qed.

Lemma edge_orbit_same : forall m (Hm : hex_map m) x y, live m x = true -> In y (edge_orbit m x) ->
  live m y = true /\ forall z, In z (edge_orbit m x) <-> In z (edge_orbit m y).
Proof.
  intros m Hm x y Lx Hy.
  assert (Ly : live m y = true).
  { destruct (closure_facts _ _ _ _ (edge_closure m Hm x Lx)) as [_ [_ _]].
    unfold closure in *. pose proof (edge_closure m Hm x Lx) as E. unfold closure in E.
    destruct (close_spec _ _ _ _ _ E) as [_ [_ [_ R4]]].
    - constructor; [intros H; inversion H|constructor].
    - apply incl_refl.
    - intros w Hw Hn. exfalso. apply Hn, Hw.
    - apply (R4 (fun z => live m z = true)); [apply (edge_step_live m Hm)|intros w [<-|[]]; exact Lx|exact Hy]. }
  split; [exact Ly|].
  apply (closure_same (fun z => live m z = true) (n_darts m) (edge_step m)) with (x := x) (y := y).
  - destruct Hm as [B _]. exact B.
  - apply (edge_step_live m Hm).
  - apply (edge_step_sym m Hm).
  - exact Lx.
  - apply edge_closure; assumption.
  - apply edge_closure; assumption.
  - exact Hy.
Qed.

Lemma edge_orbit_self : forall m (Hm : hex_map m) x, live m x = true ->
  In x (edge_orbit m x) /\ forall y, In y (edge_step m x) -> In y (edge_orbit m x).
Proof.
  intros m Hm x Lx. destruct (closure_facts _ _ _ _ (edge_closure m Hm x Lx)) as [A [B _]].
  split; [exact A|]. intros y Hy. apply (B x A), Hy.
Qed.

Lemma edge_rep_orbit : forall m (Hm : hex_map m) x, live m x = true ->
  edge_rep m x = fold_left Nat.min (edge_orbit m x) x.
Proof. intros m Hm x Lx. unfold edge_rep. rewrite (edge_closure m Hm x Lx). reflexivity. Qed.

Lemma edge_rep_same : forall m (Hm : hex_map m) x y, live m x = true -> In y (edge_orbit m x) ->
  edge_rep m y = edge_rep m x.
Proof.
  intros m Hm x y Lx Hy. destruct (edge_orbit_same m Hm x y Lx Hy) as [Ly E].
  rewrite (edge_rep_orbit m Hm x Lx), (edge_rep_orbit m Hm y Ly).
  apply fold_min_same; [apply (proj1 (edge_orbit_self m Hm y Ly))|apply (proj1 (edge_orbit_self m Hm x Lx))|].
  intros z. symmetry. apply E.
Qed.

Lemma edge_rep_b2 : forall m (Hm : hex_map m) x, live m x = true -> edge_rep m (beta2 m x) = edge_rep m x.
Proof.
  intros m Hm x Lx. apply (edge_rep_same m Hm x _ Lx).
  apply (proj2 (edge_orbit_self m Hm x Lx)). left. reflexivity.
Qed.

(* The class is a union of whole edges: an edge with a dart in the class
   has all its darts there. *)
Lemma class_edge_closed : forall m e c, sheet_ok m e c -> forall x z, In x c -> In z (edge_orbit m x) -> In z c.
Proof.
  intros m e c Ok x z Hx Hz.
  assert (Hm : hex_map m) by apply Ok.
  assert (Hc : sheet_class m e = Some c) by apply Ok.
  destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [Cl _]]].
  pose proof (class_live m e c Ok x Hx) as Lx.
  destruct (closure_facts _ _ _ _ (edge_closure m Hm x Lx)) as [_ [_ L]].
  apply (L c Hx); [|exact Hz].
  intros a Ha b Hb. unfold edge_step in Hb. destruct (Cl a Ha) as [_ [C2 C3]].
  destruct (sewn3 m a) eqn:Sa; simpl in Hb; destruct Hb as [<-|Hb]; [exact C2| |exact C2|destruct Hb].
  destruct Hb as [<-|[]]. apply C3, sewn3_iff, Sa.
Qed.

(* An edge with a dart outside the class has none in it. *)
Lemma edge_outside_class : forall m e c, sheet_ok m e c -> forall d, live m d = true -> ~ In d c ->
  forall z, In z (edge_orbit m d) -> ~ In z c.
Proof.
  intros m e c Ok d Ld Nd z Hz Cz. apply Nd.
  assert (Hm : hex_map m) by apply Ok.
  destruct (edge_orbit_same m Hm d z Ld Hz) as [Lz E].
  apply (class_edge_closed m e c Ok z d Cz). apply E, (proj1 (edge_orbit_self m Hm d Ld)).
Qed.

(* ------------------------------------------------------------------------- *)
(*  3. Singular edges, curve vertices, the two criteria, the vertex merge    *)
(* ------------------------------------------------------------------------- *)

(* edge_valence (singularity.cpp): the hexes around the edge (each holds two
   darts of the <beta2, beta3> orbit, x and beta2 x), and whether a quad at
   the edge is on the boundary (a 3-free dart). *)
Definition edge_valence (m : cmap) (x : nat) : nat := length (edge_orbit m x) / 2.
Definition edge_on_boundary (m : cmap) (x : nat) : bool := existsb (fun d => negb (sewn3 m d)) (edge_orbit m x).
(* Edge_valence::irregular: boundary ? valence != 2 : valence != 4. *)
Definition singular_edge (m : cmap) (x : nat) : bool :=
  if edge_on_boundary m x then negb (edge_valence m x =? 2) else negb (edge_valence m x =? 4).

(* on_curve: v is the vertex of a dart whose edge is singular (the vertices
   of the singular curves, which are chains of singular edges). *)
Definition on_curve (m : cmap) (v : nat) : bool :=
  existsb (fun d => live m d && (vertex_rep m d =? v) && singular_edge m d) (seq 0 (n_darts m)).

(* The two ends of the parallel edge of a class dart x: its vertex and the
   vertex of beta2 x (as touches_itself takes them). *)
Definition end0 (m : cmap) (x : nat) : nat := vertex_rep m x.
Definition end1 (m : cmap) (x : nat) : nat := vertex_rep m (beta2 m x).

(* Criterion 1 as base_complex_sheets performs it: a regular parallel edge
   must not have both end nodes on singular curves. *)
Definition criterion1 (m : cmap) (c : list nat) : bool :=
  forallb (fun x => singular_edge m x || negb (on_curve m (end0 m x) && on_curve m (end1 m x))) c.

(* Criterion 2 as base_complex_sheets performs it: a singular parallel edge
   must not be a whole curve (chain.size() < the curve's length): every
   curve through its edge has another edge. *)
Definition criterion2 (m : cmap) (c : list nat) (curves : list (list nat)) : bool :=
  forallb (fun x => negb (singular_edge m x) ||
     forallb (fun cv => negb (existsb (fun d => edge_rep m d =? edge_rep m x) cv) ||
                        existsb (fun d => negb (edge_rep m d =? edge_rep m x)) cv) curves) c.

(* A singular curve on the darts: one dart per edge, each live and on a
   singular edge, consecutive edges joined head to tail at a vertex. *)
Fixpoint joined (m : cmap) (l : list nat) : bool :=
  match l with
  | d :: ((d' :: _) as r) => (end1 m d =? end0 m d') && joined m r
  | _ => true
  end.
Definition is_curve (m : cmap) (cv : list nat) : bool :=
  negb (match cv with [] => true | _ => false end) &&
  forallb (fun d => live m d && singular_edge m d) cv && joined m cv.

(* contract_cell<1> on every parallel edge: its two end vertices become one.
   The merged vertex is named by the pair of ends of the parallel edge found
   at v (touches_itself is false: v ends darts of one parallel edge only, and
   no parallel edge is a loop); a vertex at no parallel edge stays (v, v). *)
Definition merge_vertex (m : cmap) (c : list nat) (v : nat) : nat * nat :=
  match find (fun x => vertex_rep m x =? v) c with
  | Some x => let w := end1 m x in (Nat.min v w, Nat.max v w)
  | None => (v, v)
  end.

(* ------------------------------------------------------------------------- *)
(*  4. Criterion 1: only the ends of a singular parallel edge merge          *)
(* ------------------------------------------------------------------------- *)

Lemma merge_vertex_cases : forall m c v,
  (merge_vertex m c v = (v, v) /\ forall x, In x c -> vertex_rep m x <> v) \/
  (exists x, In x c /\ end0 m x = v /\
     merge_vertex m c v = (Nat.min v (end1 m x), Nat.max v (end1 m x))).
Proof.
  intros m c v. unfold merge_vertex.
  destruct (find (fun x => vertex_rep m x =? v) c) as [x|] eqn:F.
  - right. exists x. apply find_some in F as [Hx E]. apply Nat.eqb_eq in E. auto.
  - left. split; [reflexivity|]. intros x Hx E.
    apply (find_none _ _ F x) in Hx. apply Nat.eqb_neq in Hx. contradiction.
Qed.

Theorem criterion1_merge :
  forall m c, criterion1 m c = true ->
    forall u v, on_curve m u = true -> on_curve m v = true -> u <> v ->
      merge_vertex m c u = merge_vertex m c v ->
      exists x, In x c /\ singular_edge m x = true /\
        ((end0 m x = u /\ end1 m x = v) \/ (end0 m x = v /\ end1 m x = u)).
Proof.
  intros m c C1 u v Cu Cv Nuv E.
  assert (Both : forall x, In x c -> end0 m x = u /\ end1 m x = v \/ end0 m x = v /\ end1 m x = u ->
                 exists x, In x c /\ singular_edge m x = true /\
                   ((end0 m x = u /\ end1 m x = v) \/ (end0 m x = v /\ end1 m x = u))).
  { intros x Hx H. exists x. split; [exact Hx|split; [|exact H]].
    unfold criterion1 in C1. rewrite forallb_forall in C1. specialize (C1 x Hx).
    destruct (singular_edge m x); [reflexivity|]. exfalso.
    destruct H as [[A B]|[A B]]; rewrite A, B, ?Cu, ?Cv in C1; discriminate. }
  destruct (merge_vertex_cases m c u) as [[Mu _]|[x [Hx [Ex Mu]]]];
  destruct (merge_vertex_cases m c v) as [[Mv _]|[y [Hy [Ey Mv]]]];
  rewrite Mu, Mv in E; inversion E as [[E1 E2]].
  - contradiction.
  - exfalso. apply Nuv. lia.
  - exfalso. apply Nuv. lia.
  - assert (end1 m x = v) by lia. apply (Both x Hx). left. split; assumption.
Qed.

(* The strict form: with no singular parallel edge, distinct curve vertices
   stay distinct. *)
Corollary criterion1_merge_injective :
  forall m c, criterion1 m c = true -> forallb (fun x => negb (singular_edge m x)) c = true ->
    forall u v, on_curve m u = true -> on_curve m v = true ->
      merge_vertex m c u = merge_vertex m c v -> u = v.
Proof.
  intros m c C1 R u v Cu Cv E. destruct (Nat.eq_dec u v) as [|N]; [assumption|exfalso].
  destruct (criterion1_merge m c C1 u v Cu Cv N E) as [x [Hx [Sx _]]].
  rewrite forallb_forall in R. specialize (R x Hx). rewrite Sx in R. discriminate.
Qed.

(* ------------------------------------------------------------------------- *)
(*  5. Criterion 2: no singular curve is contracted away                     *)
(* ------------------------------------------------------------------------- *)

(* touches_itself is false: class darts at one vertex are on one edge. *)
Lemma touches_itself_false : forall m c, touches_itself m c = false ->
  forall x y, In x c -> In y c -> vertex_rep m x = vertex_rep m y -> edge_rep m x = edge_rep m y.
Proof.
  intros m c T x y Hx Hy V. destruct (Nat.eq_dec (edge_rep m x) (edge_rep m y)) as [E|N]; [exact E|exfalso].
  unfold touches_itself in T. rewrite <- not_true_iff_false in T. apply T. apply existsb_exists.
  exists (x, vertex_rep m x, edge_rep m x). split; [apply in_map_iff; exists x; auto|].
  apply orb_true_intro. right. apply existsb_exists.
  exists (y, vertex_rep m y, edge_rep m y). split; [apply in_map_iff; exists y; auto|].
  rewrite V, Nat.eqb_refl. cbn. apply negb_true_iff, Nat.eqb_neq, N.
Qed.

Lemma touches_itself_no_loop : forall m c, touches_itself m c = false ->
  forall x, In x c -> end0 m x <> end1 m x.
Proof.
  intros m c T x Hx V. unfold touches_itself in T. rewrite <- not_true_iff_false in T. apply T.
  apply existsb_exists. exists (x, vertex_rep m x, edge_rep m x). split; [apply in_map_iff; exists x; auto|].
  apply orb_true_intro. left. apply Nat.eqb_eq, V.
Qed.

(* A chain of parallel edges joined at vertices is one edge. *)
Lemma joined_in_class_one_edge : forall m e c, sheet_ok m e c -> touches_itself m c = false ->
  forall r x, (forall d, In d (x :: r) -> In d c) -> joined m (x :: r) = true ->
    forall d, In d (x :: r) -> edge_rep m d = edge_rep m x.
Proof.
  intros m e c Ok T r. assert (Hm : hex_map m) by apply Ok.
  assert (Hc : sheet_class m e = Some c) by apply Ok.
  destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [Cl _]]].
  induction r as [|y r IH]; intros x Ic J d Hd.
  - destruct Hd as [<-|[]]. reflexivity.
  - destruct Hd as [<-|Hd]; [reflexivity|].
    cbn [joined] in J. apply andb_prop in J as [J1 J2]. apply Nat.eqb_eq in J1.
    assert (Hx : In x c) by (apply Ic; left; reflexivity).
    assert (Hy : In y c) by (apply Ic; right; left; reflexivity).
    assert (Exy : edge_rep m y = edge_rep m x).
    { rewrite <- (edge_rep_b2 m Hm x (class_live m e c Ok x Hx)).
      symmetry. apply (touches_itself_false m c T); [apply (Cl x Hx)|exact Hy|exact J1]. }
    rewrite <- Exy. apply (IH y); [intros z Hz; apply Ic; right; exact Hz|exact J2|exact Hd].
Qed.

Theorem criterion2_keeps_curves :
  forall m e c curves, sheet_ok m e c -> touches_itself m c = false -> criterion2 m c curves = true ->
    forall cv, In cv curves -> is_curve m cv = true ->
      exists d, In d cv /\ forall z, In z (edge_orbit m d) -> ~ In z c.
Proof.
  intros m e c curves Ok T C2 cv Hcv Cv.
  unfold is_curve in Cv. apply andb_prop in Cv as [Cv J]. apply andb_prop in Cv as [Ne Ls].
  rewrite forallb_forall in Ls.
  destruct (existsb (fun d => negb (mem d c)) cv) eqn:X.
  - apply existsb_exists in X as [d [Hd Nd]]. apply negb_true_iff, mem_false in Nd.
    exists d. split; [exact Hd|]. apply (edge_outside_class m e c Ok d); [|exact Nd].
    specialize (Ls d Hd). apply andb_prop in Ls as [L _]. exact L.
  - exfalso. destruct cv as [|x r]; [discriminate|].
    assert (Ic : forall d, In d (x :: r) -> In d c).
    { intros d Hd. rewrite <- not_true_iff_false in X. apply mem_In.
      destruct (mem d c) eqn:M; [reflexivity|]. exfalso. apply X, existsb_exists. exists d.
      rewrite M. auto. }
    pose proof (joined_in_class_one_edge m e c Ok T r x Ic J) as One.
    assert (Sx : singular_edge m x = true) by (pose proof (Ls x (or_introl eq_refl)) as S; apply andb_prop in S as [_ S]; exact S).
    unfold criterion2 in C2. rewrite forallb_forall in C2.
    specialize (C2 x (Ic x (or_introl eq_refl))). rewrite Sx in C2. cbn [negb orb] in C2.
    rewrite forallb_forall in C2. specialize (C2 _ Hcv).
    rewrite (proj2 (existsb_exists _ _)) in C2 by (exists x; split; [left; reflexivity|apply Nat.eqb_refl]).
    cbn [negb orb] in C2. apply existsb_exists in C2 as [d [Hd Nd]].
    rewrite (One d Hd), Nat.eqb_refl in Nd. discriminate.
Qed.

(* ------------------------------------------------------------------------- *)
(*  6. The cell count that the collapse changes by a closed amount: hexes    *)
(* ------------------------------------------------------------------------- *)

(* Hex_map::number_of_hexes: the hexes h whose darts 24 h + slot are live. *)
Definition n_hexes (m : cmap) : nat := length (filter (fun h => live m (24 * h)) (seq 0 (n_darts m / 24))).

Lemma filter_split_length : forall (p q : nat -> bool) l,
  length (filter (fun x => p x && negb (q x)) l) + length (filter (fun x => p x && q x) l) = length (filter p l).
Proof.
  intros p q l. induction l as [|x r IH]; [reflexivity|]. cbn.
  destruct (p x), (q x); cbn; lia.
Qed.

Lemma nodup_nat_NoDup : forall l, NoDup (nodup_nat l).
Proof.
  induction l as [|x r IH]; [constructor|]. cbn. destruct (mem x r) eqn:M; [exact IH|].
  constructor; [|exact IH]. rewrite In_nodup_nat. apply mem_false, M.
Qed.

Lemma hex_of_24 : forall h, hex_of (24 * h) = h.
Proof. intros h. unfold hex_of. rewrite Nat.mul_comm. apply Nat.div_mul. lia. Qed.

Theorem collapse_hex_count :
  forall m e c, sheet_ok m e c ->
    n_hexes (contract_sheet m c) + length (sheet_hexes c) = n_hexes m.
Proof.
  intros m e c Ok. assert (Hm : hex_map m) by apply Ok.
  set (hs := sheet_hexes c).
  set (N := n_darts m / 24).
  assert (Live' : forall h, live (contract_sheet m c) (24 * h) = live m (24 * h) && negb (mem h hs)).
  { intros h. rewrite (result_live m e c Ok). unfold in_sheet. rewrite hex_of_24. reflexivity. }
  unfold n_hexes. replace (n_darts (contract_sheet m c)) with (n_darts m) by reflexivity. fold N.
  rewrite (filter_ext _ _ Live').
  rewrite <- (filter_split_length (fun h => live m (24 * h)) (fun h => mem h hs)).
  f_equal.
  (* the live hexes that are sheet hexes are the sheet hexes *)
  assert (Hs : forall h, In h hs -> h < N /\ live m (24 * h) = true).
  { intros h Hh. unfold hs, sheet_hexes in Hh. rewrite In_nodup_nat in Hh.
    apply in_map_iff in Hh as [x [<- Hx]]. pose proof (class_live m e c Ok x Hx) as Lx.
    assert (L0 : live m (24 * hex_of x) = true) by (apply (live_hex m Hm x); [exact Lx|apply hex_of_24]).
    split; [|exact L0].
    assert (L23 : live m (24 * hex_of x + 23) = true).
    { apply (live_hex m Hm x); [exact Lx|]. unfold hex_of. apply div_mod_24. lia. }
    destruct Hm as [B _]. specialize (B _ L23). unfold N.
    assert (hex_of x + 1 <= n_darts m / 24) by (apply Nat.div_le_lower_bound; lia). lia. }
  apply Nat.le_antisymm; apply NoDup_incl_length.
  - apply nodup_nat_NoDup.
  - intros h Hh. destruct (Hs h Hh) as [Lt L]. apply filter_In. split; [apply in_seq; lia|].
    rewrite L. apply mem_In in Hh. rewrite Hh. reflexivity.
  - apply NoDup_filter, seq_NoDup.
  - intros h Hh. apply filter_In in Hh as [_ Hh]. apply andb_prop in Hh as [_ Hh]. apply mem_In, Hh.
Qed.

(* ------------------------------------------------------------------------- *)
(*  7. Orbits of any symmetric step, and the vertices (vertex_step)          *)
(* ------------------------------------------------------------------------- *)

Definition orbit_of (step : nat -> list nat) (N x : nat) : list nat :=
  match closure step (S N) x with Some l => l | None => [x] end.

Lemma orbit_facts :
  forall (P : nat -> Prop) N step,
    (forall x, P x -> x < N) -> (forall x y, P x -> In y (step x) -> P y) ->
    (forall x y, P x -> In y (step x) -> In x (step y)) ->
    forall x, P x ->
      closure step (S N) x = Some (orbit_of step N x) /\
      In x (orbit_of step N x) /\ incl (step x) (orbit_of step N x) /\
      (forall y, In y (orbit_of step N x) ->
         P y /\ (forall z, In z (orbit_of step N x) <-> In z (orbit_of step N y)) /\
         fold_left Nat.min (orbit_of step N y) y = fold_left Nat.min (orbit_of step N x) x).
Proof.
  intros P N step B Pr Sy.
  assert (Cl : forall x, P x -> closure step (S N) x = Some (orbit_of step N x)).
  { intros x Px. unfold orbit_of.
    destruct (close_some P N step B Pr) with (fuel := S N) (todo := [x]) (seen := [x]) as [l E].
    - constructor; [intros H; inversion H|constructor].
    - intros z [<-|[]]; exact Px.
    - apply incl_refl.
    - specialize (B x Px). simpl. lia.
    - unfold closure. rewrite E. reflexivity. }
  intros x Px. pose proof (Cl x Px) as Ex.
  destruct (closure_facts _ _ _ _ Ex) as [Xx [Cx _]].
  split; [exact Ex|split; [exact Xx|split; [intros y Hy; apply (Cx x Xx), Hy|]]].
  intros y Hy.
  assert (Py : P y).
  { unfold closure in Ex. destruct (close_spec _ _ _ _ _ Ex) as [_ [_ [_ R4]]].
    - constructor; [intros H; inversion H|constructor].
    - apply incl_refl.
    - intros w Hw Hn. exfalso. apply Hn, Hw.
    - apply (R4 P); [exact Pr|intros w [<-|[]]; exact Px|exact Hy]. }
  pose proof (Cl y Py) as Ey. destruct (closure_facts _ _ _ _ Ey) as [Yy _].
  pose proof (closure_same P N step B Pr Sy x y _ _ Px Ex Ey Hy) as Same.
  split; [exact Py|split; [exact Same|]].
  apply fold_min_same; [exact Yy|exact Xx|]. intros z. symmetry. apply Same.
Qed.

(* Equal smallest darts: the same orbit. *)
Lemma orbit_rep_eq :
  forall (P : nat -> Prop) N step,
    (forall x, P x -> x < N) -> (forall x y, P x -> In y (step x) -> P y) ->
    (forall x y, P x -> In y (step x) -> In x (step y)) ->
    forall x y, P x -> P y ->
      fold_left Nat.min (orbit_of step N x) x = fold_left Nat.min (orbit_of step N y) y ->
      In y (orbit_of step N x).
Proof.
  intros P N step B Pr Sy x y Px Py E.
  destruct (orbit_facts P N step B Pr Sy x Px) as [_ [Xx [_ Fx]]].
  destruct (orbit_facts P N step B Pr Sy y Py) as [_ [Yy [_ Fy]]].
  set (r := fold_left Nat.min (orbit_of step N x) x) in *.
  assert (Rx : In r (orbit_of step N x)).
  { destruct (fold_min_spec (orbit_of step N x) x) as [_ [_ [H|H]]]; fold r in H; [rewrite H|]; assumption. }
  assert (Ry : In r (orbit_of step N y)).
  { destruct (fold_min_spec (orbit_of step N y) y) as [_ [_ [H|H]]]; rewrite <- E in H; fold r in H; [rewrite H|]; assumption. }
  destruct (Fx r Rx) as [_ [Sx _]]. destruct (Fy r Ry) as [_ [Sy' _]].
  apply Sx, Sy', Yy.
Qed.

Lemma b1_b0 : forall m (Hm : hex_map m) x, live m x = true -> beta1 m (std_b0 x) = x /\ live m (std_b0 x) = true.
Proof.
  intros m Hm x Lx. destruct (std_b0_parts x) as [H S].
  assert (L : live m (std_b0 x) = true) by (apply (live_hex m Hm x); assumption).
  split; [|exact L].
  rewrite (b1_at m Hm _ L), S. unfold std_b0. rewrite base_at_slot by apply slot_b0_lt, slot_lt.
  destruct (slot_tables _ (slot_lt x)) as [T _]. rewrite T. symmetry. apply dart_split.
Qed.

Lemma b0_b1 : forall m (Hm : hex_map m) x, live m x = true -> std_b0 (beta1 m x) = x.
Proof.
  intros m Hm x Lx. unfold std_b0. rewrite (b1_slot m Hm x Lx), (b1_at m Hm x Lx).
  rewrite base_at_slot by apply slot_b1_lt, slot_lt.
  destruct (slot_tables _ (slot_lt x)) as [_ [T _]]. rewrite T. symmetry. apply dart_split.
Qed.

Lemma vertex_step_live : forall m (Hm : hex_map m) x y, live m x = true -> In y (vertex_step m x) -> live m y = true.
Proof.
  intros m Hm x y Lx Hy. destruct (b1_b0 m Hm x Lx) as [_ L0].
  unfold vertex_step in Hy. apply in_app_iff in Hy as [Hy|Hy]; [|apply in_app_iff in Hy as [Hy|Hy]].
  - destruct Hy as [<-|[<-|[]]]; [apply (b1_live m Hm), (b2_live m Hm), Lx|apply (b2_live m Hm), L0].
  - destruct (sewn3 m x); [|destruct Hy]. destruct Hy as [<-|[]]. apply (b1_live m Hm), (b3_live m Hm), Lx.
  - destruct (sewn3 m (std_b0 x)); [|destruct Hy]. destruct Hy as [<-|[]]. apply (b3_live m Hm), L0.
Qed.

Lemma sewn3_back : forall m (Hm : hex_map m) x, live m x = true -> sewn3 m x = true -> sewn3 m (beta3 m x) = true.
Proof.
  intros m Hm x Lx S. apply sewn3_iff in S. apply sewn3_iff. rewrite (b3_inv m Hm x Lx).
  intros E. apply S. symmetry. exact E.
Qed.

Lemma vertex_step_sym : forall m (Hm : hex_map m) x y, live m x = true -> In y (vertex_step m x) -> In x (vertex_step m y).
Proof.
  intros m Hm x y Lx Hy. destruct (b1_b0 m Hm x Lx) as [B10 L0].
  unfold vertex_step in Hy |- *. apply in_app_iff in Hy as [Hy|Hy]; [|apply in_app_iff in Hy as [Hy|Hy]].
  - destruct Hy as [<-|[<-|[]]].
    + apply in_app_iff. left. right. left.
      rewrite (b0_b1 m Hm _ (b2_live m Hm x Lx)). apply (b2_inv m Hm), Lx.
    + apply in_app_iff. left. left. rewrite (b2_inv m Hm _ L0). exact B10.
  - destruct (sewn3 m x) eqn:Sx; [|destruct Hy]. destruct Hy as [<-|[]].
    pose proof (b3_live m Hm x Lx) as L3.
    rewrite (b0_b1 m Hm _ L3), (sewn3_back m Hm x Lx Sx).
    apply in_app_iff. right. apply in_app_iff. right. left. apply (b3_inv m Hm), Lx.
  - destruct (sewn3 m (std_b0 x)) eqn:S0; [|destruct Hy]. destruct Hy as [<-|[]].
    rewrite (sewn3_back m Hm _ L0 S0).
    apply in_app_iff. right. apply in_app_iff. left. left. rewrite (b3_inv m Hm _ L0). exact B10.
Qed.

Lemma vertex_facts : forall m (Hm : hex_map m) x, live m x = true ->
  vertex_rep m x = fold_left Nat.min (orbit_of (vertex_step m) (n_darts m) x) x /\
  incl (vertex_step m x) (orbit_of (vertex_step m) (n_darts m) x) /\
  (forall y, In y (orbit_of (vertex_step m) (n_darts m) x) -> vertex_rep m y = vertex_rep m x).
Proof.
  intros m Hm x Lx.
  assert (B : forall z, live m z = true -> z < n_darts m) by (destruct Hm as [B _]; exact B).
  destruct (orbit_facts (fun z => live m z = true) (n_darts m) (vertex_step m) B
              (vertex_step_live m Hm) (vertex_step_sym m Hm) x Lx) as [_ [_ [I F]]].
  split; [reflexivity|split; [exact I|]].
  intros y Hy. destruct (F y Hy) as [_ [_ E]]. exact E.
Qed.

Lemma vertex_rep_step : forall m (Hm : hex_map m) x y, live m x = true -> In y (vertex_step m x) ->
  vertex_rep m y = vertex_rep m x.
Proof.
  intros m Hm x y Lx Hy. destruct (vertex_facts m Hm x Lx) as [_ [I F]]. apply F, I, Hy.
Qed.

(* The two ends of an edge are the same for each of its darts (swapped
   along beta2 and beta3). *)
Lemma edge_ends : forall m (Hm : hex_map m) x, live m x = true ->
  forall z, In z (edge_orbit m x) ->
    (end0 m z = end0 m x /\ end1 m z = end1 m x) \/ (end0 m z = end1 m x /\ end1 m z = end0 m x).
Proof.
  intros m Hm x Lx z Hz.
  pose proof (edge_closure m Hm x Lx) as E. unfold closure in E.
  destruct (close_spec _ _ _ _ _ E) as [_ [_ [_ R4]]].
  - constructor; [intros H; inversion H|constructor].
  - apply incl_refl.
  - intros w Hw Hn. exfalso. apply Hn, Hw.
  - assert (Q : live m z = true /\
                ((end0 m z = end0 m x /\ end1 m z = end1 m x) \/ (end0 m z = end1 m x /\ end1 m z = end0 m x)));
      [|apply Q].
    apply (R4 (fun z => live m z = true /\
                ((end0 m z = end0 m x /\ end1 m z = end1 m x) \/ (end0 m z = end1 m x /\ end1 m z = end0 m x))));
      [|intros w [<-|[]]; split; [exact Lx|left; split; reflexivity]|exact Hz].
    intros a b [La Ha] Hb. split; [apply (edge_step_live m Hm a b La Hb)|].
    (* the ends of b are those of a, swapped *)
    assert (Sw : end0 m b = end1 m a /\ end1 m b = end0 m a).
    { unfold edge_step in Hb. unfold end0, end1.
      assert (V2 : vertex_rep m (beta2 m a) = vertex_rep m (beta1 m a)).
      { symmetry. apply (vertex_rep_step m Hm _ _ (b2_live m Hm a La)).
        left. rewrite (b2_inv m Hm a La). reflexivity. }
      destruct (sewn3 m a) eqn:Sa; simpl in Hb.
      - destruct Hb as [<-|[<-|[]]].
        + rewrite (b2_inv m Hm a La). split; reflexivity.
        + pose proof (b3_live m Hm a La) as L3.
          split.
          * rewrite V2. symmetry. apply (vertex_rep_step m Hm _ _ L3).
            unfold vertex_step. rewrite (sewn3_back m Hm a La Sa), (b3_inv m Hm a La).
            apply in_app_iff. right. apply in_app_iff. left. left. reflexivity.
          * assert (A1 : vertex_rep m (beta1 m (beta3 m a)) = vertex_rep m a).
            { apply (vertex_rep_step m Hm _ _ La). unfold vertex_step. rewrite Sa.
              apply in_app_iff. right. apply in_app_iff. left. left. reflexivity. }
            rewrite <- A1. symmetry. apply (vertex_rep_step m Hm _ _ (b2_live m Hm _ L3)).
            left. rewrite (b2_inv m Hm _ L3). reflexivity.
      - destruct Hb as [<-|[]]. rewrite (b2_inv m Hm a La). split; reflexivity. }
    destruct Sw as [S0 S1]. rewrite S0, S1. destruct Ha as [[A0 A1]|[A0 A1]]; [right|left]; auto.
Qed.

(* ------------------------------------------------------------------------- *)
(*  8. The vertex merge of contract_cell<1>, exactly                          *)
(* ------------------------------------------------------------------------- *)

(* With the refusal's touches_itself false, the merged vertex at an end of a
   parallel edge is named by that edge's two ends, whichever class dart at
   the vertex find returns. *)
Lemma merge_vertex_end : forall m e c, sheet_ok m e c -> touches_itself m c = false ->
  forall x, In x c -> merge_vertex m c (end0 m x) = (Nat.min (end0 m x) (end1 m x), Nat.max (end0 m x) (end1 m x)).
Proof.
  intros m e c Ok T x Hx. assert (Hm : hex_map m) by apply Ok.
  pose proof (class_live m e c Ok x Hx) as Lx.
  destruct (merge_vertex_cases m c (end0 m x)) as [[_ N]|[y [Hy [Ey My]]]].
  - exfalso. apply (N x Hx). reflexivity.
  - rewrite My. pose proof (class_live m e c Ok y Hy) as Ly.
    assert (Er : edge_rep m y = edge_rep m x) by (apply (touches_itself_false m c T); auto).
    assert (Iy : In y (edge_orbit m x)).
    { pose proof (orbit_rep_eq (fun z => live m z = true) (n_darts m) (edge_step m)) as R.
      assert (Oe : forall z, orbit_of (edge_step m) (n_darts m) z = edge_orbit m z) by reflexivity.
      rewrite <- Oe.
      apply R; [destruct Hm as [B _]; exact B|apply (edge_step_live m Hm)|apply (edge_step_sym m Hm)|exact Lx|exact Ly|].
      rewrite !Oe, <- (edge_rep_orbit m Hm x Lx), <- (edge_rep_orbit m Hm y Ly). symmetry. exact Er. }
    destruct (edge_ends m Hm x Lx y Iy) as [[A0 A1]|[A0 A1]].
    + rewrite A1. reflexivity.
    + exfalso. apply (touches_itself_no_loop m c T x Hx). rewrite <- A0. symmetry. exact Ey.
Qed.

(* contract_edges identifies exactly the two ends of each parallel edge. *)
Theorem merge_vertex_identifies :
  forall m e c, sheet_ok m e c -> touches_itself m c = false ->
    forall u v, merge_vertex m c u = merge_vertex m c v <->
                u = v \/ exists x, In x c /\ end0 m x = u /\ end1 m x = v.
Proof.
  intros m e c Ok T u v. assert (Hm : hex_map m) by apply Ok.
  assert (Hc : sheet_class m e = Some c) by apply Ok.
  destruct (sheet_class_closure _ _ _ Hc) as [_ [_ [Cl _]]].
  split.
  - intros E.
    destruct (merge_vertex_cases m c u) as [[Mu _]|[x [Hx [Ex _]]]];
    destruct (merge_vertex_cases m c v) as [[Mv _]|[y [Hy [Ey _]]]].
    + rewrite Mu, Mv in E. inversion E. left. reflexivity.
    + subst v. rewrite Mu, (merge_vertex_end m e c Ok T y Hy) in E. inversion E. left. lia.
    + subst u. rewrite Mv, (merge_vertex_end m e c Ok T x Hx) in E. inversion E. left. lia.
    + subst u v. rewrite (merge_vertex_end m e c Ok T x Hx), (merge_vertex_end m e c Ok T y Hy) in E.
      inversion E as [[E1 E2]].
      destruct (Nat.eq_dec (end0 m x) (end0 m y)) as [D|D]; [left; exact D|right].
      exists x. split; [exact Hx|split; [reflexivity|lia]].
  - intros [<-|[x [Hx [<- <-]]]]; [reflexivity|].
    pose proof (class_live m e c Ok x Hx) as Lx.
    assert (B0 : end0 m (beta2 m x) = end1 m x) by reflexivity.
    assert (B1 : end1 m (beta2 m x) = end0 m x) by (unfold end1, end0; rewrite (b2_inv m Hm x Lx); reflexivity).
    destruct (Cl x Hx) as [_ [C2 _]].
    rewrite (merge_vertex_end m e c Ok T x Hx), <- B0, (merge_vertex_end m e c Ok T _ C2), B0, B1.
    rewrite Nat.min_comm, Nat.max_comm. reflexivity.
Qed.

(* The other end of a parallel edge is also the vertex of beta1 x, as
   base_complex_sheets reads it (vertex_id of beta1 of the chain's end). *)
Lemma end1_beta1 : forall m (Hm : hex_map m) x, live m x = true -> end1 m x = vertex_rep m (beta1 m x).
Proof.
  intros m Hm x Lx. unfold end1. symmetry. apply (vertex_rep_step m Hm _ _ (b2_live m Hm x Lx)).
  left. rewrite (b2_inv m Hm x Lx). reflexivity.
Qed.

(* ------------------------------------------------------------------------- *)
(*  9. For the model's collapse                                              *)
(* ------------------------------------------------------------------------- *)

(* When collapse does not refuse, the refusal's touches_itself was false. *)
Lemma collapse_passed :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    sheet_ok (as_read m0) e c /\ touches_itself (as_read m0) c = false /\ m' = contract_sheet (as_read m0) c.
Proof.
  intros m0 e c m' E. destruct (collapse_keeps_hex_map m0 e c m' E) as [_ [Ok [Em _]]].
  split; [exact Ok|split; [|exact Em]].
  unfold collapse in E.
  destruct (check_hex_map (as_read m0) && (e <? n_darts (as_read m0))); cbn [negb] in E; [|discriminate].
  destruct (sheet_class (as_read m0) e) as [c0|]; [|discriminate].
  destruct (refusal (as_read m0) e c0) eqn:R; [|discriminate].
  inversion E; subst c0. unfold refusal in R.
  destruct (negb (orientable_class (as_read m0) e c)); [discriminate|].
  destruct (self_intersecting c); [discriminate|].
  destruct (touches_itself (as_read m0) c); [discriminate|reflexivity].
Qed.

(* The hex count of the model's collapse drops by the sheet's hexes. *)
Corollary collapse_hex_count_drops :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    n_hexes m' + length (sheet_hexes c) = n_hexes (as_read m0).
Proof.
  intros m0 e c m' E. destruct (collapse_passed m0 e c m' E) as [Ok [_ ->]].
  apply (collapse_hex_count _ e c Ok).
Qed.

(* The criteria on the model's collapse: (b) criterion 1 merges two distinct
   curve vertices only along a singular parallel edge; (c) criterion 2 keeps
   an edge of every singular curve out of the contracted edges. *)
Corollary collapse_criteria :
  forall m0 e c m' curves, collapse m0 e = Collapsed c m' ->
    let m := as_read m0 in
    (forall u v, merge_vertex m c u = merge_vertex m c v <->
                 u = v \/ exists x, In x c /\ end0 m x = u /\ end1 m x = v) /\
    (criterion1 m c = true ->
       forall u v, on_curve m u = true -> on_curve m v = true -> u <> v ->
         merge_vertex m c u = merge_vertex m c v ->
         exists x, In x c /\ singular_edge m x = true /\
           ((end0 m x = u /\ end1 m x = v) \/ (end0 m x = v /\ end1 m x = u))) /\
    (criterion2 m c curves = true ->
       forall cv, In cv curves -> is_curve m cv = true ->
         exists d, In d cv /\ forall z, In z (edge_orbit m d) -> ~ In z c).
Proof.
  intros m0 e c m' curves E m. destruct (collapse_passed m0 e c m' E) as [Ok [T _]].
  split; [apply (merge_vertex_identifies m e c Ok T)|split].
  - intros C1. apply (criterion1_merge m c C1).
  - intros C2. apply (criterion2_keeps_curves m e c curves Ok T C2).
Qed.

(* ------------------------------------------------------------------------- *)
(*  10. The cell counts V, E, F, C and the Euler characteristic (computable) *)
(* ------------------------------------------------------------------------- *)

(* The face (<beta1, beta3>) and the volume (<beta1, beta2>) of a dart, with
   beta0 as the inverse step of beta1 so that each step can be walked back. *)
Definition face_step (m : cmap) (x : nat) : list nat :=
  [beta1 m x; std_b0 x] ++ (if sewn3 m x then [beta3 m x] else []).
Definition volume_step (m : cmap) (x : nat) : list nat := [beta1 m x; std_b0 x; beta2 m x].

Definition cell_rep (step : nat -> list nat) (N x : nat) : nat := fold_left Nat.min (orbit_of step N x) x.
(* The number of cells: the live darts that are the smallest of their cell. *)
Definition n_cells (m : cmap) (step : nat -> list nat) : nat :=
  length (filter (fun x => live m x && (cell_rep step (n_darts m) x =? x)) (seq 0 (n_darts m))).

Definition n_vertices (m : cmap) : nat := n_cells m (vertex_step m).
Definition n_edges (m : cmap) : nat := n_cells m (edge_step m).
Definition n_faces (m : cmap) : nat := n_cells m (face_step m).
Definition n_volumes (m : cmap) : nat := n_cells m (volume_step m).
(* count_cells(map).euler() *)
Definition euler (m : cmap) : Z := (Z.of_nat (n_vertices m) + Z.of_nat (n_faces m) - Z.of_nat (n_edges m) - Z.of_nat (n_volumes m))%Z.

(* Each cell of a symmetric step has exactly one dart counted: its smallest. *)
Lemma cell_rep_unique :
  forall (P : nat -> Prop) N step,
    (forall x, P x -> x < N) -> (forall x y, P x -> In y (step x) -> P y) ->
    (forall x y, P x -> In y (step x) -> In x (step y)) ->
    forall x, P x ->
      In (cell_rep step N x) (orbit_of step N x) /\
      cell_rep step N (cell_rep step N x) = cell_rep step N x /\
      (forall y, In y (orbit_of step N x) -> cell_rep step N y = y -> y = cell_rep step N x).
Proof.
  intros P N step B Pr Sy x Px.
  destruct (orbit_facts P N step B Pr Sy x Px) as [_ [Xx [_ F]]].
  assert (R : In (cell_rep step N x) (orbit_of step N x)).
  { unfold cell_rep. destruct (fold_min_spec (orbit_of step N x) x) as [_ [_ [H|H]]]; [rewrite H|]; assumption. }
  split; [exact R|split].
  - destruct (F _ R) as [_ [_ E]]. exact E.
  - intros y Hy Ey. destruct (F y Hy) as [_ [_ E]]. unfold cell_rep in Ey |- *. congruence.
Qed.

Lemma face_step_live : forall m (Hm : hex_map m) x y, live m x = true -> In y (face_step m x) -> live m y = true.
Proof.
  intros m Hm x y Lx Hy. unfold face_step in Hy. destruct (sewn3 m x); simpl in Hy.
  - destruct Hy as [<-|[<-|[<-|[]]]]; [apply (b1_live m Hm), Lx|apply (b1_b0 m Hm x Lx)|apply (b3_live m Hm), Lx].
  - destruct Hy as [<-|[<-|[]]]; [apply (b1_live m Hm), Lx|apply (b1_b0 m Hm x Lx)].
Qed.

Lemma face_step_sym : forall m (Hm : hex_map m) x y, live m x = true -> In y (face_step m x) -> In x (face_step m y).
Proof.
  intros m Hm x y Lx Hy. unfold face_step in *.
  assert (Two : forall z, In x [beta1 m z; std_b0 z] -> In x ([beta1 m z; std_b0 z] ++ (if sewn3 m z then [beta3 m z] else []))).
  { intros z H. apply in_app_iff. left. exact H. }
  destruct (sewn3 m x) eqn:Sx; simpl in Hy.
  - destruct Hy as [<-|[<-|[<-|[]]]].
    + apply Two. right. left. apply (b0_b1 m Hm x Lx).
    + apply Two. left. apply (b1_b0 m Hm x Lx).
    + rewrite (sewn3_back m Hm x Lx Sx). right. right. left. apply (b3_inv m Hm), Lx.
  - destruct Hy as [<-|[<-|[]]].
    + apply Two. right. left. apply (b0_b1 m Hm x Lx).
    + apply Two. left. apply (b1_b0 m Hm x Lx).
Qed.

Lemma volume_step_live : forall m (Hm : hex_map m) x y, live m x = true -> In y (volume_step m x) -> live m y = true.
Proof.
  intros m Hm x y Lx Hy. destruct Hy as [<-|[<-|[<-|[]]]];
    [apply (b1_live m Hm), Lx|apply (b1_b0 m Hm x Lx)|apply (b2_live m Hm), Lx].
Qed.

Lemma volume_step_sym : forall m (Hm : hex_map m) x y, live m x = true -> In y (volume_step m x) -> In x (volume_step m y).
Proof.
  intros m Hm x y Lx Hy. destruct Hy as [<-|[<-|[<-|[]]]].
  - right. left. apply (b0_b1 m Hm x Lx).
  - left. apply (b1_b0 m Hm x Lx).
  - right. right. left. apply (b2_inv m Hm), Lx.
Qed.

(* In a hex map the four counts count cells: every vertex, edge, face and
   volume orbit of a live dart holds exactly one dart that n_cells counts. *)
Theorem cells_counted_once :
  forall m, hex_map m -> forall step, In step [vertex_step m; edge_step m; face_step m; volume_step m] ->
    forall x, live m x = true ->
      In (cell_rep step (n_darts m) x) (orbit_of step (n_darts m) x) /\
      cell_rep step (n_darts m) (cell_rep step (n_darts m) x) = cell_rep step (n_darts m) x /\
      (forall y, In y (orbit_of step (n_darts m) x) -> cell_rep step (n_darts m) y = y ->
         y = cell_rep step (n_darts m) x).
Proof.
  intros m Hm step Hs x Lx.
  assert (B : forall z, live m z = true -> z < n_darts m) by (destruct Hm as [B _]; exact B).
  destruct Hs as [<-|[<-|[<-|[<-|[]]]]];
    apply (cell_rep_unique (fun z => live m z = true)); auto.
  - apply (vertex_step_live m Hm).
  - apply (vertex_step_sym m Hm).
  - apply (edge_step_live m Hm).
  - apply (edge_step_sym m Hm).
  - apply (face_step_live m Hm).
  - apply (face_step_sym m Hm).
  - apply (volume_step_live m Hm).
  - apply (volume_step_sym m Hm).
Qed.

(* ------------------------------------------------------------------------- *)
(*  11. The volumes are the hexes, so C drops by the sheet's hexes           *)
(* ------------------------------------------------------------------------- *)

Definition vslot_step (s : nat) : list nat := [slot_b1 s; slot_b0 s; slot_b2 s].
Fixpoint vreach (n s : nat) : list nat :=
  match n with 0 => [s] | S k => let r := vreach k s in r ++ flat_map vslot_step r end.

Lemma vreach_lt : forall n s t, s < 24 -> In t (vreach n s) -> t < 24.
Proof.
  induction n as [|k IH]; intros s t Hs Ht; simpl in Ht.
  - destruct Ht as [<-|[]]. exact Hs.
  - apply in_app_iff in Ht as [Ht|Ht]; [apply (IH s); assumption|].
    apply in_flat_map in Ht as [u [Hu Ht]]. pose proof (IH s u Hs Hu) as Lu.
    destruct Ht as [<-|[<-|[<-|[]]]]; [apply slot_b1_lt|apply slot_b0_lt|apply slot_b2_lt]; exact Lu.
Qed.

Lemma vreach_zero : forall s, s < 24 -> In 0 (vreach 6 s).
Proof.
  intros s Hs. apply mem_In.
  assert (F : forallb (fun s => mem 0 (vreach 6 s)) (seq 0 24) = true) by (vm_compute; reflexivity).
  exact (forall_slots _ F s Hs).
Qed.

Lemma volume_closed_reach : forall m (Hm : hex_map m) x, live m x = true ->
  forall l, (forall z, In z l -> incl (volume_step m z) l) ->
  forall k s t, s < 24 -> In (base x + s) l -> In t (vreach k s) -> In (base x + t) l.
Proof.
  intros m Hm x Lx l Cl. induction k as [|k IH]; intros s t Hs Hl Ht; simpl in Ht.
  - destruct Ht as [<-|[]]. exact Hl.
  - apply in_app_iff in Ht as [Ht|Ht]; [apply (IH s); assumption|].
    apply in_flat_map in Ht as [u [Hu Ht]]. pose proof (vreach_lt k s u Hs Hu) as Lu.
    pose proof (IH s u Hs Hl Hu) as Iu. pose proof (Cl _ Iu) as C.
    assert (Lbu : live m (base x + u) = true) by (apply (live_slot m Hm); assumption).
    destruct Ht as [<-|[<-|[<-|[]]]].
    + apply C. left. rewrite (b1_at m Hm _ Lbu), base_at_slot, at_slot_slot by exact Lu. reflexivity.
    + apply C. right. left. unfold std_b0. rewrite base_at_slot, at_slot_slot by exact Lu. reflexivity.
    + apply C. right. right. left. rewrite (b2_at m Hm _ Lbu), base_at_slot, at_slot_slot by exact Lu. reflexivity.
Qed.

Lemma volume_rep : forall m (Hm : hex_map m) x, live m x = true ->
  cell_rep (volume_step m) (n_darts m) x = base x.
Proof.
  intros m Hm x Lx.
  assert (B : forall z, live m z = true -> z < n_darts m) by (destruct Hm as [B _]; exact B).
  destruct (orbit_facts (fun z => live m z = true) (n_darts m) (volume_step m) B
              (volume_step_live m Hm) (volume_step_sym m Hm) x Lx) as [E [Xx [_ _]]].
  set (o := orbit_of (volume_step m) (n_darts m) x) in *.
  destruct (closure_facts _ _ _ _ E) as [_ [Cl _]].
  (* base x is in the orbit *)
  assert (Bx : In (base x) o).
  { pose proof (volume_closed_reach m Hm x Lx o Cl 6 (x mod 24) 0 (slot_lt x)) as R.
    rewrite <- dart_split, Nat.add_0_r in R. apply R; [exact Xx|apply vreach_zero, slot_lt]. }
  (* every dart of the orbit is in x's hex *)
  assert (Hx : forall z, In z o -> hex_of z = hex_of x).
  { intros z Hz. unfold closure in E. destruct (close_spec _ _ _ _ _ E) as [_ [_ [_ R4]]].
    - constructor; [intros H; inversion H|constructor].
    - apply incl_refl.
    - intros w Hw Hn. exfalso. apply Hn, Hw.
    - apply (R4 (fun z => live m z = true /\ hex_of z = hex_of x)) in Hz as [_ Hz]; [exact Hz| |].
      + intros a b [La Ha] Hb. split; [apply (volume_step_live m Hm a b La Hb)|].
        destruct Hb as [<-|[<-|[<-|[]]]]; rewrite <- Ha;
          [apply (b1_hex m Hm), La|apply std_b0_parts|apply (b2_hex m Hm), La].
      + intros w [<-|[]]. split; [exact Lx|reflexivity]. }
  assert (Ge : forall z, In z o -> base x <= z).
  { intros z Hz. rewrite <- (base_hex z x (Hx z Hz)). rewrite (dart_split z) at 2. lia. }
  unfold cell_rep. fold o.
  destruct (fold_min_spec o x) as [_ [Le [Eq|In']]].
  - pose proof (Le _ Bx). pose proof (Ge x Xx). lia.
  - pose proof (Le _ Bx). pose proof (Ge _ In'). lia.
Qed.

Lemma NoDup_map_inj_nat : forall l, NoDup l -> NoDup (map (fun h => 24 * h) l).
Proof.
  induction l as [|a r IH]; intros D; cbn; [constructor|]. inversion D; subst.
  constructor; [|apply IH; assumption].
  intros H. apply in_map_iff in H as [b [E Hb]]. assert (b = a) by lia. subst b. contradiction.
Qed.

(* In a hex map the volumes are counted by the hexes. *)
Theorem volumes_are_hexes : forall m, hex_map m -> n_volumes m = n_hexes m.
Proof.
  intros m Hm.
  assert (B : forall z, live m z = true -> z < n_darts m) by (destruct Hm as [B _]; exact B).
  unfold n_volumes, n_cells.
  rewrite (filter_ext _ (fun x => live m x && (x mod 24 =? 0))).
  2:{ intros x. destruct (live m x) eqn:Lx; [|reflexivity]. cbn [andb].
      rewrite (volume_rep m Hm x Lx). unfold base.
      pose proof (Nat.div_mod x 24) as D.
      destruct (x mod 24 =? 0) eqn:M; [apply Nat.eqb_eq in M|apply Nat.eqb_neq in M];
        apply Nat.eqb_eq || apply Nat.eqb_neq; lia. }
  unfold n_hexes. set (N := n_darts m).
  rewrite <- (map_length (fun h => 24 * h) (filter (fun h => live m (24 * h)) (seq 0 (N / 24)))).
  assert (Top : forall h, live m (24 * h) = true -> h < N / 24).
  { intros h L. assert (L23 : live m (24 * h + 23) = true).
    { apply (live_hex m Hm (24 * h)); [exact L|]. rewrite hex_of_24. unfold hex_of. apply div_mod_24. lia. }
    specialize (B _ L23). assert (h + 1 <= N / 24) by (apply Nat.div_le_lower_bound; unfold N; lia). lia. }
  apply Nat.le_antisymm; apply NoDup_incl_length.
  - apply NoDup_filter, seq_NoDup.
  - intros x Hx. apply filter_In in Hx as [Hs Hx]. apply andb_prop in Hx as [L M]. apply Nat.eqb_eq in M.
    apply in_map_iff. exists (x / 24).
    assert (Ex : 24 * (x / 24) = x) by (pose proof (Nat.div_mod x 24); lia).
    split; [exact Ex|]. apply filter_In. rewrite Ex. split; [|exact L].
    apply in_seq. split; [lia|]. pose proof (Top (x / 24)) as T. rewrite Ex in T. specialize (T L). lia.
  - apply (NoDup_map_inj_nat). apply NoDup_filter, seq_NoDup.
  - intros x Hx. apply in_map_iff in Hx as [h [<- Hh]]. apply filter_In in Hh as [Hs L].
    apply filter_In. split.
    + apply in_seq. pose proof (Top h L). assert (24 * h + 23 < N) by (pose proof (B _ L); apply (B (24 * h + 23)), (live_hex m Hm (24 * h)); [exact L|rewrite hex_of_24; unfold hex_of; apply div_mod_24; lia]). lia.
    + rewrite L, andb_true_l. apply Nat.eqb_eq. rewrite Nat.mul_comm. apply Nat.mod_mul. lia.
Qed.

(* The term C of euler: the collapse removes exactly the sheet's hexes from
   the volume count. *)
Theorem collapse_volume_count :
  forall m e c, sheet_ok m e c ->
    n_volumes (contract_sheet m c) + length (sheet_hexes c) = n_volumes m.
Proof.
  intros m e c Ok. assert (Hm : hex_map m) by apply Ok.
  rewrite (volumes_are_hexes _ (contract_sheet_hex_map m e c Ok)), (volumes_are_hexes m Hm).
  apply (collapse_hex_count m e c Ok).
Qed.

Corollary collapse_volumes_drop :
  forall m0 e c m', collapse m0 e = Collapsed c m' ->
    n_volumes m' + length (sheet_hexes c) = n_volumes (as_read m0).
Proof.
  intros m0 e c m' E. destruct (collapse_passed m0 e c m' E) as [Ok [_ ->]].
  apply (collapse_volume_count _ e c Ok).
Qed.
