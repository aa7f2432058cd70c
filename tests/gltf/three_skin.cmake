# One gltf.threejs_skin test: skin_dump FILE ANIMATION TIMES... > OUT/NAME.jsonl, then
# node three_skin.mjs FILE ANIMATION OUT/NAME.jsonl (its exit code is the test's).
get_filename_component(name ${FILE} NAME_WE)
file(MAKE_DIRECTORY ${OUT})
set(dump ${OUT}/${name}.${ANIMATION}.jsonl)
execute_process(COMMAND ${DUMP} ${FILE} ${ANIMATION} ${TIMES} OUTPUT_FILE ${dump} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "skin_dump ${FILE} ${ANIMATION}: exit ${rc}")
endif()
execute_process(COMMAND ${NODE} ${SCRIPT} ${FILE} ${ANIMATION} ${dump} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "three_skin.mjs ${FILE} ${ANIMATION}: exit ${rc}")
endif()
