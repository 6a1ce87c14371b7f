#include "scene/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <streambuf>
#include <string>
#include <vector>

namespace scene {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw OutputError("cannot write " + path.string() + ": " + what + ": " + std::strerror(error));
}

// unique within the process and across processes sharing the folder
fs::path temporary_name_for(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  std::string name(".");
  name += target.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(counter++);
  return target.parent_path() / name;
}

void write_all(int fd, const char* data, size_t size, const fs::path& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "write failed", errno);
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
}

// the rename itself is durable only once the folder is synced
void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: some file systems refuse to open folders
  ::fsync(fd);
  ::close(fd);
}

// A buffered std::streambuf over a file descriptor.
class FdBuffer : public std::streambuf {
 public:
  FdBuffer(int fd, fs::path shown) : fd_(fd), shown_(std::move(shown)), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  void flush_all() {
    write_all(fd_, pbase(), static_cast<size_t>(pptr() - pbase()), shown_);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }

 protected:
  int_type overflow(int_type ch) override {
    flush_all();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n > epptr() - pptr()) {
      flush_all();
      if (n >= static_cast<std::streamsize>(buffer_.size())) {
        write_all(fd_, s, static_cast<size_t>(n), shown_);
        return n;
      }
    }
    std::memcpy(pptr(), s, static_cast<size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }

 private:
  int fd_;
  fs::path shown_;
  std::vector<char> buffer_;
};

}  // namespace

struct AtomicFile::Impl {
  fs::path target;
  fs::path temporary;
  int fd = -1;
  bool committed = false;
  std::unique_ptr<FdBuffer> buffer;
  std::unique_ptr<std::ostream> stream;
};

AtomicFile::AtomicFile(fs::path path) : impl_(std::make_unique<Impl>()) {
  impl_->target = std::move(path);
  impl_->temporary = temporary_name_for(impl_->target);
  impl_->fd = ::open(impl_->temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (impl_->fd < 0) fail(impl_->target, "cannot create the temporary file " + impl_->temporary.string(), errno);
  impl_->buffer = std::make_unique<FdBuffer>(impl_->fd, impl_->target);
  impl_->stream = std::make_unique<std::ostream>(impl_->buffer.get());
  // a failed write throws from inside the buffer; let it reach the caller
  impl_->stream->exceptions(std::ios::badbit);
}

AtomicFile::~AtomicFile() {
  if (!impl_ || impl_->committed) return;
  if (impl_->fd >= 0) ::close(impl_->fd);
  std::error_code ignored;
  fs::remove(impl_->temporary, ignored);
}

AtomicFile::AtomicFile(AtomicFile&&) noexcept = default;
AtomicFile& AtomicFile::operator=(AtomicFile&&) noexcept = default;

std::ostream& AtomicFile::stream() {
  if (impl_->committed) throw OutputError(impl_->target.string() + ": written to after commit()");
  return *impl_->stream;
}

void AtomicFile::commit() {
  if (impl_->committed) return;
  impl_->stream->flush();
  impl_->buffer->flush_all();
  if (::fsync(impl_->fd) != 0) fail(impl_->target, "fsync failed", errno);
  if (::close(impl_->fd) != 0) {
    impl_->fd = -1;
    fail(impl_->target, "close failed", errno);
  }
  impl_->fd = -1;
  if (::rename(impl_->temporary.c_str(), impl_->target.c_str()) != 0)
    fail(impl_->target, "rename from " + impl_->temporary.string() + " failed", errno);
  impl_->committed = true;
  sync_folder(impl_->target.parent_path());
}

bool AtomicFile::committed() const { return impl_->committed; }
const fs::path& AtomicFile::path() const { return impl_->target; }
const fs::path& AtomicFile::temporary_path() const { return impl_->temporary; }

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

}  // namespace scene
