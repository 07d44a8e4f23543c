(* diff_collapse -- the Coq model of sheet collapse (proofs/Sheet_collapse.v,
   extracted to sheet_collapse_model.ml) against hexcmap::collapse_sheet, on
   the cases tests/proofs/export_collapse.cpp writes.

   Per case the model reads the map before (24 hex + slot) and the edge dart
   only, and computes its own collapse; that result must be isomorphic (as a
   map: beta1, beta2, beta3, free darts) to the map the code left, or both
   must refuse, for the same reason.  Compared: the bare contractions
   (collapse_sheet_unchecked) always, and collapse_sheet when it is done.
   collapse_sheet may roll back for a check the model leaves out (the
   singularity signature, the arrays writing back); those cases are counted.
   A rollback for a check the model's theorems cover (validity, the hex
   count) is a failure.  Also checked on every case the model collapses
   (proofs/Sheet_euler.v): the cell counts V, E, F after are the ones the
   tally of the sheet predicts (cells_as_predicted: the untouched cells and
   the merged classes that keep a dart outside the sheet), and generic_sheet
   holds exactly when the Euler characteristic is kept, wherever no merged
   vertex or edge class splits; either failing is a mismatch.
   checked_collapse (proofs/Sheet_euler.v, its chi theorem in Sheet_cells.v)
   must refuse exactly where collapse_sheet rolls back for chi; the last
   case, the slit map, must be one of them.  Exit 0 when every case agrees,
   1 otherwise.
   Usage: diff_collapse cases.txt [--verbose] *)

module M = Sheet_collapse_model

type cmap_arrays = { n : int; b : int array array (* b.(i-1).(x), -1 free *) }

let fail_count = ref 0
let same_numbering = ref 0 and other_numbering = ref 0
let verbose = ref false

let words line = List.filter (fun s -> s <> "") (String.split_on_char ' ' line)

let read_map ic header =
  match words header with
  | _ :: n :: _ ->
      let n = int_of_string n in
      let row () =
        let ws = Array.of_list (List.map int_of_string (words (input_line ic))) in
        if Array.length ws <> n then failwith "bad row length";
        ws
      in
      let b1 = row () in
      let b2 = row () in
      let b3 = row () in
      { n; b = [| b1; b2; b3 |] }
  | _ -> failwith ("bad map header: " ^ header)

let model_of (a : cmap_arrays) : M.cmap =
  let f i x = if x >= 0 && x < a.n && a.b.(i).(x) >= 0 then a.b.(i).(x) else x in
  { M.n_darts = a.n; live = (fun x -> x >= 0 && x < a.n); beta1 = f 0; beta2 = f 1; beta3 = f 2 }

(* The live darts of a model map, compacted in increasing order. *)
let arrays_of (m : M.cmap) : cmap_arrays =
  let live = List.filter m.M.live (List.init m.M.n_darts (fun x -> x)) in
  let n = List.length live in
  let index = Hashtbl.create (2 * n + 1) in
  List.iteri (fun i x -> Hashtbl.replace index x i) live;
  let b = Array.init 3 (fun _ -> Array.make n (-1)) in
  let beta = [| m.M.beta1; m.M.beta2; m.M.beta3 |] in
  List.iteri (fun i x ->
      for k = 0 to 2 do
        let y = beta.(k) x in
        if y <> x then
          b.(k).(i) <- (match Hashtbl.find_opt index y with Some j -> j | None -> -2 (* a dead dart *))
      done) live;
  { n; b }

(* Isomorphism of two maps: per connected component of a, a start dart
   matched to some dart of b, extended by BFS along the three betas. *)
let isomorphic (a : cmap_arrays) (b : cmap_arrays) : bool =
  if a.n <> b.n then false
  else begin
    let phi = Array.make a.n (-1) and used = Array.make b.n false in
    let try_match a0 b0 =
      let assigned = ref [] in
      let ok = ref true in
      let queue = Queue.create () in
      let assign x y =
        if phi.(x) = -1 && not used.(y) then begin
          phi.(x) <- y; used.(y) <- true; assigned := x :: !assigned; Queue.add x queue
        end else if phi.(x) <> y then ok := false
      in
      assign a0 b0;
      while !ok && not (Queue.is_empty queue) do
        let x = Queue.pop queue in
        let y = phi.(x) in
        for k = 0 to 2 do
          let x' = a.b.(k).(x) and y' = b.b.(k).(y) in
          if !ok then
            if x' < 0 || y' < 0 then (if x' <> y' then ok := false) else assign x' y'
        done
      done;
      if not !ok then List.iter (fun x -> used.(phi.(x)) <- false; phi.(x) <- -1) !assigned;
      !ok
    in
    let result = ref true in
    for x = 0 to a.n - 1 do
      if !result && phi.(x) = -1 then begin
        (* the same index first: the two numberings agree when both keep the
           order of the surviving hexes *)
        let found = ref (x < b.n && not used.(x) && try_match x x) in
        if !found then incr same_numbering else incr other_numbering;
        let y = ref 0 in
        while not !found && !y < b.n do
          if not used.(!y) then found := try_match x !y;
          incr y
        done;
        if not !found then result := false
      end
    done;
    !result
  end

