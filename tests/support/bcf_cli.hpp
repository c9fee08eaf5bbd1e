#pragma once
// The shell command that runs this build's `bcf` with the test plugins (BCF_PLUGIN_PATH), for the
// tests that drive the command line; both paths single-quoted.
#include "test_support.hpp"

#include <string>

namespace bcf::test {

inline std::string bcf_cli() {
  return "BCF_PLUGIN_PATH='" + plugin_dir().string() + "' '" + (bin_dir() / "bcf").string() + "'";
}

// `bcf <arguments>` with its standard error merged into the output.
inline std::string bcf_command(const std::string& arguments) { return bcf_cli() + " " + arguments + " 2>&1"; }

}  // namespace bcf::test
