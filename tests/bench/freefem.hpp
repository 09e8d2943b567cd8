#pragma once
// FreeFEM as a benchmark peer: FreeFem++ run on a script of the benchmark's, its start-up and the
// script's parse included (about 0.1 s here). Skipped, with the reason, when FreeFem++ is not installed.
#include "temp_dir.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace basinmesh::bench {

// Runs the script once per iteration in a fresh folder; `read` then gets the folder, for the script's
// results. False (the benchmark skipped) without FreeFem++ or when it fails.
template <class Read>
bool run_freefem(benchmark::State& state, const std::string& script, Read&& read) {
  if (std::system("command -v FreeFem++ > /dev/null 2>&1") != 0) {
    state.SkipWithError("FreeFem++ is not installed (Debian package freefem++)");
    return false;
  }
  const test::TempDir scratch("bench-freefem");
  std::ofstream(scratch.path() / "run.edp") << script;
  const std::string command = "cd '" + scratch.path().string() + "' && FreeFem++ -nw -ne run.edp > /dev/null 2>&1";
  for (auto _ : state)
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("FreeFem++ failed");
      return false;
    }
  read(scratch.path());
  return true;
}

}  // namespace basinmesh::bench
