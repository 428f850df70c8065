// Reading spec text from a file or standard input, with a size limit so
// that absurd inputs are refused before any parsing.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "idapbc/core/errors.hpp"
#include "idapbc/spec/spec.hpp"

namespace idapbc::spec {

namespace {
constexpr std::size_t kMaxBytes = 1 << 20;

std::string read_all(std::istream& in, const SourceLocation& where) {
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes) {
      in.seekg(0, std::ios::end);
      std::size_t total = in ? static_cast<std::size_t>(in.tellg()) : text.size();
      throw errors::input_too_large(where, std::max(total, text.size()), kMaxBytes);
    }
  }
  return text;
}
}  // namespace

SourceText read_source(const std::string& path) {
  SourceText src;
  src.file = path == "-" ? "<stdin>" : path;
  SourceLocation where{src.file, 0, 0, ""};
  if (path == "-") {
    src.text = read_all(std::cin, where);
    return src;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw errors::cannot_read(where, "it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw errors::cannot_read(where, std::strerror(errno));
  in.seekg(0, std::ios::end);
  auto size = in.tellg();
  if (size > 0 && static_cast<std::size_t>(size) > kMaxBytes)
    throw errors::input_too_large({src.file, 1, 1, ""}, static_cast<std::size_t>(size), kMaxBytes);
  in.seekg(0, std::ios::beg);
  src.text = read_all(in, {src.file, 1, 1, ""});
  if (in.bad()) throw errors::cannot_read(where, "read error (is it a directory?)");
  return src;
}

}  // namespace idapbc::spec
