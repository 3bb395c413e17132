#include "memory_files.hpp"

#include <system_error>

#include <llvm/ADT/SmallString.h>

namespace nsp::jit {
namespace {

// Device number of the in-memory files' UniqueIDs: far from any real device, so Clang's
// FileManager never takes one of them for a file on disk.
constexpr std::uint64_t kMemoryDevice = 0x6e73706a6974ull;  // "nspjit"

class MemoryFile : public llvm::vfs::File {
 public:
  MemoryFile(llvm::vfs::Status status, llvm::MemoryBufferRef bytes)
      : status_(std::move(status)), bytes_(bytes) {}
  llvm::ErrorOr<llvm::vfs::Status> status() override { return status_; }
  llvm::ErrorOr<std::unique_ptr<llvm::MemoryBuffer>> getBuffer(const llvm::Twine&, int64_t, bool,
                                                               bool) override {
    // Not copied; the buffer's text is NUL-terminated where Clang needs it (both are
    // std::string-backed, whose data() ends with '\0').
    return llvm::MemoryBuffer::getMemBuffer(bytes_, /*RequiresNullTerminator=*/false);
  }
  std::error_code close() override { return {}; }

 private:
  llvm::vfs::Status status_;
  llvm::MemoryBufferRef bytes_;
};

class MemoryFilesFileSystem : public llvm::vfs::ProxyFileSystem {
 public:
  MemoryFilesFileSystem(llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> base,
                        std::vector<std::pair<std::string, llvm::MemoryBufferRef>> files)
      : ProxyFileSystem(std::move(base)), files_(std::move(files)), dirs_(parent_dirs(files_)) {}

  llvm::ErrorOr<llvm::vfs::Status> status(const llvm::Twine& path) override {
    if (auto i = find(path); i >= 0) return make_status(static_cast<std::size_t>(i));
    llvm::SmallString<256> p;
    llvm::StringRef s = path.toStringRef(p);
    for (std::size_t i = 0; i < dirs_.size(); ++i)  // Clang looks the directory up first
      if (dirs_[i] == s)
        return llvm::vfs::Status(dirs_[i], llvm::sys::fs::UniqueID(kMemoryDevice, 1000 + i),
                                 llvm::sys::TimePoint<>(), 0, 0, 0,
                                 llvm::sys::fs::file_type::directory_file,
                                 llvm::sys::fs::perms::all_read | llvm::sys::fs::perms::all_exe);
    return ProxyFileSystem::status(path);
  }
  llvm::ErrorOr<std::unique_ptr<llvm::vfs::File>> openFileForRead(
      const llvm::Twine& path) override {
    if (auto i = find(path); i >= 0)
      return std::make_unique<MemoryFile>(make_status(static_cast<std::size_t>(i)),
                                          files_[static_cast<std::size_t>(i)].second);
    return ProxyFileSystem::openFileForRead(path);
  }
  bool exists(const llvm::Twine& path) override {
    return find(path) >= 0 || ProxyFileSystem::exists(path);
  }

 private:
  static std::vector<std::string> parent_dirs(
      const std::vector<std::pair<std::string, llvm::MemoryBufferRef>>& files) {
    std::vector<std::string> dirs;
    for (const auto& f : files)
      for (auto cut = f.first.rfind('/'); cut != std::string::npos && cut > 0;
           cut = f.first.rfind('/', cut - 1)) {
        std::string d = f.first.substr(0, cut);
        bool known = false;
        for (const auto& x : dirs) known = known || x == d;
        if (!known) dirs.push_back(std::move(d));
      }
    return dirs;
  }
  long find(const llvm::Twine& path) const {
    llvm::SmallString<256> p;
    llvm::StringRef s = path.toStringRef(p);
    for (std::size_t i = 0; i < files_.size(); ++i)
      if (files_[i].first == s) return static_cast<long>(i);
    return -1;
  }
  llvm::vfs::Status make_status(std::size_t i) const {
    return llvm::vfs::Status(files_[i].first, llvm::sys::fs::UniqueID(kMemoryDevice, i + 1),
                             llvm::sys::TimePoint<>(), 0, 0, files_[i].second.getBufferSize(),
                             llvm::sys::fs::file_type::regular_file,
                             llvm::sys::fs::perms::all_read);
  }

  const std::vector<std::pair<std::string, llvm::MemoryBufferRef>> files_;
  const std::vector<std::string> dirs_;  // their parent directories ("/nsp-jit/pch", "/nsp-jit")
};

}  // namespace

llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> make_memory_files_file_system(
    llvm::IntrusiveRefCntPtr<llvm::vfs::FileSystem> base,
    std::vector<std::pair<std::string, llvm::MemoryBufferRef>> files) {
  return llvm::makeIntrusiveRefCnt<MemoryFilesFileSystem>(std::move(base), std::move(files));
}

}  // namespace nsp::jit
