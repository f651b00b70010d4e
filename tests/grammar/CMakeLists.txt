# Tests of taskgrasp::grammar: the spec language, its schema and the bad-input corpus.
# Wired in by tests/CMakeLists.txt with `add_subdirectory(grammar)`; needs GTest, nlohmann_json
# (both found by the top-level CMakeLists) and, for the schema validation, python3 with the
# jsonschema and yaml modules (Debian: python3-jsonschema python3-yaml).
include(GoogleTest)

function(taskgrasp_grammar_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE taskgrasp::grammar GTest::gtest_main taskgrasp_warnings)
  target_compile_definitions(${name} PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS grammar)
endfunction()

taskgrasp_grammar_test(grammar_loader_test loader_test.cpp)
taskgrasp_grammar_test(grammar_bezier_test bezier_test.cpp)
taskgrasp_grammar_test(grammar_bad_input_test bad_input_test.cpp)
taskgrasp_grammar_test(grammar_warnings_test warnings_test.cpp)

# The schema test compares the schema with the loader's internal key table (grammar/src/reader.h).
taskgrasp_grammar_test(grammar_schema_test schema_test.cpp)
target_include_directories(grammar_schema_test PRIVATE ${PROJECT_SOURCE_DIR}/grammar/src)
target_link_libraries(grammar_schema_test PRIVATE nlohmann_json::nlohmann_json)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME grammar.schema_validate
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/schema_validate.py --root ${PROJECT_SOURCE_DIR})
  set_tests_properties(grammar.schema_validate PROPERTIES LABELS grammar)
else()
  message(WARNING "python3 not found: the schema validation test (grammar.schema_validate) is skipped")
endif()
