# examples/barge_time_domain.yaml then examples/floating_barge.yaml in a scratch folder; the
# simulation file must say it floated and hold motion, the force components, wave_elevation
# and K(t).
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(COPY ${EXAMPLES}/barge_time_domain.yaml ${EXAMPLES}/floating_barge.yaml DESTINATION ${OUT})
execute_process(COMMAND ${ABREAST} solve barge_time_domain.yaml -o barge_time_domain.nc WORKING_DIRECTORY ${OUT}
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "abreast solve failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${ABREAST} simulate floating_barge.yaml -o run.nc --json WORKING_DIRECTORY ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "abreast simulate failed (${rc}): ${err}")
endif()
foreach(key "\"n_floating_bodies\": 1" "\"radiation\": \"convolution\"" "\"wave_components\": 200" "\"termination\": \"completed\"")
  string(FIND "${json}" "${key}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the run summary lacks ${key}: ${json}")
  endif()
endforeach()
file(READ ${OUT}/run.nc head LIMIT 4 HEX)
if(NOT head STREQUAL "89484446")
  message(FATAL_ERROR "run.nc is not a NetCDF-4 file (${head})")
endif()
# NetCDF-4 (HDF5) stores variable names as plain strings.
file(STRINGS ${OUT}/run.nc names REGEX "motion|_force|wave_elevation|retardation_kernel|added_mass")
foreach(v motion excitation_force radiation_force hydrostatic_force wave_elevation retardation_kernel added_mass_infinite)
  string(FIND "${names}" "${v}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "run.nc has no variable ${v}")
  endif()
endforeach()
