(* ========================================================================= *)
(*  hexcmap -- Coq model of the two facts that sheet collapse relies on:     *)
(*  removing darts (and re-gluing across a removed pillow) keeps the betas   *)
(*  involutions, and the §4.2 candidate criteria keep the singular curves.   *)
(*  Standard library only (Coq 8.16).                                        *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY  (C++ name  ->  name in this file)                              *)
(*                                                                           *)
(*  hexcmap::collapse_sheet     -> sections a-c (darts) and d-e (graph)      *)
(*    (src/collapse/collapse.cpp)                                            *)
(*  darts removed by            -> [s : dart -> bool], s x = true when x is  *)
(*    contract_cell<1>, <2>, <3>  removed; the survivors are [kept s].       *)
(*  beta2 / beta3 (CGAL)        -> an involution [b] (Darts.v convention:    *)
(*                                 free = fixed point).  The results hold    *)
(*                                 for any involution, so for beta2 and      *)
(*                                 beta3 alike.                              *)
(*  the removed darts form      -> [closed_under s b] (b maps S into S):     *)
(*    whole orbits of b           e.g. an edge orbit <beta2, beta3> for      *)
(*                                 contract_cell<1>.                         *)
(*  beta restricted to the      -> [involutive_on (kept s) b] (on the        *)
(*    surviving darts              survivors), or the total function         *)
(*                                 [remove_darts s b] (removed darts become  *)
(*                                 fixed points, i.e. no longer darts).      *)
(*  a pillow of contract_cell<3> -> pairs (p, q) of removed darts with       *)
(*    (two quads glued by beta2;   surviving outer partners u = b p,         *)
(*    the outer neighbours of     v = b q; a whole pillow is the list of its *)
(*    the two quads are 3-sewn)   four pairs (p, beta2 p): [ps].             *)
(*  beta3 after contract_cell<3> -> [reglue_one b p q] (one pair: b except   *)
(*                                 u |-> v and v |-> u), [reglue b ps]       *)
(*                                 (every pair), [collapsed_beta s b ps]     *)
(*                                 (the same as a total function: removed    *)
(*                                 darts fixed, partners of removed darts    *)
(*                                 free, [detach]).                          *)
(*  check_validity V1 after     -> [collapse_keeps_involution],              *)
(*    the collapse                 [pillow_reglue_all],                      *)
(*                                 [collapse_total_beta]                     *)
(*                                                                           *)
(*  vertex id (vertex_id)       -> [vertex] := nat                           *)
(*  a hex edge / B-edge with    -> [edge] := vertex * vertex                 *)
(*    end nodes u, w                                                         *)
(*  Singular_curve              -> [curve] := list edge, a path of edges     *)
(*    (Singularity_structure)     ([is_path]); the curves: [curves]          *)
(*  on_curve (sheets.cpp)       -> [on_curves curves x]                      *)
(*  Sheet::edges, the parallel  -> [par : list edge], one pair (u, w) per    *)
(*    edges of the sheet          parallel edge                              *)
(*  collapse_refusal: the sheet -> [NoDup (ends par)]: no vertex is an end   *)
(*    touches itself at vertex v  of two parallel edges                      *)
(*  contract_cell<1> merging    -> [merge par]: identity except u |-> w for  *)
(*    the two ends of an edge     each (u, w) in par                         *)
(*  §4.2 criterion 1 (regular   -> hypothesis of [criteria_keep_curves] (a), *)
(*    B-edge with both end         [criterion1_merges_only_along_curves]     *)
(*    nodes on singular curves)                                              *)
(*  §4.2 criterion 2 (singular  -> hypothesis of [criteria_keep_curves] (b); *)
(*    B-edge that is a whole      the C++ length form: [criterion2_from_     *)
(*    curve)                       curve_length], [no_curve_vanishes]        *)
(*  a curve edge is parallel    -> [is_parallel par e] (either orientation)  *)
(*  the curve after the         -> [remove_parallel par c]                   *)
(*    collapse                                                               *)
(* ========================================================================= *)

From Coq Require Import Arith Lia List Bool.
From Hexcmap Require Import Darts.
Import ListNotations.

(* ------------------------------------------------------------------------- *)
(*  a. Removing a set of darts closed under an involution                    *)
(* ------------------------------------------------------------------------- *)

(* The darts that survive the removal of S = {x | s x = true}. *)
Definition kept (s : dart -> bool) (x : dart) : Prop := s x = false.

(* f restricted to P is an involution of P. *)
Definition involutive_on (P : dart -> Prop) (f : dart -> dart) : Prop :=
  (forall x, P x -> P (f x)) /\ (forall x, P x -> f (f x) = x).

(* b maps S into S. *)
Definition closed_under (s : dart -> bool) (b : dart -> dart) : Prop :=
  forall x, s x = true -> s (b x) = true.

