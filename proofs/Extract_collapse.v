(* Extraction of the collapse model (Sheet_collapse.v) to OCaml, for the
   differential test tests/proofs/diff_collapse.ml, with the tally of a sheet
   and the generic condition of Sheet_euler.v (sheet_tally, generic_sheet).  nat is extracted to
   OCaml's int (ExtrOcamlNatInt: the darts of the tests are far below
   max_int), Nat.div, Nat.modulo and Nat.sub to machine arithmetic; nothing else is
   changed.  coqc writes sheet_collapse_model.ml
   and .mli in the directory it runs in (check.sh: its temporary copy). *)
From Coq Require Import Arith Extraction ExtrOcamlBasic ExtrOcamlNatInt.
From Hexcmap Require Import Sheet_collapse Sheet_euler.

Extraction Language OCaml.
(* Nat.div, Nat.modulo and Nat.sub as machine arithmetic, with Coq's values
   at the edges (x / 0 = 0, x mod 0 = x, truncated subtraction);
   ExtrOcamlNatInt leaves them as unary recursion. *)
Extract Constant Nat.div => "(fun n m -> if m = 0 then 0 else n / m)".
Extract Constant Nat.modulo => "(fun n m -> if m = 0 then n else n mod m)".
Extract Constant Nat.sub => "(fun n m -> Stdlib.max 0 (n - m))".
Extraction "sheet_collapse_model.ml" collapse check_hex_map sheet_class vertex_rep edge_rep
  sheet_tally generic_sheet vertex_classes_connectedb edge_classes_connectedb euler_check checked_collapse.
