#pragma once
// `ludingcal verify RESULT.json --code CODE`: the export run in the real code (docs/verify.md).
#include <CLI/CLI.hpp>
#include <string>

#include "common.hpp"
#include "io/verify.hpp"

namespace luding::cli {

struct VerifyCmdOptions {
  std::string file;
  io::VerifyOptions verify;
  OutputOptions out;
};

CLI::App* setup_verify(CLI::App& app, VerifyCmdOptions& o);
int run_verify(const VerifyCmdOptions& o);

}  // namespace luding::cli
