# Compiles proofs/Sheet_collapse.v, Sheet_criteria.v, Sheet_euler.v and
# Extract_collapse.v in OUT (the last writes sheet_collapse_model.ml and .mli
# there), then links the
# OCaml driver diff_collapse.ml with the extracted model.
foreach(f Sheet_collapse.v Sheet_criteria.v Sheet_euler.v Extract_collapse.v)
  file(COPY ${PROOFS}/${f} DESTINATION ${OUT})
  execute_process(COMMAND ${COQC} -Q . Hexcmap ${f} WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "coqc ${f} failed")
  endif()
endforeach()
file(COPY ${DRIVER} DESTINATION ${OUT})
execute_process(COMMAND ${OCAMLFIND} ocamlopt -w -a sheet_collapse_model.mli sheet_collapse_model.ml
                        diff_collapse.ml -o diff_collapse
                WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ocamlopt failed")
endif()
