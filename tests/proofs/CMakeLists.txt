# Differential test of collapse_sheet against the Coq model of proofs/:
# export_collapse writes generated cases (maps before and after, in index
# form 24 hex + slot); the model's collapse, extracted from
# proofs/Sheet_collapse.v to OCaml, computes its own result from the map
# before and the edge, and diff_collapse checks that the two are isomorphic
# (or that both refuse).  Needs coqc and ocamlfind/ocamlopt (Debian: coq,
# ocaml-findlib); without them the test is not added.
add_executable(export_collapse export_collapse.cpp)
target_link_libraries(export_collapse PRIVATE hexcmap::hexcmap hexcmap_warnings)

find_program(HEXCMAP_COQC coqc)
find_program(HEXCMAP_OCAMLFIND ocamlfind)
if(HEXCMAP_COQC AND HEXCMAP_OCAMLFIND)
  set(proofs_dir ${PROJECT_SOURCE_DIR}/proofs)
  set(model_dir ${CMAKE_CURRENT_BINARY_DIR}/model)
  # The model is Sheet_collapse.v, with the tally of a sheet of Sheet_euler.v
  # (and Sheet_criteria.v, which it imports); standard library only.
  set(coq_sources ${proofs_dir}/Sheet_collapse.v ${proofs_dir}/Sheet_criteria.v ${proofs_dir}/Sheet_euler.v)
  add_custom_command(
    OUTPUT ${model_dir}/diff_collapse
    COMMAND ${CMAKE_COMMAND} -E make_directory ${model_dir}
    COMMAND ${CMAKE_COMMAND} -DPROOFS=${proofs_dir} -DOUT=${model_dir} -DCOQC=${HEXCMAP_COQC}
            -DOCAMLFIND=${HEXCMAP_OCAMLFIND} -DDRIVER=${CMAKE_CURRENT_SOURCE_DIR}/diff_collapse.ml
            -P ${CMAKE_CURRENT_SOURCE_DIR}/extract_model.cmake
    DEPENDS ${coq_sources} ${proofs_dir}/Extract_collapse.v ${CMAKE_CURRENT_SOURCE_DIR}/diff_collapse.ml
            ${CMAKE_CURRENT_SOURCE_DIR}/extract_model.cmake
    COMMENT "Extracting the Coq collapse model to OCaml and building diff_collapse"
    VERBATIM)
  add_custom_target(diff_collapse_model ALL DEPENDS ${model_dir}/diff_collapse)
  add_test(NAME Proofs.CollapseModelMatchesCode
           COMMAND ${CMAKE_COMMAND} -DEXPORT=$<TARGET_FILE:export_collapse>
                   -DDRIVER=${model_dir}/diff_collapse -DCASES=600 -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_diff.cmake)
  set_tests_properties(Proofs.CollapseModelMatchesCode PROPERTIES TIMEOUT 600)
else()
  message(WARNING "coqc or ocamlfind not found: the differential test of the collapse model is not added")
endif()
