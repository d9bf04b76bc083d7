// run_command: runs a shell command line as a test's child (popen), and
// returns its exit status (-1 if it did not exit) with its stdout and
// stderr together, for the tests that run a program to completion.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace nbvscout::test_support {

inline int run_command(const std::string& command, std::string& output) {
  output.clear();
  std::FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace nbvscout::test_support
