// A few files served from memory over another file system: the compiler's prelude and its PCH.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <llvm/ADT/IntrusiveRefCntPtr.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/VirtualFileSystem.h>

namespace nsp::jit {

// `files`: absolute path -> bytes (not copied: they must outlive every compile using the file
// system). Every other path goes to `base`. Unlike llvm::vfs::InMemoryFileSystem, adding a file
// does not hash its contents (the PCH is ~55 MB: that was ~3.5 ms of every compile), and the
// result is immutable, so concurrent compiles may share it.
llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> make_memory_files_file_system(
    llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> base,
    std::vector<std::pair<std::string, llvm::MemoryBufferRef>> files);

}  // namespace nsp::jit
