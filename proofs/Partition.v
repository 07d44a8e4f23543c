(* ========================================================================= *)
(*  hexcmap -- Coq model of the base-complex partition: the classes of hexes *)
(*  that the flood fill of extract_base_complex computes, the darts of a    *)
(*  block, and the 24 darts of a block hexahedron.  Standard library only   *)
(*  (Coq 8.16).                                                              *)
(* ========================================================================= *)
(*                                                                           *)
(*  GLOSSARY  (C++ name  ->  name in this file)                              *)
(*                                                                           *)
(*  hex id 0 .. nh-1            -> a natural h < n                           *)
(*  quad side 6 hex + f not     -> [open_adj h1 h2]: h2 is the hex across a  *)
(*    stopped (quad_flags has     quad of h1 that is neither boundary nor on *)
(*    none of the `stop` bits)    a separation (or cut) surface.  Assumed    *)
(*                                symmetric ([symmetric_adj]): mark_quad     *)
(*                                sets a flag on both sides of a quad.       *)
(*  one step of `flood`         -> [flood_step n open_adj h1 h2]             *)
(*    (base_complex.cpp: pop hex,                                            *)
(*    push g.hex(g.b3(24 hex+4f)))                                           *)
(*  a flood class (component,   -> [same_component n open_adj]: the          *)
(*    Base_complex::hex_component reflexive-transitive closure of the step;  *)
(*    before cuts, hex_block      with [symmetric_adj] it is the reflexive-  *)
(*    after them)                 symmetric-transitive closure             *)
(*                                ([same_component_rst]).                    *)
(*  the class of hex a          -> [component n open_adj a] (a predicate)    *)
(*  label[] filled by `flood`   -> [label : nat -> nat]                      *)
(*  Base_complex::hex_block     -> [block_of_hex : nat -> nat]               *)
(*  H dart in index form        -> [dart_index h s] = 24 h + s, s < 24       *)
(*    (Base_complex::h_beta3,                                                *)
(*    index_of, Hex_index_view::hex)                                         *)
(*  block of an H dart          -> [block_of_dart block_of_hex d]            *)
(*                                = block_of_hex (d / 24)                    *)
(*  B dart of a block           -> [slot_dart f i] = 4 f + i: position i < 4 *)
(*    hexahedron (Dart_data::slot)  of the beta1 cycle of quad f < 6, the    *)
(*                                C++ numbering (cmap/local_hex.h).          *)
(*  invariant B4 of             -> [flood_partition], [darts_in_one_block]   *)
(*    check_base_complex                                                     *)
(*  check_validity V4 on bc.map -> [block_darts_bijection]                   *)
(*    (via invariant B1)                                                     *)
(* ========================================================================= *)

From Coq Require Import Arith Lia Relations.

(* ------------------------------------------------------------------------- *)
(*  a. The flood relation and its classes                                    *)
(* ------------------------------------------------------------------------- *)

Definition symmetric_adj (open_adj : nat -> nat -> Prop) : Prop :=
  forall x y, open_adj x y -> open_adj y x.

(* One step of the flood: from hex x to the hex y across an open quad.  Both *)
(* ends are hexes: the flood never leaves 0 .. n-1.                          *)
Definition flood_step (n : nat) (open_adj : nat -> nat -> Prop) (x y : nat) : Prop :=
  x < n /\ y < n /\ open_adj x y.

(* Hexes reached by the flood from x: the reflexive-transitive closure.     *)
Definition same_component (n : nat) (open_adj : nat -> nat -> Prop) : relation nat :=
  clos_refl_trans nat (flood_step n open_adj).

(* The class of hex a, as a predicate on hexes. *)
Definition component (n : nat) (open_adj : nat -> nat -> Prop) (a : nat) : nat -> Prop :=
  fun h => same_component n open_adj a h.

Lemma same_component_sym :
  forall n open_adj, symmetric_adj open_adj ->
  forall x y, same_component n open_adj x y -> same_component n open_adj y x.