(* The cell counts V, E, F, C of a compacted map (cells as orbits, as
   count_cells counts them). *)
let cells (a : cmap_arrays) : int * int * int * int =
  let n = a.n in
  let b k x = a.b.(k).(x) in
  let b0 x = let rec go y = if b 0 y = x then y else go (b 0 y) in go x in
  let count gens =
    let seen = Array.make n false and cells = ref 0 in
    for s = 0 to n - 1 do
      if not seen.(s) then begin
        incr cells;
        let stack = ref [ s ] in
        seen.(s) <- true;
        while !stack <> [] do
          let x = List.hd !stack in
          stack := List.tl !stack;
          List.iter (fun y -> if y >= 0 && not seen.(y) then (seen.(y) <- true; stack := y :: !stack)) (gens x)
        done
      end
    done;
    !cells
  in
  let comp f g x = let y = g x in if y < 0 then -1 else f y in
  let v = count (fun x -> [ comp (b 0) (b 1) x; b 1 (b0 x); comp (b 0) (b 2) x;
                            (let y = b0 x in if b 2 y < 0 then -1 else b 2 y) ]) in
  let e = count (fun x -> [ b 1 x; b 2 x ]) in
  let f = count (fun x -> [ b 0 x; b 2 x ]) in
  let c = count (fun x -> [ b 0 x; b 1 x ]) in
  (v, e, f, c)

(* Euler characteristic V - E + F - C. *)
let euler (a : cmap_arrays) : int = let v, e, f, c = cells a in v - e + f - c

let reason_code (s : string) : int =
  let has sub =
    let ls = String.length s and lsub = String.length sub in
    let rec go i = i + lsub <= ls && (String.sub s i lsub = sub || go (i + 1)) in
    go 0
  in
  if has "non-orientable" then 3
  else if has "self-intersecting" then 4
  else if has "touches itself" then 5
  else if has "outside the sheet holds" then 6
  else 0

