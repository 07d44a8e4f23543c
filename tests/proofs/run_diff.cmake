# ctest driver: export the cases, then check them with the extracted model.
execute_process(COMMAND ${EXPORT} ${CASES} OUTPUT_FILE ${WORK}/collapse_cases.txt RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "export_collapse failed (${rc})")
endif()
execute_process(COMMAND ${DRIVER} ${WORK}/collapse_cases.txt RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "diff_collapse: the model and the code disagree (${rc})")
endif()
