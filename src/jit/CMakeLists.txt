# nsp_jit: the only target that includes LLVM/Clang headers. Plan source -> object (Clang 19
# in-process, cached PCH, restricted file system) and object -> running code (ORC JITLink with an
# allow-list of libraries). LLVM's flags stay PRIVATE here (nsp_use_llvm), so exceptions stay on
# everywhere else.
add_library(nsp_jit STATIC
  compiler.cpp
  diagnostics.cpp
  header_access.cpp
  memory_files.cpp
  pch_cache.cpp
  native_target.cpp
  plan_loader.cpp
  symbol_policy.cpp
  plan_lines.cpp
)
add_library(nsp::jit ALIAS nsp_jit)
nsp_target_defaults(nsp_jit)
nsp_use_llvm(nsp_jit)
# Private headers of src/ (jit/plan_loader.hpp, jit/plan_lines.hpp) for the sandbox worker.
target_include_directories(nsp_jit PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(nsp_jit PUBLIC nsp_core nsp_runtime PRIVATE ${CMAKE_DL_LIBS})
# Where the runtime headers live: the source tree (a build-tree run) and the install prefix.
# Overridable at run time with CompileOptions::runtime_include_dir or $NSP_RUNTIME_INCLUDE_DIR.
target_compile_definitions(nsp_jit PRIVATE
  NSP_BUILD_RUNTIME_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/runtime/include"
  NSP_INSTALL_RUNTIME_INCLUDE_DIR="${CMAKE_INSTALL_FULL_INCLUDEDIR}"
  NSP_CLANG_EXECUTABLE="${NSP_CLANG_EXECUTABLE}")
