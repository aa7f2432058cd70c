# Checks of the glTF export that no one here wrote, run by node from the build tree:
#   gltf.npm_ci     installs the pinned gltf-validator and three (package-lock.json) into build/npm
#   gltf.samples    `quatskull export` writes GLB files from sample clips (gltf_samples.cpp makes the
#                   inputs) and `quatskull pose` samples them (run_samples.py)
#   gltf.validator  Khronos glTF-Validator: 0 errors and 0 warnings for each file and for skull.glb
#   gltf.threejs.*  three.js GLTFLoader + AnimationMixer: node 0's matrices equal quatskull's poses
#                   (cubic_keys: translation and scale equal, rotation within the export's 5e-4 rad)
#   gltf.cli        the command line with glTF files (cli_gltf_test.py)
#   gltf.window     the window with an export as --model and --keyframes (window_gltf_test.py, Xvfb)
# Needs node and npm (tools/setup-deps.sh) and the npm registry for gltf.npm_ci.
find_program(QS_NODE NAMES node nodejs)
find_program(QS_NPM NAMES npm)
if(NOT QS_NODE OR NOT QS_NPM)
  message(FATAL_ERROR "tests/gltf needs node and npm: run tools/setup-deps.sh (or leave the suite out with "
                      "-DQS_TEST_SUITES=\"anim;assets;...\")")
endif()
set(npm_dir ${CMAKE_BINARY_DIR}/npm)
set(samples_dir ${CMAKE_BINARY_DIR}/gltf-samples)

add_executable(gltf_samples gltf_samples.cpp)
target_link_libraries(gltf_samples PRIVATE qs_defaults qs_assets qs_base qs_io)

add_test(NAME gltf.npm_ci
         COMMAND ${CMAKE_COMMAND} -DNPM=${QS_NPM} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DDEST=${npm_dir}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.cmake)
set_tests_properties(gltf.npm_ci PROPERTIES FIXTURES_SETUP gltf_npm LABELS gltf TIMEOUT 300)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME gltf.samples
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_samples.py $<TARGET_FILE:quatskull>
                 $<TARGET_FILE:gltf_samples> ${samples_dir} ${PROJECT_SOURCE_DIR}/assets/models/skull.glb
                 ${PROJECT_SOURCE_DIR}/assets/animations/skull.json)
set_tests_properties(gltf.samples PROPERTIES FIXTURES_SETUP gltf_samples LABELS gltf TIMEOUT 120)

set(samples linear step mixed cubic cubic_keys)
set(sample_files)
foreach(s ${samples})
  list(APPEND sample_files ${samples_dir}/${s}.glb)
endforeach()
# node finds ES modules' packages only in node_modules folders above the importing script (NODE_PATH does
# not apply to `import`), so the scripts run from a copy next to the packages; CMake re-copies on edits.
configure_file(validate.mjs ${npm_dir}/validate.mjs COPYONLY)
configure_file(three_sample.mjs ${npm_dir}/three_sample.mjs COPYONLY)
add_test(NAME gltf.validator
         COMMAND ${QS_NODE} ${npm_dir}/validate.mjs ${sample_files}
                 ${PROJECT_SOURCE_DIR}/assets/models/skull.glb)
# cubic_keys is an export of "cubic" keyframes: its translation and scale are CUBICSPLINE (held to 1e-5
# like the others), but glTF has no SQUAD, so its rotation is LINEAR samples that the export promises to
# keep within 5e-4 rad of quatskull's curve (assets/gltf_export.h); that promise is the rotation's limit.
set(threejs_args_cubic_keys 5e-4)
foreach(s ${samples})
  add_test(NAME gltf.threejs.${s}
           COMMAND ${QS_NODE} ${npm_dir}/three_sample.mjs ${samples_dir}/${s}.glb
                   ${samples_dir}/${s}.poses.jsonl ${threejs_args_${s}})
  list(APPEND node_tests gltf.threejs.${s})
endforeach()
set_tests_properties(gltf.validator ${node_tests} PROPERTIES
  FIXTURES_REQUIRED "gltf_npm;gltf_samples" LABELS gltf TIMEOUT 120)

