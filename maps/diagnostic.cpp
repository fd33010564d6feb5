#include "maps/diagnostic.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace lockstep::maps {

std::string Diagnostic::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message;
}

LoadError::LoadError(Diagnostic d) : std::runtime_error(d.str()), diag_(std::move(d)) {}

std::string readInputFile(const std::filesystem::path& file, std::string_view what) {
  const std::string kind(what);
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw LoadError({file.string(), 1, 1, "is a directory, not a " + kind + " file"});
  auto fail = [&](int err) {
    throw LoadError({file.string(), 1, 1, "cannot read " + kind + " file: " + std::strerror(err)});
  };
  errno = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"),
                                                          std::fclose);
  if (!f) fail(errno != 0 ? errno : EIO);
  std::string text;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) text.append(buf, n);
  if (std::ferror(f.get())) fail(errno != 0 ? errno : EIO);
  return text;
}

}  // namespace lockstep::maps
