# One gltf.threejs_skin test: skin_dump FILE ANIMATION TIMES... > OUT/NAME.jsonl, then
# node three_skin.mjs FILE ANIMATION OUT/NAME.jsonl (its exit code is the test's). With POSE_NODE:
# `QUATSKULL pose -k FILE --animation ANIMATION --node POSE_NODE -t ...` instead of skin_dump.
get_filename_component(name ${FILE} NAME_WE)
file(MAKE_DIRECTORY ${OUT})
if(DEFINED POSE_NODE)
  set(dump ${OUT}/${name}.${ANIMATION}.pose${POSE_NODE}.jsonl)
  set(args)
  foreach(t ${TIMES})
    list(APPEND args -t ${t})
  endforeach()
  execute_process(COMMAND ${QUATSKULL} pose -k ${FILE} --animation ${ANIMATION} --node ${POSE_NODE} ${args}
                  OUTPUT_FILE ${dump} RESULT_VARIABLE rc)
else()
  set(dump ${OUT}/${name}.${ANIMATION}.jsonl)
  execute_process(COMMAND ${DUMP} ${FILE} ${ANIMATION} ${TIMES} OUTPUT_FILE ${dump} RESULT_VARIABLE rc)
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${dump}: exit ${rc}")
endif()
execute_process(COMMAND ${NODE} ${SCRIPT} ${FILE} ${ANIMATION} ${dump} ${POSE_NODE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "three_skin.mjs ${FILE} ${ANIMATION}: exit ${rc}")
endif()
