// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One libFuzzer binary for every target of fuzz_targets.h: it is linked
// once (the readers' code is large) and run under the name fuzz_<target>
// (a link the build makes), whose suffix picks the target.

#include "fuzz_targets.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

const toposimp_fuzz::Target* chosen = nullptr;

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
  const std::string self = std::filesystem::path((*argv)[0]).filename().string();
  const std::string prefix = "fuzz_";
  if(self.rfind(prefix, 0) == 0)
    chosen = toposimp_fuzz::target_named(self.substr(prefix.size()));
  if(chosen == nullptr) {
    std::fprintf(stderr, "%s: run as fuzz_<target>, one of:", self.c_str());
    for(const auto& t : toposimp_fuzz::targets())
      std::fprintf(stderr, " %s", t.name);
    std::fprintf(stderr, "\n");
    std::exit(2);
  }
  (void)argc;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  chosen->run(data, size);
  return 0;
}
