#include "output.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace luding::io {

std::string temp_sibling(const std::string& file) {
  const std::filesystem::path target(file);
  std::string name = ".";  // built by appends: GCC 12 warns falsely on "." + std::string
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  return (target.parent_path() / name).string();
}

void write_atomic(const std::string& file, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(file);
  const fs::path tmp(temp_sibling(file));
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp);
      throw std::runtime_error("write failed: " + tmp.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp);
    throw std::runtime_error("cannot create " + file + ": " + ec.message());
  }
}

}  // namespace luding::io
