# sandbox_test: the zygote/executor against the hostile and good plan corpus, stress and
# concurrency, the result parser and the outcome messages. Its main() starts the zygote first.
nsp_add_test(sandbox_test
  SOURCES main.cpp plan_build.cpp result_protocol_test.cpp classify_test.cpp corpus_test.cpp
          stress_test.cpp orc_plans_test.cpp huge_heap_test.cpp
  LIBS nsp_sandbox nsp_core
  LABELS sandbox)
target_include_directories(sandbox_test PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET nsp_jit)
  target_compile_definitions(sandbox_test PRIVATE NSP_SANDBOX_TEST_HAVE_COMPILER=1)
endif()
set_tests_properties(sandbox_test PROPERTIES TIMEOUT 1200)
