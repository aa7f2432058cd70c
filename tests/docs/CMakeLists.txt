# The documentation's links: tools/check-links.py over README.md and docs/ in the source tree (the
# installed tree is checked by the install test), and a test that the checker catches what it must.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.links COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check-links.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links_catch_breakage
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_links_test.py
                 ${PROJECT_SOURCE_DIR}/tools/check-links.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links docs.links_catch_breakage PROPERTIES LABELS docs)