(* The beta after the removal, as a total function (Darts.v convention): a   *)
(* removed dart is no longer a dart of the map, so it becomes a fixed point. *)
Definition remove_darts (s : dart -> bool) (b : dart -> dart) : dart -> dart :=
  fun x => if s x then x else b x.

Lemma kept_closed :
  forall s b, involutive b -> closed_under s b ->
  forall x, kept s x -> kept s (b x).
Proof.
  intros s b Hb Hcl x Hx. unfold kept in *.
  destruct (s (b x)) eqn:E; [|reflexivity].
  apply Hcl in E. rewrite Hb in E. congruence.
Qed.

Lemma remove_closed_valid :
  forall s b, involutive b -> closed_under s b ->
    involutive_on (kept s) b /\
    involutive (remove_darts s b) /\
    (forall x, kept s x -> remove_darts s b x = b x) /\
    (forall x, s x = true -> is_free (remove_darts s b) x).
Proof.
  intros s b Hb Hcl.
  assert (Hk := kept_closed s b Hb Hcl).
  assert (Hr : forall x, kept s x -> remove_darts s b x = b x).
  { intros x Hx. unfold remove_darts, kept in *. rewrite Hx. reflexivity. }
  split; [split; [exact Hk|intros x _; apply Hb]|split; [|split; [exact Hr|]]].
  - intros x. destruct (s x) eqn:Ex.
    + unfold remove_darts. rewrite Ex, Ex. reflexivity.
    + rewrite (Hr x Ex), (Hr (b x) (Hk x Ex)). apply Hb.
  - intros x Ex. unfold is_free, remove_darts. rewrite Ex. reflexivity.
Qed.

(* ------------------------------------------------------------------------- *)
(*  b. Facts on lists of dart pairs and on sew3_all (Darts.v)                *)
(* ------------------------------------------------------------------------- *)

Lemma In_darts_of :
  forall (ps : list (dart * dart)) z,
    In z (darts_of ps) <-> exists x y, In (x, y) ps /\ (z = x \/ z = y).
Proof.
  induction ps as [|[x y] ps IH]; intros z; simpl.
  - split; [intros []|intros (x & y & [] & _)].
  - rewrite IH. split.
    + intros [E|[E|(x' & y' & Hin & Hz)]].
      * exists x, y. split; [left; reflexivity|left; symmetry; exact E].
      * exists x, y. split; [left; reflexivity|right; symmetry; exact E].
      * exists x', y'. split; [right; exact Hin|exact Hz].
    + intros (x' & y' & [E|Hin] & Hz).
      * injection E as E1 E2. subst.
        destruct Hz as [->| ->]; [left|right; left]; reflexivity.
      * right. right. exists x', y'. split; assumption.
Qed.

Lemma darts_of_pair_neq :
  forall ps x y, NoDup (darts_of ps) -> In (x, y) ps -> x <> y.
Proof.
  induction ps as [|[a c] ps IH]; intros x y Hnd Hin; simpl in *; [destruct Hin|].
  inversion Hnd as [|? ? Ha Hnd1]; subst.
  inversion Hnd1 as [|? ? Hc Hnd2]; subst.
  destruct Hin as [E|Hin].
  - injection E as E1 E2. subst. intros E. subst. apply Ha. left. reflexivity.
  - exact (IH x y Hnd2 Hin).
Qed.

(* sew3_all changes only the darts it sews (no precondition needed). *)
Lemma sew3_all_outside :
  forall ps (b : dart -> dart) z, ~ In z (darts_of ps) -> sew3_all b ps z = b z.
Proof.
  induction ps as [|[x y] ps IH]; intros b z Hz; simpl in *; [reflexivity|].
  rewrite IH by tauto. unfold sew3.
  destruct (Nat.eq_dec z x); [exfalso; apply Hz; left; congruence|].
  destruct (Nat.eq_dec z y); [exfalso; apply Hz; right; left; congruence|].
  reflexivity.
Qed.

(* On pairwise-distinct darts, sew3_all links every pair (whatever b was). *)
Lemma sew3_all_pairs :
  forall ps (b : dart -> dart), NoDup (darts_of ps) ->
  forall x y, In (x, y) ps -> sew3_all b ps x = y /\ sew3_all b ps y = x.
