# Run by install.runs_from_any_directory (see CMakeLists.txt): -DBUILD_DIR -DSOURCE_DIR -DPREFIX -DWORK
# -DPYTHON -DREADELF. Installs the way the README says (--strip), then checks the installed tree.
file(REMOVE_RECURSE ${PREFIX} ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --strip
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --strip failed (${rc})")
endif()

# The documents: README, LICENSE and every file of docs/ (pictures, demo clips), byte for byte.
set(docdir ${PREFIX}/share/doc/quatskull)
file(GLOB_RECURSE docs RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/docs/*)
list(LENGTH docs n)
if(n EQUAL 0)
  message(FATAL_ERROR "no files under ${SOURCE_DIR}/docs")
endif()
foreach(doc README.md LICENSE ${docs})
  set(installed ${docdir}/${doc})
  if(NOT EXISTS ${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
  file(SHA256 ${installed} got)
  file(SHA256 ${SOURCE_DIR}/${doc} want)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "${installed} differs from ${SOURCE_DIR}/${doc}")
  endif()
endforeach()
# Every relative link and image in the installed README and docs resolves in the installed tree.
execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/tools/check-links.py --installed ${docdir}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "broken links in the installed documents (${docdir}):\n${err}${out}")
endif()
message(STATUS "${out}")

# No debug information in the installed binary, whatever the build tree's build type keeps for the debugger.
function(debug_sections exe out_var)
  execute_process(COMMAND ${READELF} -S -W ${exe} RESULT_VARIABLE rc OUTPUT_VARIABLE sections)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "readelf -S ${exe} failed (${rc})")
  endif()
  string(REGEX MATCHALL "\\.debug_[a-z_]+" found "${sections}")
  set(${out_var} "${found}" PARENT_SCOPE)
endfunction()
debug_sections(${PREFIX}/bin/quatskull installed_debug)
if(installed_debug)
  list(REMOVE_DUPLICATES installed_debug)
  message(FATAL_ERROR "the installed ${PREFIX}/bin/quatskull has debug sections: ${installed_debug}")
endif()

foreach(args "--version" "pose;--time;1" "render;--time;1;--size;64x48;--out;f.png")
  execute_process(COMMAND ${PREFIX}/bin/quatskull ${args} WORKING_DIRECTORY ${WORK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed quatskull ${args} exited ${rc}:\n${out}\n${err}")
  endif()
endforeach()
if(NOT EXISTS ${WORK}/f.png)
  message(FATAL_ERROR "installed quatskull render wrote no f.png")
endif()

# The bundled demonstration clips (src/app/core/bundled_clips.h) are installed, valid, and found by name
# (--keyframes NAME) from another directory: by `pose` and, under Xvfb when there is one, by the window.
foreach(clip skull turns pitch twist)
  set(file ${PREFIX}/share/quatskull/assets/animations/${clip}.json)
  execute_process(COMMAND ${PREFIX}/bin/quatskull check ${file} WORKING_DIRECTORY ${WORK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed quatskull check ${file} exited ${rc}:\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${PREFIX}/bin/quatskull pose --keyframes ${clip} --time 1 WORKING_DIRECTORY ${WORK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE by_name ERROR_VARIABLE err)
  execute_process(COMMAND ${PREFIX}/bin/quatskull pose --keyframes ${file} --time 1 WORKING_DIRECTORY ${WORK}
                  OUTPUT_VARIABLE by_path)
  if(NOT rc EQUAL 0 OR NOT by_name STREQUAL by_path)
    message(FATAL_ERROR "installed quatskull pose --keyframes ${clip} exited ${rc} or differs from the file's "
                        "pose:\n${by_name}\n${by_path}\n${err}")
  endif()
endforeach()
if(XVFB_RUN)
  execute_process(COMMAND ${XVFB_RUN} -a ${PREFIX}/bin/quatskull --keyframes pitch --paused --quit-after 3
                          --report ${WORK}/window.json
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(READ ${WORK}/window.json report)
  string(JSON path GET "${report}" clip path)
  string(JSON keys GET "${report}" clip keys)
  if(NOT rc EQUAL 0 OR NOT path STREQUAL "${PREFIX}/share/quatskull/assets/animations/pitch.json" OR
     NOT keys EQUAL 7)
    message(FATAL_ERROR "installed quatskull --keyframes pitch exited ${rc}, played '${path}' (${keys} keys):\n"
                        "${out}\n${err}")
  endif()
endif()
