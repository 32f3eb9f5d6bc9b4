# The time-domain tests' databases: `abreast solve` on every case of tests/timedomain/data,
# written to OUT (cmake -DABREAST=... -DSRC=... -DOUT=... -P solve_databases.cmake).
file(MAKE_DIRECTORY ${OUT})
file(GLOB cases ${SRC}/*.yaml)
foreach(c ${cases})
  get_filename_component(name ${c} NAME_WE)
  execute_process(COMMAND ${ABREAST} solve ${c} -o ${OUT}/${name}.nc
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "abreast solve ${c} failed (${rc}): ${err}")
  endif()
endforeach()
