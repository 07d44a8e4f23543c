(* ========================================================================= *)
(*  hexcmap -- Coq model of what Yen's k shortest loopless paths relies on   *)
(*  (issue 20): a candidate root ++ spur is loopless and a walk of the       *)
(*  graph, and the validity test of the diagonal B-edges (no three           *)
(*  consecutive edges in one cell) is closed under prefixes.                 *)
(*  Standard library only (Coq 8.16).                                        *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY  (C++ name  ->  name in this file)                              *)
(*                                                                           *)
(*  vertex_descriptor (vecS)    -> nat                                       *)
(*  Weighted_path::vertices     -> a list of vertices [l : list nat]         *)
(*  the graph's edges           -> a relation [E : nat -> nat -> Prop]       *)
(*  a path goes edge after edge -> [walk E l]: consecutive vertices are      *)
(*    (is_valid_path, tests)        E-related                                *)
(*  loopless (no vertex twice)  -> [NoDup l]                                 *)
(*  the root: p.vertices[0..j]  -> [root], [last root 0 = v]                 *)
(*  the spur vertex p.vertices[j] -> [v]                                     *)
(*  Yen_search::hide (root       -> [hidden : nat -> Prop], holding every     *)
(*    vertices but the spur;        root vertex but v (and possibly more:    *)
(*    vertices that cannot reach    the C++ also hides the vertices that     *)
(*    t)                            cannot reach t)                          *)
(*  the deviated edges          -> [removed : nat -> nat -> Prop]            *)
(*    (`removed` in for_each_k_shortest_path)                                *)
(*  boost::filtered_graph with  -> [filtered E hidden removed]               *)
(*    Edge_predicate, Vertex_predicate                                       *)
(*  the spur path (spur_path)   -> [v :: st] (or [spur], hd_error = Some v)  *)
(*  the candidate c.vertices    -> [root ++ st] = [root ++ tl spur]          *)
(*  candidate loopless, a path  -> [spur_concat_loopless],                   *)
(*                                 [yen_candidate_loopless]                  *)
(*  the `valid` lambda of       -> [valid3 dec l] with [dec] deciding an     *)
(*    Correction::diagonal          abstract [in_one_cell a b c d] (three    *)
(*    (three edges around one       edges a-b, b-c, c-d in one quad / hex);  *)
(*    quad)                         [valid2 ok l] for its "steps back" test  *)
(*  validity of a prefix        -> [valid3_app_l], [valid3_app_r],           *)
(*                                 [invalid_root_no_spur], [valid2_app_l]    *)
(* ========================================================================= *)

Require Import List Arith.
Import ListNotations.

(* ------------------------------------------------------------------------- *)
(* a. Walks and loopless paths                                                *)
(* ------------------------------------------------------------------------- *)

(* [walk E l]: every two consecutive vertices of [l] are joined by an edge. *)
Fixpoint walk (E : nat -> nat -> Prop) (l : list nat) : Prop :=
  match l with
  | x :: r => match r with
              | y :: _ => E x y /\ walk E r
              | [] => True
              end
  | [] => True
  end.

(* The graph a spur search runs on: the edges of E between vertices that are
   not hidden, minus the removed (deviated) edges. *)
Definition filtered (E : nat -> nat -> Prop) (hidden : nat -> Prop)
    (removed : nat -> nat -> Prop) : nat -> nat -> Prop :=
  fun a b => E a b /\ ~ hidden a /\ ~ hidden b /\ ~ removed a b.

Lemma nodup_app_disjoint :
  forall (a b : list nat),
    NoDup a -> NoDup b -> (forall x, In x a -> ~ In x b) -> NoDup (a ++ b).
Proof.
  induction a as [|x a IH]; intros b Ha Hb Hd; simpl; [exact Hb|].
  inversion Ha as [|? ? Hx Ha']; subst.
  constructor.
  - intro Hin. apply in_app_or in Hin. destruct Hin as [Hin|Hin].
    + exact (Hx Hin).
    + exact (Hd x (or_introl eq_refl) Hin).
  - apply IH; auto. intros y Hy. apply Hd. right. exact Hy.
Qed.

Lemma walk_app_at :
  forall E (root st : list nat) v,
    root <> [] -> last root 0 = v ->
    walk E root -> walk E (v :: st) -> walk E (root ++ st).
Proof.
  intros E root. induction root as [|x r IH]; intros st v Hne Hlast Hr Hs.
  - contradiction Hne; reflexivity.
  - destruct r as [|y r'].
    + simpl in Hlast. subst x. exact Hs.
    + simpl in Hr. destruct Hr as [Hxy Hr].
      change ((x :: y :: r') ++ st) with (x :: ((y :: r') ++ st)).
      simpl. split; [exact Hxy|].
      apply (IH st v); auto; discriminate.
Qed.

Lemma walk_mono :
  forall (E F : nat -> nat -> Prop) l,
    (forall a b, E a b -> F a b) -> walk E l -> walk F l.
Proof.
  intros E F l HEF. induction l as [|x r IH]; simpl; auto.
  destruct r as [|y r']; auto.
  intros [Hxy Hr]. split; auto.
Qed.

(* A walk of the filtered graph from a vertex that is not hidden meets no
   hidden vertex. *)
Lemma filtered_walk_avoids :
  forall E hidden removed st v,
    ~ hidden v -> walk (filtered E hidden removed) (v :: st) ->
    forall x, In x (v :: st) -> ~ hidden x.
Proof.
  intros E hidden removed st. induction st as [|y st IH]; intros v Hv Hw x Hx.
  - destruct Hx as [Hx|[]]. subst. exact Hv.
  - simpl in Hw. destruct Hw as [[_ [_ [Hy _]]] Hw].
    destruct Hx as [Hx|Hx].
    + subst. exact Hv.
    + exact (IH y Hy Hw x Hx).
Qed.

(* (1) The candidate of a spur: loopless, and a walk when both parts are. *)
Theorem spur_concat_loopless :
  forall (E : nat -> nat -> Prop) (root spur : list nat) (v : nat),
    NoDup root -> root <> [] -> last root 0 = v ->
    hd_error spur = Some v -> NoDup spur ->
    (forall x, In x root -> In x spur -> x = v) ->
    NoDup (root ++ tl spur) /\
    (walk E root -> walk E spur -> walk E (root ++ tl spur)).
Proof.
  intros E root spur v Hroot Hne Hlast Hhd Hspur Havoid.
  destruct spur as [|s st]; [discriminate|].
  simpl in Hhd. injection Hhd as Hs. subst s. simpl.
  apply NoDup_cons_iff in Hspur. destruct Hspur as [Hv Hst].
  split.
  - apply nodup_app_disjoint; auto.
    intros x Hx Hin.
    assert (x = v) by (apply Havoid; [exact Hx | right; exact Hin]).
    subst x. exact (Hv Hin).
  - intros Hr Hs. exact (walk_app_at E root st v Hne Hlast Hr Hs).
Qed.

Lemma last_app_cons :
  forall (l l' : list nat) a d, last (l ++ a :: l') d = last (a :: l') d.
Proof.
  induction l as [|x l IH]; intros l' a d; [reflexivity|].
  simpl. rewrite IH. destruct l; reflexivity.
Qed.

(* (1) as for_each_k_shortest_path uses it: the spur path [v :: st] is found
   on the filtered graph that hides every root vertex but v (and possibly
   more) and removes the deviated edges.  The candidate [root ++ st] is
   loopless, a walk of the whole graph, starts where the root starts and ends
   where the spur path ends. *)
Theorem yen_candidate_loopless :
  forall (E : nat -> nat -> Prop) (hidden : nat -> Prop)
         (removed : nat -> nat -> Prop) (root st : list nat) (v : nat),
    NoDup root -> root <> [] -> last root 0 = v ->
    (forall x, In x root -> x <> v -> hidden x) -> ~ hidden v ->
    NoDup (v :: st) -> walk (filtered E hidden removed) (v :: st) ->
    walk E root ->
    NoDup (root ++ st) /\ walk E (root ++ st) /\
    hd_error (root ++ st) = hd_error root /\
    last (root ++ st) 0 = last (v :: st) 0.
Proof.
  intros E hidden removed root st v Hroot Hne Hlast Hhid Hv Hnd Hw Hr.
  assert (Havoid : forall x, In x root -> In x (v :: st) -> x = v).
  { intros x Hx Hin.
    destruct (Nat.eq_dec x v) as [e|n]; [exact e|].
    exfalso. exact (filtered_walk_avoids E hidden removed st v Hv Hw x Hin
                      (Hhid x Hx n)). }
  destruct (spur_concat_loopless E root (v :: st) v Hroot Hne Hlast eq_refl Hnd
              Havoid) as [H1 H2].
  change (tl (v :: st)) with st in H1, H2.
  split; [exact H1|]. split.
  - apply H2; [exact Hr|].
    apply (walk_mono (filtered E hidden removed)); [|exact Hw].
    intros a b [Hab _]. exact Hab.
  - split.
    + destruct root; [contradiction Hne; reflexivity | reflexivity].
    + rewrite (app_removelast_last 0 Hne), Hlast, <- app_assoc.
      simpl. apply last_app_cons.
Qed.

(* ------------------------------------------------------------------------- *)
(* b. The validity test of the diagonal B-edges                               *)
(* ------------------------------------------------------------------------- *)

(* [valid3 dec l]: no window a, b, c, d of four consecutive vertices (three
   consecutive edges) satisfies [in_one_cell], decided by [dec]. *)
Fixpoint valid3 {in_one_cell : nat -> nat -> nat -> nat -> Prop}
    (dec : forall a b c d, {in_one_cell a b c d} + {~ in_one_cell a b c d})
    (l : list nat) : bool :=
  match l with
  | a :: r => match r with
              | b :: c :: d :: _ => if dec a b c d then false else valid3 dec r
              | _ => true
              end
  | [] => true
  end.

Lemma valid3_cons :
  forall P (dec : forall a b c d, {P a b c d} + {~ P a b c d}) x r,
    valid3 dec (x :: r) = true -> valid3 dec r = true.
Proof.
  intros P dec x r H.
  destruct r as [|b [|c [|d r']]]; try reflexivity.
  simpl in H. destruct (dec x b c d); [discriminate | exact H].
Qed.

(* What valid3 means: no window of the list lies in one cell. *)
Theorem valid3_spec :
  forall P (dec : forall a b c d, {P a b c d} + {~ P a b c d}) l,
    valid3 dec l = true <->
    (forall l1 a b c d l2, l = l1 ++ a :: b :: c :: d :: l2 -> ~ P a b c d).
Proof.
  intros P dec l. split.
  - intros H l1. revert l H.
    induction l1 as [|x l1 IH]; intros l H a b c d l2 Hl.
    + subst l. simpl in H. destruct (dec a b c d); [discriminate | assumption].
    + subst l. apply valid3_cons in H. exact (IH _ H a b c d l2 eq_refl).
  - induction l as [|x r IH]; intros H; [reflexivity|].
    destruct r as [|b [|c [|d r']]]; try reflexivity.
    simpl. destruct (dec x b c d) as [p|n].
    + exfalso. exact (H [] x b c d r' eq_refl p).
    + apply IH. intros l1 a b' c' d' l2 Hl.
      apply (H (x :: l1) a b' c' d' l2). rewrite Hl. reflexivity.
Qed.

(* (2) The test is closed under prefixes (and suffixes). *)
Theorem valid3_app_l :
  forall P (dec : forall a b c d, {P a b c d} + {~ P a b c d}) l1 l2,
    valid3 dec (l1 ++ l2) = true -> valid3 dec l1 = true.
Proof.
  intros P dec l1 l2 H. apply valid3_spec. intros m1 a b c d m2 Hl.
  apply (proj1 (valid3_spec P dec (l1 ++ l2)) H m1 a b c d (m2 ++ l2)).
  rewrite Hl, <- app_assoc. reflexivity.
Qed.

Theorem valid3_app_r :
  forall P (dec : forall a b c d, {P a b c d} + {~ P a b c d}) l1 l2,
    valid3 dec (l1 ++ l2) = true -> valid3 dec l2 = true.
Proof.
  intros P dec l1 l2 H. apply valid3_spec. intros m1 a b c d m2 Hl.
  apply (proj1 (valid3_spec P dec (l1 ++ l2)) H (l1 ++ m1) a b c d m2).
  rewrite Hl, <- app_assoc. reflexivity.
Qed.

(* A path whose root is invalid gives only invalid candidates: every
   candidate root ++ st spurred from it is rejected, so it needs no spur. *)
Corollary invalid_root_no_spur :
  forall P (dec : forall a b c d, {P a b c d} + {~ P a b c d}) root,
    valid3 dec root = false -> forall st, valid3 dec (root ++ st) = false.
Proof.
  intros P dec root Hroot st.
  destruct (valid3 dec (root ++ st)) eqn:H; [|reflexivity].
  apply valid3_app_l in H. rewrite H in Hroot. discriminate.
Qed.

(* The other half of the C++ test ("steps back across the section") looks
   at windows of two vertices; it is closed under prefixes too. *)
Fixpoint valid2 (ok : nat -> nat -> bool) (l : list nat) : bool :=
  match l with
  | a :: r => match r with
              | b :: _ => ok a b && valid2 ok r
              | [] => true
              end
  | [] => true
  end.

Theorem valid2_app_l :
  forall ok l1 l2, valid2 ok (l1 ++ l2) = true -> valid2 ok l1 = true.
Proof.
  intros ok l1. induction l1 as [|x r IH]; intros l2 H; [reflexivity|].
  destruct r as [|y r'].
  - reflexivity.
  - change ((x :: y :: r') ++ l2) with (x :: y :: (r' ++ l2)) in H.
    simpl in H. apply andb_prop in H. destruct H as [Hxy H].
    simpl. rewrite Hxy. simpl. apply (IH l2). exact H.
Qed.