Proof.
  intros n adj Hsym x y H.
  induction H as [x y (Hx & Hy & A)| x | x y z _ IH1 _ IH2].
  - apply rt_step. split; [exact Hy|split; [exact Hx|apply Hsym; exact A]].
  - apply rt_refl.
  - apply rt_trans with y; assumption.
Qed.

(* With a symmetric adjacency the closure is the reflexive-symmetric-        *)
(* transitive closure of the step: the flood reaches exactly the hexes      *)
(* connected to the seed by open quads, whichever way they are crossed.     *)
Lemma same_component_rst :
  forall n open_adj, symmetric_adj open_adj ->
  forall x y, same_component n open_adj x y <->
              clos_refl_sym_trans nat (flood_step n open_adj) x y.
Proof.
  intros n adj Hsym x y. split; intros H.
  - apply clos_rt_clos_rst. exact H.
  - induction H as [x y S| x | x y _ IH | x y z _ IH1 _ IH2].
    + apply rt_step. exact S.
    + apply rt_refl.
    + apply (same_component_sym n adj Hsym). exact IH.
    + apply rt_trans with y; assumption.
Qed.

(* A class that contains a hex contains only hexes; a non-hex x >= n is     *)
(* related to itself only.                                                  *)
Lemma same_component_bounded :
  forall n open_adj x y, same_component n open_adj x y ->
    x = y \/ (x < n /\ y < n).