Proof.
  induction ps as [|[a c] ps IH]; intros b Hnd x y Hin; simpl in *; [destruct Hin|].
  inversion Hnd as [|? ? Ha Hnd1]; subst.
  inversion Hnd1 as [|? ? Hc Hnd2]; subst.
  destruct Hin as [E|Hin].
  - injection E as E1 E2. subst.
    assert (Na : ~ In x (darts_of ps)) by (intros H; apply Ha; right; exact H).
    rewrite (sew3_all_outside ps _ x Na), (sew3_all_outside ps _ y Hc).
    assert (Hxy : x <> y) by (intros ->; apply Ha; left; reflexivity).
    unfold sew3.
    destruct (Nat.eq_dec x x) as [_|Hn]; [|congruence].
    destruct (Nat.eq_dec y x) as [E|_]; [congruence|].
    destruct (Nat.eq_dec y y) as [_|Hn]; [|congruence].
    split; reflexivity.
  - apply IH; assumption.
Qed.

Lemma NoDup_map_inj :
  forall (f : dart -> dart) l,
    (forall x y, f x = f y -> x = y) -> NoDup l -> NoDup (map f l).
Proof.
  intros f l Hf Hnd.
  induction Hnd as [|x l Hx Hnd IH]; simpl; constructor; [|exact IH].
  intros Hin. apply in_map_iff in Hin. destruct Hin as (y & E & Hy).
  apply Hf in E. subst. contradiction.
Qed.

(* ------------------------------------------------------------------------- *)
(*  c. Re-gluing across removed pillows (contract_cell<3>)                   *)
(* ------------------------------------------------------------------------- *)

(* The outer partners (u, v) = (b p, b q) of the pillow pairs (p, q). *)
Fixpoint outer_pairs (b : dart -> dart) (ps : list (dart * dart)) : list (dart * dart) :=
  match ps with
  | [] => []
  | (p, q) :: ps' => (b p, b q) :: outer_pairs b ps'
  end.

