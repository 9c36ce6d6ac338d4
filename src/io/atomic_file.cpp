#include "io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/io_error.h"

namespace stepfis::io {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw IoError(file.string(), 0, "", what + ": " + std::strerror(errno));
}

// The file a save replaces: a symlink (or a chain of them) is followed so
// that the link stays and its target gets the new contents.
std::filesystem::path resolveLinks(const std::filesystem::path& target) {
  std::filesystem::path p = target;
  std::error_code ec;
  for (int hops = 0; hops < 40 && std::filesystem::is_symlink(p, ec); ++hops) {
    const std::filesystem::path next = std::filesystem::read_symlink(p, ec);
    if (ec) break;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  return p;
}

// Writes `contents` to a new temporary file beside `file` (mode: the existing
// file's, else 0644 less the umask) and returns its name.
std::filesystem::path writeTemporary(const std::filesystem::path& file, std::string_view contents,
                                     const std::filesystem::path& named) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  std::random_device rd;
  const std::filesystem::path tmp =
      dir / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) fail(named, "cannot create temporary file");
  struct stat old {};
  if (::stat(file.c_str(), &old) == 0 && S_ISREG(old.st_mode)) (void)::fchmod(fd, old.st_mode & 07777);
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      errno = err;
      fail(named, "write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    errno = err;
    fail(named, "flush failed");
  }
  return tmp;
}

void renameOver(const std::filesystem::path& tmp, const std::filesystem::path& file, const std::filesystem::path& named) {
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    errno = err;
    fail(named, "cannot replace the file");
  }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& target, std::string_view contents) {
  const std::filesystem::path file = resolveLinks(target);
  renameOver(writeTemporary(file, contents, target), file, target);
}

void OutputBatch::add(const std::filesystem::path& target, std::string contents) {
  outputs_.push_back({target, std::move(contents)});
}

void OutputBatch::commit() {
  std::vector<std::filesystem::path> files, temps;
  try {
    for (const auto& o : outputs_) {
      files.push_back(resolveLinks(o.target));
      temps.push_back(writeTemporary(files.back(), o.contents, o.target));
    }
  } catch (...) {
    for (const auto& t : temps) ::unlink(t.c_str());
    throw;
  }
  // Every temporary is on disk: a rename within one folder does not fail for want of space.
  for (std::size_t i = 0; i < temps.size(); ++i) {
    try {
      renameOver(temps[i], files[i], outputs_[i].target);
    } catch (...) {
      for (std::size_t j = i + 1; j < temps.size(); ++j) ::unlink(temps[j].c_str());
      throw;
    }
  }
  outputs_.clear();
}

std::string readTextFile(const std::filesystem::path& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked before any read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw IoError(path.string(), 0, "", "no such file");
    fail(path, "cannot open");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    errno = err;
    fail(path, "cannot read");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    const char* kind = S_ISDIR(st.st_mode)    ? "is a directory"
                       : S_ISFIFO(st.st_mode) ? "is a FIFO (named pipe)"
                       : S_ISSOCK(st.st_mode) ? "is a socket"
                                              : "is a device";
    throw IoError(path.string(), 0, "", std::string(kind) + ", not a regular file");
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      errno = err;
      fail(path, "read failed");
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace stepfis::io