Proof.
  intros n adj x y H.
  induction H as [x y (Hx & Hy & _)| x | x y z _ IH1 _ IH2].
  - right. split; assumption.
  - left. reflexivity.
  - destruct IH1 as [<-|(Hx & Hy)]; destruct IH2 as [<-|(Hy' & Hz)].
    + left. reflexivity.
    + right. split; assumption.
    + right. split; assumption.
    + right. split; assumption.
Qed.

Theorem flood_partition :
  forall (n : nat) (open_adj : nat -> nat -> Prop),
    symmetric_adj open_adj ->
    equivalence nat (same_component n open_adj) /\
    (forall h, component n open_adj h h) /\
    (forall a b h, component n open_adj a h -> component n open_adj b h ->
                   forall x, component n open_adj a x <-> component n open_adj b x) /\
    (forall a h, a < n -> component n open_adj a h -> h < n).
Proof.
  intros n adj Hsym.
  assert (Heq : equivalence nat (same_component n adj)).
  { split.
    - intros x. apply rt_refl.
    - intros x y z H1 H2. apply rt_trans with y; assumption.
    - intros x y H. apply (same_component_sym n adj Hsym). exact H. }
  split; [exact Heq|split; [|split]].
  - intros h. apply rt_refl.
  - intros a b h Ha Hb x. unfold component in *.
    assert (Hab : same_component n adj a b).
    { apply rt_trans with h; [exact Ha|]. apply (equiv_sym _ _ Heq). exact Hb. }
    split; intros H.
    + apply rt_trans with a; [apply (equiv_sym _ _ Heq); exact Hab|exact H].
    + apply rt_trans with b; [exact Hab|exact H].
  - intros a h Ha H. unfold component in H.
    destruct (same_component_bounded n adj a h H) as [<-|(_ & Hh)];
      assumption.
Qed.

(* "Every hex lies in exactly one class": the class of h is component h,    *)
(* and any class component a that contains h is equal to it as a predicate. *)
Corollary hex_in_exactly_one_component :
  forall (n : nat) (open_adj : nat -> nat -> Prop),
    symmetric_adj open_adj ->
    forall h, component n open_adj h h /\
              (forall a, component n open_adj a h ->
                         forall x, component n open_adj a x <-> component n open_adj h x).
Proof.
  intros n adj Hsym h.
  destruct (flood_partition n adj Hsym) as (_ & Hrefl & Huniq & _).
  split; [apply Hrefl|].
  intros a Ha. apply (Huniq a h h Ha (Hrefl h)).
Qed.

(* ------------------------------------------------------------------------- *)
(*  b. A flood labelling induces exactly the partition                       *)
(* ------------------------------------------------------------------------- *)

(* What `flood` guarantees of label[]: (a) it pushes every open neighbour   *)
(* of a popped hex with the current label, so hexes adjacent across an open *)
(* quad get equal labels; (b) every hex carrying label c was pushed from     *)
(* the seed of class c, so hexes with equal labels are connected.           *)
Theorem flood_labels :
  forall (n : nat) (open_adj : nat -> nat -> Prop) (label : nat -> nat),
    (forall h1 h2, h1 < n -> h2 < n -> open_adj h1 h2 -> label h1 = label h2) ->
    (forall h1 h2, h1 < n -> h2 < n -> label h1 = label h2 ->
                   same_component n open_adj h1 h2) ->
    forall h1 h2, h1 < n -> h2 < n ->
      (label h1 = label h2 <-> same_component n open_adj h1 h2).
Proof.
  intros n adj label Hadj Hconn h1 h2 H1 H2. split.
  - apply Hconn; assumption.
  - intros H. clear H1 H2.
    induction H as [x y (Hx & Hy & A)| x | x y z _ IH1 _ IH2].
    + apply Hadj; assumption.
    + reflexivity.
    + rewrite IH1. exact IH2.
Qed.

(* The same, class by class: the hexes with the label of hex a are exactly  *)
(* the class of a (the symmetry of open_adj is not even needed here).       *)
Corollary label_classes_are_components :
  forall (n : nat) (open_adj : nat -> nat -> Prop) (label : nat -> nat),
    (forall h1 h2, h1 < n -> h2 < n -> open_adj h1 h2 -> label h1 = label h2) ->
    (forall h1 h2, h1 < n -> h2 < n -> label h1 = label h2 ->
                   same_component n open_adj h1 h2) ->
    forall a h, a < n -> h < n ->
      (label h = label a <-> component n open_adj a h).
Proof.
  intros n adj label Hadj Hconn a h Ha Hh. unfold component.
  rewrite <- (flood_labels n adj label Hadj Hconn a h Ha Hh).
  split; intros E; symmetry; exact E.
Qed.

(* ------------------------------------------------------------------------- *)
(*  c. Quotient and remainder: (q, r) |-> k q + r                            *)
(* ------------------------------------------------------------------------- *)

(* For k > 0, (q, r) |-> k q + r is a bijection from {q < m} x {r < k} onto  *)
(* {d < k m}, with inverse d |-> (d / k, d mod k).                           *)
Lemma div_mod_bijection :
  forall k m, 0 < k ->
    (forall q r, q < m -> r < k ->
       k * q + r < k * m /\ (k * q + r) / k = q /\ (k * q + r) mod k = r) /\
    (forall d, d < k * m ->
       d / k < m /\ d mod k < k /\ k * (d / k) + d mod k = d).
Proof.
  intros k m Hk. split.
  - intros q r Hq Hr. split; [|split].
    + nia.
    + rewrite Nat.mul_comm, Nat.div_add_l by lia.
      rewrite Nat.div_small by exact Hr. lia.
    + rewrite Nat.mul_comm, Nat.add_comm, Nat.mod_add by lia.
      apply Nat.mod_small. exact Hr.
  - intros d Hd. split; [|split].
    + apply Nat.div_lt_upper_bound; lia.
    + apply Nat.mod_upper_bound. lia.
    + symmetry. apply Nat.div_mod. lia.
Qed.

(* ------------------------------------------------------------------------- *)
(*  d. Every H dart lies in exactly one block                                *)
(* ------------------------------------------------------------------------- *)

(* Index form of H: dart (hex h, slot s) is 24 h + s (Base_complex::h_beta3). *)
Definition dart_index (h s : nat) : nat := 24 * h + s.
Definition dart_hex (d : nat) : nat := d / 24.
Definition dart_slot (d : nat) : nat := d mod 24.

Definition block_of_dart (block_of_hex : nat -> nat) (d : nat) : nat :=
  block_of_hex (dart_hex d).

(* d is a dart of block b. *)
Definition in_block (block_of_hex : nat -> nat) (b d : nat) : Prop :=
  block_of_dart block_of_hex d = b.

Theorem darts_in_one_block :
  forall (n : nat) (block_of_hex : nat -> nat),
    (* every dart's hex is a hex, and the dart lies in exactly one block *)
    (forall d, d < 24 * n ->
       dart_hex d < n /\
       (forall b1 b2, block_of_dart block_of_hex d = b1 ->
                      block_of_dart block_of_hex d = b2 -> b1 = b2) /\
       (exists! b, in_block block_of_hex b d)) /\
    (* the darts of block b are the 24 slots of the hexes labelled b *)
    (forall b d, d < 24 * n ->
       (in_block block_of_hex b d <->
        exists h s, h < n /\ s < 24 /\ block_of_hex h = b /\ d = dart_index h s)) /\
    (* d |-> (d / 24, d mod 24) and (h, s) |-> 24 h + s are inverse bijections *)
    (forall d, d < 24 * n ->
       dart_hex d < n /\ dart_slot d < 24 /\
       dart_index (dart_hex d) (dart_slot d) = d) /\
    (forall h s, h < n -> s < 24 ->
       dart_index h s < 24 * n /\
       dart_hex (dart_index h s) = h /\ dart_slot (dart_index h s) = s).
Proof.
  intros n boh.
  destruct (div_mod_bijection 24 n ltac:(lia)) as (Hto & Hof).
  unfold in_block, block_of_dart, dart_index, dart_hex, dart_slot.
  split; [|split; [|split]].
  - intros d Hd. destruct (Hof d Hd) as (Hh & _ & _).
    split; [exact Hh|split].
    + intros b1 b2 <- <-. reflexivity.
    + exists (boh (d / 24)). split; [reflexivity|].
      intros b E. exact E.
  - intros b d Hd. split.
    + intros E. destruct (Hof d Hd) as (Hh & Hs & Hdm).
      exists (d / 24), (d mod 24).
      split; [exact Hh|split; [exact Hs|split; [exact E|symmetry; exact Hdm]]].
    + intros (h & s & Hh & Hs & E & ->).
      destruct (Hto h s Hh Hs) as (_ & Hq & _). rewrite Hq. exact E.
  - exact Hof.
  - exact Hto.
Qed.

(* ------------------------------------------------------------------------- *)
(*  e. The 24 darts of a block hexahedron: 8 corners x 3 local frames        *)
(* ------------------------------------------------------------------------- *)

(* The block map B has one combinatorial hexahedron per block, whatever its *)
(* size a x b x c: its darts do not depend on the grid of hexes inside.     *)
(* The C++ numbering of the 24 darts of a hexahedron (cmap/local_hex.h):
   slot 4 f + i is position i of the beta1 cycle of quad f. *)
Definition slot_dart (f i : nat) : nat := 4 * f + i.

Theorem block_darts_bijection :
  (forall f i, f < 6 -> i < 4 ->
     slot_dart f i < 24 /\
     slot_dart f i / 4 = f /\ slot_dart f i mod 4 = i) /\
  (forall d, d < 24 ->
     d / 4 < 6 /\ d mod 4 < 4 /\ slot_dart (d / 4) (d mod 4) = d) /\
  (forall f i f' i', f < 6 -> i < 4 -> f' < 6 -> i' < 4 ->
     slot_dart f i = slot_dart f' i' -> f = f' /\ i = i').
Proof.
  destruct (div_mod_bijection 4 6 ltac:(lia)) as (Hto & Hof).
  unfold slot_dart.
  split; [|split].
  - intros f i Hf Hi. exact (Hto f i Hf Hi).
  - intros d Hd. exact (Hof d Hd).
  - intros f i f' i' Hf Hi Hf' Hi' E.
    destruct (Hto f i Hf Hi) as (_ & Hq & Hr).
    destruct (Hto f' i' Hf' Hi') as (_ & Hq' & Hr').
    rewrite E in Hq, Hr. split; [rewrite <- Hq; exact Hq'|rewrite <- Hr; exact Hr'].
Qed.