# The command line with glTF keyframes: export, check, pose and render on the export, exit codes.
add_test(NAME gltf.cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_gltf_test.py $<TARGET_FILE:quatskull>
                 ${PROJECT_SOURCE_DIR}/assets/animations/skull.json ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(gltf.cli PROPERTIES LABELS "gltf;cli" TIMEOUT 600
  ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")

# The window with an exported GLB as both model and animation: the bundled skull's picture, byte for byte.
# Under a private Xvfb like the window suite, sharing its lock (xvfb-run -a races for display numbers).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME gltf.window
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/window_gltf_test.py $<TARGET_FILE:quatskull>
                   ${PROJECT_SOURCE_DIR}/assets/animations/skull.json ${CMAKE_CURRENT_BINARY_DIR}/window)
  set_tests_properties(gltf.window PROPERTIES LABELS "gltf;window" RESOURCE_LOCK xvfb TIMEOUT 300
    ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")
endif()

# Skeletons and skins (issue 22) against three.js (GLTFLoader + AnimationMixer + SkinnedMesh): Blender
# 3.4 exports made by tools/make-test-rigs.py (data/), their joint world matrices and linear-blend
# skinned vertices from skin_dump (quatskull's loader and skeleton jobs) at times across and beyond
# the clip, compared by three_skin.mjs within 1e-5 relative after negating z.
add_executable(skin_dump skin_dump.cpp)
target_link_libraries(skin_dump PRIVATE qs_defaults qs_assets qs_anim qs_base)
configure_file(three_skin.mjs ${npm_dir}/three_skin.mjs COPYONLY)
set(skin_times -0.1 0 0.05 0.2 0.37 0.5 0.71 0.99 1 1.013 1.25 1.5 1.62 1.9 2 2.4)
foreach(rig twist_linear:0 twist_bezier:twist hier:all hier:0 hier:child_action)
  string(REPLACE ":" ";" parts ${rig})
  list(GET parts 0 file)
  list(GET parts 1 animation)
  add_test(NAME gltf.threejs_skin.${file}.${animation}
           COMMAND ${CMAKE_COMMAND} -DDUMP=$<TARGET_FILE:skin_dump> -DNODE=${QS_NODE}
                   -DSCRIPT=${npm_dir}/three_skin.mjs -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/data/${file}.glb
                   -DANIMATION=${animation} "-DTIMES=${skin_times}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/skin
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/three_skin.cmake)
  set_tests_properties(gltf.threejs_skin.${file}.${animation} PROPERTIES
    FIXTURES_REQUIRED gltf_npm LABELS gltf TIMEOUT 120)
endforeach()
# `quatskull pose --node` on the two-object scene: each node's world matrix (the child's down from its
# parent) against three.js, one animation and all at once.
foreach(case all:0 all:1 1:0 0:1)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 animation)
  list(GET parts 1 node)
  add_test(NAME gltf.threejs_pose.hier.${animation}.node${node}
           COMMAND ${CMAKE_COMMAND} -DQUATSKULL=$<TARGET_FILE:quatskull> -DPOSE_NODE=${node} -DNODE=${QS_NODE}
                   -DSCRIPT=${npm_dir}/three_skin.mjs -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/data/hier.glb
                   -DANIMATION=${animation} "-DTIMES=${skin_times}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/skin
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/three_skin.cmake)
  set_tests_properties(gltf.threejs_pose.hier.${animation}.node${node} PROPERTIES
    FIXTURES_REQUIRED gltf_npm LABELS gltf TIMEOUT 120)
endforeach()
# `quatskull pose --model` on the two-object scene, played as a node tree (a one-influence skin, as
# render and the window draw it): every node's world and every vertex (each cube's own positions times
# its node's matrixWorld in three.js) for each animation and all at once.
foreach(animation all 0 child_action)
  add_test(NAME gltf.threejs_tree.hier.${animation}
           COMMAND ${CMAKE_COMMAND} -DQUATSKULL=$<TARGET_FILE:quatskull> -DPOSE_NODE=model -DNODE=${QS_NODE}
                   -DSCRIPT=${npm_dir}/three_skin.mjs -DFILE=${CMAKE_CURRENT_SOURCE_DIR}/data/hier.glb
                   -DANIMATION=${animation} "-DTIMES=${skin_times}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/skin
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/three_skin.cmake)
  set_tests_properties(gltf.threejs_tree.hier.${animation} PROPERTIES
    FIXTURES_REQUIRED gltf_npm LABELS gltf TIMEOUT 120)
endforeach()
# The command line with node trees and skins: the bad-rig corpus (tests/gltf/bad), pose down the tree,
# check's tree and skin lines, a --model's mistyped --animation (cli_skin_test.py).
add_test(NAME gltf.cli_skin
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_skin_test.py $<TARGET_FILE:quatskull>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/bad)
set_tests_properties(gltf.cli_skin PROPERTIES LABELS "gltf;cli" TIMEOUT 300
  ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")
