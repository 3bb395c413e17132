# nsp_sandbox: the zygote fork server, the hardened worker, the result protocol and the
# outcome classification. Links the JIT loader from src/jit when that target exists.
add_library(nsp_sandbox STATIC
  classify.cpp
  executor.cpp
  huge_heap.cpp
  plan_object.cpp
  result_protocol.cpp
  seccomp_policy.cpp
  wire.cpp
  worker.cpp
  zygote.cpp
  python_worker.cpp
  python_run.cpp
  python_result.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/python_bootstrap.cpp
)
add_library(nsp::sandbox ALIAS nsp_sandbox)
nsp_target_defaults(nsp_sandbox)
target_include_directories(nsp_sandbox PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(nsp_sandbox PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(nsp_sandbox PUBLIC nsp_runtime PRIVATE PkgConfig::SECCOMP ${CMAKE_DL_LIBS})
# Python plans: the bootstrap script, embedded (re-configured when it changes), and JSON for its
# result lines.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/python_bootstrap.py NSP_PYTHON_BOOTSTRAP)
configure_file(python_bootstrap.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/python_bootstrap.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python_bootstrap.py)
target_include_directories(nsp_sandbox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nsp_sandbox PRIVATE nlohmann_json::nlohmann_json)
if(TARGET nsp_jit)
  target_link_libraries(nsp_sandbox PUBLIC nsp_jit)
  target_compile_definitions(nsp_sandbox PRIVATE NSP_SANDBOX_HAVE_JIT=1)
endif()

# The result parser alone, for the fuzz target (benchmarks/sandbox-overhead/fuzz).
add_library(nsp_result_protocol STATIC result_protocol.cpp)
nsp_target_defaults(nsp_result_protocol)