let () =
  let file = ref "" in
  Arg.parse [ ("--verbose", Arg.Set verbose, " print every case") ] (fun f -> file := f) "diff_collapse cases.txt";
  let ic = open_in !file in
  let t0 = Sys.time () in
  let total = ref 0 and collapsed = ref 0 and refused = ref 0 and checked_done = ref 0 in
  let rolled_unmodelled = ref 0 and euler_changed = ref 0 and euler_rollbacks = ref 0 in
  let unpredicted = ref 0 and generic = ref 0 and generic_disagree = ref 0 and checked_refused = ref 0 and slit_ok = ref false and split_classes = ref 0 in
  let rec loop () =
    let line = input_line ic in
    match words line with
    | "end" :: _ -> ()
    | "cases" :: _ -> loop ()
    | "case" :: k :: desc ->
        incr total;
        let slit = desc = [ "slit" ] in
        let desc = k ^ " (" ^ String.concat " " desc ^ ")" in
        let before = read_map ic (input_line ic) in
        let e = match words (input_line ic) with [ "edge"; e ] -> int_of_string e | _ -> failwith "edge" in
        let status_line () = match words (input_line ic) with
          | tag :: st :: why -> (tag, st, String.concat " " why) | _ -> failwith "status" in
        let _, c_st, c_why = status_line () in
        let c_after = if c_st = "done" then Some (read_map ic (input_line ic)) else None in
        let _, r_st, r_why = status_line () in
        let r_after = if r_st = "done" then Some (read_map ic (input_line ic)) else None in
        let bad msg = incr fail_count; Printf.printf "MISMATCH case %s: %s\n%!" desc msg in
        let model = M.collapse (model_of before) e in
        (match model, r_st, r_after with
         | M.Collapsed (c, res), "done", Some after ->
             incr collapsed;
             let mine = arrays_of res in
             if not (isomorphic mine after) then
               bad (Printf.sprintf "the model's result (%d darts) is not isomorphic to collapse_sheet_unchecked's (%d darts)" mine.n after.n);
             let chi0 = euler (arrays_of (model_of before)) and chi1 = euler mine in
             if chi0 <> chi1 then incr euler_changed;
             (* Sheet_euler.v: the cells after are the surviving merged
                classes (cells_as_predicted), and generic_sheet holds
                exactly when chi is kept. *)
             let t = M.sheet_tally (model_of before) c in
             let v0, e0, f0, _ = cells (arrays_of (model_of before)) and v1, e1, f1, _ = cells mine in
             let pv = v1 + t.M.t_vnodes = v0 + t.M.t_vsurv
             and pe = e1 + t.M.t_par + t.M.t_enodes = e0 + t.M.t_esurv
             and pf = f1 + t.M.t_side + t.M.t_fnodes = f0 + t.M.t_fsurv in
             (* Sheet_cells.v proves both claims when no merged vertex or
                edge class splits; the slit map shows they need it. *)
             let connected = M.vertex_classes_connectedb (model_of before) c
                             && M.edge_classes_connectedb (model_of before) c in
             if not connected then incr split_classes;
             if connected && not (pv && pe && pf) then begin
               incr unpredicted;
               bad (Printf.sprintf "the cells after are not the surviving merged classes of sheet_tally (V %b, E %b, F %b)" pv pe pf)
             end;
             let g = M.generic_tally t in  (* generic_sheet, on the tally above *)
             if g then incr generic;
             if connected && g <> (chi0 = chi1) then begin
               incr generic_disagree;
               bad (Printf.sprintf "generic_sheet is %b but the Euler characteristic %s" g
                      (if chi0 = chi1 then "is kept" else "changes"))
             end;
             (* Sheet_cells.v: checked_collapse keeps chi; it refuses (8)
                exactly where collapse_sheet rolls back for chi.  Its check,
                euler_check, is g && connected (computed above); on the
                slit map the extracted checked_collapse itself is run. *)
             let checked_refuses = not (g && connected) in
             if checked_refuses then incr checked_refused;
             if slit then begin
               if checked_refuses && chi0 <> chi1 && c_st = "rolledback"
                  && M.checked_collapse (model_of before) e = M.Refused 8 then slit_ok := true
               else bad "the slit map: the model's collapse must change chi, checked_collapse refuse, collapse_sheet roll back"
             end;
             (match c_st, c_after with
              | "done", Some a ->
                  incr checked_done;
                  if not (isomorphic mine a) then bad "the model's result is not isomorphic to collapse_sheet's";
                  if chi0 <> chi1 then bad "collapse_sheet kept the Euler characteristic, the model's result changes it";
                  if checked_refuses then bad "collapse_sheet is done, checked_collapse refuses"
              | "rolledback", _ ->
                  let has s = let n = String.length s in String.length c_why >= n && String.sub c_why 0 n = s in
                  if has "the map is not valid" || has "the hex count" then
                    bad ("collapse_sheet rolled back for a property the model proves: " ^ c_why)
                  else if has "the Euler characteristic changed" then begin
                    incr euler_rollbacks;
                    if chi0 = chi1 then bad "collapse_sheet saw the Euler characteristic change, the model does not";
                    if not checked_refuses then bad "collapse_sheet rolled back for chi, checked_collapse collapses"
                  end
                  else begin
                    incr rolled_unmodelled;
                    if checked_refuses then bad ("checked_collapse refuses, collapse_sheet passed chi and rolled back for: " ^ c_why)
                  end
              | st, _ -> bad ("collapse_sheet " ^ st ^ " where the bare contraction was done: " ^ c_why))
         | M.Refused k, "refused", _ ->
             incr refused;
             if k <> reason_code r_why then bad (Printf.sprintf "the model refuses (%d), the code for another reason: %s" k r_why);
             if c_st <> "refused" then bad "collapse_sheet did not refuse"
         | M.Refused k, st, _ -> bad (Printf.sprintf "the model refuses (%d), the code's contraction %s %s" k st r_why)
         | M.Collapsed _, st, _ -> bad (Printf.sprintf "the model collapses, the code's contraction %s: %s" st r_why));
        if !verbose then Printf.printf "case %s: code %s / %s\n%!" desc r_st c_st;
        loop ()
    | _ -> failwith ("unexpected line: " ^ line)
  in
  loop ();
  Printf.printf "diff_collapse: components matched with the same numbering: %d, with another: %d\n"
    !same_numbering !other_numbering;
  Printf.printf
    "diff_collapse: %d cases, %d collapsed by both (%d also by collapse_sheet, %d rolled back there for a check the model leaves out; Euler characteristic changed in %d, where collapse_sheet rolled back for it in %d), %d refused by both for the same reason; %d mismatches (%.1f s)\n"
    !total !collapsed !checked_done !rolled_unmodelled !euler_changed !euler_rollbacks !refused !fail_count (Sys.time () -. t0);
  Printf.printf
    "diff_collapse: Sheet_euler: generic_sheet holds in %d of the %d collapsed cases, disagrees with the Euler characteristic being kept in %d; cells after not as predicted in %d\n"
    !generic !collapsed !generic_disagree !unpredicted;
  Printf.printf
    "diff_collapse: Sheet_cells: a merged vertex or edge class splits in %d of the %d collapsed cases; checked_collapse refuses %d for its structure check (collapse_sheet rolled back for chi in %d)\n"
    !split_classes !collapsed !checked_refused !euler_rollbacks;
  if not !slit_ok then begin
    incr fail_count;
    print_endline "MISMATCH: the slit case is missing or not collapsed by the model"
  end;
  exit (if !fail_count = 0 && !total > 0 then 0 else 1)