(* One pair, in the words of the model: b3' is b3 except u |-> v, v |-> u. *)
Definition reglue_one (b : dart -> dart) (p q : dart) : dart -> dart :=
  fun z => if Nat.eq_dec z (b p) then b q
           else if Nat.eq_dec z (b q) then b p
           else b z.

(* Every pair: the outer partners are sewn together (sew3 of Darts.v). *)
Definition reglue (b : dart -> dart) (ps : list (dart * dart)) : dart -> dart :=
  sew3_all b (outer_pairs b ps).

Lemma darts_of_outer :
  forall b ps, darts_of (outer_pairs b ps) = map b (darts_of ps).
Proof.
  induction ps as [|[p q] ps IH]; simpl; [reflexivity|rewrite IH; reflexivity].
Qed.

Lemma In_outer :
  forall b ps p q, In (p, q) ps -> In (b p, b q) (outer_pairs b ps).
Proof.
  induction ps as [|[p' q'] ps IH]; intros p q Hin; simpl in *; [destruct Hin|].
  destruct Hin as [E|Hin].
  - injection E as E1 E2. subst. left. reflexivity.
  - right. apply IH. exact Hin.
Qed.

(* What the lemmas below assume of a list ps of pillow pairs (p, q):        *)
(*   NoDup (darts_of ps)          the darts p, q of all pairs are distinct;  *)
(*   s p = s q = true             they are removed;                         *)
(*   kept s (b p), kept s (b q)   their outer partners survive (so neither  *)
(*                                p nor q is free: no boundary quad);       *)
(*   every other removed dart has its partner removed (b maps the rest of S  *)
(*   into S).                                                               *)

Lemma pillow_partner_kept :
  forall s b ps, involutive b ->
    (forall p q, In (p, q) ps -> s p = true /\ s q = true /\ kept s (b p) /\ kept s (b q)) ->
    (forall x, s x = true -> ~ In x (darts_of ps) -> s (b x) = true) ->
    forall x, kept s x -> ~ In x (darts_of (outer_pairs b ps)) ->
      kept s (b x) /\ ~ In (b x) (darts_of (outer_pairs b ps)).
Proof.
  intros s b ps Hb Hpairs Hrest x Hx Hout. unfold kept in *.
  rewrite darts_of_outer in *.
  destruct (involution_bijective _ b Hb) as (Hinj & _ & _).
  assert (Hrm : forall r, In r (darts_of ps) -> s r = true).
  { intros r Hr. apply In_darts_of in Hr.
    destruct Hr as (p & q & Hin & [-> | ->]);
      destruct (Hpairs p q Hin) as (Hp & Hq & _); assumption. }
  split.
  - destruct (s (b x)) eqn:E; [|reflexivity]. exfalso.
    destruct (in_dec Nat.eq_dec (b x) (darts_of ps)) as [Hin|Hnin].
    + apply Hout. rewrite <- (Hb x). apply in_map. exact Hin.
    + apply Hrest in E; [|exact Hnin]. rewrite Hb in E. congruence.
  - intros Hin. apply in_map_iff in Hin. destruct Hin as (r & E & Hr).
    apply Hinj in E. subst. rewrite (Hrm x Hr) in Hx. discriminate.
Qed.

Theorem pillow_reglue_all :
  forall (s : dart -> bool) (b : dart -> dart) (ps : list (dart * dart)),
    involutive b ->
    NoDup (darts_of ps) ->
    (forall p q, In (p, q) ps -> s p = true /\ s q = true /\ kept s (b p) /\ kept s (b q)) ->
    (forall x, s x = true -> ~ In x (darts_of ps) -> s (b x) = true) ->
    involutive_on (kept s) (reglue b ps) /\
    (forall p q, In (p, q) ps ->
       reglue b ps (b p) = b q /\ reglue b ps (b q) = b p /\
       ~ is_free (reglue b ps) (b p) /\ ~ is_free (reglue b ps) (b q)) /\
    (forall x, ~ In x (darts_of (outer_pairs b ps)) -> reglue b ps x = b x).
Proof.
  intros s b ps Hb Hnd Hpairs Hrest.
  destruct (involution_bijective _ b Hb) as (Hinj & _ & _).
  assert (Hnd' : NoDup (darts_of (outer_pairs b ps))).
  { rewrite darts_of_outer. apply NoDup_map_inj; assumption. }
  assert (Hpq : forall p q, In (p, q) ps ->
            reglue b ps (b p) = b q /\ reglue b ps (b q) = b p).
  { intros p q Hin. unfold reglue. apply sew3_all_pairs; [exact Hnd'|].
    apply In_outer. exact Hin. }
  assert (Hout : forall x, ~ In x (darts_of (outer_pairs b ps)) -> reglue b ps x = b x).
  { intros x Hx. unfold reglue. apply sew3_all_outside. exact Hx. }
  (* A surviving dart is an outer partner b p or b q, or it keeps b. *)
  assert (Hcase : forall x, kept s x ->
            (exists p q, In (p, q) ps /\ (x = b p \/ x = b q)) \/
            ~ In x (darts_of (outer_pairs b ps))).
  { intros x Hx.
    destruct (in_dec Nat.eq_dec x (darts_of (outer_pairs b ps))) as [Hin|Hnin];
      [left|right; exact Hnin].
    rewrite darts_of_outer in Hin. apply in_map_iff in Hin.
    destruct Hin as (r & <- & Hr). apply In_darts_of in Hr.
    destruct Hr as (p & q & Hin & [-> | ->]); exists p, q; split; auto. }
  split; [split|split; [|exact Hout]].
  - intros x Hx. destruct (Hcase x Hx) as [(p & q & Hin & [-> | ->])|Hnin].
    + rewrite (proj1 (Hpq p q Hin)). apply (Hpairs p q Hin).
    + rewrite (proj2 (Hpq p q Hin)). apply (Hpairs p q Hin).
    + rewrite (Hout x Hnin). apply (pillow_partner_kept s b ps Hb Hpairs Hrest x Hx Hnin).
  - intros x Hx. destruct (Hcase x Hx) as [(p & q & Hin & [-> | ->])|Hnin].
    + destruct (Hpq p q Hin) as (E1 & E2). rewrite E1, E2. reflexivity.
    + destruct (Hpq p q Hin) as (E1 & E2). rewrite E2, E1. reflexivity.
    + destruct (pillow_partner_kept s b ps Hb Hpairs Hrest x Hx Hnin) as (_ & Hbx).
      rewrite (Hout x Hnin), (Hout (b x) Hbx). apply Hb.
  - intros p q Hin. destruct (Hpq p q Hin) as (E1 & E2).
    assert (Hne : b p <> b q).
    { intros E. apply Hinj in E. exact (darts_of_pair_neq ps p q Hnd Hin E). }
    unfold is_free. rewrite E1, E2.
    split; [reflexivity|split; [reflexivity|split]].
    + intros E. apply Hne. symmetry. exact E.
    + exact Hne.
Qed.

(* The two facts of the collapse, as the C++ uses them:                     *)
(*  1. contract_cell<i> removes a set S of darts that b maps into S: b is    *)
(*     still an involution of the survivors;                                *)
(*  2. contract_cell<3> removes a pillow and 3-sews the outer partners       *)
(*     u = b p, v = b q: b3' (b3 except u |-> v, v |-> u) is an involution   *)
(*     of the survivors, and u, v are not free.  This single-pair form       *)
(*     assumes that b maps every other dart of S into S; a whole pillow has  *)
(*     four such pairs, which [pillow_reglue_all] handles at once.           *)
Theorem collapse_keeps_involution :
  forall (s : dart -> bool) (b : dart -> dart),
    involutive b ->
    (* 1. removing a set S = {x | s x = true} with b S ⊆ S *)
    ((forall x, s x = true -> s (b x) = true) ->
       involutive_on (kept s) b /\
       involutive (remove_darts s b) /\
       (forall x, kept s x -> remove_darts s b x = b x) /\
       (forall x, s x = true -> is_free (remove_darts s b) x)) /\
    (* 2. re-gluing across a removed pillow (p, q) with outer partners b p, b q *)
    (forall p q,
       s p = true -> s q = true -> p <> q ->
       kept s (b p) -> kept s (b q) ->
       (forall x, s x = true -> x <> p -> x <> q -> s (b x) = true) ->
       involutive_on (kept s) (reglue_one b p q) /\
       reglue_one b p q (b p) = b q /\ reglue_one b p q (b q) = b p /\
       ~ is_free (reglue_one b p q) (b p) /\ ~ is_free (reglue_one b p q) (b q)).
Proof.
  intros s b Hb. split.
  - intros Hcl. exact (remove_closed_valid s b Hb Hcl).
  - intros p q Hp Hq Hpq Kp Kq Hrest.
    change (reglue_one b p q) with (reglue b [(p, q)]).
    assert (Hnd : NoDup (darts_of [(p, q)])).
    { simpl. constructor; [|constructor; [intros []|constructor]].
      intros [E|[]]. apply Hpq. symmetry. exact E. }
    assert (Hpairs : forall p' q', In (p', q') [(p, q)] ->
              s p' = true /\ s q' = true /\ kept s (b p') /\ kept s (b q')).
    { intros p' q' [E|[]]. injection E as E1 E2. subst. auto. }
    assert (Hrest' : forall x, s x = true -> ~ In x (darts_of [(p, q)]) -> s (b x) = true).
    { intros x Hx Hn. apply Hrest; [exact Hx| |]; intros ->; apply Hn; simpl; auto. }
    destruct (pillow_reglue_all s b [(p, q)] Hb Hnd Hpairs Hrest') as (Hinv & Hpq' & _).
    split; [exact Hinv|]. apply Hpq'. left. reflexivity.
Qed.

(* The same as a total function, in the Darts.v convention: removed darts    *)
(* become fixed points, a surviving dart whose partner was removed becomes   *)
(* free, then the outer partners are sewn.  This is an involution on all of  *)
(* nat, and it agrees with reglue on every surviving dart.                  *)
Definition detach (s : dart -> bool) (b : dart -> dart) : dart -> dart :=
  fun x => if s x then x else if s (b x) then x else b x.

Definition collapsed_beta (s : dart -> bool) (b : dart -> dart)
           (ps : list (dart * dart)) : dart -> dart :=
  sew3_all (detach s b) (outer_pairs b ps).

Lemma detach_involutive :
  forall s b, involutive b -> involutive (detach s b).
Proof.
  intros s b Hb x. unfold detach.
  destruct (s x) eqn:Ex; [rewrite Ex; reflexivity|].
  destruct (s (b x)) eqn:Ebx; [rewrite Ex, Ebx; reflexivity|].
  rewrite Ebx, (Hb x), Ex. reflexivity.
Qed.

Theorem collapse_total_beta :
  forall (s : dart -> bool) (b : dart -> dart) (ps : list (dart * dart)),
    involutive b ->
    NoDup (darts_of ps) ->
    (forall p q, In (p, q) ps -> s p = true /\ s q = true /\ kept s (b p) /\ kept s (b q)) ->
    (forall x, s x = true -> ~ In x (darts_of ps) -> s (b x) = true) ->
    involutive (collapsed_beta s b ps) /\
    (forall x, s x = true -> is_free (collapsed_beta s b ps) x) /\
    (forall x, kept s x -> collapsed_beta s b ps x = reglue b ps x).
Proof.
  intros s b ps Hb Hnd Hpairs Hrest.
  destruct (involution_bijective _ b Hb) as (Hinj & _ & _).
  assert (Hnd' : NoDup (darts_of (outer_pairs b ps))).
  { rewrite darts_of_outer. apply NoDup_map_inj; assumption. }
  (* An outer partner is a surviving dart whose partner is removed. *)
  assert (Houter : forall z, In z (darts_of (outer_pairs b ps)) ->
            kept s z /\ s (b z) = true).
  { intros z Hz. rewrite darts_of_outer in Hz. apply in_map_iff in Hz.
    destruct Hz as (r & <- & Hr). rewrite Hb. apply In_darts_of in Hr.
    destruct Hr as (p & q & Hin & [-> | ->]);
      destruct (Hpairs p q Hin) as (Hp & Hq & Kp & Kq); split; assumption. }
  assert (Hfree : forall z, In z (darts_of (outer_pairs b ps)) -> is_free (detach s b) z).
  { intros z Hz. destruct (Houter z Hz) as (Kz & Sz).
    unfold is_free, detach. unfold kept in Kz. rewrite Kz, Sz. reflexivity. }
  destruct (sew3_all_valid (outer_pairs b ps) (detach s b) (detach_involutive s b Hb)
              Hnd' Hfree) as (Hinv & Hps & Hrest').
  split; [exact Hinv|split].
  - intros x Hx. unfold is_free, collapsed_beta.
    rewrite Hrest'.
    + unfold detach. rewrite Hx. reflexivity.
    + intros Hin. destruct (Houter x Hin) as (Kx & _). unfold kept in Kx. congruence.
  - intros x Hx. unfold collapsed_beta, reglue.
    destruct (in_dec Nat.eq_dec x (darts_of (outer_pairs b ps))) as [Hin|Hnin].
    + apply In_darts_of in Hin. destruct Hin as (u & v & Huv & [-> | ->]).
      * rewrite (proj1 (Hps u v Huv)), (proj1 (sew3_all_pairs _ b Hnd' u v Huv)).
        reflexivity.
      * rewrite (proj2 (Hps u v Huv)), (proj2 (sew3_all_pairs _ b Hnd' u v Huv)).
        reflexivity.
    + rewrite (Hrest' x Hnin), (sew3_all_outside _ b x Hnin).
      destruct (pillow_partner_kept s b ps Hb Hpairs Hrest x Hx Hnin) as (Kbx & _).
      unfold detach. unfold kept in Hx, Kbx. rewrite Hx, Kbx. reflexivity.
Qed.

(* ------------------------------------------------------------------------- *)
(*  d. The graph model of §4.2: vertices, curves, parallel edges, merge      *)
(* ------------------------------------------------------------------------- *)

Definition vertex := nat.
Definition edge := (vertex * vertex)%type.
Definition curve := list edge.

(* x is an end of an edge of some singular curve. *)
Definition on_curves (curves : list curve) (x : vertex) : Prop :=
  exists c u w, In c curves /\ In (u, w) c /\ (x = u \/ x = w).

(* The ends of the parallel edges, u1 :: w1 :: u2 :: w2 :: ... *)
Definition ends (par : list edge) : list vertex := darts_of par.

(* The collapse merges u into w for every parallel edge (u, w). *)
Fixpoint merge (par : list edge) (x : vertex) : vertex :=
  match par with
  | [] => x
  | (u, w) :: r => if Nat.eq_dec x u then w else merge r x
  end.

(* Edges are compared without orientation. *)
Definition edge_eqb (e f : edge) : bool :=
  ((fst e =? fst f) && (snd e =? snd f)) || ((fst e =? snd f) && (snd e =? fst f)).

Definition is_parallel (par : list edge) (e : edge) : bool :=
  existsb (edge_eqb e) par.

Definition is_curve_edge (curves : list curve) (e : edge) : bool :=
  existsb (fun c => existsb (edge_eqb e) c) curves.

(* A curve after the collapse: its parallel edges are gone. *)
Definition remove_parallel (par : list edge) (c : curve) : curve :=
  filter (fun e => negb (is_parallel par e)) c.

(* A curve is a path: consecutive edges meet, and are different edges. *)
Fixpoint is_path (c : curve) : Prop :=
  match c with
  | [] => True
  | e1 :: r =>
      match r with
      | [] => True
      | e2 :: _ => snd e1 = fst e2 /\ edge_eqb e1 e2 = false
      end /\ is_path r
  end.

(* merge moves x along the first parallel edge that starts at x, or not at *)
(* all.                                                                     *)
Lemma merge_cases :
  forall par x,
    (merge par x = x /\ forall w, ~ In (x, w) par) \/ In (x, merge par x) par.
Proof.
  induction par as [|[u w] r IH]; intros x; simpl.
  - left. split; [reflexivity|intros w []].
  - destruct (Nat.eq_dec x u) as [->|Hne].
    + right. left. reflexivity.
    + destruct (IH x) as [(E & Hno)|Hin].
      * left. split; [exact E|].
        intros w' [E'|Hin]; [injection E' as E1 E2; congruence|exact (Hno w' Hin)].
      * right. right. exact Hin.
Qed.

Lemma in_pair_ends :
  forall par (e : edge), In e par -> In (fst e) (ends par) /\ In (snd e) (ends par).
Proof.
  intros par [u w] Hin. unfold ends. simpl.
  split; apply In_darts_of; exists u, w; auto.
Qed.

(* Two parallel edges with a common end are the same entry. *)
Lemma shared_end_same_pair :
  forall par (p1 p2 : edge) v, NoDup (ends par) -> In p1 par -> In p2 par ->
    (v = fst p1 \/ v = snd p1) -> (v = fst p2 \/ v = snd p2) -> p1 = p2.
Proof.
  induction par as [|[a c] par IH]; intros p1 p2 v Hnd H1 H2 Hv1 Hv2;
    [destruct H1|].
  unfold ends in Hnd. simpl in Hnd.
  inversion Hnd as [|? ? Ha Hnd1]; subst.
  inversion Hnd1 as [|? ? Hc Hnd2]; subst.
  assert (Hv : forall p, In p par -> (v = fst p \/ v = snd p) -> In v (darts_of par)).
  { intros p Hp [-> | ->]; apply (in_pair_ends par p Hp). }
  destruct H1 as [<-|H1], H2 as [<-|H2].
  - reflexivity.
  - exfalso. specialize (Hv p2 H2 Hv2). simpl in Hv1.
    destruct Hv1 as [-> | ->]; [apply Ha; right; exact Hv|exact (Hc Hv)].
  - exfalso. specialize (Hv p1 H1 Hv1). simpl in Hv2.
    destruct Hv2 as [-> | ->]; [apply Ha; right; exact Hv|exact (Hc Hv)].
  - exact (IH p1 p2 v Hnd2 H1 H2 Hv1 Hv2).
Qed.

Lemma merge_target_unique :
  forall par x y w, NoDup (ends par) -> In (x, w) par -> In (y, w) par -> x = y.
Proof.
  intros par x y w Hnd Hx Hy.
  assert (E := shared_end_same_pair par (x, w) (y, w) w Hnd Hx Hy
                 (or_intror eq_refl) (or_intror eq_refl)).
  injection E as E. exact E.
Qed.

Lemma edge_eqb_flip :
  forall x y e, edge_eqb (y, x) e = edge_eqb (x, y) e.
Proof.
  intros x y [a c]. unfold edge_eqb. simpl.
  destruct (x =? a), (y =? c), (x =? c), (y =? a); reflexivity.
Qed.

Lemma is_curve_edge_flip :
  forall curves x y, is_curve_edge curves (y, x) = is_curve_edge curves (x, y).
Proof.
  intros curves x y. unfold is_curve_edge.
  induction curves as [|c cs IH]; simpl; [reflexivity|].
  rewrite IH. f_equal. induction c as [|e c IHc]; simpl; [reflexivity|].
  rewrite IHc, edge_eqb_flip. reflexivity.
Qed.

(* ------------------------------------------------------------------------- *)
(*  e. The §4.2 criteria keep the singular curves                            *)
(* ------------------------------------------------------------------------- *)

(* Criterion 1 as the C++ applies it (to regular B-edges only: a parallel   *)
(* edge that is not itself a curve edge must not have both ends on curves). *)
(* Then two curve vertices are merged only along a parallel edge that is an *)
(* edge of a singular curve (which shortens that curve).                    *)
Theorem criterion1_merges_only_along_curves :
  forall (curves : list curve) (par : list edge),
    NoDup (ends par) ->
    (forall u w, In (u, w) par -> is_curve_edge curves (u, w) = false ->
       ~ (on_curves curves u /\ on_curves curves w)) ->
    forall x y, on_curves curves x -> on_curves curves y ->
      merge par x = merge par y ->
      x = y \/ ((In (x, y) par \/ In (y, x) par) /\ is_curve_edge curves (x, y) = true).
Proof.
  intros curves par Hnd Hc1 x y Hx Hy E.
  assert (Hedge : forall u w, In (u, w) par -> on_curves curves u -> on_curves curves w ->
                    is_curve_edge curves (u, w) = true).
  { intros u w Hin Hu Hw. destruct (is_curve_edge curves (u, w)) eqn:C; [reflexivity|].
    exfalso. exact (Hc1 u w Hin C (conj Hu Hw)). }
  destruct (merge_cases par x) as [(Ex & Hnx)|Hinx];
    destruct (merge_cases par y) as [(Ey & Hny)|Hiny].
  - left. congruence.
  - right. rewrite <- E, Ex in Hiny.
    split; [right; exact Hiny|]. rewrite <- is_curve_edge_flip. apply Hedge; assumption.
  - right. rewrite E, Ey in Hinx.
    split; [left; exact Hinx|]. apply Hedge; assumption.
  - left. rewrite E in Hinx. exact (merge_target_unique par x y _ Hnd Hinx Hiny).
Qed.

(* The two criteria of §4.2, on the graph model:                            *)
(*  (a) no parallel edge has both ends on singular curves (criterion 1):    *)
(*      merge is injective on the vertices of the curves, so no two curves  *)
(*      are merged and no curve vertex is merged into another one;          *)
(*  (b) every parallel edge that is a curve edge is a proper part of its    *)
(*      curve (criterion 2: the curve has an edge that is not parallel):    *)
(*      no curve vanishes, every curve keeps an edge.                       *)
(* Assumed throughout: no vertex is an end of two parallel edges.           *)
Theorem criteria_keep_curves :
  forall (curves : list curve) (par : list edge),
    NoDup (ends par) ->
    ((forall u w, In (u, w) par -> ~ (on_curves curves u /\ on_curves curves w)) ->
     forall x y, on_curves curves x -> on_curves curves y ->
       merge par x = merge par y -> x = y) /\
    ((forall c, In c curves -> c <> []) ->
     (forall c e, In c curves -> In e c -> is_parallel par e = true ->
        exists e', In e' c /\ is_parallel par e' = false) ->
     forall c, In c curves -> remove_parallel par c <> []).
Proof.
  intros curves par Hnd. split.
  - intros Hc1 x y Hx Hy E.
    destruct (criterion1_merges_only_along_curves curves par Hnd
                (fun u w Hin _ => Hc1 u w Hin) x y Hx Hy E)
      as [Exy|([Hin|Hin] & _)]; [exact Exy| |].
    + exfalso. exact (Hc1 x y Hin (conj Hx Hy)).
    + exfalso. exact (Hc1 y x Hin (conj Hy Hx)).
  - intros Hne Hc2 c Hc Hnil.
    assert (Hkeep : forall e, In e c -> is_parallel par e = false -> False).
    { intros e He Hp. assert (Hin : In e (remove_parallel par c)).
      { unfold remove_parallel. apply filter_In. split; [exact He|].
        rewrite Hp. reflexivity. }
      rewrite Hnil in Hin. destruct Hin. }
    destruct c as [|e c']; [exact (Hne [] Hc eq_refl)|].
    destruct (is_parallel par e) eqn:P.
    + destruct (Hc2 (e :: c') e Hc (or_introl eq_refl) P) as (e' & He' & P').
      exact (Hkeep e' He' P').
    + exact (Hkeep e (or_introl eq_refl) P).
Qed.

(* Two consecutive edges of a path cannot both be parallel: they share a    *)
(* vertex, and no vertex is an end of two parallel edges.                   *)
Lemma consecutive_parallel_edges_equal :
  forall par (e1 e2 : edge), NoDup (ends par) ->
    is_parallel par e1 = true -> is_parallel par e2 = true -> snd e1 = fst e2 ->
    edge_eqb e1 e2 = true.
Proof.
  intros par [a v] [v' c] Hnd H1 H2 E. simpl in E. subst v'.
  unfold is_parallel in *. apply existsb_exists in H1, H2.
  destruct H1 as ([x1 y1] & In1 & Q1), H2 as ([x2 y2] & In2 & Q2).
  unfold edge_eqb in *. simpl in *.
  rewrite orb_true_iff, !andb_true_iff, !Nat.eqb_eq in Q1, Q2.
  assert (Hxy : x1 <> y1) by exact (darts_of_pair_neq par x1 y1 Hnd In1).
  assert (P : (x1, y1) = (x2, y2)).
  { apply (shared_end_same_pair par (x1, y1) (x2, y2) v Hnd In1 In2); simpl; lia. }
  injection P as P1 P2. subst x2 y2.
  apply orb_true_iff. right. rewrite andb_true_iff, !Nat.eqb_eq. lia.
Qed.

(* Criterion 2 in the form the C++ checks (the parallel B-edge is not the  *)
(* whole curve: the curve has at least two edges) gives the hypothesis of  *)
(* criteria_keep_curves (b) for a path.                                    *)
Lemma criterion2_from_curve_length :
  forall (par : list edge) (c : curve), NoDup (ends par) -> is_path c -> 2 <= length c ->
    exists e', In e' c /\ is_parallel par e' = false.
Proof.
  intros par c Hnd Hp Hl.
  destruct c as [|e1 [|e2 c]]; simpl in Hl; [lia|lia|].
  simpl in Hp. destruct Hp as ((E & Hne) & _).
  destruct (is_parallel par e1) eqn:P1;
    [|exists e1; split; [left; reflexivity|exact P1]].
  destruct (is_parallel par e2) eqn:P2;
    [|exists e2; split; [right; left; reflexivity|exact P2]].
  rewrite (consecutive_parallel_edges_equal par e1 e2 Hnd P1 P2 E) in Hne.
  discriminate.
Qed.

Corollary no_curve_vanishes :
  forall (curves : list curve) (par : list edge),
    NoDup (ends par) ->
    (forall c, In c curves -> c <> [] /\ is_path c) ->
    (forall c e, In c curves -> In e c -> is_parallel par e = true -> 2 <= length c) ->
    forall c, In c curves -> remove_parallel par c <> [].
Proof.
  intros curves par Hnd Hcs Hlen.
  destruct (criteria_keep_curves curves par Hnd) as (_ & Hb).
  apply Hb.
  - intros c Hc. apply (Hcs c Hc).
  - intros c e Hc He Hp.
    exact (criterion2_from_curve_length par c Hnd (proj2 (Hcs c Hc)) (Hlen c e Hc He Hp)).
Qed.
