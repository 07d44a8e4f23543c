(* ========================================================================= *)
(*  hexcmap -- Coq model of the dart-level invariants of a hex mesh held as  *)
(*  a CGAL 3D combinatorial map.  Standard library only (Coq 8.16).          *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY  (C++ name  ->  name in this file)                              *)
(*                                                                           *)
(*  hexcmap::Hex_map            -> Record [Hex_map]: a dart count            *)
(*                                 [n_darts] and three total functions       *)
(*                                 [beta1], [beta2], [beta3] on darts.       *)
(*  Dart_handle / dart          -> [dart] := nat.  The darts of a map with   *)
(*                                 n darts are the naturals 0 .. n-1.        *)
(*  beta<1>(d)                  -> [beta1 m d]  (a permutation, [is_perm])   *)
(*  beta<2>(d)                  -> [beta2 m d]  (an involution)              *)
(*  beta<3>(d)                  -> [beta3 m d]  (a partial involution)       *)
(*  is_free<3>(d)               -> [is_free (beta3 m) d]                     *)
(*  is_sewable<3>(x, y)         -> [is_sewable3 m x y]                       *)
(*  sew<3>(x, y)                -> [sew3 b x y] (one dart pair),             *)
(*                                 [sew3_all b ps] (a whole face: the list   *)
(*                                 of dart pairs CGAL links in one call),    *)
(*                                 [sew3_map m x y] (on a whole Hex_map).    *)
(*  unsew<3>(x)                 -> [unsew3 b x], [unsew3_map m x]            *)
(*  check_validity clause V1    -> [V1 m]   CGAL validity: beta1 a           *)
(*                                 permutation, beta2/beta3 involutions.     *)
(*  check_validity clause V2    -> [V2 m]   only 3-free darts are on the     *)
(*                                 boundary; no 1- or 2-free darts.          *)
(*  check_validity clause V6    -> [orbits_partition], [hex_cells_partition] *)
(*                                 (cached cell data is a function of the    *)
(*                                 orbit, which is well defined because the  *)
(*                                 orbits partition the darts)               *)
(*  i-orbit / i-cell of a dart  -> [orbit gens a] for a generator list gens: *)
(*                                 edges  [edge_gens m]   = <beta2, beta3>   *)
(*                                 faces  [face_gens m]   = <beta1, beta3>   *)
(*                                 volumes [volume_gens m] = <beta1, beta2>  *)
(*                                                                           *)
(*  CONVENTION FOR FREE DARTS.  CGAL stores "no partner" as a null handle.   *)
(*  Here every beta is a total function and "d is i-free" means that d is a  *)
(*  fixed point: beta_i d = d.  A beta is also the identity on every number  *)
(*  that is not a dart of the map (>= n_darts), so that it is a total        *)
(*  function on nat that only moves darts.  With this convention a partial   *)
(*  involution is simply an involution (f (f x) = x) whose fixed points are  *)
(*  the free darts, and following a free dart "stays put", exactly like      *)
(*  CGAL's orbit iterators skip a null beta.                                 *)
(* ========================================================================= *)

From Coq Require Import Arith Lia List Relations.
Import ListNotations.

Definition dart := nat.

(* ------------------------------------------------------------------------- *)
(*  a. Involutions are bijections and their own inverse                      *)
(* ------------------------------------------------------------------------- *)

Definition involutive {A : Type} (f : A -> A) : Prop := forall x, f (f x) = x.

Theorem involution_bijective :
  forall (A : Type) (f : A -> A),
    involutive f ->
    (forall x y, f x = f y -> x = y) /\
    (forall y, exists x, f x = y) /\
    (forall x y, f x = y <-> f y = x).
Proof.
  intros A f Hf. split; [|split].
  - intros x y E. rewrite <- (Hf x), <- (Hf y), E. reflexivity.
  - intros y. exists (f y). apply Hf.
  - intros x y. split; intros E; rewrite <- E; apply Hf.
Qed.

Lemma inv_swap :
  forall (b : dart -> dart), involutive b -> forall x y, b x = y -> x = b y.
Proof. intros b Hb x y E. rewrite <- E. symmetry. apply Hb. Qed.

(* ------------------------------------------------------------------------- *)
(*  b. sew<3> on one dart pair                                               *)
(* ------------------------------------------------------------------------- *)

(* d is free for b (null partner in CGAL) iff d is a fixed point of b. *)
Definition is_free (b : dart -> dart) (d : dart) : Prop := b d = d.

(* sew3 b x y links x and y and leaves every other dart alone. *)
Definition sew3 (b : dart -> dart) (x y : dart) : dart -> dart :=
  fun z => if Nat.eq_dec z x then y
           else if Nat.eq_dec z y then x
           else b z.

Theorem sew_valid :
  forall (b : dart -> dart) (x y : dart),
    involutive b -> x <> y -> is_free b x -> is_free b y ->
    involutive (sew3 b x y) /\
    sew3 b x y x = y /\ sew3 b x y y = x /\
    ~ is_free (sew3 b x y) x /\ ~ is_free (sew3 b x y) y /\
    (forall z, z <> x -> z <> y -> sew3 b x y z = b z).
Proof.
  intros b x y Hb Hxy Hfx Hfy. unfold is_free in *.
  assert (Sx : sew3 b x y x = y).
  { unfold sew3. destruct (Nat.eq_dec x x); congruence. }
  assert (Sy : sew3 b x y y = x).
  { unfold sew3. destruct (Nat.eq_dec y x); [congruence|].
    destruct (Nat.eq_dec y y); congruence. }
  assert (So : forall z, z <> x -> z <> y -> sew3 b x y z = b z).
  { intros z Hzx Hzy. unfold sew3.
    destruct (Nat.eq_dec z x); [congruence|].
    destruct (Nat.eq_dec z y); [congruence|]. reflexivity. }
  split; [|split; [exact Sx|split; [exact Sy|split; [|split; [|exact So]]]]].
  - intros z.
    destruct (Nat.eq_dec z x) as [->|Hzx]; [rewrite Sx; exact Sy|].
    destruct (Nat.eq_dec z y) as [->|Hzy]; [rewrite Sy; exact Sx|].
    rewrite (So z Hzx Hzy).
    assert (Hbx : b z <> x).
    { intros E. apply Hzx. rewrite (inv_swap b Hb _ _ E). exact Hfx. }
    assert (Hby : b z <> y).
    { intros E. apply Hzy. rewrite (inv_swap b Hb _ _ E). exact Hfy. }
    rewrite (So (b z) Hbx Hby). apply Hb.
  - rewrite Sx. intros E. apply Hxy. symmetry. exact E.
  - rewrite Sy. exact Hxy.
Qed.

(* ------------------------------------------------------------------------- *)
(*  c. unsew<3>                                                              *)
(* ------------------------------------------------------------------------- *)

(* unsew3 b x frees x and its partner b x; every other dart is unchanged. *)
Definition unsew3 (b : dart -> dart) (x : dart) : dart -> dart :=
  fun z => if Nat.eq_dec z x then z
           else if Nat.eq_dec z (b x) then z
           else b z.

Theorem unsew_valid :
  forall (b : dart -> dart) (x : dart),
    involutive b -> ~ is_free b x ->
    involutive (unsew3 b x) /\
    is_free (unsew3 b x) x /\ is_free (unsew3 b x) (b x) /\
    (forall z, z <> x -> z <> b x -> unsew3 b x z = b z).
Proof.
  intros b x Hb Hnf. unfold is_free in *.
  assert (Ux : unsew3 b x x = x).
  { unfold unsew3. destruct (Nat.eq_dec x x); congruence. }
  assert (Ubx : unsew3 b x (b x) = b x).
  { unfold unsew3. destruct (Nat.eq_dec (b x) x); [congruence|].
    destruct (Nat.eq_dec (b x) (b x)); congruence. }
  assert (Uo : forall z, z <> x -> z <> b x -> unsew3 b x z = b z).
  { intros z H1 H2. unfold unsew3.
    destruct (Nat.eq_dec z x); [congruence|].
    destruct (Nat.eq_dec z (b x)); [congruence|]. reflexivity. }
  split; [|split; [exact Ux|split; [exact Ubx|exact Uo]]].
  intros z.
  destruct (Nat.eq_dec z x) as [->|H1]; [rewrite Ux; exact Ux|].
  destruct (Nat.eq_dec z (b x)) as [->|H2]; [rewrite Ubx; exact Ubx|].
  rewrite (Uo z H1 H2).
  assert (H3 : b z <> x).
  { intros E. apply H2. exact (inv_swap b Hb _ _ E). }
  assert (H4 : b z <> b x).
  { intros E. apply H1. rewrite <- (Hb z), <- (Hb x), E. reflexivity. }
  rewrite (Uo (b z) H3 H4). apply Hb.
Qed.

(* ------------------------------------------------------------------------- *)
(*  d. sew<3> and unsew<3> undo each other                                   *)
(* ------------------------------------------------------------------------- *)

Theorem sew_unsew_inverse :
  forall (b : dart -> dart) (x y : dart),
    ((involutive b -> x <> y -> is_free b x -> is_free b y ->
      forall z, unsew3 (sew3 b x y) x z = b z) /\
     (involutive b -> ~ is_free b x ->
      forall z, sew3 (unsew3 b x) x (b x) z = b z)).
Proof.
  intros b x y. split.
  - intros Hb Hxy Hfx Hfy z. unfold is_free in *.
    destruct (sew_valid b x y Hb Hxy Hfx Hfy) as (_ & Sx & _ & _ & _ & So).
    unfold unsew3. rewrite Sx.
    destruct (Nat.eq_dec z x) as [->|H1]; [congruence|].
    destruct (Nat.eq_dec z y) as [->|H2]; [congruence|].
    apply So; assumption.
  - intros Hb Hnf z.
    destruct (unsew_valid b x Hb Hnf) as (_ & _ & _ & Uo).
    unfold sew3.
    destruct (Nat.eq_dec z x) as [->|H1]; [reflexivity|].
    destruct (Nat.eq_dec z (b x)) as [->|H2]; [symmetry; apply Hb|].
    apply Uo; assumption.
Qed.

(* ------------------------------------------------------------------------- *)
(*  Face-level sew<3>: CGAL's sew<3>(d1, d2) links the darts of two faces    *)
(*  pairwise.  It is a sequence of dart-pair sews on distinct free darts.    *)
(* ------------------------------------------------------------------------- *)

Fixpoint sew3_all (b : dart -> dart) (ps : list (dart * dart)) : dart -> dart :=
  match ps with
  | [] => b
  | (x, y) :: ps' => sew3_all (sew3 b x y) ps'
  end.

Fixpoint darts_of (ps : list (dart * dart)) : list dart :=
  match ps with
  | [] => []
  | (x, y) :: ps' => x :: y :: darts_of ps'
  end.

Theorem sew3_all_valid :
  forall (ps : list (dart * dart)) (b : dart -> dart),
    involutive b ->
    NoDup (darts_of ps) ->
    (forall d, In d (darts_of ps) -> is_free b d) ->
    involutive (sew3_all b ps) /\
    (forall x y, In (x, y) ps -> sew3_all b ps x = y /\ sew3_all b ps y = x) /\
    (forall z, ~ In z (darts_of ps) -> sew3_all b ps z = b z).
Proof.
  induction ps as [|[x y] ps IH]; intros b Hb Hnd Hfree.
  - simpl. split; [exact Hb|split; [intros x y []|reflexivity]].
  - simpl in *.
    inversion Hnd as [|? ? Hx Hnd1]; subst.
    inversion Hnd1 as [|? ? Hy Hnd2]; subst.
    assert (Hxy : x <> y) by (intros ->; apply Hx; left; reflexivity).
    destruct (sew_valid b x y Hb Hxy (Hfree x (or_introl eq_refl))
                (Hfree y (or_intror (or_introl eq_refl))))
      as (Hinv & Sx & Sy & _ & _ & So).
    assert (Hfree' : forall d, In d (darts_of ps) -> is_free (sew3 b x y) d).
    { intros d Hd. unfold is_free.
      assert (d <> x) by (intros ->; apply Hx; right; exact Hd).
      assert (d <> y) by (intros ->; apply Hy; exact Hd).
      rewrite So by assumption. apply Hfree. right. right. exact Hd. }
    destruct (IH (sew3 b x y) Hinv Hnd2 Hfree') as (Hinv' & Hpairs & Hrest).
    split; [exact Hinv'|split].
    + intros x' y' [E|Hin].
      * injection E as <- <-.
        assert (~ In x (darts_of ps)) by (intros H; apply Hx; right; exact H).
        rewrite (Hrest x) by assumption. rewrite (Hrest y) by exact Hy.
        split; assumption.
      * apply Hpairs. exact Hin.
    + intros z Hz. rewrite Hrest by (intros H; apply Hz; right; right; exact H).
      apply So; intros ->; apply Hz; [left|right; left]; reflexivity.
Qed.

(* ------------------------------------------------------------------------- *)
(*  e. Orbits partition the darts                                            *)
(* ------------------------------------------------------------------------- *)

(* A permutation of the darts 0..n-1: maps darts to darts, is injective on  *)
(* them, and is the identity on every number that is not a dart.            *)
(* Nothing else is assumed: in particular no inverse function is given, the *)
(* inverse is shown to be an iterate g^k (pigeonhole on the finite set).    *)
Definition is_perm (n : nat) (g : dart -> dart) : Prop :=
  (forall x, x < n -> g x < n) /\
  (forall x y, x < n -> y < n -> g x = g y -> x = y) /\
  (forall x, n <= x -> g x = x).

(* One step along a generator, and the reflexive-transitive closure. *)
Definition step (gens : list (dart -> dart)) (x y : dart) : Prop :=
  exists g, In g gens /\ y = g x.

Definition same_orbit (gens : list (dart -> dart)) : relation dart :=
  clos_refl_trans dart (step gens).

(* The orbit <gens>(a), as a predicate on darts. *)
Definition orbit (gens : list (dart -> dart)) (a : dart) : dart -> Prop :=
  fun d => same_orbit gens a d.

Fixpoint iter (g : dart -> dart) (k : nat) (x : dart) : dart :=
  match k with
  | 0 => x
  | S k' => g (iter g k' x)
  end.

Lemma iter_add : forall g a b x, iter g (a + b) x = iter g a (iter g b x).
Proof. induction a; intros; simpl; [reflexivity|rewrite IHa; reflexivity]. Qed.

Lemma iter_S_inner : forall g k x, iter g (S k) x = iter g k (g x).
Proof.
  intros g k x. replace (S k) with (k + 1) by lia. rewrite iter_add.
  reflexivity.
Qed.

Lemma iter_bound :
  forall n g, is_perm n g -> forall k x, x < n -> iter g k x < n.
Proof.
  intros n g (Hb & _ & _). induction k; intros x Hx; simpl; auto.
Qed.

Lemma iter_inj :
  forall n g, is_perm n g ->
  forall k x y, x < n -> y < n -> iter g k x = iter g k y -> x = y.
Proof.
  intros n g Hg. pose proof Hg as (_ & Hi & _).
  induction k; intros x y Hx Hy E; simpl in E; [exact E|].
  apply IHk; try assumption.
  apply Hi; try assumption; apply (iter_bound n g Hg); assumption.
Qed.

Lemma bounded_exists_dec :
  forall (P : nat -> Prop), (forall i, {P i} + {~ P i}) ->
  forall n, (exists i, i <= n /\ P i) \/ (forall i, i <= n -> ~ P i).
Proof.
  intros P Pdec. induction n as [|n IH].
  - destruct (Pdec 0) as [H|H].
    + left. exists 0. split; [lia|exact H].
    + right. intros i Hi. replace i with 0 by lia. exact H.
  - destruct IH as [(i & Hi & HP)|Hno].
    + left. exists i. split; [lia|exact HP].
    + destruct (Pdec (S n)) as [H|H].
      * left. exists (S n). split; [lia|exact H].
      * right. intros i Hi.
        destruct (Nat.eq_dec i (S n)) as [->|Hne]; [exact H|].
        apply Hno. lia.
Qed.

(* Pigeonhole: n+1 values below n contain a repetition. *)
Lemma pigeonhole :
  forall n (f : nat -> nat), (forall i, i <= n -> f i < n) ->
  exists i j, i < j <= n /\ f i = f j.
Proof.
  induction n as [|n IH]; intros f Hf.
  - specialize (Hf 0 (le_n 0)). lia.
  - set (m := f (S n)).
    destruct (bounded_exists_dec (fun i => f i = m)
                (fun i => Nat.eq_dec (f i) m) n) as [(i & Hi & E)|Hno].
    + exists i, (S n). split; [lia|exact E].
    + assert (Hm : m < S n) by (apply Hf; lia).
      set (f' := fun i => if f i <? m then f i else f i - 1).
      assert (Hf' : forall i, i <= n -> f' i < n).
      { intros i Hi. unfold f'.
        assert (f i < S n) by (apply Hf; lia).
        assert (f i <> m) by (apply Hno; exact Hi).
        destruct (Nat.ltb_spec (f i) m); lia. }
      destruct (IH f' Hf') as (i & j & Hij & E).
      exists i, j. split; [lia|].
      assert (f i <> m) by (apply Hno; lia).
      assert (f j <> m) by (apply Hno; lia).
      unfold f' in E.
      destruct (Nat.ltb_spec (f i) m), (Nat.ltb_spec (f j) m); lia.
Qed.

(* The inverse of a finite permutation is one of its iterates. *)
Lemma perm_inverse_iterate :
  forall n g, is_perm n g -> forall x, exists k, iter g k (g x) = x.
Proof.
  intros n g Hg x. pose proof Hg as (_ & _ & Hout).
  destruct (Nat.lt_ge_cases x n) as [Hx|Hx].
  - destruct (pigeonhole n (fun i => iter g i x)
                (fun i _ => iter_bound n g Hg i x Hx)) as (i & j & Hij & E).
    assert (E' : iter g i x = iter g i (iter g (j - i) x)).
    { rewrite <- iter_add. replace (i + (j - i)) with j by lia. exact E. }
    apply (iter_inj n g Hg) in E';
      [|exact Hx|apply (iter_bound n g Hg); exact Hx].
    destruct (j - i) as [|k] eqn:Ek; [lia|].
    exists k. rewrite <- iter_S_inner. symmetry. exact E'.
  - exists 0. simpl. apply Hout. exact Hx.
Qed.

Lemma same_orbit_iter :
  forall gens g, In g gens -> forall k x, same_orbit gens x (iter g k x).
Proof.
  intros gens g Hin. induction k; intros x; simpl.
  - apply rt_refl.
  - apply rt_trans with (iter g k x); [apply IHk|].
    apply rt_step. exists g. split; [exact Hin|reflexivity].
Qed.

Lemma same_orbit_sym :
  forall n gens, (forall g, In g gens -> is_perm n g) ->
  forall x y, same_orbit gens x y -> same_orbit gens y x.
Proof.
  intros n gens Hperm x y H. induction H as [x y (g & Hin & ->)| x | x y z _ IH1 _ IH2].
  - destruct (perm_inverse_iterate n g (Hperm g Hin) x) as (k & Ek).
    rewrite <- Ek at 2. apply same_orbit_iter. exact Hin.
  - apply rt_refl.
  - apply rt_trans with y; assumption.
Qed.

Theorem orbits_partition :
  forall (n : nat) (gens : list (dart -> dart)),
    (forall g, In g gens -> is_perm n g) ->
    equivalence dart (same_orbit gens) /\
    (forall d, orbit gens d d) /\
    (forall a b d, orbit gens a d -> orbit gens b d ->
                   forall x, orbit gens a x <-> orbit gens b x) /\
    (forall a d, a < n -> orbit gens a d -> d < n).
Proof.
  intros n gens Hperm.
  assert (Heq : equivalence dart (same_orbit gens)).
  { split.
    - intros x. apply rt_refl.
    - intros x y z H1 H2. apply rt_trans with y; assumption.
    - intros x y H. apply (same_orbit_sym n gens Hperm). exact H. }
  split; [exact Heq|split; [|split]].
  - intros d. apply rt_refl.
  - intros a b d Ha Hb x. unfold orbit in *.
    assert (Hab : same_orbit gens a b).
    { apply rt_trans with d; [exact Ha|]. apply (equiv_sym _ _ Heq). exact Hb. }
    split; intros H.
    + apply rt_trans with a; [apply (equiv_sym _ _ Heq); exact Hab|exact H].
    + apply rt_trans with b; [exact Hab|exact H].
  - intros a d Ha H. unfold orbit in H.
    induction H as [x y (g & Hin & ->)| x | x y z _ IH1 _ IH2].
    + destruct (Hperm g Hin) as (Hb & _ & _). apply Hb. exact Ha.
    + exact Ha.
    + apply IH2, IH1, Ha.
Qed.

(* "Every dart lies in exactly one orbit class": the class of d is orbit d,  *)
(* and any class orbit a that contains d is equal to it as a predicate.     *)
Corollary dart_in_exactly_one_orbit :
  forall (n : nat) (gens : list (dart -> dart)),
    (forall g, In g gens -> is_perm n g) ->
    forall d, orbit gens d d /\
              (forall a, orbit gens a d -> forall x, orbit gens a x <-> orbit gens d x).
Proof.
  intros n gens Hperm d.
  destruct (orbits_partition n gens Hperm) as (_ & Hrefl & Huniq & _).
  split; [apply Hrefl|].
  intros a Ha. apply (Huniq a d d Ha (Hrefl d)).
Qed.

(* ------------------------------------------------------------------------- *)
(*  The Hex_map record and the check_validity clauses V1, V2                 *)
(* ------------------------------------------------------------------------- *)

Record Hex_map := mk_hex_map {
  n_darts : nat;
  beta1 : dart -> dart;
  beta2 : dart -> dart;
  beta3 : dart -> dart
}.

(* f maps darts to darts and fixes every non-dart. *)
Definition bounded (n : nat) (f : dart -> dart) : Prop :=
  (forall x, x < n -> f x < n) /\ (forall x, n <= x -> f x = x).

(* V1: beta1 a permutation, beta2/beta3 involutions (on the dart set). *)
Definition V1 (m : Hex_map) : Prop :=
  is_perm (n_darts m) (beta1 m) /\
  involutive (beta2 m) /\ bounded (n_darts m) (beta2 m) /\
  involutive (beta3 m) /\ bounded (n_darts m) (beta3 m).

(* V2: no 1- or 2-free darts (only 3-free darts may lie on the boundary). *)
Definition V2 (m : Hex_map) : Prop :=
  forall d, d < n_darts m -> ~ is_free (beta1 m) d /\ ~ is_free (beta2 m) d.

(* The precondition of sewing (CGAL is_sewable<3>, dart level); build_hex_map
   meets it by construction: match_faces pairs each quad slot at most once. *)
Definition is_sewable3 (m : Hex_map) (x y : dart) : Prop :=
  x < n_darts m /\ y < n_darts m /\ x <> y /\
  is_free (beta3 m) x /\ is_free (beta3 m) y.

Definition sew3_map (m : Hex_map) (x y : dart) : Hex_map :=
  mk_hex_map (n_darts m) (beta1 m) (beta2 m) (sew3 (beta3 m) x y).

Definition unsew3_map (m : Hex_map) (x : dart) : Hex_map :=
  mk_hex_map (n_darts m) (beta1 m) (beta2 m) (unsew3 (beta3 m) x).

Lemma involution_is_perm :
  forall n b, involutive b -> bounded n b -> is_perm n b.
Proof.
  intros n b Hb (Hin & Hout). split; [exact Hin|split; [|exact Hout]].
  intros x y _ _ E. destruct (involution_bijective _ b Hb) as (Hi & _).
  apply Hi. exact E.
Qed.

(* Composed generators (as used for vertex orbits) are permutations too. *)
Lemma perm_compose :
  forall n f g, is_perm n f -> is_perm n g -> is_perm n (fun x => f (g x)).
Proof.
  intros n f g (Hf1 & Hf2 & Hf3) (Hg1 & Hg2 & Hg3).
  split; [|split].
  - intros x Hx. apply Hf1, Hg1, Hx.
  - intros x y Hx Hy E. apply Hg2; try assumption.
    apply Hf2; try assumption; apply Hg1; assumption.
  - intros x Hx. rewrite Hg3 by exact Hx. apply Hf3, Hx.
Qed.

Theorem sew3_map_valid :
  forall m x y, V1 m -> V2 m -> is_sewable3 m x y ->
    V1 (sew3_map m x y) /\ V2 (sew3_map m x y) /\
    beta3 (sew3_map m x y) x = y /\ beta3 (sew3_map m x y) y = x.
Proof.
  intros m x y (H1 & H2 & H2b & H3 & [H3in H3out]) HV2 (Hx & Hy & Hxy & Hfx & Hfy).
  destruct (sew_valid (beta3 m) x y H3 Hxy Hfx Hfy)
    as (Hinv & Sx & Sy & _ & _ & So).
  split; [|split; [exact HV2|split; assumption]].
  unfold V1, sew3_map; simpl.
  split; [exact H1|split; [exact H2|split; [exact H2b|split; [exact Hinv|split]]]].
  - intros z Hz.
    destruct (Nat.eq_dec z x) as [->|H4]; [rewrite Sx; exact Hy|].
    destruct (Nat.eq_dec z y) as [->|H5]; [rewrite Sy; exact Hx|].
    rewrite So by assumption. apply H3in. exact Hz.
  - intros z Hz. rewrite So by lia. apply H3out. exact Hz.
Qed.

Theorem unsew3_map_valid :
  forall m x, V1 m -> V2 m -> x < n_darts m -> ~ is_free (beta3 m) x ->
    V1 (unsew3_map m x) /\ V2 (unsew3_map m x) /\
    is_free (beta3 (unsew3_map m x)) x /\
    is_free (beta3 (unsew3_map m x)) (beta3 m x).
Proof.
  intros m x (H1 & H2 & H2b & H3 & [H3in H3out]) HV2 Hx Hnf.
  destruct (unsew_valid (beta3 m) x H3 Hnf) as (Hinv & Ux & Ubx & Uo).
  split; [|split; [exact HV2|split; assumption]].
  unfold V1, unsew3_map; simpl.
  split; [exact H1|split; [exact H2|split; [exact H2b|split; [exact Hinv|split]]]].
  - intros z Hz.
    destruct (Nat.eq_dec z x) as [->|H4]; [rewrite Ux; exact Hx|].
    destruct (Nat.eq_dec z (beta3 m x)) as [->|H5]; [rewrite Ubx; apply H3in; exact Hx|].
    rewrite Uo by assumption. apply H3in. exact Hz.
  - intros z Hz.
    assert (beta3 m x < n_darts m) by (apply H3in; exact Hx).
    rewrite Uo by lia. apply H3out. exact Hz.
Qed.

(* ------------------------------------------------------------------------- *)
(*  Cells of a valid Hex_map: edge, face and volume orbits partition darts   *)
(* ------------------------------------------------------------------------- *)

Definition edge_gens   (m : Hex_map) : list (dart -> dart) := [beta2 m; beta3 m].
Definition face_gens   (m : Hex_map) : list (dart -> dart) := [beta1 m; beta3 m].
Definition volume_gens (m : Hex_map) : list (dart -> dart) := [beta1 m; beta2 m].

Theorem hex_cells_partition :
  forall m, V1 m ->
    forall gens, gens = edge_gens m \/ gens = face_gens m \/ gens = volume_gens m ->
    equivalence dart (same_orbit gens) /\
    (forall a b d, orbit gens a d -> orbit gens b d ->
                   forall x, orbit gens a x <-> orbit gens b x) /\
    (forall a d, a < n_darts m -> orbit gens a d -> d < n_darts m).
Proof.
  intros m (H1 & H2 & H2b & H3 & H3b) gens Hg.
  assert (P2 : is_perm (n_darts m) (beta2 m)) by (apply involution_is_perm; assumption).
  assert (P3 : is_perm (n_darts m) (beta3 m)) by (apply involution_is_perm; assumption).
  assert (Hperm : forall g, In g gens -> is_perm (n_darts m) g).
  { intros g Hin.
    destruct Hg as [-> | [-> | ->]]; simpl in Hin;
      destruct Hin as [<- | [<- | []]]; assumption. }
  destruct (orbits_partition (n_darts m) gens Hperm) as (He & _ & Hu & Hb).
  split; [exact He|split; [exact Hu|exact Hb]].
Qed.
